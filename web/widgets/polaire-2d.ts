// polaire-2d: drag the point P of the plane, or set r and θ; x and y follow, from the core.
// "Tourner puis avancer" replays the two moves that place (r, θ).
import {
  BufferGeometry,
  CircleGeometry,
  ConeGeometry,
  Line,
  LineBasicMaterial,
  LineDashedMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  OrthographicCamera,
  Scene,
  Vector3,
} from 'three';
import model, { arcPoints } from './polaire-2d.model.mjs';
import type { S as PolarState } from './polaire-2d.model.mjs';
import { disposeScene, fitOrtho, label, ribbon, type Palette } from './scene';
import type { Pose, View, ViewContext, WidgetModule } from './types';

const HALF = 4.7;

type PolarView = View<PolarState> & { camera: OrthographicCamera };

function createView({ core, renderer, palette }: ViewContext): PolarView {
  const scene = new Scene();
  const camera = new OrthographicCamera(-HALF, HALF, HALF, -HALF, -10, 10);
  camera.position.z = 5;
  let p: Palette = palette;

  const gridPts: Vector3[] = [];
  for (let k = -4; k <= 4; k++) {
    gridPts.push(new Vector3(k, -4, 0), new Vector3(k, 4, 0), new Vector3(-4, k, 0), new Vector3(4, k, 0));
  }
  const grid = new LineSegments(new BufferGeometry().setFromPoints(gridPts), new LineBasicMaterial());
  const axis = new Line(new BufferGeometry().setFromPoints([new Vector3(0, 0, 0), new Vector3(4.35, 0, 0)]), new LineBasicMaterial());
  const head = new Mesh(new ConeGeometry(0.09, 0.3, 12), new MeshBasicMaterial());
  head.position.set(4.4, 0, 0);
  head.rotation.z = -Math.PI / 2;
  const pole = new Mesh(new CircleGeometry(0.08, 20), new MeshBasicMaterial());
  const point = new Mesh(new CircleGeometry(0.14, 28), new MeshBasicMaterial());
  const radius = new Line(new BufferGeometry().setFromPoints([new Vector3(), new Vector3()]), new LineBasicMaterial());
  const ray = new Line(
    new BufferGeometry().setFromPoints([new Vector3(), new Vector3()]),
    new LineDashedMaterial({ dashSize: 0.15, gapSize: 0.1 }),
  );
  const arc = new Line(new BufferGeometry(), new LineBasicMaterial());
  // the projector theme's thick lines: flat bands (WebGL ignores a line's width), shown in place
  // of the GL lines when the palette's weight is above 1
  const band = () => new Mesh(new BufferGeometry(), new MeshBasicMaterial());
  const thick = { axis: band(), radius: band(), ray: band(), arc: band() };
  thick.axis.geometry = ribbon([new Vector3(0, 0, 0), new Vector3(4.35, 0, 0)], 0.02);
  scene.add(grid, axis, head, pole, radius, ray, arc, thick.axis, thick.radius, thick.ray, thick.arc, point);
  /** half the width of a thick line, in plane units */
  const half = () => 0.018 * p.weight;

  let labels: ReturnType<typeof label>[] = [];
  const makeLabels = () => {
    for (const l of labels) {
      scene.remove(l);
      disposeScene(l);
    }
    // larger names with the projector theme's thick lines
    const grow = 1 + (p.weight - 1) * 0.3;
    const mk = (t: string, c = p.text, h = 0.36) => {
      const l = label(t, c, h * grow);
      scene.add(l);
      return l;
    };
    labels = [mk('axe polaire', p.axisX, 0.3), mk('O'), mk('P', p.accent2, 0.42), mk('r', p.accent2), mk('θ', p.accent)];
  };

  const paint = () => {
    (grid.material as LineBasicMaterial).color.copy(p.grid);
    (axis.material as LineBasicMaterial).color.copy(p.axisX);
    (head.material as MeshBasicMaterial).color.copy(p.axisX);
    (pole.material as MeshBasicMaterial).color.copy(p.text);
    (point.material as MeshBasicMaterial).color.copy(p.accent2);
    (radius.material as LineBasicMaterial).color.copy(p.accent2);
    (ray.material as LineDashedMaterial).color.copy(p.muted);
    (arc.material as LineBasicMaterial).color.copy(p.accent);
    thick.axis.material.color.copy(p.axisX);
    thick.radius.material.color.copy(p.accent2);
    thick.ray.material.color.copy(p.muted);
    thick.arc.material.color.copy(p.accent);
    const heavy = p.weight > 1;
    axis.visible = radius.visible = arc.visible = !heavy;
    for (const m of Object.values(thick)) m.visible = heavy;
    thick.axis.geometry.dispose();
    thick.axis.geometry = ribbon([new Vector3(0, 0, 0), new Vector3(4.35, 0, 0)], half());
    head.scale.setScalar(heavy ? 1.5 : 1);
    renderer.setClearColor(p.bg);
    makeLabels();
  };
  paint();

  const xy = (r: number, thetaDeg: number) => {
    const [x, y] = core.polarToCartesian(r, core.radians(thetaDeg));
    return new Vector3(x, y, 0);
  };

  return {
    camera,
    render(state: PolarState, pose: Pose | null) {
      const { r, theta } = state;
      // during "tourner puis avancer": phase 0 turns the ray, phase 1 moves along it
      const turning = pose?.phase === 0;
      const shownTheta = turning ? core.lerp(0, theta, pose!.s) : theta;
      const shownR = pose ? (turning ? 0 : core.lerp(0, r, pose.s)) : r;
      const P = xy(shownR, shownTheta);
      point.position.copy(P);
      point.visible = !turning;
      radius.geometry.setFromPoints([new Vector3(), P]);
      ray.visible = !!pose;
      ray.geometry.setFromPoints([new Vector3(), xy(4.3, shownTheta)]);
      ray.computeLineDistances();
      const pts = arcPoints(shownTheta, core, 0.8).map(([x, y]: number[]) => new Vector3(x, y, 0));
      arc.geometry.dispose();
      arc.geometry = new BufferGeometry().setFromPoints(pts);
      if (p.weight > 1) {
        const set = (m: Mesh<BufferGeometry, MeshBasicMaterial>, g: BufferGeometry) => {
          m.geometry.dispose();
          m.geometry = g;
        };
        set(thick.radius, ribbon([new Vector3(), P], half()));
        set(thick.arc, ribbon(pts, half()));
        set(thick.ray, ribbon([new Vector3(), xy(4.3, shownTheta)], half() * 0.8, [0.22, 0.14]));
        thick.ray.visible = !!pose;
        ray.visible = false;
      }
      const [axisLabel, o, pl, rl, tl] = labels;
      axisLabel.position.set(3.4, -0.35, 0);
      o.position.set(-0.3, -0.3, 0);
      pl.position.copy(P).add(new Vector3(0.3, 0.3, 0));
      pl.visible = !turning;
      rl.position.copy(xy(core.lerp(0, shownR, 0.5), shownTheta)).add(xy(0.3, shownTheta + 90));
      rl.visible = !turning && shownR > 0.6;
      tl.position.copy(xy(1.15, core.lerp(0, shownTheta, 0.5)));
      tl.visible = Math.abs(shownTheta) > 8;
      renderer.render(scene, camera);
    },
    resize(w: number, h: number) {
      fitOrtho(camera, HALF, w, h);
    },
    repaint(next: Palette) {
      p = next;
      paint();
    },
    dispose() {
      disposeScene(scene);
    },
  };
}

/** How far from P (plane units: the grid's unit) a finger may land and still grab it. */
const TOUCH_REACH = 0.8;

const widget: WidgetModule<PolarState> = {
  createView,
  drag(host, e, view) {
    // the pointer on the plane, through the camera's extent
    const cam = (view as PolarView).camera;
    const x = e.x * cam.right,
      y = e.y * cam.top;
    // a finger must start on P (within TOUCH_REACH plane units) to drag it: elsewhere on the
    // figure a touch is a tap or a swipe, and P stays where it is
    if (e.first && e.pointerType === 'touch') {
      const [px, py] = host.core.polarToCartesian(host.state.r, host.core.radians(host.state.theta));
      if (Math.hypot(x - px, y - py) > TOUCH_REACH) return false;
    }
    const [r, theta] = host.core.cartesianToPolar(x, y);
    // rounding to 0,1° can leave the canonical range (−179,96° → −180°): the core brings the
    // rounded angle back into (−180°, 180°]
    const rounded = host.core.radians(Math.round(host.core.degrees(theta) * 10) / 10);
    const canonical = host.core.degrees(host.core.canonicalPolar(1, rounded)[1]);
    return {
      r: Math.min((model.fields.r as { max: number }).max, Math.round(r * 100) / 100),
      theta: Math.round(canonical * 10) / 10,
    };
  },
};

export default widget;
