// @ts-check
// The figure of derive-matrices, as plain geometry shared by the SVG poster and the three.js
// view: the error curves of the core's driftExperiment on a logarithmic scale (steps along x,
// 10⁻¹⁷ … 10¹ along y), their labels kept apart, and two small frames x′, y′ whose right angle
// closes by the f32 and f64 matrices' orthonormality errors, magnified. Units: a 16 × 10 box,
// y up (WIDE), or on a phone an 11 × 13 box with the frames above the plot (NARROW), so that
// fewer units share the width and the text can be drawn large enough. Positions only: every
// number comes from the core; the log scale is how it is drawn.
import { fr, superscript } from '../format.mjs';

/**
 * A layout: the box, the plot's frame in it, the origins of the two frames, the height of a
 * label (box units) and the least gap between the curves' end labels.
 * @typedef {{ box: { w: number, h: number }, plot: { x0: number, x1: number, y0: number, y1: number },
 *   frames: number[][], text: number, gap: number }} Layout
 */

/** The wide layout (desktop, poster): frames on the left, the plot on the right. */
export const WIDE = /** @type {Layout} */ ({
  box: { w: 16, h: 10 },
  plot: { x0: 6.4, x1: 14.3, y0: 1.5, y1: 9.3 },
  frames: [
    [1.2, 5.6],
    [1.2, 1.6],
  ],
  text: 0.4,
  gap: 0.55,
});
/** The narrow layout (a phone): the two frames side by side above the plot. */
export const NARROW = /** @type {Layout} */ ({
  box: { w: 11, h: 13 },
  plot: { x0: 2.3, x1: 8.9, y0: 1.5, y1: 8.4 },
  frames: [
    [0.6, 9.9],
    [6, 9.9],
  ],
  text: 0.52,
  gap: 0.62,
});
/** The wide layout's box and plot frame, in the box's own units (y up). */
export const BOX = WIDE.box;
export const PLOT = WIDE.plot;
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

/** Where a value sits along y (its decade) in `plot`, on the floor for 0 and below. */
export function yOf(/** @type {number} */ value, plot = PLOT) {
  const a = Math.abs(value);
  const e = a > 0 ? Math.min(LOG.max, Math.max(LOG.min, Math.log10(a))) : LOG.min;
  return plot.y0 + ((e - LOG.min) / (LOG.max - LOG.min)) * (plot.y1 - plot.y0);
}

/** Where a step sits along x in `plot`, for N steps in all. */
export const xOf = (/** @type {number} */ step, /** @type {number} */ n, plot = PLOT) => plot.x0 + (step / n) * (plot.x1 - plot.x0);

/**
 * The points of one curve: column `col` of the groups of 9 of a driftExperiment result.
 * @param {ArrayLike<number>} data
 * @param {number} col
 * @param {number} n  the number of steps N
 */
export function curve(data, col, n, plot = PLOT) {
  const pts = [];
  for (let i = 0; i + 8 < data.length; i += 9) pts.push([xOf(data[i], n, plot), yOf(data[i + col], plot)]);
  return pts;
}

/** The ticks of the axes: decades every 4 along y (1, 10⁻⁴, …), 0, N/2 and N along x. */
export function ticks(/** @type {number} */ n, plot = PLOT) {
  const y = [];
  for (let e = 0; e >= LOG.min + 1; e -= 4) y.push({ at: yOf(10 ** e, plot), text: e === 0 ? '1' : `10${superscript(e)}` });
  const x = [0, n / 2, n].map((s) => ({ at: xOf(s, n, plot), text: fr(s, 0) }));
  return { x, y };
}

/**
 * Label heights for the curves' ends, pushed apart by at least `gap` (their order kept), none
 * below `floor` (clear of the x axis's tick labels).
 * @param {number[]} ys
 */
export function spread(ys, gap = 0.55, floor = -Infinity) {
  const order = ys.map((y, i) => [y, i]).sort((a, b) => a[0] - b[0]);
  const out = ys.slice();
  let last = floor - gap;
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
