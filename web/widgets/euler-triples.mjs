// @ts-check
// Pieces shared by the widgets that show Euler triples taken as they are (any three numbers,
// aliases): the French text of a triple, the triple in radians, and the trail a point of the
// plane follows while the three rotations of a triple are played (heading, then pitch, then
// bank), each orientation from the core. No three.js here: the posters use it too.
import { frDeg } from '../format.mjs';

/** @typedef {import('./types').Core} Core */

/** A triple of angles in degrees as the course writes it: `(180° ; 45° ; −30°)`. */
export function tripleText(/** @type {ArrayLike<number>} */ deg, digits = 0) {
  return `(${Array.from(deg, (d) => frDeg(d, digits)).join('\u00a0; ')})`;
}

/** A triple of angles in radians, written in degrees: `(180° ; 45° ; −30°)`. */
export function tripleTextRad(/** @type {Core} */ core, /** @type {ArrayLike<number>} */ rad, digits = 0) {
  return tripleText(
    Array.from(rad, (r) => core.degrees(r)),
    digits,
  );
}

/** The triple (h ; p ; b) given in degrees, in radians. */
export function tripleRadians(/** @type {Core} */ core, /** @type {ArrayLike<number>} */ deg) {
  return /** @type {[number, number, number]} */ (Array.from(deg, (d) => core.radians(d)));
}

/**
 * The path of the point `ref` (course frame, object space) while the triple `hpb` (radians) is
 * played from the upright orientation: the heading turns from 0 to h, then the pitch from 0 to
 * p, then the bank from 0 to b; `n` samples per rotation. Flat [x, y, z, …], upright space.
 * @param {Core} core
 * @param {ArrayLike<number>} hpb
 * @param {ArrayLike<number>} ref
 */
export function eulerTrail(core, hpb, ref, n = 32) {
  const point = new Float64Array(ref);
  const out = new Float64Array(3 * (3 * n + 1));
  let k = 0;
  for (let stage = 0; stage < 3; stage++) {
    for (let i = stage === 0 ? 0 : 1; i <= n; i++) {
      const angles = [0, 1, 2].map((j) => (j < stage ? hpb[j] : j === stage ? core.lerp(0, hpb[j], i / n) : 0));
      const q = core.eulerToQuaternion(angles[0], angles[1], angles[2]);
      out.set(core.quatRotateVector(q, point), 3 * k++);
    }
  }
  return out;
}

/** The flat points of a trail as an array of [x, y, z] (for the posters' projection). */
export function trailPoints(/** @type {Float64Array} */ flat) {
  /** @type {number[][]} */
  const out = [];
  for (let i = 0; i + 2 < flat.length; i += 3) out.push([flat[i], flat[i + 1], flat[i + 2]]);
  return out;
}
