// unites-angles: the angle θ from the polar axis and the arc it intercepts on the circle of
// radius r, marked radian by radian (each piece as long as the radius); "Enrouler le rayon"
// winds a copy of the radius OA onto the circle, where it covers exactly 1 rad. Drag the end of
// the arc to set θ (snapped to the common angles when « Aimanter » is on). Every position comes
// from the core (unites-angles.model.mjs); this file only draws.
import {
  BufferGeometry,
  CircleGeometry,
  ConeGeometry,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  OrthographicCamera,
  Scene,
  Vector3,
} from 'three';
import model, { COMMON, arc, radianMarks, windRadius } from './unites-angles.model.mjs';
import type { S as AngleState } from './unites-angles.model.mjs';
import { touchHandle } from './plan-cartesien';
import { disposeScene, fitOrtho, label, ribbon, type Palette } from './scene';
import type { Pose, View, ViewContext, WidgetModule } from './types';

const HALF = 3.9;
const AXIS = 3.5;
/** The most radian marks a full turn has (2π ≈ 6,28). */
const MARKS = 6;

type AngleView = View<AngleState> & { camera: OrthographicCamera };
type Band = Mesh<BufferGeometry, MeshBasicMaterial>;

const v3 = (p: ArrayLike<number>) => new Vector3(p[0], p[1], 0);

function createView({ core, renderer, canvas, palette }: ViewContext): AngleView {
  const handle = touchHandle(canvas);
  const scene = new Scene();
  const camera = new OrthographicCamera(-HALF, HALF, HALF, -HALF, -10, 10);
  camera.position.z = 5;
  let p: Palette = palette;

  const gridPts: Vector3[] = [];
  for (let k = -3; k <= 3; k++) {
    gridPts.push(new Vector3(k, -3, 0), new Vector3(k, 3, 0), new Vector3(-3, k, 0), new Vector3(3, k, 0));
  }
  const grid = new LineSegments(new BufferGeometry().setFromPoints(gridPts), new LineBasicMaterial());
  const band = (): Band => new Mesh(new BufferGeometry(), new MeshBasicMaterial());
  // every line is a flat band (WebGL ignores a line's width), thicker with the projector theme
  const b = {
    xAxis: band(),
    yAxis: band(),
    circle: band(),
    arc: band(),
    first: band(),
    oa: band(),
    ob: band(),
    wound: band(),
    straight: band(),
  };
  const head = (rot: number) => {
    const m = new Mesh(new ConeGeometry(0.07, 0.24, 12), new MeshBasicMaterial());
    m.rotation.z = rot;
    return m;
  };
  const xHead = head(-Math.PI / 2);
  xHead.position.set(AXIS + 0.05, 0, 0);
  const yHead = head(0);
  yHead.position.set(0, AXIS + 0.05, 0);
  const pole = new Mesh(new CircleGeometry(0.06, 20), new MeshBasicMaterial());
  const point = new Mesh(new CircleGeometry(0.11, 28), new MeshBasicMaterial());
  const ticks = Array.from({ length: MARKS }, band);
  scene.add(grid, ...Object.values(b), ...ticks, xHead, yHead, pole, point);
  /** half the width of a line, in plane units */
  const half = (k = 1) => 0.014 * k * p.weight;
  const set = (m: Band, g: BufferGeometry) => {
    m.geometry.dispose();
    m.geometry = g;
  };

  let labels: Record<string, ReturnType<typeof label>> = {};
  let marks: ReturnType<typeof label>[] = [];
  const makeLabels = () => {
    for (const l of [...Object.values(labels), ...marks]) {
      scene.remove(l);
      disposeScene(l);
    }
    const grow = 1 + (p.weight - 1) * 0.3;
    const mk = (t: string, c = p.text, h = 0.3) => {
      const l = label(t, c, h * grow);
      scene.add(l);
      return l;
    };
    labels = {
      x: mk('axe polaire (x)', p.axisX, 0.28),
      y: mk('y', p.axisY, 0.28),
      sense: mk('↺ sens positif (trigonométrique)', p.muted, 0.26),
      o: mk('O'),
      a: mk('A', p.accent2),
      r: mk('r', p.accent2),
      theta: mk('θ', p.accent),
      s: mk('s = r θ', p.accent, 0.3),
      wound: mk('longueur r', p.accent2, 0.28),
    };
    marks = Array.from({ length: MARKS }, (_, i) => mk(`${i + 1} rad`, p.accent2, 0.27));
  };

  const paint = () => {
    (grid.material as LineBasicMaterial).color.copy(p.grid);
    const colors: [Band, keyof Palette][] = [
      [b.xAxis, 'axisX'],
      [b.yAxis, 'axisY'],
      [b.circle, 'muted'],
      [b.arc, 'accent'],
      [b.first, 'accent2'],
      [b.oa, 'accent2'],
      [b.ob, 'text'],
      [b.wound, 'accent2'],
      [b.straight, 'accent2'],
    ];
    for (const [m, c] of colors) m.material.color.copy(p[c] as typeof p.text);
    for (const t of ticks) t.material.color.copy(p.accent2);
    xHead.material.color.copy(p.axisX);
    yHead.material.color.copy(p.axisY);
    pole.material.color.copy(p.text);
    point.material.color.copy(p.accent);
    const grow = p.weight > 1 ? 1.5 : 1;
    xHead.scale.setScalar(grow);
    yHead.scale.setScalar(grow);
    set(b.xAxis, ribbon([new Vector3(-AXIS, 0, 0), new Vector3(AXIS, 0, 0)], half()));
    set(b.yAxis, ribbon([new Vector3(0, -AXIS, 0), new Vector3(0, AXIS, 0)], half(), [0.2, 0.12]));
    renderer.setClearColor(p.bg);
    makeLabels();
  };
  paint();

  return {
    camera,
    render(state: AngleState, pose: Pose | null) {
      const { r, theta } = model.compute(state, core);
      const winding = pose !== null && 'u' in pose;
      set(b.circle, ribbon(arc(core, r, 0, core.radians(360), 120).map(v3), half(0.6)));
      const arcPts = arc(core, r, 0, theta, 96).map(v3);
      set(b.arc, ribbon(arcPts, half(2.2)));
      const first = Math.min(1, theta);
      b.first.visible = first > 0 && !winding;
      if (b.first.visible) set(b.first, ribbon(arc(core, r, 0, first, 32).map(v3), half(3)));
      // a tick across the circle at each whole radian, and its name outside
      const ks = radianMarks(theta);
      marks.forEach((m, i) => {
        m.visible = ticks[i].visible = i < ks.length;
        if (!m.visible) return;
        // on a small circle the names stand further out, clear of O, A and the point
        m.position.copy(v3(core.polarToCartesian(Math.max(r + 0.5, 1.35), ks[i])));
        set(ticks[i], ribbon([v3(core.polarToCartesian(r - 0.14, ks[i])), v3(core.polarToCartesian(r + 0.14, ks[i]))], half(1.6)));
      });
      const A = v3([r, 0]);
      const B = v3(core.polarToCartesian(r, theta));
      set(b.oa, ribbon([new Vector3(), A], half(1.8)));
      set(b.ob, ribbon([new Vector3(), B], half(1.2)));
      point.position.copy(B);
      handle.place(B.x, B.y, camera, TOUCH_REACH);
      pole.position.set(0, 0, 0);
      // the copy of OA being wound onto the circle from A
      b.wound.visible = b.straight.visible = winding;
      if (winding) {
        const { wound, straight } = windRadius(core, r, pose!.u);
        if (wound.length > 1 && pose!.u > 0) set(b.wound, ribbon(wound.map(v3), half(3)));
        else b.wound.visible = false;
        set(b.straight, ribbon(straight.map(v3), half(3)));
      }
      const L = labels;
      L.x.position.set(AXIS - 0.85, -0.62, 0);
      L.y.position.set(0.25, AXIS - 0.1, 0);
      // flush with the left edge, clear of the y axis' arrow
      L.sense.position.set(camera.left + L.sense.scale.x / 2 + 0.12, camera.top - 0.25, 0);
      L.o.position.set(-0.25, -0.25, 0);
      L.a.position.copy(A).add(new Vector3(0.16, -0.24, 0));
      // the mark of 6 rad falls just above A's name on a small circle
      L.a.visible = !(ks.length === MARKS && r < 1.6);
      L.r.position.set(r / 2, -0.25, 0);
      L.r.visible = r >= 1;
      // θ and s on the bisector of the angle, nudged off the axes (θ below the x axis, s above it,
      // when the bisector runs along the negative x axis: θ near a full turn)
      const tp = core.polarToCartesian(Math.min(0.55, r * 0.45), core.lerp(0, theta, 0.5));
      if (tp[0] < 0 && Math.abs(tp[1]) < 0.2) {
        tp[0] = Math.min(tp[0], -0.8);
        tp[1] = -0.3;
      }
      L.theta.position.copy(v3(tp));
      L.theta.visible = state.theta > 12 && r >= 1;
      // s is named at the middle of the arc, inside the circle
      const sp = core.polarToCartesian(r * 0.62, core.lerp(0, theta, 0.5));
      if (Math.abs(sp[1]) < 0.35) sp[1] = 0.35;
      if (Math.abs(sp[0]) < 0.65) sp[0] = sp[0] < 0 ? -0.65 : 0.65;
      L.s.position.copy(v3(sp));
      L.s.visible = state.theta > 40 && r >= 1.2;
      L.wound.visible = winding && pose!.u >= 1;
      if (L.wound.visible) L.wound.position.copy(v3(core.polarToCartesian(r + 0.95, 0.5)));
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
      handle.dispose();
      disposeScene(scene);
    },
  };
}

/** How far from the end B of the arc (plane units) a finger may land and still grab it. */
const TOUCH_REACH = 0.8;
/** How close (degrees) to a common angle the drag snaps to it. */
const SNAP = 3;

const widget: WidgetModule<AngleState> = {
  createView,
  drag(host, e, view) {
    const cam = (view as AngleView).camera;
    const x = e.x * cam.right,
      y = e.y * cam.top;
    const { core, state } = host;
    if (e.first && e.pointerType === 'touch') {
      const [bx, by] = core.polarToCartesian(state.r, core.radians(state.theta));
      if (Math.hypot(x - bx, y - by) > TOUCH_REACH) return false;
    }
    if (x === 0 && y === 0) return null;
    // the canonical angle is in (−180°, 180°]: the widget's θ runs over one turn, [0°, 360°]
    let deg = core.degrees(core.cartesianToPolar(x, y)[1]);
    if (deg < 0) deg += 360;
    // just above the polar axis is 0°, just below it a full turn
    deg = Math.round(deg * 10) / 10;
    if (state.aimant) {
      const near = COMMON.find((c) => Math.abs(c - deg) <= SNAP);
      if (near !== undefined) deg = near;
    }
    return { theta: deg };
  },
};

export default widget;
