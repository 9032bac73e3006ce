// @ts-check
// unites-angles: one angle θ read in degrees and in radians, and the arc it intercepts on a
// circle of radius r, of length s = r·θ (θ in radians). The figure marks the arc radian by
// radian: each piece is as long as the radius, which "Enrouler le rayon" shows by winding a
// copy of the radius onto the circle. Every number comes from the core:
//   θ in radians      core.radians(θ°)
//   arc length        s = core.lerp(0, core.radians(θ°), r), the core's a + t·(b − a) with
//                     a = 0, b = θ, t = r: the product r·θ computed in the core
//   fraction of turn  core.lerp(0, θ°, 1/360), the same product with the definition of the
//                     degree (a turn is 360°)
// The exact forms (π/3, 1/6) are labels found by integer arithmetic on a whole number of
// degrees: they name a value, the decimals shown beside them are the core's.
import { fr } from '../format.mjs';
import { circle, line, polyline, svgDocument, text } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ r: number, theta: number, unit: 'deg' | 'rad', aimant: boolean }} S  r, θ in degrees, the unit typed, snapping */

/** The common angles, in degrees: what the snap and "Angle remarquable suivant" stop at. */
export const COMMON = [0, 30, 45, 60, 90, 120, 135, 150, 180, 210, 225, 240, 270, 300, 315, 330, 360];

const gcd = (/** @type {number} */ a, /** @type {number} */ b) => {
  let [x, y] = [Math.abs(a), Math.abs(b)];
  while (y) [x, y] = [y, x % y];
  return x;
};

/** A whole number of degrees, or null (θ = 57,2958° is not one). */
const wholeDegrees = (/** @type {number} */ deg) => (Math.abs(deg - Math.round(deg)) < 1e-9 ? Math.round(deg) : null);

/**
 * The fraction n/m in lowest terms, as text with a symbol after the numerator: `π/3`, `2π/3`,
 * `π`, `1/6` (symbol ''), or null when `deg` is not a multiple of 15°.
 * @param {number} deg  the angle in degrees
 * @param {number} per  the degrees of the unit of the fraction (180 for π, 360 for a turn)
 * @param {string} symbol
 */
function fraction(deg, per, symbol) {
  const d = wholeDegrees(deg);
  if (d === null || d % 15 !== 0) return null;
  if (d === 0) return '0';
  const g = gcd(d, per);
  const [n, m] = [d / g, per / g];
  const sign = n < 0 ? '−' : '';
  const top = Math.abs(n) === 1 && symbol ? symbol : `${Math.abs(n)}${symbol}`;
  return m === 1 ? `${sign}${top}` : `${sign}${top}/${m}`;
}

/** θ in radians as a multiple of π (`π/3`, `3π/4`, `2π`), for a multiple of 15°; else null. */
export const piForm = (/** @type {number} */ deg) => fraction(deg, 180, 'π');

/** The fraction of a turn (`1/6`, `3/8`, `1`), for a multiple of 15°; else null. */
export const turnForm = (/** @type {number} */ deg) => fraction(deg, 360, '');

/** Whether θ (degrees) is one radian, as the "1 radian" button sets it (the core's degrees(1)). */
const isOneRadian = (/** @type {number} */ deg, /** @type {Core} */ core) => Math.abs(deg - core.degrees(1)) < 1e-6;

/** The exact form of θ in radians shown beside the decimals, or ''. */
function exactRadians(/** @type {number} */ deg, /** @type {Core} */ core) {
  if (isOneRadian(deg, core)) return '1';
  return piForm(deg) ?? '';
}

/** The next common angle after θ (degrees), back to 30° after a full turn. */
export function nextCommon(/** @type {number} */ deg) {
  return COMMON.find((c) => c > deg + 1e-9) ?? COMMON[1];
}

/**
 * Points of the arc of radius `radius` from angle `from` to `to` (radians), through the core.
 * @param {Core} core
 * @param {number} radius
 * @param {number} from
 * @param {number} to
 */
export function arc(core, radius, from, to, n = 48) {
  const pts = [];
  for (let i = 0; i <= n; i++) {
    const [x, y] = core.polarToCartesian(radius, core.lerp(from, to, i / n));
    pts.push([x, y]);
  }
  return pts;
}

/**
 * The radians marked along the arc of θ (radians): 1, 2, … up to θ.
 * @param {number} theta
 */
export function radianMarks(theta) {
  const marks = [];
  for (let k = 1; k <= theta + 1e-9; k++) marks.push(k);
  return marks;
}

/**
 * A copy of the radius being wound onto the circle from A = (r ; 0): at u ∈ [0, 1], its first
 * part lies on the circle from 0 to u rad (length r·u), the rest is the tangent at angle u, of
 * length r(1 − u). Returns the wound arc and the straight part, both from the core: the tip is
 * the point (r ; r(1 − u)) of the frame turned by u, i.e. cartesianToPolar then polarToCartesian.
 * @param {Core} core
 * @param {number} r
 * @param {number} u
 */
export function windRadius(core, r, u) {
  const wound = arc(core, r, 0, u, 24);
  const rest = core.lerp(r, 0, u);
  const [rho, alpha] = core.cartesianToPolar(r, rest);
  const [x, y] = core.polarToCartesian(rho, alpha + u);
  return { wound, straight: [wound[wound.length - 1], [x, y]] };
}

/** @type {import('./types').Model<S, { r: number, theta: number, turn: number, s: number }>} */
const model = {
  id: 'unites-angles',
  title: 'Un angle en degrés et en radians, et l’arc qu’il intercepte',
  fields: {
    theta: { kind: 'range', label: 'θ (angle depuis l’axe polaire)', min: 0, max: 360, step: 1, default: 60, unit: 'deg' },
    r: { kind: 'range', label: 'r (rayon du cercle)', min: 0.5, max: 3, step: 0.1, default: 2, unit: '' },
    unit: {
      kind: 'choice',
      label: 'Unité de θ dans le champ',
      values: ['deg', 'rad'],
      labels: { deg: 'degrés', rad: 'radians' },
      default: 'deg',
    },
    aimant: { kind: 'bool', label: 'Aimanter le glisser aux angles remarquables', default: true },
  },
  actions: [
    { id: 'remarquable', label: 'Angle remarquable suivant', patch: (s) => ({ theta: nextCommon(s.theta) }) },
    {
      id: 'enrouler',
      label: 'Enrouler le rayon sur le cercle',
      // u: how much of the copy of the radius is wound onto the circle, from A
      timeline: [
        { ms: 700, pose: { u: [0, 0] }, status: () => 'Une copie du rayon OA est dressée en A, le long de la tangente…' },
        { ms: 2200, pose: { u: [0, 1] }, status: () => '… et s’enroule sur le cercle.' },
        { ms: 1600, pose: { u: [1, 1] }, status: () => 'Elle couvre exactement 1 radian : l’arc de 1 rad est aussi long que le rayon.' },
      ],
      done: () => '',
    },
  ],
  angleUnit: (state) => (state.unit === 'rad' ? 'rad' : 'deg'),

  compute(state, core) {
    const theta = core.radians(state.theta);
    return { r: state.r, theta, turn: core.lerp(0, state.theta, 1 / 360), s: core.lerp(0, theta, state.r) };
  },

  readouts(state, core) {
    const { r, theta, turn, s } = model.compute(state, core);
    const exact = exactRadians(state.theta, core);
    const turnExact = turnForm(state.theta);
    return [
      { key: 'deg', label: 'θ en degrés', kind: 'value', text: `${fr(state.theta, 2)}°` },
      {
        key: 'rad',
        label: 'θ en radians',
        kind: 'value',
        text: `${fr(theta, 4, { fixed: true })}\u00a0rad${exact ? ` = ${exact}\u00a0rad` : ''}`,
      },
      {
        key: 'tour',
        label: 'fraction de tour (θ / 360°)',
        kind: 'value',
        text: `${fr(turn, 4, { fixed: true })}${turnExact ? ` = ${turnExact}` : ''}`,
      },
      { key: 'r', label: 'r', kind: 'value', text: fr(r, 2) },
      { key: 's', label: 's = r θ (θ en radians)', kind: 'value', text: fr(s, 3, { fixed: true }) },
    ];
  },

  describe(state, core) {
    const { theta, turn, s } = model.compute(state, core);
    const exact = exactRadians(state.theta, core);
    return (
      `L’angle θ mesure ${fr(state.theta, 2)}°, soit ${fr(theta, 4)}\u00a0rad${exact ? ` (${exact}\u00a0rad)` : ''} et ${fr(turn, 4)} tour. ` +
      `Sur le cercle de rayon ${fr(state.r, 2)}, l’arc qu’il intercepte mesure s = ${fr(s, 3)}, soit ${fr(theta, 4)} fois le rayon\u00a0; ` +
      `des repères marquent chaque radian, un arc aussi long que le rayon.`
    );
  },

  poster(state, core) {
    const S = 46,
      C = [170, 165];
    const P = (/** @type {ArrayLike<number>} */ p) => [C[0] + S * p[0], C[1] - S * p[1]];
    const { r, theta, s } = model.compute(state, core);
    let body = '';
    body += line(P([-3.3, 0]), P([3.3, 0]), 'axis axis-polar');
    body += line(P([0, -3.3]), P([0, 3.3]), 'axis axis-y').replace('/>', ' stroke-dasharray="7 4"/>');
    body += text(P([2.0, -0.35]), 'axe polaire (x)');
    body += text(P([0.12, 3.1]), 'y');
    body += text(P([-3.3, 3.1]), '↺ sens positif');
    body += polyline(arc(core, r, 0, core.radians(360), 96).map(P), 'grid');
    body += polyline(arc(core, r, 0, theta).map(P), 'arc');
    const first = Math.min(1, theta);
    if (first > 0) body += polyline(arc(core, r, 0, first, 24).map(P), 'radius');
    for (const k of radianMarks(theta)) {
      body += line(P(core.polarToCartesian(r - 0.15, k)), P(core.polarToCartesian(r + 0.15, k)), 'radius');
      body += text(P(core.polarToCartesian(r + 0.45, k)), `${k}\u00a0rad`);
    }
    body += line(P([0, 0]), P([r, 0]), 'radius');
    body += line(P([0, 0]), P(core.polarToCartesian(r, theta)), 'radius');
    body += circle(P([0, 0]), 4, 'pole');
    body += circle(P(core.polarToCartesian(r, theta)), 6, 'point');
    body += text(P([-0.35, -0.35]), 'O');
    body += text(P(core.polarToCartesian(r * 0.45, core.lerp(0, theta, 0.5))), 'θ');
    return svgDocument(
      340,
      330,
      `L’angle ${fr(state.theta, 2)}°, soit ${fr(theta, 4)} rad, intercepte sur le cercle de rayon ${fr(r, 2)} un arc de longueur ${fr(s, 3)}`,
      body,
    );
  },
};

export default model;
