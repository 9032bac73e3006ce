// matrice-vers-quaternion: the plane turned by the typed rotation M, M's rows as its axes
// x′, y′, z′, the diagonal cells that give the four squares drawn as components of those rows,
// and the core's quaternion of M as four bars (the shared conversion view).
import { createConversionView } from './conversion-view';
import { DIAGONAL, solve } from './matrice-vers-quaternion.model.mjs';
import type { S as MatrixQuatState } from './matrice-vers-quaternion.model.mjs';
import type { ViewContext, WidgetModule } from './types';

const widget: WidgetModule<MatrixQuatState> = {
  createView: (ctx: ViewContext) =>
    createConversionView<MatrixQuatState>(ctx, (state, core) => {
      const s = solve(state, core);
      return { M: s.M, cells: DIAGONAL, bars: { q: s.q, title: 'q du cœur' } };
    }),
};

export default widget;
