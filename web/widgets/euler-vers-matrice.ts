// euler-vers-matrice: the plane turned by M = B·P·H of the chosen angles, M's rows as its axes
// x′, y′, z′, the focused cell m_ij drawn as the component of row i along the world's axis j
// (the shared conversion view). A drag turns heading (sideways) and pitch (up and down).
import { createConversionView } from './conversion-view';
import { focusIndex, solve } from './euler-vers-matrice.model.mjs';
import type { S as EulerMatrixState } from './euler-vers-matrice.model.mjs';
import type { ViewContext, WidgetModule } from './types';

const widget: WidgetModule<EulerMatrixState> = {
  createView: (ctx: ViewContext) =>
    createConversionView<EulerMatrixState>(ctx, (state, core) => ({ M: solve(state, core).M, cells: [focusIndex(state)] })),
};

export default widget;
