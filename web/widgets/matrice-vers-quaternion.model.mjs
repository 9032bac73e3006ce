// @ts-check
// matrice-vers-quaternion: a rotation matrix M typed by the reader (or picked: an exact example,
// a half turn about y, almost a half turn, a tie, a triple of angles) gives its unit quaternion
// through the core's matrixToQuaternion, the largest-component method. The four candidates of
// matrixToQuaternionCandidates are laid out: the square w², x², y², z² each reads on the
// diagonal, the quaternion its branch gives (none when its square is zero: a division by zero),
// and its gap to the chosen one; the largest square is chosen, so that the division is by at
// least 2. The round trip back to a matrix comes from the core. A typed matrix that is not a
// rotation is refused in French and changes nothing. Every number from the core.
import { frSci } from '../format.mjs';
import {
  cellsText,
  conversionPoster,
  f4,
  focusField,
  formulaTable,
  gapText,
  gapUpToSign,
  largestGap,
  rotationField,
  sixDecimals,
  typedRotation,
} from './conversion.mjs';
import { quat4 } from './quaternion-products.mjs';
import { Q_BRANCHES, Q_NAMES, readCandidates } from './quaternion-cells.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ M: number[], candidat: 'w' | 'x' | 'y' | 'z' }} S */

/** Lesson 17's exact matrix, that of the quaternion [0,8 (0,4 0,2 0,4)]. */
export const START = [0.6, 0.8, 0, -0.48, 0.36, 0.8, 0.64, -0.48, 0.6];

/** The diagonal cells every square reads (m₁₁, m₂₂, m₃₃). */
export const DIAGONAL = [0, 4, 8];

/** A square or a component: 4 fixed decimals, or the scientific form when it is tiny but not 0. */
const small = (/** @type {number} */ v) => (v !== 0 && Math.abs(v) < 1e-3 ? frSci(v, 2) : f4(v));

/** A gap between quaternions: `0`, `6,0 × 10⁻¹⁶`, or 4 decimals when it is large (a wrong branch). */
const gapShown = (/** @type {number} */ g) => (g >= 1e-3 ? f4(g) : gapText(g));

/**
 * A 6-decimal copy of the matrix of a rotation of `deg` degrees about `axis`, from the core.
 * @param {Core} core
 * @param {number[]} axis
 * @param {number} deg
 */
function turnMatrix(core, axis, deg) {
  return sixDecimals(core.quaternionToMatrix(core.quatFromAxisAngle(new Float64Array(axis), core.radians(deg))));
}

/** The index 0 … 3 of the focused candidate (w if the state names none). */
export const focusIndex = (/** @type {S} */ state) => Math.max(0, Q_NAMES.indexOf(state.candidat));

/**
 * The rotation typed (re-orthonormalized by the core), the four candidates and the one chosen,
 * the core's quaternion, each branch's gap to it up to sign, and the round trip.
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const { M, error } = typedRotation(core, state.M);
  const c = readCandidates(core.matrixToQuaternionCandidates(M));
  const q = core.matrixToQuaternion(M);
  const gaps = c.branches.map((b) => (b ? gapUpToSign(core, q, b).gap : Number.NaN));
  const again = core.quaternionToMatrix(q);
  return { M, error, ...c, q, gaps, again, gap: largestGap(M, again) };
}

/** @type {import('./types').Model<S, { M: Float64Array, q: Float64Array, chosen: number }>} */
const model = {
  id: 'matrice-vers-quaternion',
  title: 'De la matrice au quaternion\u00a0: les quatre candidats',
  fields: {
    M: rotationField('M, ses lignes sont les axes x′, y′, z′ de l’objet', START),
    candidat: focusField('Candidat suivi', [...Q_NAMES], ['w, depuis la trace', 'x, depuis m₁₁', 'y, depuis m₂₂', 'z, depuis m₃₃'], 'w'),
  },
  actions: [
    { id: 'exemple', label: 'Matrice exacte de départ', reset: true, patch: () => ({ M: START }) },
    { id: 'demi-tour', label: 'Demi-tour autour de y', patch: (_s, core) => ({ M: turnMatrix(core, [0, 1, 0], 180), candidat: 'w' }) },
    {
      id: 'presque',
      label: 'Presque un demi-tour\u00a0: 179,9° autour de y',
      patch: (_s, core) => ({ M: turnMatrix(core, [0, 1, 0], 179.9), candidat: 'x' }),
    },
    {
      id: 'egalite',
      label: 'Égalité\u00a0: 120° autour de (1\u00a0; 1\u00a0; 1)',
      patch: (_s, core) => ({ M: turnMatrix(core, [1, 1, 1], 120) }),
    },
    {
      id: 'angles',
      label: 'Depuis les angles (30°\u00a0; 45°\u00a0; 60°)',
      patch: (_s, core) => ({ M: sixDecimals(core.eulerToMatrix(core.radians(30), core.radians(45), core.radians(60))) }),
    },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    return { M: s.M, q: s.q, chosen: s.chosen };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const k = focusIndex(state);
    const name = Q_NAMES[s.chosen];
    const branch = s.branches[k];
    const rows = Q_BRANCHES.map((b, i) => [
      b.name,
      b.square.split(' = ')[1],
      small(s.squares[i]),
      s.branches[i] ? gapShown(s.gaps[i]) : 'impossible',
      i === s.chosen ? 'oui' : 'non',
    ]);
    return [
      { key: 'defaut', label: 'Défaut de M saisie, max |MᵀM − I|', kind: 'value', text: f4(s.error) },
      formulaTable('candidats', 'Les quatre candidats, un par composante', ['c', '4c²', 'c²', 'écart', 'choisi'], rows, k),
      {
        key: 'choix',
        label: 'Branche choisie',
        kind: 'value',
        text: `${name}, car ${name}² = ${small(s.squares[s.chosen])} est le plus grand carré (au moins 0,25, leur somme valant 1)\u00a0: on divise par 4${name} ≥ 2`,
      },
      {
        key: 'suivi',
        label: `Candidat ${Q_NAMES[k]}\u00a0: ${Q_BRANCHES[k].rest}`,
        kind: 'value',
        text: branch
          ? `${quat4(branch)}, écart au choisi au signe près ${gapShown(s.gaps[k])}`
          : `impossible\u00a0: ${Q_NAMES[k]}² = ${small(s.squares[k])}, la division par 4${Q_NAMES[k]} est une division par 0`,
      },
      { key: 'q', label: 'q, du cœur (matrixToQuaternion)', kind: 'value', text: quat4(s.q) },
      { key: 'retour', label: 'Retour\u00a0: la matrice de q (quaternionToMatrix)', kind: 'matrix', cells: cellsText(s.again) },
      { key: 'ecart', label: 'Écart maximal entre M et ce retour', kind: 'value', text: gapText(s.gap) },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    return `L’avion orienté par la matrice M, ses lignes dessinées comme ses axes x′, y′, z′ devant les axes x, y, z du monde (repère main gauche, y vers le haut), les cellules diagonales m₁₁, m₂₂ et m₃₃ qui donnent les quatre carrés tracées en pointillé\u00a0; les barres montrent q = ${quat4(s.q)}, tiré de la branche ${Q_NAMES[s.chosen]}\u00a0; candidat suivi\u00a0: ${Q_NAMES[focusIndex(state)]}.`;
  },

  poster(state, core) {
    const s = solve(state, core);
    return conversionPoster(core, s.M, DIAGONAL, 'L’avion orienté par M, sa diagonale et son quaternion', s.q);
  },
};

export default model;
