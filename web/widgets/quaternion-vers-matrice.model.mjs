// @ts-check
// quaternion-vers-matrice: a quaternion typed by the reader (normalized by the core; the zero
// quaternion refused in French, the state kept) gives the course's matrix M (object → upright,
// row vectors) through the core's quaternionToMatrix. Each of the nine cells is a polynomial of
// degree 2 in w, x, y, z: the cell under the reader's focus is marked in the formula table with
// the components it uses, and the figure draws it as the component of the object's axis
// (row i) along the world's axis j. −q gives the same matrix; the transpose Mᵀ, the matrix a
// column-vector book writes, is the matrix of the conjugate q*, the inverse rotation. The round
// trip matrixToQuaternion(M) gives q or −q back. Every number from the core.
import {
  CELL_KEYS,
  CELL_NAMES,
  cellsText,
  conversionPoster,
  f4,
  focusField,
  formulaTable,
  gapText,
  gapUpToSign,
  largestGap,
  rotationQuaternionField,
  spokenList,
  typedQuaternion,
} from './conversion.mjs';
import { quat4 } from './quaternion-products.mjs';
import { Q_CELLS, Q_NAMES } from './quaternion-cells.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ q: number[], cellule: string }} S  q = [w, x, y, z] as typed */

/** The quaternion of lesson 17's exact matrix: [0,8 (0,4 0,2 0,4)], unit. */
export const START = [0.8, 0.4, 0.2, 0.4];

/** The index 0 … 8 of the focused cell (m11 if the state names none). */
export const focusIndex = (/** @type {S} */ state) => Math.max(0, CELL_KEYS.indexOf(state.cellule));

/**
 * The unit q, its matrix, the matrix of −q, the transpose (the matrix of q*), and the round
 * trip back through the largest-component method.
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const { q, norm } = typedQuaternion(core, state.q);
  const M = core.quaternionToMatrix(q);
  const minus = core.quaternionToMatrix(core.quatNegate(q));
  const T = core.quaternionToMatrix(core.quatConjugate(q));
  const back = core.matrixToQuaternion(M);
  const trip = gapUpToSign(core, q, back);
  return { q, norm, M, minusGap: largestGap(M, minus), T, back, trip };
}

/** @type {import('./types').Model<S, { q: Float64Array, M: Float64Array, back: Float64Array }>} */
const model = {
  id: 'quaternion-vers-matrice',
  title: 'Du quaternion à la matrice M',
  fields: {
    q: rotationQuaternionField('q = [w (x y z)], normalisé par le cœur', START),
    cellule: focusField('Cellule suivie', CELL_KEYS, CELL_NAMES, 'm12'),
  },
  actions: [
    { id: 'exemple', label: 'Exemple [0,8 (0,4 0,2 0,4)]', reset: true, patch: () => ({ q: START }) },
    { id: 'oppose', label: 'Remplacer q par −q', patch: (s, core) => ({ q: Array.from(core.quatNegate(new Float64Array(s.q))) }) },
    { id: 'demi-tour', label: 'Demi-tour autour de y, [0 (0 1 0)]', patch: () => ({ q: [0, 0, 1, 0] }) },
    {
      id: 'double',
      label: 'Non unitaire\u00a0: 2q',
      patch: (s, core) => ({ q: Array.from(core.quatMultiply(new Float64Array([2, 0, 0, 0]), new Float64Array(s.q))) }),
    },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    return { q: s.q, M: s.M, back: s.back };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const k = focusIndex(state);
    const cell = Q_CELLS[k];
    const used = cell.uses.map((c) => `${c} = ${f4(s.q[Q_NAMES.indexOf(/** @type {'w'} */ (c))])}`).join('\u00a0; ');
    return [
      { key: 'unitaire', label: `q unitaire (quatNormalize), ‖q‖ saisi = ${f4(s.norm)}`, kind: 'value', text: quat4(s.q) },
      {
        key: 'cellule',
        label: `${CELL_NAMES[k]} = ${cell.text}, qui utilise ${spokenList(cell.uses)}`,
        kind: 'value',
        text: `${used}\u00a0; donc ${CELL_NAMES[k]} = ${f4(s.M[k])}`,
      },
      formulaTable(
        'formules',
        'M (quaternionToMatrix)\u00a0: ses neuf cellules en w, x, y, z',
        ['cellule', 'formule', 'valeur'],
        Q_CELLS.map((c, i) => [CELL_NAMES[i], c.text, f4(s.M[i])]),
        k,
      ),
      {
        key: 'transposee',
        label: 'Mᵀ (vecteurs-colonnes) = matrice de q*',
        kind: 'matrix',
        cells: cellsText(s.T),
      },
      {
        key: 'retour',
        label: 'Retour\u00a0: matrixToQuaternion(M)',
        kind: 'value',
        text: `${quat4(s.back)}, soit ${s.trip.negated ? '−q (même rotation, signe opposé)' : 'q'} à ${gapText(s.trip.gap)} près\u00a0; écart de M(−q) à M\u00a0: ${gapText(s.minusGap)}`,
      },
    ];
  },

  describe(state, core) {
    const k = focusIndex(state);
    const s = solve(state, core);
    return `L’avion orienté par q = ${quat4(s.q)}, les lignes de M dessinées comme ses axes x′, y′, z′ devant les axes x, y, z du monde (repère main gauche, y vers le haut), les quatre composantes de q en barres\u00a0; la cellule ${CELL_NAMES[k]} = ${f4(s.M[k])} est la composante de l’axe ${['x′', 'y′', 'z′'][Math.floor(k / 3)]} le long de l’axe ${'xyz'[k % 3]}, en pointillé.`;
  },

  poster(state, core) {
    const k = focusIndex(state);
    const s = solve(state, core);
    return conversionPoster(core, s.M, [k], `L’avion orienté par q = ${quat4(s.q)} et la cellule ${CELL_NAMES[k]} de M`, s.q);
  },
};

export default model;
