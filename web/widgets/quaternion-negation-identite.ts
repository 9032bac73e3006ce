// quaternion-negation-identite: the plane turned by θ about n̂ (the upright plane as a ghost),
// the nose's arc, and two pinned diagrams: the circle on which the quaternion's point
// (w ; sin(θ/2)) runs half as fast as the plane turns, and the bars of q's components. The
// course's left-handed frame (y up, z forward) through `at`; every number from the core.
import { type PerspectiveCamera, Scene, Vector3 } from 'three';
import { PLANE } from './plane.mjs';
import { circlePoint, solve } from './quaternion-negation-identite.model.mjs';
import type { S as NegationState } from './quaternion-negation-identite.model.mjs';
import { turnArc } from './quaternion-parts.mjs';
import { quatBars, quatCircle } from './quat-bars';
import { arc } from './svg.mjs';
import { arrow, at, axes, courseCamera, disposeScene, lights, orient, plane, type Palette } from './scene';
import { coursePoints, dashed, Layer, path } from './spheres';
import type { View, ViewContext, WidgetModule } from './types';
import { titleLines } from './view-titles';

/** The camera, aimed left of the origin so that the diagrams fit on the right. */
function cameraFor(core: ViewContext['core'], w: number, h: number): PerspectiveCamera {
  const narrow = w < 480;
  const c = courseCamera(core, -30, 24, narrow ? 9.6 : 8.6, narrow ? [2.2, 0.3, 0] : [1.6, 0.2, 0]);
  c.aspect = w / h;
  c.updateProjectionMatrix();
  return c;
}

function createView({ core, renderer, palette }: ViewContext): View<NegationState> {
  let p: Palette = palette;
  let width = 2;
  let height = 1;
  let camera = cameraFor(core, width, height);
  const scene = new Scene();
  const fixed = new Layer();
  const live = new Layer();
  scene.add(fixed, live);
  lights(scene);
  let body = plane(p);

  const build = () => {
    fixed.reset();
    body = plane(p);
    fixed.add(axes(p, 2.4), plane(p, { ghost: true }), body);
    const narrow = width < 480;
    titleLines(
      fixed,
      narrow
        ? ['main gauche, y en haut']
        : ['repère main gauche, y vers le haut, z vers l’avant', 'en transparence : l’orientation de référence'],
      p.text,
      camera,
      height,
      false,
    );
    renderer.setClearColor(p.bg);
  };
  build();

  return {
    render(state: NegationState) {
      const s = solve(state, core);
      orient(core, body, s.q);
      live.reset();
      live.add(arrow(s.n, 2.2, p.accent, 'n̂', p.accent, { weight: p.weight }));
      live.add(dashed(new Vector3(), at(s.n).multiplyScalar(-2.2), p.accent, 0.012 * p.weight, 0.12));
      // the nose's arc: one turn at most (the second turn runs over the first)
      live.add(path(coursePoints(turnArc(core, s.n, Math.min(s.theta, 2 * Math.PI), PLANE.nose)), p.accent2, 0.03 * p.weight));
      const narrow = width < 480;
      const unit = Math.min(60, 0.2 * height, 0.09 * width);
      const run = arc((t) => [...circlePoint(core, s.n, t * s.theta), 0], 96);
      live.add(
        quatCircle(run, [s.q[0], s.sinHalf], p, camera, {
          ndc: narrow ? [0.55, 0.05] : [0.42, 0.38],
          unit,
          height,
          title: 'le point de q',
          short: narrow,
        }),
      );
      // on a phone the components are in the table under the figure
      if (!narrow) live.add(quatBars(s.q, p, camera, { ndc: [0.5, -0.5], unit: unit * 0.8, height }));
      renderer.render(scene, camera);
    },
    resize(w, h) {
      width = w;
      height = h;
      camera = cameraFor(core, w, h);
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

const widget: WidgetModule<NegationState> = {
  createView,
  drag(host, e) {
    // a finger scrolls the page; a mouse or a pen sweeps θ
    if (e.first) return e.pointerType === 'touch' ? false : null;
    return { theta: Math.round(Math.max(0, Math.min(720, host.state.theta + e.dx))) };
  },
};

export default widget;
