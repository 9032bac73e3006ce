// Every widget's model, by id (shared by the build and the browser runtime).
import * as polaire2d from './polaire-2d.model.mjs';
import * as eulerConventions from './euler-conventions.model.mjs';
import * as slerp from './slerp.model.mjs';

export const MODELS = {
  'polaire-2d': polaire2d,
  'euler-conventions': eulerConventions,
  slerp,
};
