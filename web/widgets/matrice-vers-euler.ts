// matrice-vers-euler: the plane turned by the typed rotation M, M's rows as its axes x′, y′, z′,
// and the cells the focused angle uses, in the branch taken (general or gimbal lock), drawn as
// the components of those rows along the world's axes (the shared conversion view).
import { createConversionView } from './conversion-view';
import { focusCells, solve } from './matrice-vers-euler.model.mjs';
import type { S as MatrixEulerState } from './matrice-vers-euler.model.mjs';
import type { ViewContext, WidgetModule } from './types';

const widget: WidgetModule<MatrixEulerState> = {
  createView: (ctx: ViewContext) =>
    createConversionView<MatrixEulerState>(ctx, (state, core) => {
      const s = solve(state, core);
      return { M: s.M, cells: focusCells(state, s.pole) };
    }),
};

export default widget;
