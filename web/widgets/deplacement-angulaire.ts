// deplacement-angulaire: the plane in orientation A and in orientation B (ghosts, named), the
// plane at the fraction t of the displacement d (opaque), the axis n̂ of d as an arrow from the
// origin, and the arc the nose follows from A to B, ending in an arrowhead: the displacement
// drawn the way a vector joins two points. The course's left-handed frame (y up, z forward)
// through `at`; every position and orientation from the core.
import { ConeGeometry, type Group, Mesh, MeshLambertMaterial, type PerspectiveCamera, Scene, Vector3 } from 'three';
import { AXIS, pathOf, solve } from './deplacement-angulaire.model.mjs';
import type { S as DisplacementState } from './deplacement-angulaire.model.mjs';
import { PLANE } from './plane.mjs';
import { arrow, at, axes, courseCamera, disposeScene, grid, lights, noseTag, orient, plane, type Palette } from './scene';
import { coursePoints, dashed, Layer, narrowGrow, path } from './spheres';
import { titleLines } from './view-titles';
import type { View, ViewContext, WidgetModule } from './types';
import { mouseDrag } from './mouse-drag';

const UP = new Vector3(0, 1, 0);

/** A cone at the end of a path of three.js points, along its last stretch: the arc's arrowhead. */
function head(points: Vector3[], color: Palette['accent'], size: number): Mesh {
  const end = points[points.length - 1];
  const before = points[Math.max(0, points.length - 4)];
  const cone = new Mesh(new ConeGeometry(size * 0.45, size * 1.3, 16), new MeshLambertMaterial({ color }));
  const dir = end.clone().sub(before);
  cone.position.copy(end);
  if (dir.lengthSq() > 1e-12) cone.quaternion.setFromUnitVectors(UP, dir.normalize());
  return cone;
}

function createView({ core, renderer, palette }: ViewContext): View<DisplacementState> {
  let p: Palette = palette;
  let camera: PerspectiveCamera = courseCamera(core, -20, 30, 7.8, [0, 0.5, 0]);
  const scene = new Scene();
  const fixed = new Layer();
  const live = new Layer();
  scene.add(fixed, live);
  lights(scene);
  let small = 1;
  let width = 2;
  let height = 1;
  let ghostA: Group;
  let ghostB: Group;
  let body: Group;

  const build = () => {
    fixed.reset();
    fixed.add(grid(p), axes(p, 2.2));
    ghostA = plane(p, { ghost: true });
    ghostB = plane(p, { ghost: true });
    body = plane(p);
    // A and B named ahead of each ghost's nose (the course's +z is drawn at three.js −z)
    for (const [ghost, name] of [
      [ghostA, 'A'],
      [ghostB, 'B'],
    ] as const)
      noseTag(ghost, name, p.text, 0.05 * (1 + (p.weight - 1) * 0.3) * small);
    fixed.add(ghostA, ghostB, body);
    const narrow = width < 480;
    const lines = narrow
      ? ['main gauche, y en haut', 'A, B en transparence ; n̂ : axe de d']
      : ['main gauche, y vers le haut, z vers l’avant', 'A et B en transparence ; n̂ : l’axe de d'];
    titleLines(fixed, lines, p.text, camera, height, false);
    renderer.setClearColor(p.bg);
  };
  build();

  return {
    render(state: DisplacementState) {
      const s = solve(state, core);
      orient(core, ghostA, s.qa);
      orient(core, ghostB, s.qb);
      orient(core, body, s.qt);
      live.reset();
      const thick = 0.03 * p.weight;
      if (!s.none) {
        const weight = { weight: p.weight };
        // the axis n̂ of d, from the origin, and its line continued behind (dashed)
        live.add(arrow(s.axis, AXIS, p.accent, 'n̂', p.accent, weight));
        live.add(dashed(new Vector3(), at(s.axis).multiplyScalar(-AXIS * 0.8), p.accent, 0.012 * p.weight, 0.12));
        // the nose from A to B (an arrow of rotation) and the right wing tip, thinner
        const nose = coursePoints(pathOf(state, core, PLANE.nose));
        live.add(path(nose, p.accent2, thick), head(nose, p.accent2, 0.22 * Math.sqrt(p.weight)));
        const tip = coursePoints(pathOf(state, core, PLANE.rightWingTip));
        live.add(path(tip, p.muted, thick * 0.5), head(tip, p.muted, 0.15 * Math.sqrt(p.weight)));
      }
      renderer.render(scene, camera);
    },
    resize(w, h) {
      width = w;
      height = h;
      small = narrowGrow(w);
      // a phone's view is small: the camera steps back a little and looks higher, under the titles
      const next = courseCamera(core, -20, 30, w < 480 ? 8.6 : 7.8, [0, w < 480 ? 0.9 : 0.5, 0]);
      next.aspect = w / h;
      next.updateProjectionMatrix();
      camera = next;
      build();
    },
    repaint(next: Palette) {
      p = next;
      build();
    },
    dispose() {
      disposeScene(scene);
    },
  };
}

const widget: WidgetModule<DisplacementState> = {
  createView,
  // a finger scrolls the page; a mouse or a pen drags t along the displacement
  drag: mouseDrag((host, e) => {
    const t = Math.max(0, Math.min(1, host.state.t + e.dx / 300));
    return { t: Math.round(t * 100) / 100 };
  }),
};

export default widget;
