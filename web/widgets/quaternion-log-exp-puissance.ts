// quaternion-log-exp-puissance: the plane turned by q (ghost) and by qᵗ (opaque), the arc its
// nose follows through the powers q^(f·t), log q as an arrow from the origin along the axis
// (a thick rod of length α = θ/2, scaled by LOG_SCALE), the axis as a dashed line, and the four components of
// qᵗ as bars. The course's left-handed frame (y up, z forward) through `at`; every position
// from the core.
import { MeshLambertMaterial, Vector3 } from 'three';
import { logDirection, noseArc, solve } from './quaternion-log-exp-puissance.model.mjs';
import type { S as PowerState } from './quaternion-log-exp-puissance.model.mjs';
import { quatBars } from './quat-bars';
import { at, label, orient, segment } from './scene';
import { coursePoints, dashed, dot, path } from './spheres';
import type { View, ViewContext, WidgetModule } from './types';
import { mouseDrag } from './mouse-drag';
import { uprightView } from './upright-stage';

/** Course units drawn for one radian of log q (π, the longest, stays inside the view). */
const LOG_SCALE = 0.8;

function createView(ctx: ViewContext): View<PowerState> {
  const { core } = ctx;
  return uprightView<PowerState>(
    ctx,
    {
      // aimed left of the origin so that the bars fit on the right; higher on a phone (no bars)
      distance: [7.6, 8.2],
      target: [
        [0, 0.9, 0],
        [1.3, 0.5, 0],
      ],
      titles: [
        ['main gauche, y en haut', 'plein : qᵗ ; transparent : q'],
        ['repère main gauche, y vers le haut, z vers l’avant', 'en plein : qᵗ ; en transparence : q', 'flèche : log q = (θ/2) n̂'],
      ],
    },
    (state, { p, width, height, narrow, camera, body, ghost, live }) => {
      const s = solve(state, core);
      orient(core, ghost, s.q);
      orient(core, body, s.qt);
      const dir = logDirection(core, s.log);
      if (dir) {
        const end = at(dir).multiplyScalar(2.2);
        live.add(dashed(end.clone().negate(), end, p.muted, 0.01 * p.weight, 0.12));
        // a thick rod with a bead at its tip, wider than the world's axes it may lie along
        const tip = at(dir).multiplyScalar(LOG_SCALE * s.alpha);
        const rod = new MeshLambertMaterial({ color: p.accent });
        live.add(segment(new Vector3(), tip, 0.05 * p.weight, rod), dot(tip, p.accent, 0.1 * Math.sqrt(p.weight)));
        const name = label('log q', p.text, 0.3 * (1 + (p.weight - 1) * 0.3));
        // on a phone, above the bead (the world's z name sits at its right); beside it otherwise
        if (narrow) {
          name.center.set(0.5, 0);
          name.position.copy(tip).add(new Vector3(0, 0.16, 0));
        } else {
          name.center.set(0, 0.5);
          name.position.copy(tip).add(new Vector3(0.18, 0, 0));
        }
        live.add(name);
      } else {
        live.add(dot(new Vector3(), p.accent, 0.08 * Math.sqrt(p.weight)));
      }
      live.add(path(coursePoints(noseArc(core, s.q, state.t)), p.accent2, 0.03 * p.weight));
      if (!narrow) {
        const unit = Math.min(60, 0.18 * height, 0.08 * width);
        live.add(quatBars(s.qt, p, camera, { ndc: [0.5, -0.45], unit, height, title: 'qᵗ' }));
      }
    },
  );
}

const widget: WidgetModule<PowerState> = {
  createView,
  // a finger scrolls the page; a mouse or a pen drags the exponent t
  drag: mouseDrag((host, e) => {
    const t = Math.max(-1, Math.min(3, host.state.t + e.dx / 150));
    return { t: Math.round(t * 100) / 100 };
  }),
};

export default widget;
