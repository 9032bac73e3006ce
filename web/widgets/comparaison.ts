// comparaison: three panels side by side (stacked on a narrow stage), the plane turned by the
// matrix, by the Euler angles and by the quaternion the chosen task gives; each titled with its
// representation and what it did. Drawing only: the orientations come from the model (the core).
import { runTask } from './comparaison.model.mjs';
import type { S as ComparaisonState } from './comparaison.model.mjs';
import { panelsView } from './panels-view';
import type { View, ViewContext, WidgetModule } from './types';

const NAMES = ['matrice', 'Euler', 'quaternion'];

function createView(ctx: ViewContext): View<ComparaisonState> {
  return panelsView<ComparaisonState>(ctx, (state, core) => {
    const run = runTask(state, core);
    return NAMES.map((title, i) => ({ title, note: run.notes[i], short: title, q: run.q[i] }));
  });
}

const widget: WidgetModule<ComparaisonState> = { createView };

export default widget;
