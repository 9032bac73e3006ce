// @ts-check
// Pure pieces shared by the widgets of lesson 10 (quaternion-produit, quaternion-rotation-vecteur):
// a rotation quaternion from an axis named by a choice field and an angle in degrees, a
// quaternion scaled by a number (a product with the real quaternion [k 0], in the core), the
// p′ = q p q⁻¹ sandwich written with the core's products, and the French readouts' formats.
// Every number from the core.
import { fr, frQuat, frTuple } from '../format.mjs';

/** @typedef {import('./types').Core} Core */

/** The axes a choice field offers, course frame (the diagonal is normalized by the core). */
export const AXES = /** @type {const} */ ({ x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1], d: [1, 1, 1] });

/** @typedef {keyof typeof AXES} AxisName */

/** The choice field of an axis: x, y, z or the diagonal (1 ; 1 ; 1). */
export function axisField(/** @type {string} */ label, /** @type {AxisName} */ def) {
  return /** @type {import('./fields.mjs').ChoiceField} */ ({
    kind: 'choice',
    label,
    values: Object.keys(AXES),
    labels: { x: 'x', y: 'y', z: 'z', d: 'diagonale (1\u00a0; 1\u00a0; 1)' },
    default: def,
  });
}

/** A range field of an angle in degrees, −180° to 180°. */
export function angleField(/** @type {string} */ label, /** @type {number} */ def) {
  return /** @type {import('./fields.mjs').RangeField} */ ({
    kind: 'range',
    label,
    min: -180,
    max: 180,
    step: 1,
    default: def,
    unit: 'deg',
  });
}

/**
 * The unit quaternion of a rotation of `deg` degrees about the named axis (or a raw axis).
 * @param {Core} core
 * @param {AxisName | ArrayLike<number>} axis
 * @param {number} deg
 */
export function rotation(core, axis, deg) {
  const n = typeof axis === 'string' ? AXES[axis] : axis;
  return core.quatFromAxisAngle(new Float64Array(n), core.radians(deg));
}

/**
 * k·q, as the product of the real quaternion [k (0 0 0)] and q (the core's Hamilton product).
 * @param {Core} core
 * @param {number} k
 * @param {Float64Array} q
 */
export function scaled(core, k, q) {
  return core.quatMultiply(new Float64Array([k, 0, 0, 0]), q);
}

/**
 * p′ = q p q⁻¹ for the vector v, written with the core's products: p = [0 v], and the whole
 * quaternion p′ is returned (its w is 0 for every non-zero q).
 * @param {Core} core
 * @param {Float64Array} q
 * @param {ArrayLike<number>} v
 */
export function sandwich(core, q, v) {
  const p = new Float64Array([0, v[0], v[1], v[2]]);
  return core.quatMultiply(core.quatMultiply(q, p), core.quatInverse(q));
}

/** True when two arrays of numbers agree within `tol` in every entry (a comparison, no formula). */
export function agree(/** @type {ArrayLike<number>} */ a, /** @type {ArrayLike<number>} */ b, tol = 1e-9) {
  return a.length === b.length && Array.from(a).every((x, i) => Math.abs(x - b[i]) <= tol);
}

/** A quaternion with exactly 4 decimals: `[0,5000 (0,5000 0,5000 −0,5000)]`. */
export const quat4 = (/** @type {ArrayLike<number>} */ q) => frQuat(q, 4, { fixed: true });
/** A vector with exactly 4 decimals: `(1,0000 ; 0,0000 ; 0,0000)`. */
export const tuple4 = (/** @type {ArrayLike<number>} */ v) => frTuple(v, 4, { fixed: true });
/** A number with exactly 4 decimals. */
export const num4 = (/** @type {number} */ x) => fr(x, 4, { fixed: true });
