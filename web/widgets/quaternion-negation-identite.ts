// quaternion-negation-identite: the plane turned by θ about n̂ (the upright plane as a ghost),
// the nose's arc, and two pinned diagrams: the circle on which the quaternion's point
// (w ; sin(θ/2)) runs half as fast as the plane turns, and the bars of q's components. The
// course's left-handed frame (y up, z forward) through `at`; every number from the core.
import { Vector3 } from 'three';
import { PLANE } from './plane.mjs';
import { circlePoint, solve } from './quaternion-negation-identite.model.mjs';
import type { S as NegationState } from './quaternion-negation-identite.model.mjs';
import { turnArc } from './quaternion-parts.mjs';
import { quatBars, quatCircle } from './quat-bars';
import { arc } from './svg.mjs';
import { arrow, at, orient } from './scene';
import { coursePoints, dashed, path } from './spheres';
import type { View, ViewContext, WidgetModule } from './types';
import { mouseDrag } from './mouse-drag';
import { uprightView } from './upright-stage';

function createView(ctx: ViewContext): View<NegationState> {
  const { core } = ctx;
  return uprightView<NegationState>(
    ctx,
    { distance: [9.6, 8.6], target: [2.2] },
    (state, { p, width, height, narrow, camera, body, live }) => {
      const s = solve(state, core);
      orient(core, body, s.q);
      live.add(arrow(s.n, 2.2, p.accent, 'n̂', p.accent, { weight: p.weight }));
      live.add(dashed(new Vector3(), at(s.n).multiplyScalar(-2.2), p.accent, 0.012 * p.weight, 0.12));
      // the nose's arc: one turn at most (the second turn runs over the first)
      live.add(path(coursePoints(turnArc(core, s.n, Math.min(s.theta, 2 * Math.PI), PLANE.nose)), p.accent2, 0.03 * p.weight));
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
    },
  );
}

const widget: WidgetModule<NegationState> = {
  createView,
  // a finger scrolls the page; a mouse or a pen sweeps θ
  drag: mouseDrag((host, e) => ({ theta: Math.round(Math.max(0, Math.min(720, host.state.theta + e.dx))) })),
};

export default widget;
