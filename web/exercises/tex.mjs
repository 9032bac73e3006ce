// @ts-check
// How the exercises write numbers: in TeX for statements and solutions (decimal comma, `\ ;\ `
// between components, as the lessons do), and as plain French text for the answers written
// out (what a student would type). Display only: every number comes from the core.
import { fr, frMath, frMatrixTex } from '../format.mjs';

/** A number in TeX: `-0{,}7071`; `fixed` keeps every decimal (`0{,}5000`). */
export const num = (/** @type {number} */ x, digits = 4, { fixed = false } = {}) => frMath(x, digits, { fixed });

/** TeX in parentheses when it starts with a minus sign. */
const signed = (/** @type {string} */ tex) => (tex.startsWith('-') ? `(${tex})` : tex);

/** A factor in TeX, in parentheses when negative: `3 \times (-0{,}342)`, never `3 \times -0{,}342`. */
export const factor = (/** @type {number} */ x, digits = 4) => signed(num(x, digits));

/** An angle given in degrees, in TeX: `30^\circ`. */
export const deg = (/** @type {number} */ x, digits = 2) => `${frMath(x, digits)}^\\circ`;

/** An angle in degrees as the argument of cos or sin, in parentheses when negative: `\cos(-60^\circ)`. */
export const degArg = (/** @type {number} */ x, digits = 2) => signed(deg(x, digits));

/** Components in TeX: `(1{,}5\ ;\ -2)`; `fixed` keeps every decimal. */
export const tuple = (/** @type {ArrayLike<number | string>} */ values, digits = 4, { fixed = false } = {}) =>
  `(${Array.from(values, (v) => (typeof v === 'string' ? v : frMath(v, digits, { fixed }))).join('\\ ;\\ ')})`;

/** A quaternion in TeX as the course writes it: `[0{,}7071\ (0\ \ 0{,}7071\ \ 0)]`; `fixed` keeps every decimal. */
export const quat = (/** @type {ArrayLike<number>} */ q, digits = 4, { fixed = false } = {}) => {
  const [w, x, y, z] = Array.from(q, (v) => frMath(v, digits, { fixed }));
  return `[${w}\\ (${x}\\ \\ ${y}\\ \\ ${z})]`;
};

/** A 3×3 row-major matrix in TeX. */
export const mat = (/** @type {ArrayLike<number>} */ m, digits = 4) => frMatrixTex(m, digits);

/** A number as a student types it: `−0,7071`. */
export const txt = (/** @type {number} */ x, digits = 4) => fr(x, digits).replace(/\u202f/g, '');

/** An angle in degrees as typed: `−30°`. */
export const txtDeg = (/** @type {number} */ x, digits = 2) => `${txt(x, digits)}°`;

/** Components as typed: `(1,5 ; −2)`; strings are kept (`30°`). */
export const txtTuple = (/** @type {ArrayLike<number | string>} */ values, digits = 4) =>
  `(${Array.from(values, (v) => (typeof v === 'string' ? v : txt(v, digits))).join(' ; ')})`;

/** A quaternion as typed: `[0,7071 ; 0 ; 0,7071 ; 0]`. */
export const txtQuat = (/** @type {ArrayLike<number>} */ q, digits = 4) => `[${Array.from(q, (v) => txt(v, digits)).join(' ; ')}]`;

/** A matrix as typed: rows separated by `|`, entries by `;`. */
export const txtMat = (/** @type {ArrayLike<number>} */ m, digits = 4) =>
  [0, 1, 2].map((i) => [0, 1, 2].map((j) => txt(m[3 * i + j], digits)).join(' ; ')).join(' | ');

/**
 * An angle in degrees rounded as shown (`digits` decimals), kept in (−180°, 180°]: −179,999°
 * shows as 180°, not as −180°, which is outside the canonical range (the core's wrapPi).
 * @param {{ degrees(x: number): number, radians(x: number): number, wrapPi(x: number): number }} core
 * @param {number} x
 */
export const shownCanonical = (core, x, digits = 2) => core.degrees(core.wrapPi(core.radians(Number(x.toFixed(digits)))));

/** A radian value as typed, cut (not rounded) to 4 decimals: π stays below π, inside (−π, π]. */
export const txtRad = (/** @type {number} */ x) => `${txt(Math.trunc(x * 1e4) / 1e4)} rad`;
