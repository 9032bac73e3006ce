// @ts-check
// Every widget, one entry each: its id (the id of the topic and lesson section it serves), its
// model (shared by the build and the browser) and the loader of its 3D view (three.js, loaded
// only when the reader engages). A new widget is a model, a view and one line here.
import polaire2d from './polaire-2d.model.mjs';
import eulerConventions from './euler-conventions.model.mjs';
import slerp from './slerp.model.mjs';
import polaireVersCartesien from './polaire-vers-cartesien.model.mjs';
import atan2 from './atan2.model.mjs';

/** @type {import('./types').Entry[]} */
export const REGISTRY = [
  { id: 'polaire-2d', model: polaire2d, load: () => import('./polaire-2d') },
  { id: 'euler-conventions', model: eulerConventions, load: () => import('./euler-conventions') },
  { id: 'slerp', model: slerp, load: () => import('./slerp') },
  { id: 'polaire-vers-cartesien', model: polaireVersCartesien, load: () => import('./polaire-vers-cartesien') },
  { id: 'atan2', model: atan2, load: () => import('./atan2') },
];

/** The entry of a widget id, or undefined. */
export const entry = (/** @type {string} */ id) => REGISTRY.find((e) => e.id === id);
