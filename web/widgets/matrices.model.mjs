// @ts-check
// matrices: a 3×3 matrix M whose rows are drawn as the object's axes x′, y′, z′ (row vectors,
// v′ = v·M), in the course's left-handed frame. Edit a cell: the orthonormality error and the
// determinant follow, and the plane, mapped by M, shears. Applying Mᵀ afterwards brings a
// rotated plane back upright; Gram-Schmidt repairs a matrix that is no longer a rotation.
// Every number from the core.
import { fr } from '../format.mjs';
import { outlineSvg, planeOutlineBy } from './plane.mjs';
import { axes3d, line, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ M: number[], gs: boolean, apres: 'rien' | 'transposee' }} S */

/** Below this orthonormality error, a matrix counts as a rotation (typed entries have 4 decimals). */
export const TOLERANCE = 1e-3;

/** A rotation with exact decimals: a pitch and a heading whose cosine is 0,8 and sine 0,6. */
export const START = [0.8, 0, -0.6, 0.36, 0.8, 0.48, 0.48, -0.6, 0.64];

/** What « Cisailler » adds to m₂₁: enough for the plane's back to lean visibly towards its right wing. */
export const SHEAR = 0.8;

/** The three.js frame is the course's with z flipped: S = diag(1, 1, −1). */
const FLIP_Z = new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, -1]);

/**
 * The matrix in use: M, or M repaired by Gram-Schmidt when asked (throws the core's French
 * error when M's first two rows are parallel or zero).
 * @param {S} state
 * @param {Core} core
 */
export function inUse(state, core) {
  const M = new Float64Array(state.M);
  return state.gs ? core.orthonormalize(M) : M;
}

/**
 * The matrix that maps the drawn object: A, or A·Aᵀ when the transpose is applied afterwards.
 * @param {S} state
 * @param {Core} core
 */
export function shown(state, core) {
  const A = inUse(state, core);
  return state.apres === 'transposee' ? core.matrixMultiply(A, core.matrixTranspose(A)) : A;
}

/**
 * What a rotation would draw, faint behind a matrix that is not one (so that the shear shows
 * at a glance): the shown matrix with M repaired by Gram-Schmidt; null when M is a rotation,
 * already repaired, or cannot be repaired (parallel or zero rows).
 * @param {S} state
 * @param {Core} core
 */
export function ghost(state, core) {
  if (state.gs) return null;
  const M = new Float64Array(state.M);
  if (core.matrixOrthonormalityError(M) < TOLERANCE && core.matrixDeterminant(M) > 0) return null;
  try {
    return shown({ ...state, gs: true }, core);
  } catch {
    return null;
  }
}

/**
 * The same linear map in three.js's right-handed frame, row-major: S·Bᵀ·S, for column vectors
 * (three.js) where the course uses row vectors.
 * @param {Core} core
 * @param {Float64Array} B
 */
export function threeMatrix(core, B) {
  return core.matrixMultiply(core.matrixMultiply(FLIP_Z, core.matrixTranspose(B)), FLIP_Z);
}

/** Row i of a row-major 3×3 matrix. */
export const row = (/** @type {ArrayLike<number>} */ m, /** @type {number} */ i) => [m[3 * i], m[3 * i + 1], m[3 * i + 2]];

/**
 * The verdict on A: a rotation, a reflection, or neither, and why.
 * @param {number} error  max |AᵀA − I|
 * @param {number} det
 */
export function verdict(error, det) {
  if (error < TOLERANCE && det > 0) return { rotation: true, text: 'oui\u00a0: lignes unitaires et orthogonales, det = 1' };
  if (error < TOLERANCE) return { rotation: false, text: 'non\u00a0: lignes orthonormées, mais det = −1 (une symétrie)' };
  return { rotation: false, text: 'non\u00a0: les lignes ne sont plus unitaires et orthogonales' };
}

const cells = (/** @type {ArrayLike<number>} */ m) => Array.from(m, (v) => fr(v, 4, { fixed: true }));

/** @type {import('./types').Model<S, { A: Float64Array, AAt: Float64Array, error: number, det: number, shown: Float64Array }>} */
const model = {
  id: 'matrices',
  title: 'Une matrice de rotation, ligne par ligne',
  fields: {
    M: { kind: 'matrix', label: 'M, ses lignes sont les axes x′, y′, z′ de l’objet', default: START },
    gs: { kind: 'bool', label: 'Réparer M par Gram-Schmidt', default: false },
    apres: {
      kind: 'choice',
      label: 'Appliquer à l’avion',
      values: ['rien', 'transposee'],
      labels: { rien: 'M seule', transposee: 'M puis sa transposée (v·M·Mᵀ)' },
      default: 'rien',
    },
  },
  actions: [
    {
      id: 'cisailler',
      label: `Cisailler\u00a0: ajouter ${fr(SHEAR, 1)} à m₂₁`,
      patch: (s) => ({ M: s.M.map((v, i) => (i === 3 ? Math.round((v + SHEAR) * 1e6) / 1e6 : v)), gs: false }),
    },
    { id: 'depart', label: 'Revenir à la rotation de départ', reset: true, patch: () => ({ M: START, gs: false, apres: 'rien' }) },
  ],
  layout: 'wide',

  compute(state, core) {
    const A = inUse(state, core);
    return {
      A,
      AAt: core.matrixMultiply(A, core.matrixTranspose(A)),
      error: core.matrixOrthonormalityError(A),
      det: core.matrixDeterminant(A),
      shown: shown(state, core),
    };
  },

  readouts(state, core) {
    const c = model.compute(state, core);
    const v = verdict(c.error, c.det);
    return [
      {
        key: 'A',
        label: state.gs ? 'M réparée par Gram-Schmidt' : 'M telle que saisie',
        kind: 'matrix',
        caption: 'Lignes = axes x′, y′, z′ de l’objet dans le monde',
        cells: cells(c.A),
      },
      { key: 'erreur', label: 'Défaut d’orthonormalité, max |MᵀM − I|', kind: 'value', text: fr(c.error, 4, { fixed: true }) },
      { key: 'det', label: 'Déterminant de M', kind: 'value', text: fr(c.det, 4, { fixed: true }) },
      { key: 'rotation', label: 'Une rotation (à 10⁻³ près)\u00a0?', kind: 'value', text: v.text, flag: v.rotation ? '' : 'faux' },
      {
        key: 'AAt',
        label: 'M·Mᵀ',
        kind: 'matrix',
        caption: 'Diagonale = carrés des longueurs des lignes, ailleurs = leurs produits scalaires\u00a0; l’identité pour une rotation',
        cells: cells(c.AAt),
      },
    ];
  },

  describe(state, core) {
    const c = model.compute(state, core);
    const what = verdict(c.error, c.det).rotation ? 'est une rotation' : 'n’est pas une rotation, l’avion est déformé';
    const faint = ghost(state, core) ? '\u00a0; en transparence, l’avion et les axes de la rotation que Gram-Schmidt en tire' : '';
    return `L’avion transformé par ${state.apres === 'transposee' ? 'M puis sa transposée' : 'la matrice M'}${state.gs ? ' réparée par Gram-Schmidt' : ''}, et les lignes de M dessinées comme ses axes x′, y′, z′ devant les axes x, y, z du monde (repère main gauche, y vers le haut)\u00a0: M ${what}, de déterminant ${fr(c.det, 2)}${faint}.`;
  },

  poster(state, core) {
    const project = view3d(core, { scale: 62, cx: 170, cy: 160 });
    const B = shown(state, core);
    let body = `<g class="faint">${axes3d(project, 1.7)}</g>`;
    const o = project([0, 0, 0]);
    ['x′', 'y′', 'z′'].forEach((name, i) => {
      const e = project(row(B, i).map((x) => 1.4 * x));
      body += line(o, e, `axis axis-${'xyz'[i]}`) + text([e[0] + 4, e[1] + 12], name, `label axis-label axis-${'xyz'[i]}`);
    });
    body += outlineSvg(
      planeOutlineBy((v) => core.matrixApply(B, v), project),
      'plane',
    );
    body += text([10, 290], 'Repère main gauche, y vers le haut');
    return svgDocument(
      340,
      300,
      `L’avion transformé par ${state.apres === 'transposee' ? 'M puis Mᵀ' : 'M'}, et les lignes de M comme ses axes`,
      body,
    );
  },
};

export default model;
