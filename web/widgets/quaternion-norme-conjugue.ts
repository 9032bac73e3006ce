// quaternion-norme-conjugue: the plane in the upright orientation (ghost) and after what is
// applied, m = q or r q (opaque): turned by m and scaled by ‖m‖², the sandwich m v m*; the
// bars of m's components. The course's left-handed frame (y up, z forward) through `at`; every
// number from the core (the scale too).
import { solve } from './quaternion-norme-conjugue.model.mjs';
import type { S as NormState } from './quaternion-norme-conjugue.model.mjs';
import { quatBars } from './quat-bars';
import { orient } from './scene';
import type { View, ViewContext, WidgetModule } from './types';
import { mouseDrag } from './mouse-drag';
import { uprightView } from './upright-stage';

function createView(ctx: ViewContext): View<NormState> {
  const { core } = ctx;
  return uprightView<NormState>(
    ctx,
    { distance: [10.5, 9.2], target: [2.6] },
    (state, { p, width, height, narrow, camera, body, live }) => {
      const s = solve(state, core);
      orient(core, body, core.quatNormalize(s.m));
      body.scale.setScalar(s.scale);
      const unit = Math.min(70, 0.22 * height, 0.11 * width);
      live.add(
        quatBars(s.m, p, camera, {
          ndc: narrow ? [0.25, -0.1] : [0.5, -0.05],
          unit,
          height,
          title: state.etape === 'retour' ? 'r q = [w (x y z)]' : 'q = [w (x y z)]',
        }),
      );
    },
  );
}

const widget: WidgetModule<NormState> = {
  createView,
  // a finger scrolls the page; a mouse or a pen turns θ
  drag: mouseDrag((host, e) => ({ theta: Math.round(Math.max(-180, Math.min(180, host.state.theta + e.dx))) })),
};

export default widget;
