// @ts-check
// What the cylindrical and spherical widgets share: the mathematicians' frame (right-handed,
// z up) in the posters, the way back (Cartesian → cylindrical or spherical) as a choice of the
// state, and a few French texts. Display only: every coordinate comes from the core.
import { fr } from '../format.mjs';
import { line, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */

/** The frame, as every figure of these widgets writes it. */
export const FRAME = 'repère main droite, z vers le haut';

/** How the views look at the frame (course heading and pitch of the camera, in degrees). */
export const VIEW = { heading: -125, pitch: 24 };

/**
 * A projection of z-up points onto a poster. The z-up point (x, y, z) is the point (x, z, y)
 * of the course's left-handed y-up frame (swapping two axes swaps the hand), which view3d
 * projects; the same axes as `atZUp` of scene.ts gives the 3D views.
 * @param {Core} core
 * @param {{ scale?: number, cx?: number, cy?: number }} [options]
 * @returns {(v: ArrayLike<number>) => number[]}
 */
export function projectZUp(core, options = {}) {
  const project = view3d(core, { ...VIEW, ...options });
  return (v) => project([v[0], v[2], v[1]]);
}

/** A dashed line of the poster (a construction line), `cls` giving its colour. */
export const dashed = (/** @type {ArrayLike<number>} */ a, /** @type {ArrayLike<number>} */ b, cls = 'grid') =>
  line(a, b, cls).replace('/>', ' stroke-dasharray="5 4"/>');

/**
 * The z-up axes x, y, z of a poster, named, x solid, y dashed, z dotted (never colour alone).
 * @param {(v: ArrayLike<number>) => number[]} project
 */
export function axesZUp(project, length = 2.4) {
  const dash = { x: '', y: ' stroke-dasharray="7 4" stroke-linecap="round"', z: ' stroke-dasharray="0.1 5" stroke-linecap="round"' };
  let out = '';
  for (const [v, name] of /** @type {[number[], 'x' | 'y' | 'z'][]} */ ([
    [[length, 0, 0], 'x'],
    [[0, length, 0], 'y'],
    [[0, 0, length], 'z'],
  ])) {
    const o = project([0, 0, 0]);
    const e = project(v);
    out += line(o, e, `axis axis-${name}`).replace('/>', `${dash[name]}/>`);
    out += text([e[0] + 4, e[1] - 4], name, `label axis-label axis-${name}`);
  }
  return out;
}

/** The sense of a converter: from the curvilinear coordinates (`aller`), or back (`retour`). */
export const SENS = /** @type {const} */ (['aller', 'retour']);

/**
 * The inputs a change of sense carries (the Model's `carry`), so that the point stays put: on the
 * way back (`retour`) the Cartesian inputs take the computed x, y, z; on the way there (`aller`)
 * the inputs named in `there` take the computed values, angles (radians) turned into degrees.
 * @param {{ sens?: string }} patch
 * @param {{ sens: string }} state
 * @param {Record<string, number>} computed  the model's compute() of `state`
 * @param {string[]} there  the inputs of the way there, e.g. ['r', 'theta', 'phi']
 * @param {(rad: number) => number} degrees  the core's radians → degrees
 * @returns {Record<string, number>}
 */
export function carrySens(patch, state, computed, there, degrees) {
  if (!patch.sens || patch.sens === state.sens) return {};
  const angle = (/** @type {string} */ k) => k === 'theta' || k === 'phi';
  const keys = patch.sens === 'retour' ? ['x', 'y', 'z'] : there;
  return Object.fromEntries(keys.map((k) => [k, angle(k) && patch.sens === 'aller' ? degrees(computed[k]) : computed[k]]));
}

/** A number as the readouts show it: exactly 3 decimals. */
export const n3 = (/** @type {number} */ x) => fr(x, 3, { fixed: true });

/** An angle in radians (as the core returns it), shown in degrees with 1 decimal. */
export const deg1 = (/** @type {Core} */ core, /** @type {number} */ a) => `${fr(core.degrees(a), 1)}°`;

/**
 * Points of an arc at `radius` drawn by `point(s)` for s from `a` to `b` (radians), n steps,
 * `point` a core conversion.
 * @param {Core} core
 * @param {(s: number) => ArrayLike<number>} point
 * @param {number} a
 * @param {number} b
 */
export function arc(core, point, a, b, n = 32) {
  const pts = [];
  for (let i = 0; i <= n; i++) pts.push(point(core.lerp(a, b, i / n)));
  return pts;
}
