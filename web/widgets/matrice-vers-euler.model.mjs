// @ts-check
// matrice-vers-euler: a rotation matrix M typed by the reader (or picked: an exact example, the
// north pole, the south pole) gives its canonical Euler angles through the core's matrixToEuler.
// The formula table shows the branch taken: the general one (p from m₃₂, h from m₃₁ and m₃₃,
// b from m₁₂ and m₂₂) or, when |m₃₂| = 1, the gimbal-lock branch (b set to 0, h from m₁₃ and
// m₁₁); the output under the reader's focus is marked, and the figure draws the cells it uses.
// The round trip back to a matrix comes from the core. A typed matrix that is not a rotation is
// refused in French and changes nothing. Every number from the core.
import { frDeg } from '../format.mjs';
import {
  CELL_NAMES,
  cellsText,
  conversionPoster,
  f4,
  focusField,
  formulaTable,
  gapText,
  largestGap,
  rotationField,
  sixDecimals,
  typedRotation,
} from './conversion.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ M: number[], sortie: 'p' | 'h' | 'b' }} S */

/** A rotation with exact decimals: the matrix of the quaternion [0,8 ; 0,4 ; 0,2 ; 0,4]. */
export const START = [0.6, 0.8, 0, -0.48, 0.36, 0.8, 0.64, -0.48, 0.6];

/** The outputs, in the order they are computed. */
export const OUTPUTS = /** @type {const} */ (['p', 'h', 'b']);

/**
 * Each output's formula and the cells it uses (indices 0 … 8), in the general branch and in the
 * gimbal-lock branch (|m₃₂| = 1, p = ±90°).
 */
export const BRANCHES = {
  general: {
    p: { formula: 'asin(−m₃₂)', cells: [7] },
    h: { formula: 'atan2(m₃₁, m₃₃)', cells: [6, 8] },
    b: { formula: 'atan2(m₁₂, m₂₂)', cells: [1, 4] },
  },
  pole: {
    p: { formula: 'asin(−m₃₂) = ±90°', cells: [7] },
    h: { formula: 'atan2(−m₁₃, m₁₁)', cells: [2, 0] },
    b: { formula: '0, par choix', cells: [] },
  },
};

/**
 * The rotation typed (re-orthonormalized by the core), its Euler angles from the core, the branch
 * taken (the core returns exactly p = ±π/2 and b = 0 at the pole), and the round trip.
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const { M, error } = typedRotation(core, state.M);
  const e = core.matrixToEuler(M);
  const pole = Math.abs(e[1]) === Math.PI / 2;
  const again = core.eulerToMatrix(e[0], e[1], e[2]);
  return { M, error, e, pole, again, gap: largestGap(M, again) };
}

/** The cells the focused output uses, in the branch taken. */
export function focusCells(/** @type {S} */ state, /** @type {boolean} */ pole) {
  const out = OUTPUTS.includes(state.sortie) ? state.sortie : 'h';
  return BRANCHES[pole ? 'pole' : 'general'][out].cells;
}

const deg = (/** @type {number} */ x) => frDeg(x, 2);

/**
 * A 6-decimal copy of the matrix of (h, p, b) in degrees, from the core (what a link keeps).
 * @param {Core} core
 * @param {number} h
 * @param {number} p
 * @param {number} b
 */
function matrixOf(core, h, p, b) {
  return sixDecimals(core.eulerToMatrix(core.radians(h), core.radians(p), core.radians(b)));
}

/** @type {import('./types').Model<S, { M: Float64Array, e: Float64Array, gap: number }>} */
const model = {
  id: 'matrice-vers-euler',
  title: 'De la matrice aux angles d’Euler',
  fields: {
    M: rotationField('M, ses lignes sont les axes x′, y′, z′ de l’objet', START),
    sortie: focusField('Angle suivi', [...OUTPUTS], ['p, le tangage', 'h, le cap', 'b, le roulis'], 'h'),
  },
  actions: [
    { id: 'exemple', label: 'Matrice exacte de départ', reset: true, patch: () => ({ M: START }) },
    { id: 'nord', label: 'Au pôle\u00a0: tangage 90° puis roulis −45°', patch: (_s, core) => ({ M: matrixOf(core, 0, 90, -45) }) },
    { id: 'sud', label: 'Au pôle\u00a0: (30°\u00a0; −90°\u00a0; 20°)', patch: (_s, core) => ({ M: matrixOf(core, 30, -90, 20) }) },
    { id: 'presque', label: 'Près du pôle\u00a0: tangage 89,9°', patch: (_s, core) => ({ M: matrixOf(core, 40, 89.9, 10) }) },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    return { M: s.M, e: s.e, gap: s.gap };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const branch = BRANCHES[s.pole ? 'pole' : 'general'];
    const cellsOf = (/** @type {number[]} */ cs) =>
      cs.length ? cs.map((c) => `${CELL_NAMES[c]} = ${f4(s.M[c])}`).join('\u00a0; ') : 'aucune';
    const angles = { h: s.e[0], p: s.e[1], b: s.e[2] };
    const active = Math.max(0, OUTPUTS.indexOf(state.sortie));
    return [
      { key: 'defaut', label: 'Défaut de M saisie, max |MᵀM − I|', kind: 'value', text: f4(s.error) },
      {
        key: 'branche',
        label: 'Branche prise',
        kind: 'value',
        text: s.pole
          ? `blocage de cardan\u00a0: m₃₂ = ${f4(s.M[7])}, donc p = ${deg(core.degrees(s.e[1]))}\u00a0; b est fixé à 0 et h tiré de m₁₃ et m₁₁`
          : `générale\u00a0: |m₃₂| = ${f4(Math.abs(s.M[7]))} < 1, cos p ≠ 0`,
      },
      formulaTable(
        'formules',
        'Les trois angles, dans l’ordre du calcul',
        ['angle', 'formule', 'valeur'],
        OUTPUTS.map((o) => [o, branch[o].formula, deg(core.degrees(angles[o]))]),
        active,
      ),
      { key: 'cellules', label: `Cellules utilisées par ${OUTPUTS[active]}`, kind: 'value', text: cellsOf(branch[OUTPUTS[active]].cells) },
      {
        key: 'angles',
        label: '(h\u00a0; p\u00a0; b) canoniques, du cœur',
        kind: 'value',
        text: `(${deg(core.degrees(s.e[0]))}\u00a0; ${deg(core.degrees(s.e[1]))}\u00a0; ${deg(core.degrees(s.e[2]))})`,
      },
      { key: 'retour', label: 'Retour\u00a0: la matrice de ces angles (eulerToMatrix)', kind: 'matrix', cells: cellsText(s.again) },
      { key: 'ecart', label: 'Écart maximal entre M et ce retour', kind: 'value', text: gapText(s.gap) },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    const cells = focusCells(state, s.pole).map((c) => CELL_NAMES[c]);
    const used = cells.length
      ? `, les cellules ${cells.join(' et ')} qu’il utilise tracées en pointillé`
      : ', qui n’utilise aucune cellule';
    return `L’avion orienté par la matrice M, ses lignes dessinées comme ses axes x′, y′, z′ devant les axes x, y, z du monde (repère main gauche, y vers le haut)\u00a0; angle suivi ${state.sortie}${used}${s.pole ? '\u00a0; M est au pôle, branche du blocage de cardan' : ''}.`;
  },

  poster(state, core) {
    const s = solve(state, core);
    return conversionPoster(core, s.M, focusCells(state, s.pole), 'L’avion orienté par M et les cellules qu’utilise l’angle suivi');
  },
};

export default model;
