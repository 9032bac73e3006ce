// @ts-check
// alias-polaires: a point P = (r ; θ) of the plane and its aliases ((−1)ᵏ r ; θ + k·180°) for
// k in a range the reader sets. Each alias is drawn as its own construction (turn by
// θ + k·180°, then walk (−1)ᵏ r along that ray, backwards when it is negative) and every one
// lands on P. Also the construction helpers shared with forme-canonique-polaire (posters and
// the views' geometry). Every number from the core.
import { fr, frDeg, frTuple } from '../format.mjs';
import { circle, line, polygon, polyline, svgDocument, text } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ r: number, theta: number, kmin: number, kmax: number, k: number }} S  θ in degrees */
/** @typedef {[number, number]} XY */

const NBSP = '\u00a0';

/** A polar pair as the course writes it: `(−2,5 ; 220°)` (θ in degrees). */
export function pair(/** @type {number} */ r, /** @type {number} */ thetaDeg, digits = 2) {
  return `(${fr(r, digits)}${NBSP}; ${frDeg(thetaDeg, digits)})`;
}

/** « avancer de 2,5 », « reculer de 2,5 », « rester au pôle »: how the walk of r reads. */
export function walkText(/** @type {number} */ r) {
  if (r === 0) return 'rester au pôle';
  return `${r > 0 ? 'avancer' : 'reculer'} de ${fr(Math.abs(r), 2)}`;
}

/**
 * The construction of (r ; θ), θ in degrees, in plane units: the ray turned by θ (from the
 * pole, `reach` long), the turning arc from the polar axis to θ (a spiral that moves out by
 * `growth` each full turn, so that θ and θ + 360° are told apart), the walk from the pole to
 * the point (backwards, behind the pole, when r < 0) and the direction of the walk at its end.
 * @param {Core} core
 * @param {number} r
 * @param {number} thetaDeg
 * @param {{ arc?: number, growth?: number, reach?: number }} [o]
 */
export function construction(core, r, thetaDeg, { arc = 0.6, growth = 0.35, reach = 4.3 } = {}) {
  const theta = core.radians(thetaDeg);
  const turns = Math.abs(thetaDeg) / 360;
  const n = Math.max(8, Math.ceil(Math.abs(thetaDeg) / 8));
  /** @type {XY[]} */
  const spiral = [];
  for (let i = 0; i <= n; i++) {
    const [x, y] = core.polarToCartesian(core.lerp(arc, arc + growth * turns, i / n), core.lerp(0, theta, i / n));
    spiral.push([x, y]);
  }
  const [ux, uy] = core.polarToCartesian(1, theta);
  const [px, py] = core.polarToCartesian(r, theta);
  const [rx, ry] = core.polarToCartesian(reach, theta);
  return {
    /** the ray the walker faces after turning */
    ray: /** @type {[XY, XY]} */ ([
      [0, 0],
      [rx, ry],
    ]),
    spiral,
    /** the end of the walk: the point */
    point: /** @type {XY} */ ([px, py]),
    /** the unit direction of the walk (the ray's, or its opposite when r < 0) */
    heading: /** @type {XY} */ (r < 0 ? [-ux, -uy] : [ux, uy]),
    backwards: r < 0,
    /** the unit vector of the ray */
    unit: /** @type {XY} */ ([ux, uy]),
  };
}

/** The aliases of the state, k from kmin to kmax: `{ k, r, theta }` (θ in degrees), from the core. */
export function aliases(/** @type {S} */ state, /** @type {Core} */ core) {
  const out = [];
  for (let k = Math.min(state.kmin, state.kmax); k <= Math.max(state.kmin, state.kmax); k++) out.push(alias(state, core, k));
  return out;
}

/** The k-th alias of the state: ((−1)ᵏ r ; θ + k·180°), θ in degrees. */
export function alias(/** @type {S} */ state, /** @type {Core} */ core, /** @type {number} */ k) {
  const [r, t] = core.polarAlias(state.r, core.radians(state.theta), k);
  return { k, r, theta: core.degrees(t) };
}

/**
 * An SVG canvas of the plane for the posters: grid, polar axis (x, to the right), y axis (up),
 * pole; returns the body and the map from plane units to the canvas.
 * @param {number} extent  half the width of the plane shown, in plane units
 */
export function planeSvg(extent, size = 320) {
  const S = (size / 2 - 14) / extent;
  const C = [size / 2, size / 2];
  const P = (/** @type {ArrayLike<number>} */ p) => [C[0] + S * p[0], C[1] - S * p[1]];
  const g = Math.floor(extent);
  let body = '';
  for (let k = -g; k <= g; k++) {
    body += line(P([k, -g]), P([k, g]), 'grid');
    body += line(P([-g, k]), P([g, k]), 'grid');
  }
  body += line(P([0, -extent + 0.2]), P([0, extent - 0.2]), 'axis axis-y').replace('/>', ' stroke-dasharray="7 4"/>');
  body += text([P([0, 0])[0] + 6, 16], 'y', 'label axis-label');
  body += line(P([-extent + 0.2, 0]), P([extent - 0.2, 0]), 'axis axis-polar');
  body += text([size - 8, P([0, 0])[1] + 18], 'axe polaire (x)', 'label label-end');
  body += circle(P([0, 0]), 4, 'pole');
  body += text([P([0, 0])[0] - 16, P([0, 0])[1] + 16], 'O');
  return { body, P, S };
}

/**
 * One construction as SVG: the faint ray, the spiral of the turn, the walk (dashed when it
 * goes backwards) and its arrowhead. `odd` draws it in the second accent colour.
 * @param {ReturnType<typeof construction>} c
 * @param {(p: ArrayLike<number>) => number[]} P
 * @param {{ odd?: boolean, faint?: boolean }} [o]
 */
export function constructionSvg(c, P, { odd = false, faint = false } = {}) {
  const dim = faint ? ' faint' : '';
  let s = line(P(c.ray[0]), P(c.ray[1]), `ray${dim}`);
  s += polyline(c.spiral.map(P), `arc${odd ? ' arc-odd' : ''}${dim}`);
  const walk = line(P([0, 0]), P(c.point), `walk${odd ? ' walk-odd' : ''}${dim}`);
  s += c.backwards ? walk.replace('/>', ' stroke-dasharray="6 4"/>') : walk;
  s += polygon(arrowHead(c, P), `head${odd ? ' head-odd' : ''}${dim}`);
  return s;
}

/** The arrowhead at the end of a walk, pointing the way the walker moves (canvas units). */
function arrowHead(/** @type {ReturnType<typeof construction>} */ c, /** @type {(p: ArrayLike<number>) => number[]} */ P) {
  const [tx, ty] = P(c.point);
  const [ox, oy] = P([0, 0]);
  const [hx, hy] = P(c.heading);
  const dx = hx - ox,
    dy = hy - oy;
  const len = Math.hypot(dx, dy) || 1;
  const [ax, ay] = [(dx / len) * 11, (dy / len) * 11];
  return [
    [tx, ty],
    [tx - ax - ay * 0.5, ty - ay + ax * 0.5],
    [tx - ax + ay * 0.5, ty - ay - ax * 0.5],
  ];
}

/** @type {import('./types').Model<S, { x: number, y: number }>} */
const model = {
  id: 'alias-polaires',
  title: 'Un point et ses alias en coordonnées polaires',
  fields: {
    r: { kind: 'range', label: 'r (distance signée)', min: -4, max: 4, step: 0.1, default: 2.5, unit: '' },
    theta: { kind: 'range', label: 'θ (angle depuis l’axe polaire)', min: -360, max: 360, step: 1, default: 40, unit: 'deg' },
    kmin: { kind: 'range', label: 'k le plus petit', min: -4, max: 0, step: 1, default: -1, unit: '' },
    kmax: { kind: 'range', label: 'k le plus grand', min: 0, max: 4, step: 1, default: 2, unit: '' },
    k: { kind: 'range', label: 'alias mis en avant (k)', min: -4, max: 4, step: 1, default: 1, unit: '' },
  },
  groups: [
    { legend: 'Le point (r\u00a0; θ)', keys: ['r', 'theta'] },
    { legend: 'Les alias (k entier)', keys: ['kmin', 'kmax', 'k'] },
  ],

  compute(state, core) {
    const [x, y] = core.polarToCartesian(state.r, core.radians(state.theta));
    return { x, y };
  },

  readouts(state, core) {
    const { x, y } = model.compute(state, core);
    const f = alias(state, core, state.k);
    const fxy = core.polarToCartesian(f.r, core.radians(f.theta));
    const [cr, ct] = core.canonicalPolar(state.r, core.radians(state.theta));
    const list = aliases(state, core)
      .map((a) => `k = ${fr(a.k)}${NBSP}: ${pair(a.r, a.theta)}`)
      .join(' · ');
    return [
      { key: 'P', label: 'P en cartésiennes (x\u00a0; y)', kind: 'value', text: frTuple([x, y], 3, { fixed: true }) },
      {
        key: 'focus',
        label: 'alias mis en avant',
        kind: 'value',
        text: `k = ${fr(state.k)}${NBSP}: ${pair(f.r, f.theta)}, tourner de ${frDeg(f.theta, 2)}, puis ${walkText(f.r)}`,
      },
      { key: 'focusXY', label: 'cet alias en (x\u00a0; y)', kind: 'value', text: frTuple(fxy, 3, { fixed: true }) },
      { key: 'canonique', label: 'forme canonique', kind: 'value', text: pair(cr, core.degrees(ct)) },
      {
        key: 'liste',
        label: 'les alias de la plage choisie',
        kind: 'value',
        text: list,
      },
    ];
  },

  describe(state, core) {
    const { x, y } = model.compute(state, core);
    const list = aliases(state, core)
      .map((a) => pair(a.r, a.theta))
      .join(', ');
    return `Le point P ${pair(state.r, state.theta)} et ses alias ${list}${NBSP}: chacun tourne de son angle puis avance ou recule de sa distance, et tous arrivent au même point (x = ${fr(x, 3)}, y = ${fr(y, 3)}).`;
  },

  poster(state, core) {
    const { body: plane, P } = planeSvg(4.7);
    let body = plane;
    const all = aliases(state, core);
    const lo = Math.min(state.kmin, state.kmax);
    const focus = alias(state, core, state.k);
    for (const a of all) {
      if (a.k === state.k) continue;
      body += constructionSvg(construction(core, a.r, a.theta, { arc: 0.45 + 0.22 * (a.k - lo) }), P, { odd: a.k % 2 !== 0, faint: true });
    }
    const c = construction(core, focus.r, focus.theta, { arc: 0.45 + 0.22 * Math.max(0, focus.k - lo) });
    body += constructionSvg(c, P, { odd: focus.k % 2 !== 0 });
    const [px, py] = P(c.point);
    body += circle([px, py], 6, 'point');
    const right = c.point[0] > 0;
    body += text([px + (right ? -10 : 10), py - 10], 'P', right ? 'label label-end' : 'label');
    body += text([12, 20], `k = ${fr(focus.k)}${NBSP}: ${pair(focus.r, focus.theta)}`);
    return svgDocument(
      320,
      320,
      `Le point P ${pair(state.r, state.theta)} et ses alias, de k = ${fr(lo)} à ${fr(Math.max(state.kmin, state.kmax))}, tous au même point`,
      body,
    );
  },
};

export default model;
