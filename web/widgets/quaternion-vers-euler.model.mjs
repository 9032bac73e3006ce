// @ts-check
// quaternion-vers-euler: a quaternion typed by the reader (or set from angles by the actions)
// gives its canonical Euler angles through the core's quaternionToEuler. A non-unit q is
// normalised first (and the readouts say so); the zero quaternion is refused in French and the
// state kept. The formula table shows the branch taken: the general one (sin p = 2(wx − yz),
// h and b by atan2 of the cells m₃₁, m₃₃ and m₁₂, m₂₂ of q's matrix) or, when p reaches ±90°,
// the gimbal-lock branch (b set to 0, h from w ± x and y ∓ z), exactly as the core decides it.
// The round trip back to a quaternion may give −q. Every number from the core.
import { frDeg } from '../format.mjs';
import { f4, focusField, formulaTable } from './conversion.mjs';
import { anglesText, notOrientation, orientationField, quaternionPoster, roundTrip } from './euler-quaternion-terms.mjs';
import { quat4, scaled } from './quaternion-products.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ q: number[], sortie: 'p' | 'h' | 'b' }} S */

/** A unit quaternion with exact decimals: [0,8 ; 0,4 ; 0,2 ; 0,4] (lesson 17's START matrix). */
export const START = [0.8, 0.4, 0.2, 0.4];

/** The outputs, in the order they are computed. */
export const OUTPUTS = /** @type {const} */ (['p', 'h', 'b']);

/**
 * Each output's formula in the general branch and in the gimbal-lock branch (p = +90° and
 * p = −90°), and what it uses.
 */
export const BRANCHES = {
  general: {
    p: { formula: 'asin(2(wx − yz))', uses: 'w, x, y, z' },
    h: { formula: 'atan2(m₃₁, m₃₃)', uses: 'w, x, y, z' },
    b: { formula: 'atan2(m₁₂, m₂₂)', uses: 'w, x, y, z' },
  },
  north: {
    p: { formula: 'sin p = 1, p = 90°', uses: 'w, x, y, z' },
    h: { formula: 'wrapPi(2 atan2(y − z, w + x))', uses: 'w + x et y − z' },
    b: { formula: '0, par choix', uses: 'rien' },
  },
  south: {
    p: { formula: 'sin p = −1, p = −90°', uses: 'w, x, y, z' },
    h: { formula: 'wrapPi(2 atan2(y + z, w − x))', uses: 'w − x et y + z' },
    b: { formula: '0, par choix', uses: 'rien' },
  },
};

/**
 * The quaternion typed (the start if a link carries a zero one), its unit form, its matrix
 * (whose cells are the general formulas' terms), the core's canonical angles, the branch taken
 * (the core returns exactly p = ±π/2 and b = 0 at the pole), and the round trip.
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const refused = notOrientation(core, state.q) !== '';
  const typed = new Float64Array(refused ? START : state.q);
  const norm = core.quatNorm(typed);
  const u = core.quatNormalize(typed);
  const M = core.quaternionToMatrix(u);
  const e = core.quaternionToEuler(typed);
  const pole = Math.abs(e[1]) === Math.PI / 2;
  const branch = pole ? (e[1] > 0 ? 'north' : 'south') : 'general';
  return { refused, typed, norm, u, M, e, pole, branch: /** @type {keyof typeof BRANCHES} */ (branch), trip: roundTrip(core, e, u) };
}

const deg = (/** @type {Core} */ core, /** @type {number} */ x) => frDeg(core.degrees(x), 2);

/** The terms the focused output uses, with their values from the core (the matrix of q, or q itself at the pole). */
function termsText(/** @type {ReturnType<typeof solve>} */ s, /** @type {'p' | 'h' | 'b'} */ out) {
  const { M, u } = s;
  if (s.pole && out !== 'p') {
    return out === 'b' ? 'aucun terme' : `w = ${f4(u[0])}\u00a0; x = ${f4(u[1])}\u00a0; y = ${f4(u[2])}\u00a0; z = ${f4(u[3])}`;
  }
  if (out === 'p') return `2(wx − yz) = −m₃₂ = ${f4(-M[7])}`;
  if (out === 'h') return `2(xz + wy) = m₃₁ = ${f4(M[6])}\u00a0; 1 − 2(x² + y²) = m₃₃ = ${f4(M[8])}`;
  return `2(xy + wz) = m₁₂ = ${f4(M[1])}\u00a0; 1 − 2(x² + z²) = m₂₂ = ${f4(M[4])}`;
}

/**
 * A 6-decimal copy of the quaternion of (h, p, b) in degrees, from the core (what a link keeps).
 * @param {Core} core
 * @param {number} h
 * @param {number} p
 * @param {number} b
 */
export function quaternionOf(core, h, p, b) {
  return Array.from(core.eulerToQuaternion(core.radians(h), core.radians(p), core.radians(b)), (v) => Math.round(v * 1e6) / 1e6 + 0);
}

/** @type {import('./types').Model<S, { q: Float64Array, e: Float64Array, gap: number }>} */
const model = {
  id: 'quaternion-vers-euler',
  title: 'Du quaternion aux angles d’Euler',
  fields: {
    q: orientationField('q = [w\u00a0; x\u00a0; y\u00a0; z]', START),
    sortie: focusField('Angle suivi', [...OUTPUTS], ['p, le tangage', 'h, le cap', 'b, le roulis'], 'h'),
  },
  actions: [
    { id: 'exemple', label: 'Quaternion exact de départ', reset: true, patch: () => ({ q: START }) },
    { id: 'angles', label: 'Depuis (30°\u00a0; 45°\u00a0; 60°)', patch: (_s, core) => ({ q: quaternionOf(core, 30, 45, 60) }) },
    { id: 'oppose', label: 'Prendre −q', patch: (s, core) => ({ q: Array.from(core.quatNegate(new Float64Array(s.q))) }) },
    { id: 'double', label: 'Doubler q (non unitaire)', patch: (s, core) => ({ q: Array.from(scaled(core, 2, new Float64Array(s.q))) }) },
    { id: 'nord', label: 'Au pôle\u00a0: (20°\u00a0; 90°\u00a0; 50°)', patch: (_s, core) => ({ q: quaternionOf(core, 20, 90, 50) }) },
    { id: 'sud', label: 'Au pôle\u00a0: (30°\u00a0; −90°\u00a0; 20°)', patch: (_s, core) => ({ q: quaternionOf(core, 30, -90, 20) }) },
    { id: 'presque', label: 'Près du pôle\u00a0: tangage 89,9°', patch: (_s, core) => ({ q: quaternionOf(core, 40, 89.9, 10) }) },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    return { q: s.u, e: s.e, gap: s.trip.gap };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const branch = BRANCHES[s.branch];
    const active = Math.max(0, OUTPUTS.indexOf(state.sortie));
    const out = OUTPUTS[active];
    const angles = { h: s.e[0], p: s.e[1], b: s.e[2] };
    // unit up to the 4 decimals shown (a link writes 6 decimals: ‖q‖ may be 1,0000005)
    const unit = Math.abs(s.norm - 1) < 5e-5;
    return [
      ...(s.refused
        ? [{ key: 'refus', label: 'Lien refusé', kind: /** @type {const} */ ('value'), text: notOrientation(core, state.q) }]
        : []),
      {
        key: 'norme',
        label: '‖q‖',
        kind: 'value',
        text: unit
          ? `${f4(s.norm)}\u00a0: q est unitaire`
          : `${f4(s.norm)}\u00a0: q n’est pas unitaire, le calcul prend q/‖q‖ = ${quat4(s.u)}`,
      },
      {
        key: 'branche',
        label: 'Branche prise',
        kind: 'value',
        text: s.pole
          ? `blocage de cardan\u00a0: 2(wx − yz) = ${f4(-s.M[7])}, p = ${deg(core, s.e[1])}\u00a0; b est fixé à 0 et h tiré de ${branch.h.uses}`
          : `générale\u00a0: |2(wx − yz)| = ${f4(Math.abs(s.M[7]))} < 1, cos p ≠ 0`,
      },
      formulaTable(
        'formules',
        'Les trois angles, dans l’ordre du calcul',
        ['angle', 'formule', 'valeur'],
        OUTPUTS.map((o) => [o, branch[o].formula, deg(core, angles[o])]),
        active,
      ),
      { key: 'termes', label: `Termes utilisés par ${out}`, kind: 'value', text: termsText(s, out) },
      { key: 'angles', label: '(h\u00a0; p\u00a0; b) canoniques, du cœur', kind: 'value', text: anglesText(core, s.e) },
      {
        key: 'retour',
        label: 'Retour\u00a0: le quaternion de ces angles (eulerToQuaternion)',
        kind: 'value',
        text: `${quat4(s.trip.back)}${s.trip.opposite ? ', c’est −q/‖q‖\u00a0: la même orientation' : ', c’est q/‖q‖'}`,
      },
      { key: 'ecart', label: 'Écart maximal entre ce retour et ±q/‖q‖', kind: 'value', text: s.trip.gapText },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    return `L’avion orienté par q/‖q‖ = ${quat4(s.u)}, devant son orientation de référence en transparence (repère main gauche, y vers le haut, z vers l’avant), et les quatre composantes en barres\u00a0; angles canoniques ${anglesText(core, s.e)}${s.pole ? ', au blocage de cardan' : ''}\u00a0; angle suivi ${OUTPUTS.includes(state.sortie) ? state.sortie : 'h'}.`;
  },

  poster(state, core) {
    const s = solve(state, core);
    return quaternionPoster(
      core,
      s.u,
      `L’avion orienté par q et ses angles ${anglesText(core, s.e)}`,
      s.pole ? 'Branche prise\u00a0: blocage de cardan' : '',
    );
  },
};

export default model;
