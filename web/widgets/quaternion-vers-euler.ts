// quaternion-vers-euler: the plane turned by the typed quaternion (normalised by the core),
// against its upright ghost, and the bars of q/‖q‖, titled with the branch taken (general or
// gimbal lock); the shared view of lesson 19.
import { solve } from './quaternion-vers-euler.model.mjs';
import type { S as QuatEulerState } from './quaternion-vers-euler.model.mjs';
import { createQuaternionEulerView } from './quaternion-euler-view';
import type { ViewContext, WidgetModule } from './types';

const widget: WidgetModule<QuatEulerState> = {
  createView: (ctx: ViewContext) =>
    createQuaternionEulerView<QuatEulerState>(ctx, (state, core, narrow) => {
      const s = solve(state, core);
      return { q: s.u, title: s.pole ? (narrow ? 'q/‖q‖, au pôle' : 'q/‖q‖, blocage de cardan') : 'q/‖q‖ = [w (x y z)]' };
    }),
};

export default widget;
