// @ts-check
// The shell the conversion widgets share (euler-vers-matrice, matrice-vers-euler, and the later
// conversions between Euler angles, matrices and quaternions): the source is edited, a formula
// table marks the output under the reader's focus (its row is `aria-current`, and its text names
// the cells or angles it uses), the result comes from the core, and the round trip back is
// checked. A matrix typed by the reader must be a rotation: otherwise a French refusal, and the
// state is left as it was. Pure (no three.js); every number from the core.
import { fr, frSci } from '../format.mjs';
import { outlineSvg, planeOutlineBy } from './plane.mjs';
import { barsSvg } from './quaternion-parts.mjs';
import { axes3d, circle, line, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */

const NBSP = '\u00a0';

/** The nine cells of a 3×3 matrix, row-major, with subscripts: m₁₁ … m₃₃. */
export const CELL_NAMES = ['m₁₁', 'm₁₂', 'm₁₃', 'm₂₁', 'm₂₂', 'm₂₃', 'm₃₁', 'm₃₂', 'm₃₃'];

/** The keys of the nine cells, for a choice field and the URL: m11 … m33. */
export const CELL_KEYS = ['m11', 'm12', 'm13', 'm21', 'm22', 'm23', 'm31', 'm32', 'm33'];

/** A number with 4 fixed decimals, the French way (the matrices and tables of the course). */
export const f4 = (/** @type {number} */ x) => fr(x, 4, { fixed: true });

/** A matrix's 9 cells as the readouts show them. */
export const cellsText = (/** @type {ArrayLike<number>} */ m) => Array.from(m, f4);

/** « h et p », « h, p et b », « w, x, y et z »: a list of names, spoken. */
export const spokenList = (/** @type {readonly string[]} */ xs) =>
  xs.length < 2 ? xs.join('') : `${xs.slice(0, -1).join(', ')} et ${xs.at(-1)}`;

/** A typed matrix is taken as a rotation up to this orthonormality error (4 typed decimals). */
export const TYPED_TOLERANCE = 1e-3;

/**
 * The choice of the cell (or output) under the reader's focus.
 * @param {string} label
 * @param {string[]} values
 * @param {string[]} names
 * @param {string} start
 * @returns {import('./fields.mjs').ChoiceField}
 */
export function focusField(label, values, names, start) {
  return { kind: 'choice', label, values, labels: Object.fromEntries(values.map((v, i) => [v, names[i]])), default: start };
}

/**
 * Why a typed matrix is not a rotation, in French, or '' when it is one (up to
 * TYPED_TOLERANCE): judged by the core's orthonormality error and determinant.
 * @param {Core} core
 * @param {ArrayLike<number>} values
 */
export function notRotation(core, values) {
  const M = new Float64Array(values);
  const error = core.matrixOrthonormalityError(M);
  const det = core.matrixDeterminant(M);
  if (error > TYPED_TOLERANCE) {
    return `Cette matrice n’est pas une rotation${NBSP}: ses lignes ne sont pas unitaires et orthogonales (écart maximal de MᵀM à l’identité${NBSP}: ${f4(error)}, au-delà de ${fr(TYPED_TOLERANCE, 3)}). Elle est refusée${NBSP}; la figure garde la matrice précédente.`;
  }
  if (det < 0) {
    return `Cette matrice n’est pas une rotation${NBSP}: son déterminant vaut ${f4(det)}, c’est une symétrie. Elle est refusée${NBSP}; la figure garde la matrice précédente.`;
  }
  return '';
}

/**
 * A matrix field whose entry must be a rotation: a typed matrix that is not one is refused
 * with the French reason (`check` throws it; the controls show it and keep the state).
 * @param {string} label
 * @param {number[]} start
 */
export function rotationField(label, start) {
  return {
    kind: /** @type {const} */ ('matrix'),
    label,
    default: start,
    /** @param {number[]} values @param {Core} core */
    check(values, core) {
      const why = notRotation(core, values);
      if (why) throw new Error(why);
    },
  };
}

/**
 * The rotation a typed matrix stands for: the matrix re-orthonormalized by the core (typed
 * entries have 4 decimals), and its orthonormality error before. Throws the French reason when
 * the matrix is not a rotation (a link may carry one).
 * @param {Core} core
 * @param {ArrayLike<number>} values
 */
export function typedRotation(core, values) {
  const why = notRotation(core, values);
  if (why) throw new Error(why);
  const typed = new Float64Array(values);
  return { M: core.orthonormalize(typed), error: core.matrixOrthonormalityError(typed) };
}

/**
 * Why a typed quaternion stands for no rotation, in French, or '' when it stands for one: the
 * zero quaternion is the only one (any other is normalized by the core).
 * @param {Core} core
 * @param {ArrayLike<number>} values
 */
export function notRotationQuaternion(core, values) {
  try {
    core.quatNormalize(new Float64Array(values));
    return '';
  } catch {
    return `Le quaternion nul [0 (0 0 0)] ne représente aucune rotation${NBSP}: sa norme vaut 0 et on ne peut pas le normaliser. Il est refusé${NBSP}; la figure garde le quaternion précédent.`;
  }
}

/**
 * A quaternion field whose entry must stand for a rotation: the zero quaternion is refused with
 * the French reason (the controls show it and keep the state); any other is normalized.
 * @param {string} label
 * @param {number[]} start
 */
export function rotationQuaternionField(label, start) {
  return {
    kind: /** @type {const} */ ('quaternion'),
    label,
    default: start,
    /** @param {number[]} values @param {Core} core */
    check(values, core) {
      const why = notRotationQuaternion(core, values);
      if (why) throw new Error(why);
    },
  };
}

/**
 * The rotation a typed quaternion stands for: its norm and the unit quaternion, from the core.
 * Throws the French reason for the zero quaternion (a link may carry one).
 * @param {Core} core
 * @param {ArrayLike<number>} values
 */
export function typedQuaternion(core, values) {
  const why = notRotationQuaternion(core, values);
  if (why) throw new Error(why);
  const typed = new Float64Array(values);
  return { q: core.quatNormalize(typed), norm: core.quatNorm(typed) };
}

/** A 6-decimal copy of a matrix, what a link keeps (the matrix field writes 6 decimals). */
export const sixDecimals = (/** @type {ArrayLike<number>} */ M) => Array.from(M, (v) => Math.round(v * 1e6) / 1e6 + 0);

/**
 * The largest gap, entry by entry, between two arrays of numbers (the round trip's check).
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 */
export function largestGap(a, b) {
  let g = 0;
  for (let i = 0; i < a.length; i++) g = Math.max(g, Math.abs(a[i] - b[i]));
  return g;
}

/**
 * The largest gap between two quaternions up to sign (q and −q are one rotation), and whether
 * `b` is closer to −a than to a (the negation is the core's).
 * @param {Core} core
 * @param {ArrayLike<number>} a
 * @param {ArrayLike<number>} b
 */
export function gapUpToSign(core, a, b) {
  const same = largestGap(a, b);
  const opposite = largestGap(core.quatNegate(new Float64Array(a)), b);
  return { gap: Math.min(same, opposite), negated: opposite < same };
}

/** A round trip's gap as the readouts write it: `0` or `2,2 × 10⁻¹⁶`. */
export const gapText = (/** @type {number} */ g) => frSci(g, 1);

/**
 * The formula table: one row an output (a cell, an angle), its formula, what it uses, its value;
 * the row under the reader's focus is marked (aria-current, and its first cell says « ▶ »).
 * @param {string} key
 * @param {string} label
 * @param {string[]} head
 * @param {string[][]} rows
 * @param {number} active
 * @returns {import('./types').Readout}
 */
export function formulaTable(key, label, head, rows, active) {
  return {
    key,
    label,
    kind: 'table',
    head,
    rows: rows.map((r, i) => [i === active ? `▶${NBSP}${r[0]}` : r[0], ...r.slice(1)]),
    active,
  };
}

/** Row i (0, 1, 2) of a row-major 3×3 matrix. */
export const matrixRow = (/** @type {ArrayLike<number>} */ m, /** @type {number} */ i) => [m[3 * i], m[3 * i + 1], m[3 * i + 2]];

/** How long the rows of M are drawn, in units of the plane's frame (the views and the posters). */
export const ROW_LENGTH = 1.9;

/**
 * Where a highlighted cell m_ij is drawn: the tip of row i (the object's axis i, drawn
 * ROW_LENGTH long) and its component along the world's axis j, the point m_ij·e_j (scaled).
 * @param {ArrayLike<number>} M
 * @param {number} cell  0 … 8
 */
export function cellGeometry(M, cell) {
  const i = Math.floor(cell / 3);
  const j = cell % 3;
  const tip = matrixRow(M, i).map((v) => v * ROW_LENGTH);
  const foot = [0, 0, 0];
  foot[j] = M[cell] * ROW_LENGTH;
  return { row: i, axis: j, tip, foot };
}

/**
 * The poster of a conversion: the world's axes, the plane mapped by the rotation M, M's rows
 * as the object's axes x′, y′, z′, and each highlighted cell m_ij as the dashed drop from the
 * tip of row i to its component on the world's axis j.
 * @param {Core} core
 * @param {Float64Array} M
 * @param {number[]} cells
 * @param {string} title
 * @param {ArrayLike<number>} [q]  a quaternion drawn as four bars at the top right
 */
export function conversionPoster(core, M, cells, title, q) {
  const project = view3d(core, { scale: 62, cx: 170, cy: 160 });
  let body = `<g class="faint">${axes3d(project, 1.7)}</g>`;
  body += outlineSvg(
    planeOutlineBy((v) => core.matrixApply(M, v), project),
    'plane',
  );
  const o = project([0, 0, 0]);
  ['x′', 'y′', 'z′'].forEach((name, i) => {
    const e = project(matrixRow(M, i).map((x) => x * ROW_LENGTH));
    body += line(o, e, `axis axis-${'xyz'[i]}`) + text([e[0] + 4, e[1] + 12], name, `label axis-label axis-${'xyz'[i]}`);
  });
  for (const c of cells) {
    const g = cellGeometry(M, c);
    const a = project(g.tip);
    const b = project(g.foot);
    body += line(a, b, 'trail') + circle(b, 4, 'point') + text([b[0] + 6, b[1] - 6], CELL_NAMES[c]);
  }
  if (q) body += barsSvg(q, 232, 70, 36);
  body += text([10, 290], 'Repère main gauche, y vers le haut');
  return svgDocument(340, 300, title, body);
}
