// quaternion-vers-matrice: the plane turned by the matrix of the typed quaternion, M's rows as
// its axes x′, y′, z′, the focused cell m_ij drawn as the component of row i along the world's
// axis j, and the four components of the unit q as bars (the shared conversion view).
import { createConversionView } from './conversion-view';
import { focusIndex, solve } from './quaternion-vers-matrice.model.mjs';
import type { S as QuatMatrixState } from './quaternion-vers-matrice.model.mjs';
import type { ViewContext, WidgetModule } from './types';

const widget: WidgetModule<QuatMatrixState> = {
  createView: (ctx: ViewContext) =>
    createConversionView<QuatMatrixState>(ctx, (state, core) => {
      const s = solve(state, core);
      return { M: s.M, cells: [focusIndex(state)], bars: { q: s.q, title: 'q unitaire' } };
    }),
};

export default widget;
