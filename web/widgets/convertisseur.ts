// convertisseur: the plane in the lab's orientation, the rows of its matrix drawn as its axes
// x′, y′, z′ in front of the world's x, y, z (the shared conversion view, no cell marked).
import { createConversionView } from './conversion-view';
import model from './convertisseur.model.mjs';
import type { S as LabState } from './convertisseur.model.mjs';
import type { ViewContext, WidgetModule } from './types';

const widget: WidgetModule<LabState> = {
  createView: (ctx: ViewContext) => createConversionView<LabState>(ctx, (state, core) => ({ M: model.compute(state, core).M, cells: [] })),
};

export default widget;
