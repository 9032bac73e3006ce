// @ts-check
// Two orientations q0 and q1 given by Euler angles (h0, p0, b0) and (h1, p1, b1) in degrees:
// the fields and the quaternions shared by the interpolation widgets (slerp, nlerp).

/** @typedef {import('./types').Core} Core */
/** @typedef {{ h0: number, p0: number, b0: number, h1: number, p1: number, b1: number }} Pair  angles in degrees */

/**
 * An angle slider in degrees, step 1°.
 * @param {string} label
 * @param {number} def
 */
export const angleField = (label, def, min = -180, max = 180) =>
  /** @type {import('./fields.mjs').RangeField} */ ({ kind: 'range', label, min, max, step: 1, default: def, unit: 'deg' });

/** q0 and q1, unit quaternions [w, x, y, z], from the state's Euler angles (degrees). */
export function ends(/** @type {Pair} */ state, /** @type {Core} */ core) {
  const r = core.radians;
  return [core.eulerToQuaternion(r(state.h0), r(state.p0), r(state.b0)), core.eulerToQuaternion(r(state.h1), r(state.p1), r(state.b1))];
}
