// @ts-check
// The pure pieces of the rotation lab (convertisseur): a convention's three angles turned back
// into the course's quaternion by composing the core's quatFromAxisAngle and quatMultiply (the
// inverse of euler-systems.mjs's systemAngles), every representation of one orientation from the
// core, the round trips, and the lines of code (three.js, glam, Unity) with a decimal point.
// No DOM, no three.js; every number from the core.
import { FRAMES, ORDERS, lettersOf, systemAngles, systemOf } from './euler-systems.mjs';

/** @typedef {import('./types').Core} Core */

/**
 * The course's quaternion of three angles (radians, the i-th about the i-th letter's axis) in a
 * convention: intrinsic L₁L₂L₃ is q₁·q₂·q₃, extrinsic is q₃·q₂·q₁; each library axis is drawn
 * along its course direction (FRAMES), and a right-handed frame, a mirror of the course's,
 * turns the other way, hence the angle's sign. The inverse of systemAngles (tested both ways).
 * @param {Core} core
 * @param {number[]} radians
 * @param {string} letters  e.g. 'YXZ'
 * @param {0 | 1 | 2} frame
 * @param {boolean} extrinsic
 */
export function quatFromLetters(core, radians, letters, frame, extrinsic) {
  const sign = frame === 0 ? 1 : -1;
  const qs = [...letters].map((l, i) => core.quatFromAxisAngle(new Float64Array(FRAMES[frame].axes['XYZ'.indexOf(l)]), sign * radians[i]));
  const [a, b, c] = extrinsic ? [qs[2], qs[1], qs[0]] : qs;
  return core.quatMultiply(core.quatMultiply(a, b), c);
}

/**
 * The course's quaternion of a system's three angles in degrees (in the letters' order).
 * @param {Core} core
 * @param {string} systemId
 * @param {string} order  the `ordre` field (for the systems whose order is free)
 * @param {number[]} degrees
 */
export function quatFromSystem(core, systemId, order, degrees) {
  const s = systemOf(systemId);
  const letters = lettersOf(s, order);
  return quatFromLetters(
    core,
    degrees.map((d) => core.radians(d)),
    letters,
    s.frame,
    s.extrinsic,
  );
}

/**
 * A system's three angles in degrees, in the letters' order, for the course's matrix M.
 * @param {Core} core
 * @param {Float64Array} M
 * @param {string} systemId
 * @param {string} order
 */
export function systemDegrees(core, M, systemId, order) {
  const a = systemAngles(core, M, systemOf(systemId), ORDERS.includes(order) ? order : 'YXZ');
  return { letters: a.letters, degrees: a.radians.map((r) => core.degrees(r)) };
}

/**
 * Every representation of the unit quaternion q, from the core: the matrix, the canonical
 * Euler angles of the course, the axis and angle (degrees), and −q.
 * @param {Core} core
 * @param {Float64Array} q  unit
 */
export function representations(core, q) {
  const M = core.quaternionToMatrix(q);
  const e = core.quaternionToEuler(q);
  const aa = core.quatToAxisAngle(q);
  return { q, M, e, axis: [aa[0], aa[1], aa[2]], angle: core.degrees(aa[3]), minus: core.quatNegate(q) };
}

/** The largest gap between q and ±r (q and −q are the same orientation). */
export function quatGap(/** @type {ArrayLike<number>} */ q, /** @type {ArrayLike<number>} */ r) {
  let plus = 0;
  let minus = 0;
  for (let i = 0; i < 4; i++) {
    plus = Math.max(plus, Math.abs(q[i] - r[i]));
    minus = Math.max(minus, Math.abs(q[i] + r[i]));
  }
  return Math.min(plus, minus);
}

/**
 * The round trips of q through each representation, from the core: q → M → q, q → (h, p, b)
 * → q, q → (axis, angle) → q, each gap up to the sign of q.
 * @param {Core} core
 * @param {Float64Array} q  unit
 */
export function roundTrips(core, q) {
  const r = representations(core, q);
  const viaM = core.matrixToQuaternion(r.M);
  const viaE = core.eulerToQuaternion(r.e[0], r.e[1], r.e[2]);
  const viaA = core.quatFromAxisAngle(new Float64Array(r.axis.some((x) => x !== 0) ? r.axis : [1, 0, 0]), core.radians(r.angle));
  return { matrix: quatGap(q, viaM), euler: quatGap(q, viaE), axis: quatGap(q, viaA) };
}

/** A number as code writes it: a decimal point, no exponent, no −0. */
export function codeNumber(/** @type {number} */ x, digits = 6) {
  const s = x.toFixed(digits);
  return /^-0\.?0*$/.test(s) ? s.slice(1) : s;
}

const list = (/** @type {ArrayLike<number>} */ v, digits = 6, suffix = '') =>
  Array.from(v, (x) => codeNumber(x, digits) + suffix).join(', ');

/**
 * The three.js line: `toThreeQuaternion` gives [x, y, z, w] in three.js's right-handed frame
 * (the course's z drawn as three.js's −z, what scene.ts's `at()` does).
 * @param {Core} core
 * @param {Float64Array} q
 */
export function threeCode(core, q) {
  return `object.quaternion.set(${list(core.toThreeQuaternion(q))});`;
}

/**
 * The glam lines (Rust, f32), in Bevy's right-handed y-up frame as the convention switcher reads
 * glam: `Quat::from_xyzw` of toThreeQuaternion, and `Mat3::from_cols_array` of the 3×3 part of
 * toThreeMatrix (column-major, for column vectors: the course's row-vector M transposed and
 * mirrored).
 * @param {Core} core
 * @param {Float64Array} q
 */
export function glamCode(core, q) {
  const e = core.toThreeMatrix(core.quaternionToMatrix(q));
  const cols = [0, 1, 2, 4, 5, 6, 8, 9, 10].map((i) => e[i]);
  return `let q = Quat::from_xyzw(${list(core.toThreeQuaternion(q))}); let m = Mat3::from_cols_array(&[${list(cols)}]);`;
}

/**
 * The Unity lines (C#): Unity's frame is the course's (left-handed, y up, z forward), so the
 * quaternion is the course's [w, x, y, z] written (x, y, z, w); `Quaternion.Euler(x, y, z)` takes
 * degrees, applied z, then x, then y about the fixed axes: the course's (p, h, b).
 * @param {Core} core
 * @param {Float64Array} q
 */
export function unityCode(core, q) {
  const e = core.quaternionToEuler(q);
  const [h, p, b] = Array.from(e, (r) => core.degrees(r));
  const xyzw = [q[1], q[2], q[3], q[0]];
  return `var q = new Quaternion(${list(xyzw, 6, 'f')}); // = Quaternion.Euler(${list([p, h, b], 4, 'f')})`;
}
