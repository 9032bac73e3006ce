// quaternion-axe-angle: the axis n̂ as an arrow from the origin to a faint sphere (dragged on
// it with a mouse or a pen), the plane in the upright orientation (ghost) and turned by q
// (opaque), the arc of its nose about n̂, and the four components of q as bars. The course's
// left-handed frame (y up, z forward) through `at`; every position from the core.
import { Mesh, MeshBasicMaterial, SphereGeometry, Vector3 } from 'three';
import { PLANE } from './plane.mjs';
import { SPHERE, solve } from './quaternion-axe-angle.model.mjs';
import type { S as AxisAngleState } from './quaternion-axe-angle.model.mjs';
import { turnArc } from './quaternion-parts.mjs';
import { quatBars } from './quat-bars';
import { arrow, at, orient } from './scene';
import { coursePoints, dashed, dot, path } from './spheres';
import type { View, ViewContext, WidgetModule } from './types';
import { mouseDrag } from './mouse-drag';
import { uprightView } from './upright-stage';

function createView(ctx: ViewContext): View<AxisAngleState> {
  const { core } = ctx;
  return uprightView<AxisAngleState>(
    ctx,
    {
      // aimed left of the origin so that the bars fit on the right, a little further on a phone
      distance: [9.6, 8.6],
      target: [
        [2.2, 0.4, 0],
        [1.2, 0.2, 0],
      ],
      titles: [
        ['main gauche, y en haut', 'transparent : référence'],
        ['repère main gauche, y vers le haut, z vers l’avant', 'en transparence : l’orientation de référence'],
      ],
      extras: (p) => [
        new Mesh(
          new SphereGeometry(SPHERE, 32, 16),
          new MeshBasicMaterial({ color: p.grid, wireframe: true, transparent: true, opacity: 0.35 }),
        ),
      ],
    },
    (state, { p, width, height, narrow, camera, body, live }) => {
      const s = solve(state, core);
      orient(core, body, s.q);
      const weight = { weight: p.weight };
      live.add(arrow(s.n, SPHERE, p.accent, 'n̂', p.accent, weight));
      live.add(dashed(new Vector3(), at(s.n).multiplyScalar(-SPHERE), p.accent, 0.012 * p.weight, 0.12));
      live.add(dot(at(s.n).multiplyScalar(SPHERE), p.accent, 0.11 * Math.sqrt(p.weight)));
      live.add(path(coursePoints(turnArc(core, s.n, s.theta, PLANE.nose)), p.accent2, 0.03 * p.weight));
      live.add(
        quatBars(s.q, p, camera, {
          ndc: narrow ? [0.22, -0.2] : [0.52, -0.1],
          unit: Math.min(70, 0.27 * height, 0.12 * width),
          height,
          title: 'q = [w (x y z)]',
        }),
      );
    },
  );
}

const widget: WidgetModule<AxisAngleState> = {
  createView,
  // a finger scrolls the page; a mouse or a pen moves the axis on the sphere
  drag: mouseDrag((host, e) => {
    const c = host.core;
    const ah = Math.round(c.degrees(c.wrapPi(c.radians(host.state.ah + e.dx * 0.6))));
    const ap = Math.round(Math.max(-90, Math.min(90, host.state.ap + e.dy * 0.6)));
    return { ah, ap };
  }),
};

export default widget;
