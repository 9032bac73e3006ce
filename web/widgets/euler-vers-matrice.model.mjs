// @ts-check
// euler-vers-matrice: heading, pitch and bank (degrees) give M = B·P·H (the course's
// object→upright matrix for row vectors), computed by the core. Each of the nine cells is a sum
// of products of sines and cosines of h, p, b: the cell under the reader's focus is marked in the
// formula table, its factors are read from the core, and the figure draws it as the component of
// the object's axis (row i) along the world's axis j. The round trip matrixToEuler(M) gives the
// canonical angles back. Every number from the core.
import { frDeg } from '../format.mjs';
import {
  CELL_KEYS,
  CELL_NAMES,
  cellsText,
  conversionPoster,
  f4,
  focusField,
  formulaTable,
  gapText,
  largestGap,
  spokenList,
} from './conversion.mjs';
import { anglesUsed, CELL_TERMS, formulaText } from './euler-cells.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ h: number, p: number, b: number, cellule: string }} S  angles in degrees */

/**
 * The cosine and sine of each angle, from the core (the point of angle a on the unit circle).
 * @param {S} state
 * @param {Core} core
 */
export function trig(state, core) {
  /** @type {Record<string, { cos: number, sin: number }>} */
  const out = {};
  for (const a of /** @type {const} */ (['h', 'p', 'b'])) {
    const [c, s] = core.polarToCartesian(1, core.radians(state[a]));
    out[a] = { cos: c, sin: s };
  }
  return out;
}

/** The index 0 … 8 of the focused cell (m11 if the state names none). */
export const focusIndex = (/** @type {S} */ state) => Math.max(0, CELL_KEYS.indexOf(state.cellule));

/**
 * M from the angles, and the round trip: the core's canonical angles of M and their matrix.
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const [h, p, b] = [state.h, state.p, state.b].map((d) => core.radians(d));
  const M = core.eulerToMatrix(h, p, b);
  const back = core.matrixToEuler(M);
  const again = core.eulerToMatrix(back[0], back[1], back[2]);
  return { M, back, again, gap: largestGap(M, again) };
}

const deg = (/** @type {number} */ x) => frDeg(x, 2);
const triple = (/** @type {ArrayLike<number>} */ t) => `(${deg(t[0])}\u00a0; ${deg(t[1])}\u00a0; ${deg(t[2])})`;

/** @type {import('./types').Model<S, { M: Float64Array, back: Float64Array, gap: number }>} */
const model = {
  id: 'euler-vers-matrice',
  title: 'Des angles d’Euler à la matrice M = B·P·H',
  fields: {
    h: { kind: 'range', label: 'h, cap (autour de y)', min: -180, max: 180, step: 1, default: 30, unit: 'deg' },
    p: { kind: 'range', label: 'p, tangage (autour de x)', min: -90, max: 90, step: 1, default: 45, unit: 'deg' },
    b: { kind: 'range', label: 'b, roulis (autour de z)', min: -180, max: 180, step: 1, default: 60, unit: 'deg' },
    cellule: focusField('Cellule suivie', CELL_KEYS, CELL_NAMES, 'm31'),
  },
  actions: [
    { id: 'reference', label: 'Exemple (30°\u00a0; 45°\u00a0; 60°)', reset: true, patch: () => ({ h: 30, p: 45, b: 60 }) },
    { id: 'pole', label: 'Au pôle\u00a0: tangage de 90°', patch: () => ({ p: 90 }) },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    return { M: s.M, back: s.back, gap: s.gap };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const k = focusIndex(state);
    const t = trig(state, core);
    const terms = CELL_TERMS[k];
    const factors = [...new Set(terms.flatMap((x) => x.factors.map(([f, a]) => `${f} ${a}`)))]
      .map((name) => {
        const [f, a] = name.split(' ');
        return `${name} = ${f4(t[a][/** @type {'cos' | 'sin'} */ (f)])}`;
      })
      .join('\u00a0; ');
    return [
      { key: 'angles', label: '(h\u00a0; p\u00a0; b)', kind: 'value', text: triple([state.h, state.p, state.b]) },
      {
        key: 'M',
        label: 'M = B·P·H',
        kind: 'matrix',
        caption: 'Matrice objet vers monde, lignes = axes x′, y′, z′ de l’objet',
        cells: cellsText(s.M),
      },
      {
        key: 'cellule',
        label: `${CELL_NAMES[k]} = ${formulaText(terms)}, qui utilise ${spokenList(anglesUsed(terms))}`,
        kind: 'value',
        text: `${factors}\u00a0; donc ${CELL_NAMES[k]} = ${f4(s.M[k])}`,
      },
      formulaTable(
        'formules',
        'Les neuf cellules de M',
        ['cellule', 'formule'],
        CELL_TERMS.map((terms, i) => [CELL_NAMES[i], formulaText(terms)]),
        k,
      ),
      {
        key: 'retour',
        label: 'Retour\u00a0: les angles canoniques de M (matrixToEuler)',
        kind: 'value',
        text: triple(s.back.map((x) => core.degrees(x))),
      },
      { key: 'ecart', label: 'Écart maximal entre M et la matrice de ces angles', kind: 'value', text: gapText(s.gap) },
    ];
  },

  describe(state, core) {
    const k = focusIndex(state);
    const s = solve(state, core);
    return `L’avion orienté par ${triple([state.h, state.p, state.b])}, les lignes de M dessinées comme ses axes x′, y′, z′ devant les axes x, y, z du monde (repère main gauche, y vers le haut)\u00a0; la cellule ${CELL_NAMES[k]} = ${f4(s.M[k])} est la composante de l’axe ${['x′', 'y′', 'z′'][Math.floor(k / 3)]} le long de l’axe ${'xyz'[k % 3]}, en pointillé.`;
  },

  poster(state, core) {
    const k = focusIndex(state);
    return conversionPoster(
      core,
      solve(state, core).M,
      [k],
      `L’avion orienté par ${triple([state.h, state.p, state.b])} et la cellule ${CELL_NAMES[k]} de M`,
    );
  },
};

export default model;
