// quaternion-avantages: two panels side by side (stacked on a narrow stage), the plane turned by
// the quaternion of the demonstration on the left, by the other form (Euler angles, a matrix,
// −q, q p q*) on the right; the titles name each and its cost. Drawing only: the orientations
// and the scale come from the model, i.e. from the core.
import { runDemo } from './quaternion-avantages.model.mjs';
import type { S as AvantagesState } from './quaternion-avantages.model.mjs';
import { panelsView } from './panels-view';
import type { View, ViewContext, WidgetModule } from './types';

function createView(ctx: ViewContext): View<AvantagesState> {
  return panelsView<AvantagesState>(ctx, (state, core) => {
    const d = runDemo(state, core);
    const [t0, n0, t1, n1] = d.titles;
    return [
      { title: t0, note: n0, short: t0, q: d.left },
      { title: t1, note: n1, short: t1, q: d.right, scale: d.scale },
    ];
  });
}

const widget: WidgetModule<AvantagesState> = { createView };

export default widget;
