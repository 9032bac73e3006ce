// @ts-check
// alias-polaires: a point P = (r ; θ) of the plane and its aliases ((−1)ᵏ r ; θ + k·180°) for
// k in a range the reader sets. Each alias is drawn as its own construction (turn by
// θ + k·180°, then walk (−1)ᵏ r along that ray, backwards when it is negative) and every one
// lands on P. The construction itself is drawn by polar-construction.mjs. Every number from the core.
import { fr, frDeg, frTuple } from '../format.mjs';
import { construction, constructionSvg, pair, planeSvg, walkText } from './polar-construction.mjs';
import { circle, svgDocument, text } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ r: number, theta: number, kmin: number, kmax: number, k: number }} S  θ in degrees */

const NBSP = '\u00a0';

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

/** @type {import('./types').Model<S, { x: number, y: number }>} */
const model = {
  id: 'alias-polaires',
  title: 'Un point et ses alias en coordonnées polaires',
  fields: {
    r: { kind: 'range', label: 'r (distance signée)', min: -4, max: 4, step: 0.1, default: 2.5, unit: '' },
    theta: { kind: 'range', label: 'θ (angle depuis l’axe polaire)', min: -360, max: 360, step: 1, default: 40, unit: 'deg' },
    kmin: { kind: 'range', label: 'k le plus petit', min: -4, max: 0, step: 1, default: -1, unit: '', integer: true },
    kmax: { kind: 'range', label: 'k le plus grand', min: 0, max: 4, step: 1, default: 2, unit: '', integer: true },
    k: { kind: 'range', label: 'alias mis en avant (k)', min: -4, max: 4, step: 1, default: 1, unit: '', integer: true },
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
    // the alias on view may lie outside the listed range: the text says so
    const lo = Math.min(state.kmin, state.kmax),
      hi = Math.max(state.kmin, state.kmax);
    const outside = state.k < lo || state.k > hi ? ` (hors de la plage choisie, de ${fr(lo)} à ${fr(hi)})` : '';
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
        text: `k = ${fr(state.k)}${outside}${NBSP}: ${pair(f.r, f.theta)}, tourner de ${frDeg(f.theta, 2)}, puis ${walkText(f.r)}`,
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
