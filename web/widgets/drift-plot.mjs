// @ts-check
// The figure of derive-matrices, as plain geometry shared by the SVG poster and the three.js
// view: the error curves of the core's driftExperiment on a logarithmic scale (steps along x,
// 10⁻¹⁷ … 10¹ along y), their labels kept apart, and two small frames x′, y′ whose right angle
// closes by the f32 and f64 matrices' orthonormality errors, magnified. Units: a 16 × 10 box,
// y up. Positions only: every number comes from the core; the log scale is how it is drawn.
import { fr } from '../format.mjs';

/** The figure's box, in its own units (y up). */
export const BOX = { w: 16, h: 10 };
/** The plot's frame in the box. */
export const PLOT = { x0: 6.4, x1: 14.3, y0: 1.5, y1: 9.3 };
/** The decades shown along y: 10^LOG.min … 10^LOG.max; smaller values (and 0) sit on the floor. */
export const LOG = { min: -17, max: 1 };
/** How much the frames' skew is magnified. */
export const MAGNIFY = 20;
/** The largest skew drawn (radians), so that a frame never folds flat. */
const MAX_SKEW = 1.2;

/**
 * The four curves of one measure: which column of a driftExperiment group holds it.
 * `forme`: the orthonormality error of the matrices, ‖q‖ − 1 of the quaternions; `angle`: the
 * angle to the exact rotation.
 */
export const SERIES = [
  { key: 'mf32', name: 'M f32', forme: 1, angle: 5, kind: 'matrix', precision: 32 },
  { key: 'mf64', name: 'M f64', forme: 2, angle: 6, kind: 'matrix', precision: 64 },
  { key: 'qf32', name: 'q f32', forme: 3, angle: 7, kind: 'quat', precision: 32 },
  { key: 'qf64', name: 'q f64', forme: 4, angle: 8, kind: 'quat', precision: 64 },
];

/** Where a value sits along y (its decade), on the floor for 0 and below. */
export function yOf(/** @type {number} */ value) {
  const a = Math.abs(value);
  const e = a > 0 ? Math.min(LOG.max, Math.max(LOG.min, Math.log10(a))) : LOG.min;
  return PLOT.y0 + ((e - LOG.min) / (LOG.max - LOG.min)) * (PLOT.y1 - PLOT.y0);
}

/** Where a step sits along x, for N steps in all. */
export const xOf = (/** @type {number} */ step, /** @type {number} */ n) => PLOT.x0 + (step / n) * (PLOT.x1 - PLOT.x0);

/**
 * The points of one curve: column `col` of the groups of 9 of a driftExperiment result.
 * @param {ArrayLike<number>} data
 * @param {number} col
 * @param {number} n  the number of steps N
 */
export function curve(data, col, n) {
  const pts = [];
  for (let i = 0; i + 8 < data.length; i += 9) pts.push([xOf(data[i], n), yOf(data[i + col])]);
  return pts;
}

/** The ticks of the axes: decades every 4 along y (10⁰, 10⁻⁴, …), 0, N/2 and N along x. */
export function ticks(/** @type {number} */ n) {
  const y = [];
  for (let e = 0; e >= LOG.min + 1; e -= 4) y.push({ at: yOf(10 ** e), text: e === 0 ? '1' : `10${superscript(e)}` });
  const x = [0, n / 2, n].map((s) => ({ at: xOf(s, n), text: fr(s, 0) }));
  return { x, y };
}

const SUP = /** @type {Record<string, string>} */ ({
  '-': '⁻',
  0: '⁰',
  1: '¹',
  2: '²',
  3: '³',
  4: '⁴',
  5: '⁵',
  6: '⁶',
  7: '⁷',
  8: '⁸',
  9: '⁹',
});
const superscript = (/** @type {number} */ e) => [...String(e)].map((c) => SUP[c]).join('');

/**
 * Label heights for the curves' ends, pushed apart by at least `gap` (their order kept).
 * @param {number[]} ys
 */
export function spread(ys, gap = 0.55) {
  const order = ys.map((y, i) => [y, i]).sort((a, b) => a[0] - b[0]);
  const out = ys.slice();
  let last = -Infinity;
  for (const [y, i] of order) {
    last = Math.max(y, last + gap);
    out[i] = last;
  }
  return out;
}

/**
 * A small frame x′, y′ whose right angle closes by `error` magnified (radians), from the core:
 * the corners O, x′, x′ + y′, y′ of the unit square's image, scaled by `side`, at `origin`.
 * @param {import('./types').Core} core
 * @param {number} error  the matrix's orthonormality error, read as the cosine of its rows' angle
 * @param {number[]} origin
 */
export function skewedFrame(core, error, origin, side = 2.2) {
  const skew = Math.min(MAX_SKEW, MAGNIFY * error);
  const y = core.polarToCartesian(side, Math.PI / 2 - skew);
  const rows = new Float64Array([side, 0, 0, y[0], y[1], 0, 0, 0, 1]);
  const corner = core.matrixApply(rows, new Float64Array([1, 1, 0]));
  const at = (/** @type {ArrayLike<number>} */ p) => [origin[0] + p[0], origin[1] + p[1]];
  return { o: at([0, 0]), x: at([side, 0]), xy: at(corner), y: at(y), skew };
}
