// @ts-check
// euler-vers-quaternion: heading, pitch and bank (degrees) give the quaternion of the
// orientation, q = h·p·b: the quaternion of the heading (about y), of the pitch (about x) and
// of the bank (about z), multiplied by the core in this order (read left to right in the
// object's axes, right to left in the world's: bank, then pitch, then heading), checked against
// the core's eulerToQuaternion. Each component is the sum of two products of half-angle cosines
// and sines: the component under the reader's focus is marked in the formula table, its two
// terms are read from the core. The round trip back goes through quaternionToEuler and may land
// on −q. Every number from the core.
import { f4, focusField, formulaTable, gapText, largestGap } from './conversion.mjs';
import {
  anglesText,
  componentText,
  elementary,
  factorsText,
  PARTS,
  Q_TERMS,
  quaternionPoster,
  roundTrip,
  termText,
  termValue,
} from './euler-quaternion-terms.mjs';
import { quat4 } from './quaternion-products.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ h: number, p: number, b: number, composante: string }} S  angles in degrees */

/** The index 0 … 3 of the focused component (w if the state names none). */
export const focusIndex = (/** @type {S} */ state) => Math.max(0, PARTS.indexOf(/** @type {any} */ (state.composante)));

/**
 * The three elementary quaternions, their product h·p·b, the core's eulerToQuaternion, and the
 * round trip through quaternionToEuler.
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const parts = elementary(core, state);
  const product = core.quatMultiply(core.quatMultiply(parts.h, parts.p), parts.b);
  const q = core.eulerToQuaternion(core.radians(state.h), core.radians(state.p), core.radians(state.b));
  const back = core.quaternionToEuler(q);
  return { parts, product, q, productGap: largestGap(product, q), back, trip: roundTrip(core, back, q) };
}

const triple = (/** @type {S} */ s) =>
  `(${[s.h, s.p, s.b].map((x) => `${String(x).replace('-', '−').replace('.', ',')}°`).join('\u00a0; ')})`;

/** @type {import('./types').Model<S, { q: Float64Array, product: Float64Array, back: Float64Array, gap: number }>} */
const model = {
  id: 'euler-vers-quaternion',
  title: 'Des angles d’Euler au quaternion q = h·p·b',
  fields: {
    h: { kind: 'range', label: 'h, cap (autour de y)', min: -180, max: 180, step: 1, default: 30, unit: 'deg' },
    p: { kind: 'range', label: 'p, tangage (autour de x)', min: -90, max: 90, step: 1, default: 45, unit: 'deg' },
    b: { kind: 'range', label: 'b, roulis (autour de z)', min: -180, max: 180, step: 1, default: 60, unit: 'deg' },
    composante: focusField('Composante suivie', [...PARTS], [...PARTS], 'w'),
  },
  actions: [
    { id: 'reference', label: 'Exemple (30°\u00a0; 45°\u00a0; 60°)', reset: true, patch: () => ({ h: 30, p: 45, b: 60 }) },
    { id: 'cap', label: 'Cap seul\u00a0: (90°\u00a0; 0°\u00a0; 0°)', patch: () => ({ h: 90, p: 0, b: 0 }) },
    { id: 'pole', label: 'Au pôle\u00a0: (20°\u00a0; 90°\u00a0; 50°)', patch: () => ({ h: 20, p: 90, b: 50 }) },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    return { q: s.q, product: s.product, back: s.back, gap: s.trip.gap };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const c = focusIndex(state);
    const terms = Q_TERMS[c];
    const values = terms.map((t) => `${t.sign < 0 ? '−' : ''}${termText(t)} = ${f4(termValue(core, s.parts, t, c))}`);
    return [
      { key: 'angles', label: '(h\u00a0; p\u00a0; b)', kind: 'value', text: triple(state) },
      { key: 'h', label: 'h, autour de y', kind: 'value', text: quat4(s.parts.h) },
      { key: 'p', label: 'p, autour de x', kind: 'value', text: quat4(s.parts.p) },
      { key: 'b', label: 'b, autour de z', kind: 'value', text: quat4(s.parts.b) },
      { key: 'hpb', label: 'h·p·b, par quatMultiply', kind: 'value', text: quat4(s.product) },
      { key: 'q', label: 'q, par eulerToQuaternion', kind: 'value', text: quat4(s.q) },
      { key: 'ecart-produit', label: 'Écart maximal entre h·p·b et eulerToQuaternion', kind: 'value', text: gapText(s.productGap) },
      { key: 'facteurs', label: 'Les demi-angles', kind: 'value', text: factorsText(s.parts) },
      formulaTable(
        'formules',
        'Les quatre composantes de q',
        ['nom', 'formule', 'valeur'],
        Q_TERMS.map((t, i) => [PARTS[i], componentText(t), f4(s.q[i])]),
        c,
      ),
      {
        key: 'composante',
        label: `${PARTS[c]} = ${componentText(terms)}`,
        kind: 'value',
        text: `${values.join('\u00a0; ')}\u00a0; donc ${PARTS[c]} = ${f4(s.q[c])}`,
      },
      {
        key: 'retour',
        label: 'Retour\u00a0: les angles canoniques de q (quaternionToEuler)',
        kind: 'value',
        text: anglesText(core, s.back),
      },
      {
        key: 'retour-q',
        label: 'Et leur quaternion (eulerToQuaternion)',
        kind: 'value',
        text: `${quat4(s.trip.back)}${s.trip.opposite ? ', c’est −q\u00a0: la même orientation' : ', c’est q'}`,
      },
      { key: 'ecart', label: 'Écart maximal entre ce retour et ±q', kind: 'value', text: s.trip.gapText },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    const c = focusIndex(state);
    return `L’avion orienté par ${triple(state)}, devant son orientation de référence en transparence (repère main gauche, y vers le haut, z vers l’avant)\u00a0; à droite, les quatre composantes de q = h·p·b = ${quat4(s.q)} en barres, la composante suivie ${PARTS[c]} = ${f4(s.q[c])}.`;
  },

  poster(state, core) {
    return quaternionPoster(core, solve(state, core).q, `L’avion orienté par ${triple(state)} et les composantes de q = h·p·b`);
  },
};

export default model;
