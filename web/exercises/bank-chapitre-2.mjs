// @ts-check
// The exercises of chapter 2 (Euler angles, matrices, quaternions, interpolation). The
// expected orientation of every orientation exercise is a unit quaternion [w, x, y, z] from the
// core, graded by the orientation it gives (q and −q alike); every number shown comes from the
// core. Parameters are drawn so that each typical mistake gives another orientation than the
// right one (two rotations about different axes do not commute, no half-turn where q* = −q).
import { rng } from './rng.mjs';
import { deg, mat, num, quat, shownCanonical, tuple, txt, txtDeg, txtMat, txtQuat, txtTuple } from './tex.mjs';
import { CELL_TERMS, formulaTex } from '../widgets/euler-cells.mjs';
import { Q_CELLS, Q_NAMES, readCandidates } from '../widgets/quaternion-cells.mjs';
import { componentTex, Q_TERMS } from '../widgets/euler-quaternion-terms.mjs';

/** How a matrix is typed (the field is a three-line text area). */
const MATRIX_FORMAT =
  'une rangée par ligne, ses trois coefficients séparés par « ; » (ou les rangées sur une ligne, séparées par « | »), par exemple 1 ; 0 ; 0 | 0 ; 1 ; 0 | 0 ; 0 ; 1 (Ctrl+Entrée vérifie)';

/** @typedef {import('./engine.mjs').Generator} Generator */
/** @typedef {import('./engine.mjs').Core} Core */
/** @typedef {import('./rng.mjs').Rng} Rng */

/** q = h·p·b for angles in degrees. */
const euler = (/** @type {Core} */ core, /** @type {number[]} */ [h, p, b]) =>
  core.eulerToQuaternion(core.radians(h), core.radians(p), core.radians(b));
/** The canonical Euler angles of q, in degrees. */
const eulerOf = (/** @type {Core} */ core, /** @type {Float64Array | number[]} */ q) => canonDeg(core, core.quaternionToEuler(q));
/** Canonical Euler angles (radians) in degrees as shown: h and b kept in (−180°, 180°] once rounded. */
const canonDeg = (/** @type {Core} */ core, /** @type {ArrayLike<number>} */ e) =>
  Array.from(e, (x, i) => (i === 1 ? core.degrees(x) : shownCanonical(core, core.degrees(x))));
/** Euler angles in degrees as typed: `(30° ; −45° ; 0°)`. */
const eulerTxt = (/** @type {number[]} */ e, digits = 2) => txtTuple(e.map((x) => txtDeg(x, digits)));
/** Euler angles in degrees in TeX. */
const eulerTex = (/** @type {number[]} */ e, digits = 2) => tuple(e.map((x) => deg(x, digits)));
/** The euler-conventions widget showing the orientation q. */
const eulerView = (/** @type {Core} */ core) => ({
  widget: 'euler-conventions',
  of: (/** @type {Float64Array | number[]} */ q) => {
    const [h, p, b] = eulerOf(core, q);
    return { h, p, b };
  },
});
/** The orientation applied in the reverse order, b then p then h: q = b·p·h. */
const reversed = (/** @type {Core} */ core, /** @type {number[]} */ [h, p, b]) =>
  core.quatMultiply(core.quatMultiply(euler(core, [0, 0, b]), euler(core, [0, p, 0])), euler(core, [h, 0, 0]));
/** Angles of a nice orientation: two or three non-zero, never a gimbal case unless asked. */
function niceEuler(/** @type {Rng} */ g, { gimbal = false } = {}) {
  const A = [30, 45, 60, 90, 120, 135, 150, -30, -45, -60, -90, -120, -135, -150];
  const P = [30, 45, 60, -30, -45, -60];
  return [g.pick(A), gimbal ? g.sign() * 90 : g.pick(P), g.pick(A)];
}
/** Unit axes the students can read: the frame's axes and a few diagonals, with their TeX. */
const AXES = [
  { n: [1, 0, 0], tex: '(1\\ ;\\ 0\\ ;\\ 0)' },
  { n: [0, 1, 0], tex: '(0\\ ;\\ 1\\ ;\\ 0)' },
  { n: [0, 0, 1], tex: '(0\\ ;\\ 0\\ ;\\ 1)' },
  { n: [0, -1, 0], tex: '(0\\ ;\\ -1\\ ;\\ 0)' },
];
const quatChecks = (/** @type {Core} */ core, /** @type {Float64Array | number[]} */ q) => ({
  accepted: [txtQuat(core.quatNegate(q)), txtQuat(q, 3)],
  // 8° away from q (about x), well beyond the 1° tolerance
  rejected: [txtQuat(core.quatMultiply(q, core.quatFromAxisAngle([1, 0, 0], core.radians(8))))],
});

/** @type {Generator} */
export const orienterAvion = {
  id: 'orienter-avion',
  topic: 'euler-conventions',
  chapter: 2,
  title: 'Orienter l’avion par ses angles d’Euler',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const e = [g.int(-17, 18) * 10, g.int(-8, 8) * 10, g.int(-17, 18) * 10];
    const q = euler(core, e);
    const flipped = euler(core, [e[0], -e[1], e[2]]);
    const mistakes =
      e[1] !== 0
        ? [{ value: flipped, reason: 'signe-tangage', message: 'Le tangage est de signe contraire : un tangage positif baisse le nez.' }]
        : [];
    return {
      statement: `Orientez l’avion de la figure au cap $h = ${deg(e[0], 0)}$, au tangage $p = ${deg(e[1], 0)}$ et au roulis $b = ${deg(e[2], 0)}$, avec ses réglages (au clavier : les flèches sur chaque curseur), puis vérifiez.`,
      expected: q,
      options: { form: 'euler', tolRad: core.radians(2) },
      format: 'l’orientation réglée sur la figure (chaque réglage accepte aussi une valeur tapée, en degrés)',
      answer: eulerTxt(e, 0),
      hints: [
        'Cap autour de l’axe vertical $y$, tangage autour de l’axe $x$ de l’avion, roulis autour de son axe $z$, dans cet ordre.',
        'Règle de la main gauche : un tangage positif baisse le nez, un cap positif le tourne vers la droite.',
      ],
      solution: `Les réglages $h = ${deg(e[0], 0)}$, $p = ${deg(e[1], 0)}$, $b = ${deg(e[2], 0)}$ donnent le quaternion $\\mathbf{q} = ${quat(q)}$ ; tout triplet qui donne la même orientation est accepté (à $2^\\circ$ près, l’angle entre les deux orientations).`,
      mistakes,
      interactive: {
        widget: 'euler-conventions',
        initial: { h: 0, p: 0, b: 0 },
        text: (/** @type {Record<string, number>} */ s) => eulerTxt([s.h, s.p, s.b], 0),
      },
      compare: eulerView(core),
      checks: {
        // an alias, (h + 180°, 180° − p, b + 180°), and an answer within the 2° tolerance
        accepted: [eulerTxt([e[0] + 180, 180 - e[1], e[2] + 180]), eulerTxt([e[0] + 1, e[1], e[2]])],
        rejected: [eulerTxt([e[0] + 10, e[1], e[2]])],
        mistakes: e[1] !== 0 ? [{ text: eulerTxt([e[0], -e[1], e[2]], 0), reason: 'signe-tangage' }] : [],
      },
    };
  },
};

/** @type {Generator} */
export const eulerEnMatrice = {
  id: 'euler-en-matrice',
  topic: 'euler-vers-matrice',
  chapter: 2,
  title: 'Des angles d’Euler à la matrice',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const e = niceEuler(g);
    const [h, p, b] = e.map((x) => core.radians(x));
    const M = core.eulerToMatrix(h, p, b);
    const q = euler(core, e);
    const H = core.eulerToMatrix(h, 0, 0),
      P = core.eulerToMatrix(0, p, 0),
      B = core.eulerToMatrix(0, 0, b);
    const wrongOrder = core.matrixMultiply(core.matrixMultiply(H, P), B);
    const T = core.matrixTranspose(M);
    return {
      statement: `Donnez la matrice $M$ (objet vers monde, vecteurs-lignes : $\\mathbf{v}' = \\mathbf{v}\\,M$) de l’orientation $(h\\ ;\\ p\\ ;\\ b) = ${eulerTex(e, 0)}$.`,
      expected: q,
      options: { form: 'matrix', tolRad: core.radians(1) },
      format: MATRIX_FORMAT,
      answer: txtMat(M),
      hints: ['Avec les vecteurs-lignes, $M = B \\cdot P \\cdot H$ : la première rotation appliquée est à droite.', `Ici $H = ${mat(H)}$.`],
      solution: `$H = ${mat(H)}$, $P = ${mat(P)}$, $B = ${mat(B)}$, et $M = B\\,P\\,H = ${mat(M)}$. Ses lignes sont les axes de l’avion exprimés dans le monde.`,
      mistakes: [
        { value: core.matrixToQuaternion(wrongOrder), reason: 'ordre', message: 'C’est H·P·B : avec les vecteurs-lignes, M = B·P·H.' },
        { value: core.matrixToQuaternion(T), reason: 'transposee', message: 'C’est la transposée de M (la matrice monde vers objet).' },
      ],
      compare: eulerView(core),
      checks: {
        accepted: [txtMat(M, 3)],
        rejected: [txtMat(core.eulerToMatrix(h + core.radians(10), p, b))],
        mistakes: [
          { text: txtMat(wrongOrder), reason: 'ordre' },
          { text: txtMat(T), reason: 'transposee' },
        ],
      },
    };
  },
};

/** @type {Generator} */
export const nezAvion = {
  id: 'nez-de-l-avion',
  topic: 'matrices',
  chapter: 2,
  title: 'Où pointe le nez ? Une ligne de la matrice',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    const e = niceEuler(g);
    const M = core.eulerToMatrix(.../** @type {[number, number, number]} */ (e.map((x) => core.radians(x))));
    const row = [M[6], M[7], M[8]];
    const column = [M[2], M[5], M[8]];
    return {
      statement: `L’avion a l’orientation de matrice $M = ${mat(M)}$ (objet vers monde, vecteurs-lignes). Son nez pointe vers son axe $+z$. Donnez cette direction dans le repère du monde.`,
      expected: row,
      options: { tol: 0.01 },
      format: '(x ; y ; z)',
      answer: txtTuple(row),
      hints: [
        "Avec $\\mathbf{v}' = \\mathbf{v}\\,M$, l’image de $(0\\ ;\\ 0\\ ;\\ 1)$ est une ligne de $M$.",
        'La ligne numéro $i$ de $M$ est l’axe numéro $i$ de l’objet.',
      ],
      solution: `$(0\\ ;\\ 0\\ ;\\ 1)\\,M$ est la troisième ligne de $M$ : le nez pointe vers $${tuple(row)}$.`,
      mistakes: [
        {
          value: column,
          reason: 'transposee',
          message: 'C’est la troisième colonne : avec les vecteurs-lignes, les axes de l’objet sont les lignes de M.',
        },
      ],
      checks: {
        accepted: [txtTuple(row, 3)],
        rejected: [txtTuple([row[0] + 0.1, row[1], row[2]])],
        mistakes: [{ text: txtTuple(column), reason: 'transposee' }],
      },
    };
  },
};

/** @type {Generator} */
export const matriceEnEuler = {
  id: 'matrice-en-euler',
  topic: 'matrice-vers-euler',
  chapter: 2,
  title: 'De la matrice aux angles d’Euler',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    // one seed in four: the gimbal case, p = ±90°, where only h + b or h − b is determined
    const gimbal = g.next() < 0.25;
    const e = niceEuler(g, { gimbal });
    const M = core.eulerToMatrix(.../** @type {[number, number, number]} */ (e.map((x) => core.radians(x))));
    const q = core.matrixToQuaternion(M);
    const canon = canonDeg(core, core.matrixToEuler(M));
    const T = core.matrixTranspose(M);
    return {
      statement: `Donnez les angles d’Euler canoniques $(h\\ ;\\ p\\ ;\\ b)$, en degrés, de l’orientation de matrice $M = ${mat(M)}$ (objet vers monde, $M = B\\,P\\,H$).${gimbal ? ' Attention : regardez $m_{32}$.' : ''}`,
      expected: q,
      options: { form: 'euler', tolRad: core.radians(1), canonical: true },
      format: '(h ; p ; b) en degrés, forme canonique',
      answer: eulerTxt(canon),
      hints: [
        '$\\sin p = -m_{32}$ ; puis $h = \\operatorname{atan2}(m_{31}, m_{33})$ et $b = \\operatorname{atan2}(m_{12}, m_{22})$.',
        'Forme canonique : $-180^\\circ < h, b \\leq 180^\\circ$, $-90^\\circ \\leq p \\leq 90^\\circ$, et $b = 0$ quand $p = \\pm 90^\\circ$.',
      ],
      solution: gimbal
        ? `$m_{32} = ${num(M[7])}$, donc $p = ${deg(canon[1])}$ : blocage de cardan. Le cap et le roulis tournent alors autour du même axe ; la forme canonique met $b = 0$ et tout dans $h = \\operatorname{atan2}(-m_{13}, m_{11}) = ${deg(canon[0])}$ : $${eulerTex(canon)}$.`
        : `$p = \\arcsin(-m_{32}) = ${deg(canon[1])}$, $h = \\operatorname{atan2}(m_{31}, m_{33}) = ${deg(canon[0])}$, $b = \\operatorname{atan2}(m_{12}, m_{22}) = ${deg(canon[2])}$ : $${eulerTex(canon)}$.`,
      mistakes: [
        {
          value: core.matrixToQuaternion(T),
          reason: 'transposee',
          message: 'Ce sont les angles de la transposée de M : lisez M comme objet vers monde.',
        },
      ],
      compare: eulerView(core),
      checks: {
        accepted: [eulerTxt(canon, 1)],
        rejected: [eulerTxt([canon[0] + 10, canon[1], canon[2]])],
        mistakes: [
          { text: eulerTxt(canonDeg(core, core.matrixToEuler(T))), reason: 'transposee' },
          ...(gimbal ? [{ text: eulerTxt([canon[0] + 30 * Math.sign(canon[1]), canon[1], 30]), reason: 'non-canonique' }] : []),
        ],
      },
    };
  },
};

/** @type {Generator} */
export const canoniqueEuler = {
  id: 'canonique-euler',
  topic: 'alias-euler',
  chapter: 2,
  title: 'La forme canonique des angles d’Euler',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const kind = g.int(0, 2);
    /** @type {number[]} */
    let e;
    if (kind === 0)
      e = [g.pick([20, 30, 40, 60, -30, -50]), g.pick([100, 110, 120, 135, -100, -120, -135]), g.pick([20, 40, 60, -20, -45])];
    else if (kind === 1) e = [g.pick([200, 270, 300, -200, -250, 390]), g.pick([20, 45, -30, -60]), g.pick([190, 240, -190, -270])];
    else e = [g.pick([30, 60, -45, 120]), 90 * g.sign(), g.pick([20, 30, 45, -60])];
    const r = e.map((x) => core.radians(x));
    const canon = canonDeg(core, core.canonicalEuler(r[0], r[1], r[2]));
    const q = euler(core, e);
    return {
      statement: `Donnez la forme canonique du triplet d’angles d’Euler $(h\\ ;\\ p\\ ;\\ b) = ${eulerTex(e, 0)}$ : la même orientation, avec $-180^\\circ < h \\leq 180^\\circ$, $-90^\\circ \\leq p \\leq 90^\\circ$, $-180^\\circ < b \\leq 180^\\circ$, et $b = 0$ si $p = \\pm 90^\\circ$.`,
      expected: q,
      options: { form: 'euler', tolRad: core.radians(1), canonical: true },
      format: '(h ; p ; b) en degrés',
      answer: eulerTxt(canon),
      hints: [
        'Un tangage hors de $[-90^\\circ\\ ;\\ 90^\\circ]$ : $(h\\ ;\\ p\\ ;\\ b) \\equiv (h + 180^\\circ\\ ;\\ 180^\\circ - p\\ ;\\ b + 180^\\circ)$.',
        'Au blocage de cardan, le roulis passe dans le cap.',
      ],
      solution: `${kind === 0 ? `Le tangage dépasse $90^\\circ$ : on passe à $(h + 180^\\circ\\ ;\\ 180^\\circ - p\\ ;\\ b + 180^\\circ)$, puis on ramène chaque angle dans son intervalle. ` : kind === 1 ? 'On ramène le cap et le roulis dans l’intervalle $]-180^\\circ\\ ;\\ 180^\\circ]$ en ajoutant des multiples de $360^\\circ$. ' : `Avec $p = ${deg(e[1], 0)}$, le roulis se reporte sur le cap et devient nul. `}Forme canonique : $${eulerTex(canon)}$.`,
      mistakes: [],
      compare: eulerView(core),
      checks: {
        accepted: [eulerTxt(canon, 1)],
        rejected: [eulerTxt([canon[0] + 20, canon[1], canon[2]])],
        mistakes: [{ text: eulerTxt(e, 0), reason: 'non-canonique' }],
      },
    };
  },
};

/** @type {Generator} */
export const quaternionAxeAngle = {
  id: 'quaternion-d-axe-angle',
  topic: 'quaternion-axe-angle',
  chapter: 2,
  title: 'Le quaternion d’un axe et d’un angle',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const axis = g.pick(AXES);
    // no 120° (its double is its opposite) nor 180° (q* = −q): each mistake is another orientation
    const t = g.pick([30, 45, 60, 90, 135, 150, -45, -60, -90]);
    const q = core.quatFromAxisAngle(axis.n, core.radians(t));
    const full = core.quatFromAxisAngle(axis.n, core.radians(2 * t));
    return {
      statement: `Donnez le quaternion unitaire de la rotation d’angle $\\theta = ${deg(t, 0)}$ autour de l’axe $\\hat{\\mathbf{n}} = ${axis.tex}$.`,
      expected: q,
      options: { form: 'quaternion', tolRad: core.radians(1) },
      format: '[w ; x ; y ; z] ou [w (x y z)]',
      answer: txtQuat(q),
      hints: [
        '$\\mathbf{q} = [\\cos(\\theta/2)\\ ;\\ \\sin(\\theta/2)\\,\\hat{\\mathbf{n}}]$ : c’est le demi-angle.',
        `Ici $\\theta/2 = ${deg(t, 0)}/2$.`,
      ],
      solution: `$\\cos(${deg(t, 0)}/2) = ${num(q[0], 4, { fixed: true })}$ et $\\sin(${deg(t, 0)}/2)\\,\\hat{\\mathbf{n}} = ${tuple([q[1], q[2], q[3]], 4, { fixed: true })}$, donc $\\mathbf{q} = ${quat(q, 4, { fixed: true })}$ ($-\\mathbf{q}$ donne la même orientation).`,
      mistakes: [{ value: full, reason: 'demi-angle', message: 'Vous avez pris l’angle entier : le quaternion utilise θ/2.' }],
      compare: eulerView(core),
      checks: { ...quatChecks(core, q), mistakes: [{ text: txtQuat(full), reason: 'demi-angle' }] },
    };
  },
};

/** Two rotations about different axes of the frame (they do not commute). */
function twoRotations(/** @type {Rng} */ g, /** @type {Core} */ core) {
  const [i, j] = g.shuffle([0, 1, 2]);
  const axis = (/** @type {number} */ k) => [0, 1, 2].map((c) => (c === k ? 1 : 0));
  const a = g.pick([60, 90, -90, 120]),
    b = g.pick([60, 90, -90, 45]);
  return { A: core.quatFromAxisAngle(axis(i), core.radians(a)), B: core.quatFromAxisAngle(axis(j), core.radians(b)) };
}

/** @type {Generator} */
export const produitQuaternions = {
  id: 'produit-de-quaternions',
  topic: 'quaternion-produit',
  chapter: 2,
  title: 'Le produit de deux quaternions, et son ordre',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    const { A, B } = twoRotations(g, core);
    const ab = core.quatMultiply(A, B),
      ba = core.quatMultiply(B, A);
    return {
      statement: `Calculez le produit de Hamilton $\\mathbf{a}\\,\\mathbf{b}$ pour $\\mathbf{a} = ${quat(A, 4, { fixed: true })}$ et $\\mathbf{b} = ${quat(B, 4, { fixed: true })}$. Le produit est un quaternion bien déterminé : son signe compte.`,
      expected: Array.from(ab),
      // the product is one quaternion: −ab is the same orientation, not the same product
      options: { tol: 0.005, quaternion: true },
      format: '[w (x y z)] ou [w ; x ; y ; z]',
      answer: txtQuat(ab),
      hints: [
        '$[w_1\\ ;\\ \\mathbf{v}_1][w_2\\ ;\\ \\mathbf{v}_2] = [w_1 w_2 - \\mathbf{v}_1\\cdot\\mathbf{v}_2\\ ;\\ w_1\\mathbf{v}_2 + w_2\\mathbf{v}_1 + \\mathbf{v}_1\\times\\mathbf{v}_2]$.',
        'Le produit vectoriel ne commute pas : l’ordre compte.',
      ],
      solution: `Partie réelle et partie vectorielle selon la formule : $\\mathbf{a}\\,\\mathbf{b} = ${quat(ab, 4, { fixed: true })}$, alors que $\\mathbf{b}\\,\\mathbf{a} = ${quat(ba, 4, { fixed: true })}$. Son opposé $-\\mathbf{a}\\,\\mathbf{b}$ décrit la même orientation, mais ce n’est pas le produit demandé.`,
      mistakes: [
        { value: Array.from(ba), reason: 'ordre', message: 'C’est ba : le produit de Hamilton ne commute pas.' },
        {
          value: Array.from(core.quatNegate(ab)),
          reason: 'signe',
          message: 'C’est −ab : la même orientation, mais pas le même quaternion. Le produit de Hamilton est unique, son signe compte.',
        },
      ],
      compare: eulerView(core),
      checks: {
        accepted: [txtQuat(ab, 3)],
        rejected: [txtQuat(core.quatNegate(ab)), ...quatChecks(core, ab).rejected],
        mistakes: [
          { text: txtQuat(ba), reason: 'ordre' },
          { text: txtQuat(core.quatNegate(ab)), reason: 'signe' },
        ],
      },
    };
  },
};

// quaternions of integer components and integer norm (not unit: the inverse is not the conjugate)
const NON_UNIT = [
  [1, 2, 2, 0],
  [2, 1, 0, 2],
  [1, 1, 1, 1],
  [2, 3, 6, 0],
  [1, 2, 2, 4],
  [0, 2, 1, 2],
  [3, 0, 4, 0],
];

/** @type {Generator} */
export const inverseQuaternion = {
  id: 'inverse-d-un-quaternion',
  topic: 'quaternion-norme-conjugue',
  chapter: 2,
  title: 'Conjugué et inverse d’un quaternion',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    const q = g.shuffle(g.pick(NON_UNIT)).map((x) => x * g.sign());
    const n = core.quatNorm(q);
    const conj = core.quatConjugate(q);
    const inv = core.quatInverse(q);
    const byNorm = core.quatNormalize(conj);
    return {
      statement: `Donnez l’inverse $\\mathbf{q}^{-1}$ du quaternion $\\mathbf{q} = ${quat(q, 0)}$, qui n’est pas unitaire.`,
      expected: Array.from(inv),
      options: { tol: 0.005, quaternion: true },
      format: '[w (x y z)] ou [w ; x ; y ; z], par exemple [0,5 (0,5 −0,5 0,5)]',
      answer: txtQuat(inv),
      hints: [
        '$\\mathbf{q}^{-1} = \\mathbf{q}^*/\\lVert\\mathbf{q}\\rVert^2$ : le conjugué, divisé par le carré de la norme.',
        `Ici $\\lVert\\mathbf{q}\\rVert = ${num(n)}$.`,
      ],
      solution: `$\\mathbf{q}^* = ${quat(conj, 0)}$ et $\\lVert\\mathbf{q}\\rVert^2 = \\mathbf{q}\\cdot\\mathbf{q} = ${num(core.quatDot(q, q), 0)}$, donc $\\mathbf{q}^{-1} = ${quat(inv, 4, { fixed: true })}$.`,
      mistakes: [
        {
          value: Array.from(conj),
          reason: 'conjugue',
          message: 'C’est le conjugué : q n’est pas unitaire, il faut encore diviser par ‖q‖².',
        },
        { value: Array.from(byNorm), reason: 'norme', message: 'Vous avez divisé par ‖q‖ : l’inverse est q*/‖q‖².' },
      ],
      checks: {
        accepted: [txtTuple(inv, 3)],
        rejected: [txtTuple(q)],
        mistakes: [
          { text: txtTuple(conj), reason: 'conjugue' },
          { text: txtTuple(byNorm), reason: 'norme' },
        ],
      },
    };
  },
};

/** @type {Generator} */
export const rotationVecteur = {
  id: 'rotation-d-un-vecteur',
  topic: 'quaternion-rotation-vecteur',
  chapter: 2,
  title: 'Faire tourner un vecteur par un quaternion',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    const axis = g.pick(AXES);
    const t = g.pick([60, 90, -90, 120, 30, -60]);
    const q = core.quatFromAxisAngle(axis.n, core.radians(t));
    let v = [0, 0, 0];
    // not along the axis (it would not move)
    do v = [g.int(-3, 3), g.int(-3, 3), g.int(-3, 3)];
    while (core.quatRotateVector(q, v).every((x, i) => Math.abs(x - v[i]) < 0.1));
    const w = core.quatRotateVector(q, v);
    const back = core.quatRotateVector(core.quatConjugate(q), v);
    return {
      statement: `Faites tourner le vecteur $\\mathbf{v} = ${tuple(v, 0)}$ par le quaternion $\\mathbf{q} = ${quat(q, 4, { fixed: true })}$ : donnez $\\mathbf{q}\\,[0\\ ;\\ \\mathbf{v}]\\,\\mathbf{q}^{-1}$.`,
      expected: Array.from(w),
      options: { tol: 0.01 },
      format: '(x ; y ; z)',
      answer: txtTuple(w),
      hints: [
        `$\\mathbf{q}$ est la rotation de $${deg(t, 0)}$ autour de $${axis.tex}$.`,
        'Dans le repère main gauche, une rotation positive suit la règle de la main gauche.',
      ],
      solution: `$\\mathbf{q} = [\\cos(${deg(t, 0)}/2)\\ ;\\ \\sin(${deg(t, 0)}/2)\\,${axis.tex}]$ fait tourner de $${deg(t, 0)}$ autour de $${axis.tex}$ : $\\mathbf{q}\\,[0\\ ;\\ \\mathbf{v}]\\,\\mathbf{q}^{-1} = ${quat([0, ...w], 4, { fixed: true })}$.`,
      mistakes: [{ value: Array.from(back), reason: 'conjugue', message: 'C’est q⁻¹ v q : la rotation dans l’autre sens.' }],
      checks: {
        accepted: [txtTuple(w, 3)],
        rejected: [txtTuple(v, 0)],
        mistakes: [{ text: txtTuple(back), reason: 'conjugue' }],
      },
    };
  },
};

/** @type {Generator} */
export const differenceOrientations = {
  id: 'difference-d-orientations',
  topic: 'quaternion-difference',
  chapter: 2,
  title: 'La «\u00a0différence\u00a0» de deux orientations',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const { A, B } = twoRotations(g, core);
    const d = core.quatDifference(A, B);
    const left = core.quatMultiply(core.quatInverse(A), B);
    return {
      statement: `Donnez le déplacement angulaire $\\mathbf{d}$ tel que $\\mathbf{d}\\,\\mathbf{a} = \\mathbf{b}$, pour $\\mathbf{a} = ${quat(A)}$ et $\\mathbf{b} = ${quat(B)}$.`,
      expected: d,
      options: { form: 'quaternion', tolRad: core.radians(1) },
      format: '[w ; x ; y ; z]',
      answer: txtQuat(d),
      hints: [
        'Multipliez $\\mathbf{d}\\,\\mathbf{a} = \\mathbf{b}$ à droite par $\\mathbf{a}^{-1}$.',
        'Pour un quaternion unitaire, $\\mathbf{a}^{-1} = \\mathbf{a}^*$.',
      ],
      solution: `$\\mathbf{d} = \\mathbf{b}\\,\\mathbf{a}^{-1} = ${quat(d)}$ ; $\\mathbf{a}^{-1}\\mathbf{b} = ${quat(left)}$ est une autre rotation, car le produit ne commute pas.`,
      mistakes: [{ value: left, reason: 'ordre', message: 'C’est a⁻¹·b : pour d·a = b, il faut d = b·a⁻¹.' }],
      compare: eulerView(core),
      checks: { ...quatChecks(core, d), mistakes: [{ text: txtQuat(left), reason: 'ordre' }] },
    };
  },
};

/** @type {Generator} */
export const angleEntreOrientations = {
  id: 'angle-entre-orientations',
  topic: 'quaternion-produit-scalaire',
  chapter: 2,
  title: 'Produit scalaire et angle entre deux orientations',
  kind: 'angle',
  make(seed, core) {
    const g = rng(seed);
    const q0 = euler(core, [g.pick([0, 30, -30, 60]), 0, 0]);
    let q1 = euler(core, [g.pick([90, 120, 150, -90, -120]), g.pick([30, -30, 45, 60]), 0]);
    // half the seeds give q1 with a negative dot product (the same orientation as −q1)
    if (core.quatDot(q0, q1) > 0 === g.next() < 0.5) q1 = core.quatNegate(q1);
    const dot = core.quatDot(q0, q1);
    const angle = core.quatAngle(q0, q1);
    const mistakes = [
      {
        value: angle / 2,
        reason: 'demi-angle',
        message: 'C’est θ/2 = arccos |q₀·q₁|, la moitié de la rotation : la rotation vaut le double.',
      },
    ];
    // without |…|: 2·arccos of a negative dot product, the long way round (2π − angle)
    if (dot < 0)
      mistakes.push({
        value: 2 * Math.PI - angle,
        reason: 'signe',
        message: 'Le produit scalaire est négatif : prenez sa valeur absolue (−q₁ est la même orientation).',
      });
    return {
      statement: `Deux orientations ont pour quaternions $\\mathbf{q}_0 = ${quat(q0)}$ et $\\mathbf{q}_1 = ${quat(q1)}$. De quel angle faut-il tourner pour passer de l’une à l’autre (en degrés) ?`,
      expected: angle,
      options: { modulo: false, unit: 'deg', tolRad: core.radians(0.5) },
      format: 'un angle en degrés',
      answer: txtDeg(core.degrees(angle)),
      hints: [
        '$\\cos(\\theta/2) = |\\mathbf{q}_0\\cdot\\mathbf{q}_1|$ donne $\\theta/2$, la moitié de la rotation entre les orientations (la valeur absolue choisit le plus court chemin).',
        'La rotation vaut le double : $\\theta = 2\\arccos|\\mathbf{q}_0\\cdot\\mathbf{q}_1|$.',
      ],
      solution: `$\\mathbf{q}_0\\cdot\\mathbf{q}_1 = ${num(dot)}$, donc $\\theta/2 = \\arccos ${num(Math.abs(dot))} = ${deg(core.degrees(angle / 2))}$ et la rotation vaut $\\theta = ${deg(core.degrees(angle))}$.`,
      mistakes,
      checks: {
        accepted: [`${txt(angle)} rad`],
        rejected: [txtDeg(core.degrees(angle) + 3)],
        mistakes: mistakes.map((m) => ({ text: txtDeg(core.degrees(m.value)), reason: m.reason })),
      },
    };
  },
};

/** @type {Generator} */
export const puissanceQuaternion = {
  id: 'puissance-d-un-quaternion',
  topic: 'quaternion-log-exp-puissance',
  chapter: 2,
  title: 'La puissance d’un quaternion',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const axis = g.pick(AXES);
    const t0 = g.pick([60, 90, 120, 150, -90]);
    const tt = g.pick([
      { t: 0.5, tex: '\\tfrac{1}{2}' },
      { t: 1 / 3, tex: '\\tfrac{1}{3}' },
      { t: 0.25, tex: '\\tfrac{1}{4}' },
      { t: 1.5, tex: '\\tfrac{3}{2}' },
    ]);
    const positive = core.quatFromAxisAngle(axis.n, core.radians(t0));
    // a third of the seeds write the orientation as −q: qᵗ depends on the sign of q
    const negative = g.next() < 1 / 3;
    const q = negative ? core.quatNegate(positive) : positive;
    const qt = core.quatPow(q, tt.t);
    const full = core.quatFromAxisAngle(axis.n, core.radians(2 * tt.t * t0));
    const mistakes = [
      { value: full, reason: 'demi-angle', message: 'Le demi-angle est compté deux fois : qᵗ tourne de t·θ, pas de 2t·θ.' },
    ];
    if (negative)
      mistakes.push({
        value: core.quatPow(positive, tt.t),
        reason: 'signe',
        message: 'C’est la puissance de −q : qᵗ dépend du signe de q (ici w < 0).',
      });
    const [, , , alpha2] = core.quatToAxisAngle(q);
    return {
      statement: `Calculez $\\mathbf{q}^t$ pour $\\mathbf{q} = ${quat(q)}$ et $t = ${tt.tex}$.`,
      expected: qt,
      options: { form: 'quaternion', tolRad: core.radians(1) },
      format: '[w ; x ; y ; z]',
      answer: txtQuat(qt),
      hints: [
        '$\\mathbf{q} = [\\cos\\alpha\\ ;\\ \\sin\\alpha\\,\\hat{\\mathbf{n}}]$ et $\\mathbf{q}^t = [\\cos(t\\alpha)\\ ;\\ \\sin(t\\alpha)\\,\\hat{\\mathbf{n}}]$.',
        'Lisez $\\alpha$ sur $w = \\cos\\alpha$ : si $w < 0$, $\\alpha > 90^\\circ$.',
      ],
      solution: `$\\mathbf{q}$ est la rotation de $${deg(core.degrees(alpha2))}$ (donc $\\alpha$ en est la moitié) autour de son axe ; $\\mathbf{q}^t = \\exp(t\\log\\mathbf{q}) = ${quat(qt)}$.`,
      mistakes,
      compare: eulerView(core),
      checks: { ...quatChecks(core, qt), mistakes: mistakes.map((m) => ({ text: txtQuat(m.value), reason: m.reason })) },
    };
  },
};

/** @type {Generator} */
export const slerpEnT = {
  id: 'slerp-en-t',
  topic: 'slerp',
  chapter: 2,
  title: 'Slerp en t',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const q0 = euler(core, [g.pick([0, 30, -30]), g.pick([0, 20, -20]), 0]);
    const target = euler(core, [g.pick([120, 150, -120, -150, 90]), g.pick([30, -30, 45]), g.pick([0, 30, 60])]);
    // the second end written with a negative dot product half the time: the short way needs −q₁
    const q1 = core.quatDot(q0, target) < 0 === g.next() < 0.5 ? target : core.quatNegate(target);
    const tt = g.pick([
      { t: 0.25, tex: '0{,}25' },
      { t: 0.5, tex: '0{,}5' },
      { t: 0.75, tex: '0{,}75' },
    ]);
    const q = core.slerp(q0, q1, tt.t);
    const dot = core.quatDot(q0, q1);
    const long = core.slerpLong(q0, q1, tt.t);
    const mistakes =
      dot < 0
        ? [{ value: long, reason: 'chemin-long', message: 'C’est le chemin le plus long : q₀ · q₁ < 0, il faut interpoler vers −q₁.' }]
        : [];
    const omega = core.quatAngle(q0, q1) / 2;
    return {
      statement: `Calculez $\\operatorname{slerp}(\\mathbf{q}_0, \\mathbf{q}_1, t)$ par le chemin le plus court, pour $\\mathbf{q}_0 = ${quat(q0)}$, $\\mathbf{q}_1 = ${quat(q1)}$ et $t = ${tt.tex}$.`,
      expected: q,
      options: { form: 'quaternion', tolRad: core.radians(1) },
      format: '[w ; x ; y ; z]',
      answer: txtQuat(q),
      hints: [
        'Regardez d’abord le signe de $\\mathbf{q}_0\\cdot\\mathbf{q}_1$ : s’il est négatif, remplacez $\\mathbf{q}_1$ par $-\\mathbf{q}_1$.',
        '$\\operatorname{slerp} = \\frac{\\sin((1-t)\\omega)}{\\sin\\omega}\\mathbf{q}_0 + \\frac{\\sin(t\\omega)}{\\sin\\omega}\\mathbf{q}_1$, avec $\\cos\\omega = \\mathbf{q}_0\\cdot\\mathbf{q}_1$.',
      ],
      solution: `$\\mathbf{q}_0\\cdot\\mathbf{q}_1 = ${num(dot)}$${dot < 0 ? ' est négatif : on interpole vers $-\\mathbf{q}_1$' : ''} ; $\\omega = ${deg(core.degrees(omega))}$, et $\\operatorname{slerp}(\\mathbf{q}_0, \\mathbf{q}_1, ${tt.tex}) = ${quat(q)}$.`,
      mistakes,
      compare: eulerView(core),
      checks: { ...quatChecks(core, q), mistakes: mistakes.map((m) => ({ text: txtQuat(m.value), reason: m.reason })) },
    };
  },
};

/** @type {Generator} */
export const nlerpVitesse = {
  id: 'nlerp-ou-slerp',
  topic: 'nlerp',
  chapter: 2,
  title: 'Nlerp contre slerp : la vitesse',
  kind: 'angle',
  make(seed, core) {
    const g = rng(seed);
    const axis = g.pick(AXES);
    const total = g.pick([120, 140, 160]);
    const tt = g.pick([
      { t: 0.25, tex: '0{,}25' },
      { t: 0.75, tex: '0{,}75' },
    ]);
    const q0 = core.quatFromAxisAngle([1, 0, 0], 0);
    const q1 = core.quatFromAxisAngle(axis.n, core.radians(total));
    const n = core.nlerp(q0, q1, tt.t);
    const angle = core.quatAngle(q0, n);
    const uniform = core.quatAngle(q0, core.slerp(q0, q1, tt.t));
    return {
      statement: `Entre $\\mathbf{q}_0 = ${quat(q0)}$ (l’identité) et $\\mathbf{q}_1 = ${quat(q1)}$, une rotation de $${deg(total, 0)}$, de quel angle (en degrés) a tourné l’objet orienté par $\\operatorname{nlerp}(\\mathbf{q}_0, \\mathbf{q}_1, ${tt.tex})$ ?`,
      expected: angle,
      options: { modulo: false, unit: 'deg', tolRad: core.radians(0.5) },
      format: 'un angle en degrés',
      answer: txtDeg(core.degrees(angle)),
      hints: [
        'nlerp normalise la moyenne pondérée $(1-t)\\mathbf{q}_0 + t\\,\\mathbf{q}_1$ : la corde, pas l’arc.',
        'L’angle de rotation est $2\\arccos w$ pour le quaternion unitaire obtenu.',
      ],
      solution: `$\\operatorname{nlerp}(\\mathbf{q}_0, \\mathbf{q}_1, ${tt.tex}) = ${quat(n)}$, soit une rotation de $${deg(core.degrees(angle))}$, et non $${deg(core.degrees(uniform))}$ comme slerp : nlerp ne tourne pas à vitesse constante.`,
      mistakes: [
        {
          value: uniform,
          reason: 'vitesse-constante',
          message: 'C’est la réponse de slerp : nlerp suit la corde, sa vitesse n’est pas constante.',
        },
      ],
      checks: {
        accepted: [`${txt(angle)} rad`],
        rejected: [txtDeg(core.degrees(angle) + 2)],
        mistakes: [{ text: txtDeg(core.degrees(uniform)), reason: 'vitesse-constante' }],
      },
    };
  },
};

const TASKS = [
  {
    task: 'interpoler en douceur, à vitesse constante, entre deux orientations d’une caméra',
    answer: 'quaternion',
    why: 'slerp donne le plus court chemin à vitesse constante, sans blocage de cardan.',
  },
  {
    task: 'faire tourner dix mille sommets d’un maillage par la même rotation',
    answer: 'matrice',
    why: 'une matrice applique la rotation à chaque sommet en neuf multiplications, sans conversion.',
  },
  {
    task: 'laisser un animateur taper une orientation à la main dans un éditeur',
    answer: 'euler',
    why: 'trois angles nommés (cap, tangage, roulis) se lisent et se tapent directement.',
  },
  {
    task: 'stocker une orientation avec le moins de nombres possible',
    answer: 'euler',
    why: 'trois nombres suffisent, contre quatre pour un quaternion et neuf pour une matrice.',
  },
  {
    task: 'composer mille petites rotations successives sans que la dérive numérique ne s’installe',
    answer: 'quaternion',
    why: 'renormaliser un quaternion est une simple division par sa norme ; une matrice demande une réorthonormalisation.',
  },
  {
    task: 'savoir directement où pointent les axes de l’objet dans le monde',
    answer: 'matrice',
    why: 'les lignes de M sont les axes de l’objet exprimés dans le monde.',
  },
];
const NAMES = /** @type {Record<string, string>} */ ({
  euler: 'les angles d’Euler',
  matrice: 'une matrice de rotation',
  quaternion: 'un quaternion',
});

/** @type {Generator} */
export const quelleRepresentation = {
  id: 'quelle-representation',
  topic: 'comparaison',
  chapter: 2,
  title: 'Quelle représentation pour quelle tâche ?',
  kind: 'choice',
  make(seed) {
    const g = rng(seed);
    const t = g.pick(TASKS);
    const values = g.shuffle(['euler', 'matrice', 'quaternion']);
    return {
      statement: `Quelle représentation d’une orientation choisir pour ${t.task} ?`,
      expected: t.answer,
      options: {},
      choices: values.map((v) => ({ value: v, label: NAMES[v] })),
      format: 'un choix parmi trois',
      answer: NAMES[t.answer],
      hints: ['Pensez au coût de chaque opération et au nombre de valeurs à manipuler.'],
      solution: `${NAMES[t.answer][0].toUpperCase()}${NAMES[t.answer].slice(1)} : ${t.why}`,
      mistakes: [],
      checks: { accepted: [t.answer], rejected: values.filter((v) => v !== t.answer), mistakes: [] },
    };
  },
};

/** @type {Generator} */
export const eulerEnQuaternion = {
  id: 'euler-en-quaternion',
  topic: 'euler-vers-quaternion',
  chapter: 2,
  title: 'Des angles d’Euler au quaternion',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const e = niceEuler(g);
    const q = euler(core, e);
    const [h, p, b] = [euler(core, [e[0], 0, 0]), euler(core, [0, e[1], 0]), euler(core, [0, 0, e[2]])];
    const wrong = reversed(core, e);
    return {
      statement: `Donnez le quaternion $\\mathbf{q} = \\mathbf{h}\\,\\mathbf{p}\\,\\mathbf{b}$ de l’orientation $(h\\ ;\\ p\\ ;\\ b) = ${eulerTex(e, 0)}$.`,
      expected: q,
      options: { form: 'quaternion', tolRad: core.radians(1) },
      format: '[w ; x ; y ; z]',
      answer: txtQuat(q),
      hints: [
        '$\\mathbf{h} = [\\cos(h/2)\\ ;\\ (0\\ ;\\ \\sin(h/2)\\ ;\\ 0)]$, de même $\\mathbf{p}$ autour de $x$ et $\\mathbf{b}$ autour de $z$.',
        'L’ordre du produit est $\\mathbf{h}\\,\\mathbf{p}\\,\\mathbf{b}$.',
      ],
      solution: `$\\mathbf{h} = ${quat(h)}$, $\\mathbf{p} = ${quat(p)}$, $\\mathbf{b} = ${quat(b)}$, et $\\mathbf{h}\\,\\mathbf{p}\\,\\mathbf{b} = ${quat(q)}$.`,
      mistakes: [{ value: wrong, reason: 'ordre', message: 'C’est b·p·h : le quaternion du cours est q = h·p·b.' }],
      compare: eulerView(core),
      checks: { ...quatChecks(core, q), mistakes: [{ text: txtQuat(wrong), reason: 'ordre' }] },
    };
  },
};

/** @type {Generator} */
export const quaternionEnEuler = {
  id: 'quaternion-en-euler',
  topic: 'quaternion-vers-euler',
  chapter: 2,
  title: 'Du quaternion aux angles d’Euler',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const q = euler(core, niceEuler(g));
    const canon = eulerOf(core, q);
    const conj = core.quatConjugate(q);
    return {
      statement: `Donnez les angles d’Euler canoniques $(h\\ ;\\ p\\ ;\\ b)$, en degrés, de l’orientation $\\mathbf{q} = ${quat(q)}$.`,
      expected: q,
      options: { form: 'euler', tolRad: core.radians(1), canonical: true },
      format: '(h ; p ; b) en degrés',
      answer: eulerTxt(canon),
      hints: [
        '$\\sin p = -2(yz - wx)$.',
        'Puis $h = \\operatorname{atan2}(xz + wy,\\ 1/2 - x^2 - y^2)$ et $b = \\operatorname{atan2}(xy + wz,\\ 1/2 - x^2 - z^2)$.',
      ],
      solution: `$p = ${deg(canon[1])}$, $h = ${deg(canon[0])}$, $b = ${deg(canon[2])}$ : $${eulerTex(canon)}$.`,
      mistakes: [{ value: conj, reason: 'conjugue', message: 'Ce sont les angles de q* (monde vers objet).' }],
      compare: eulerView(core),
      checks: {
        accepted: [eulerTxt(canon, 1)],
        rejected: [eulerTxt([canon[0], canon[1] + 10, canon[2]])],
        mistakes: [{ text: eulerTxt(eulerOf(core, conj)), reason: 'conjugue' }],
      },
    };
  },
};

/** @type {Generator} */
export const quaternionEnMatrice = {
  id: 'quaternion-en-matrice',
  topic: 'quaternion-vers-matrice',
  chapter: 2,
  title: 'Du quaternion à la matrice',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const q = euler(core, niceEuler(g));
    const M = core.quaternionToMatrix(q);
    const T = core.matrixTranspose(M);
    return {
      statement: `Donnez la matrice $M$ (objet vers monde, vecteurs-lignes) de l’orientation $\\mathbf{q} = ${quat(q)}$.`,
      expected: q,
      options: { form: 'matrix', tolRad: core.radians(1) },
      format: MATRIX_FORMAT,
      answer: txtMat(M),
      hints: [
        '$m_{11} = 1 - 2y^2 - 2z^2$, $m_{12} = 2xy + 2wz$, $m_{13} = 2xz - 2wy$.',
        'La transposée échange le signe de tous les termes en $w$.',
      ],
      solution: `$M = ${mat(M)}$.`,
      mistakes: [
        { value: core.matrixToQuaternion(T), reason: 'transposee', message: 'C’est la transposée : la matrice monde vers objet.' },
      ],
      compare: eulerView(core),
      checks: {
        accepted: [txtMat(M, 3)],
        rejected: [txtMat(core.quaternionToMatrix(euler(core, [10, 0, 0])))],
        mistakes: [{ text: txtMat(T), reason: 'transposee' }],
      },
    };
  },
};

/** @type {Generator} */
export const matriceEnQuaternion = {
  id: 'matrice-en-quaternion',
  topic: 'matrice-vers-quaternion',
  chapter: 2,
  title: 'De la matrice au quaternion',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const e = niceEuler(g);
    const M = core.eulerToMatrix(.../** @type {[number, number, number]} */ (e.map((x) => core.radians(x))));
    const q = core.matrixToQuaternion(M);
    const conj = core.quatConjugate(q);
    return {
      statement: `Donnez un quaternion unitaire de l’orientation de matrice $M = ${mat(M)}$ (objet vers monde, vecteurs-lignes).`,
      expected: q,
      options: { form: 'quaternion', tolRad: core.radians(1) },
      format: '[w ; x ; y ; z]',
      answer: txtQuat(q),
      hints: [
        '$4w^2 = 1 + m_{11} + m_{22} + m_{33}$ : commencez par la plus grande composante.',
        'Puis $x = (m_{23} - m_{32})/(4w)$, $y = (m_{31} - m_{13})/(4w)$, $z = (m_{12} - m_{21})/(4w)$.',
      ],
      solution: `La méthode de la plus grande composante donne $\\mathbf{q} = ${quat(q)}$ (ou $-\\mathbf{q}$).`,
      mistakes: [
        { value: conj, reason: 'conjugue', message: 'C’est le conjugué : les différences m₂₃ − m₃₂… sont prises dans le mauvais sens.' },
      ],
      compare: eulerView(core),
      checks: { ...quatChecks(core, q), mistakes: [{ text: txtQuat(conj), reason: 'conjugue' }] },
    };
  },
};

// derive-matrices: repairing a drifted matrix by Gram-Schmidt (helper B)
/** @type {Generator} */
export const gramSchmidt = {
  id: 'reorthonormaliser-gram-schmidt',
  topic: 'derive-matrices',
  chapter: 2,
  title: 'Réorthonormaliser une matrice qui a dérivé',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const e = niceEuler(g);
    const R = core.eulerToMatrix(.../** @type {[number, number, number]} */ (e.map((x) => core.radians(x))));
    // the drift, exaggerated so that it shows: two entries of the first two rows pushed by ±0,1,
    // then every entry kept to 2 decimals (the matrix the statement shows is exactly this one)
    const cells = g.shuffle([0, 1, 2, 3, 4, 5]).slice(0, 2);
    const D = Float64Array.from(R, (v, i) => Math.round((v + (cells.includes(i) ? g.sign() * 0.1 : 0)) * 100) / 100);
    const G = core.orthonormalize(D);
    const q = core.matrixToQuaternion(G);
    const T = core.matrixTranspose(G);
    const r1 = Float64Array.from(D.subarray(0, 3));
    return {
      statement: `Après des milliers de produits, une matrice de rotation (objet vers monde, vecteurs-lignes) a dérivé jusqu’à $D = ${mat(D, 2)}$ (dérive exagérée pour le calcul). Réorthonormalisez cette matrice par Gram-Schmidt dans l’ordre du cours : la première ligne garde sa direction, la deuxième est rendue orthogonale à la première, la troisième est le produit vectoriel des deux premières.`,
      expected: q,
      options: { form: 'matrix', tolRad: core.radians(1), tol: 2e-3 },
      format: MATRIX_FORMAT,
      answer: txtMat(G),
      hints: [
        "$\\mathbf{r}_1' = \\mathbf{r}_1 / \\lVert\\mathbf{r}_1\\rVert$, puis $\\mathbf{u} = \\mathbf{r}_2 - (\\mathbf{r}_2\\cdot\\mathbf{r}_1')\\,\\mathbf{r}_1'$ et $\\mathbf{r}_2' = \\mathbf{u}/\\lVert\\mathbf{u}\\rVert$.",
        `Enfin $\\mathbf{r}_3' = \\mathbf{r}_1' \\times \\mathbf{r}_2'$ ; ici $\\mathbf{r}_1' = ${tuple(Array.from(G.subarray(0, 3)))}$, car $\\lVert\\mathbf{r}_1\\rVert = ${num(core.quatNorm(new Float64Array([0, ...r1])))}$.`,
      ],
      solution: `Gram-Schmidt donne $${mat(G)}$, une rotation : ses lignes sont unitaires et orthogonales, et son déterminant vaut $${num(core.matrixDeterminant(G))}$. L’ancienne troisième ligne n’a servi à rien : elle est remplacée par $\\mathbf{r}_1' \\times \\mathbf{r}_2'$.`,
      mistakes: [
        {
          value: core.matrixToQuaternion(T),
          reason: 'transposee',
          message: 'C’est la transposée : Gram-Schmidt s’applique aux lignes, les axes de l’objet.',
        },
      ],
      compare: eulerView(core),
      checks: {
        accepted: [txtMat(G, 3)],
        rejected: [txtMat(G.map((v, i) => v + (i === 4 ? 0.05 : 0)))],
        mistakes: [{ text: txtMat(T), reason: 'transposee' }],
      },
    };
  },
};

// ——— blocage-cardan: the bank that a pitch of ±90° turns into a heading ———

/** @type {Generator} */
export const roulisAuBlocage = {
  id: 'roulis-au-blocage',
  topic: 'blocage-cardan',
  chapter: 2,
  title: 'Au blocage de cardan, le roulis qui remplace le cap',
  kind: 'angle',
  make(seed, core) {
    const g = rng(seed);
    const p = 90 * g.sign();
    // never 0° nor 180°, where b and −b are the same angle (the deck's sign would pass)
    const h = g.pick([20, 30, 40, 45, 60, 75, 120, 135, -30, -45, -60, -120, -150]);
    const r = core.radians;
    const P = core.eulerToMatrix(0, r(p), 0);
    // B(b) · P = P · H(h), so B(b) = P · H(h) · Pᵀ, a rotation about z: its bank is b
    const B = core.matrixMultiply(core.matrixMultiply(P, core.eulerToMatrix(r(h), 0, 0)), core.matrixTranspose(P));
    const b = core.matrixToEuler(B)[2];
    const deckSign = -b;
    return {
      statement: `Un avion part de l’orientation de référence et fait un cap $h = ${deg(h, 0)}$, puis un tangage $p = ${deg(p, 0)}$ (angles du cours : repère main gauche, $M = B \\cdot P \\cdot H$). Un second avion fait d’abord le même tangage $p = ${deg(p, 0)}$, sans cap, puis un roulis $b$. Quel roulis $b$, en degrés, lui donne la même orientation que le premier ?`,
      expected: b,
      options: { modulo: true, unit: 'deg', tolRad: r(0.5) },
      format: 'un angle, par exemple −30° (un nombre seul est lu en degrés)',
      answer: txtDeg(core.degrees(b)),
      hints: [
        `À $p = ${deg(p, 0)}$, le nez est vertical : le roulis tourne autour du même axe que le cap.`,
        `Avec $p = 90^\\circ$, seule la différence $h - b$ compte ; avec $p = -90^\\circ$, la somme $h + b$.`,
      ],
      solution: `Il faut $B(b)\\,P = P\\,H(${deg(h, 0)})$, soit $B(b) = P\\,H\\,P^{\\mathsf{T}} = ${mat(B)}$, une rotation autour de $z$ : $b = ${deg(core.degrees(b))}$. ${p > 0 ? 'Avec $p = 90^\\circ$, $h - b$ est conservé' : 'Avec $p = -90^\\circ$, $h + b$ est conservé'} : $(${deg(h, 0)}\\ ;\\ ${deg(p, 0)}\\ ;\\ 0^\\circ)$ et $(0^\\circ\\ ;\\ ${deg(p, 0)}\\ ;\\ ${deg(core.degrees(b))})$ donnent la même matrice.`,
      mistakes: [
        {
          value: deckSign,
          reason: 'signe-blocage',
          message: `C’est le signe du diaporama : avec les signes du cours, un tangage de ${p > 0 ? '+90°' : '−90°'} conserve ${p > 0 ? 'h − b' : 'h + b'}.`,
        },
      ],
      checks: {
        accepted: [`${txt(b)} rad`, txtDeg(core.degrees(b) + 360)],
        rejected: [txtDeg(core.degrees(b) + 10)],
        mistakes: [{ text: txtDeg(core.degrees(deckSign)), reason: 'signe-blocage' }],
      },
    };
  },
};

// Topic lerp (lesson interpolation-euler): a point of the segment, or a frame of an animation.
const LERP_BETAS = [
  { beta: 0.25, tex: '0{,}25' },
  { beta: 0.4, tex: '0{,}4' },
  { beta: 0.6, tex: '0{,}6' },
  { beta: 0.75, tex: '0{,}75' },
];

/** @type {Generator} */
export const pointLerp = {
  id: 'point-lerp',
  topic: 'lerp',
  chapter: 2,
  title: 'Un point du segment, une image de l’animation',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    // every coordinate of b at least 3 away from a's: each mistake lands clearly elsewhere
    const a = [g.int(-4, -1), g.int(-3, 0), g.int(-4, -1)];
    const b = [g.int(2, 5), g.int(3, 6), g.int(2, 5)];
    const frames = g.next() < 0.5;
    const fps = g.pick([10, 15]);
    const count = 2 * fps;
    const k = g.int(Math.ceil(count / 2), count - 2);
    const pick = g.pick(LERP_BETAS);
    const beta = frames ? k / count : pick.beta;
    const l = Array.from(core.lerpPoint(a, b, beta));
    const swapped = Array.from(core.lerpPoint(a, b, 1 - beta));
    const fencepost = Array.from(core.lerpPoint(a, b, k / (count - 1)));
    const ask = frames
      ? `Un objet va de $\\mathbf{a} = ${tuple(a)}$ à $\\mathbf{b} = ${tuple(b)}$ en ligne droite, à vitesse constante, en une animation de 2\u00a0s à ${fps} images par seconde ; l’image n°\u00a00 montre $\\mathbf{a}$, la dernière montre $\\mathbf{b}$. Donnez la position $(x\\ ;\\ y\\ ;\\ z)$ de l’objet sur l’image n°\u00a0${k}.`
      : `Donnez $\\operatorname{lerp}(\\mathbf{a}, \\mathbf{b}, \\beta) = (1 - \\beta)\\,\\mathbf{a} + \\beta\\,\\mathbf{b}$ pour $\\mathbf{a} = ${tuple(a)}$, $\\mathbf{b} = ${tuple(b)}$ et $\\beta = ${pick.tex}$, sous la forme $(x\\ ;\\ y\\ ;\\ z)$.`;
    const mistakes = [
      {
        value: swapped,
        reason: 'poids-inverses',
        message: 'Les poids sont échangés : (1 − β) multiplie a, le point de départ, et β multiplie b.',
      },
    ];
    if (frames)
      mistakes.push({
        value: fencepost,
        reason: 'intervalles',
        message: `Il y a ${count} intervalles entre l’image n°\u00a00 et l’image n°\u00a0${count}, pas ${count - 1} : β = ${k}/${count}.`,
      });
    return {
      statement: ask,
      expected: l,
      options: { tol: 0.01 },
      format: '(x ; y ; z), par exemple (1,25 ; −0,5 ; 2)',
      answer: txtTuple(l),
      hints: [
        frames
          ? `2\u00a0s à ${fps} images par seconde font ${count} intervalles : l’image n° $k$ est à la fraction $\\beta = k/${count}$ du segment.`
          : 'À $\\beta = 0$ on est en $\\mathbf{a}$, à $\\beta = 1$ en $\\mathbf{b}$ : le poids de $\\mathbf{a}$ est $1 - \\beta$.',
        'Coordonnée par coordonnée : $x = (1 - \\beta)\\,a_x + \\beta\\,b_x$, de même pour $y$ et $z$.',
      ],
      solution: `$\\beta = ${num(beta)}$, donc $\\operatorname{lerp}(\\mathbf{a}, \\mathbf{b}, \\beta) = ${num(1 - beta)}\\,\\mathbf{a} + ${num(beta)}\\,\\mathbf{b} = ${tuple(l)}$.`,
      mistakes,
      checks: {
        accepted: [txtTuple(l, 3)],
        rejected: [txtTuple([l[0] + 0.1, l[1], l[2]]), txtTuple(a)],
        mistakes: mistakes.map((m) => ({ text: txtTuple(m.value), reason: m.reason })),
      },
    };
  },
};

// Topic interpolation-euler: one angle lerped the short way, after wrapPi.
const WRAP_STARTS = [-170, -150, -135, 160, 170, 720, 540, 390, -400];
const WRAP_ENDS = [170, 150, 135, -160, -170, 45, 30, -20, 10];

/** @type {Generator} */
export const capWrapPi = {
  id: 'cap-apres-wrappi',
  topic: 'interpolation-euler',
  chapter: 2,
  title: 'Interpoler un cap par le plus court chemin',
  kind: 'angle',
  make(seed, core) {
    const g = rng(seed);
    let h0 = 0,
      h1 = 0,
      delta = 0;
    // a naive difference that is not already the short one (wrapPi changes it)
    do {
      h0 = g.pick(WRAP_STARTS);
      h1 = g.pick(WRAP_ENDS);
      delta = h1 - h0;
    } while (Math.abs(core.degrees(core.wrapPi(core.radians(delta))) - delta) < 1);
    const turns = Math.round((delta - core.degrees(core.wrapPi(core.radians(delta)))) / 360);
    // an even number of extra turns at t = 1/2 would land the naive answer on the right angle
    const ts = Math.abs(turns) % 2 === 1 ? [0.25, 0.5, 0.75] : [0.25, 0.75];
    const t = g.pick(ts);
    const tTex = num(t);
    const [r0, r1] = [core.radians(h0), core.radians(h1)];
    const expected = core.lerpAngle(r0, r1, t, true);
    const naive = core.lerpAngle(r0, r1, t, false);
    const wrapped = core.degrees(core.wrapPi(core.radians(delta)));
    return {
      statement: `Le cap d’un objet doit passer de $h_0 = ${deg(h0, 0)}$ à $h_1 = ${deg(h1, 0)}$ (le tangage et le roulis restent nuls). En interpolant le cap par le plus court chemin, $h_t = h_0 + t\\,\\operatorname{wrapPi}(h_1 - h_0)$, quel cap (en degrés) l’objet a-t-il à $t = ${tTex}$ ? Tout angle équivalent à 360° près est accepté.`,
      expected,
      options: { modulo: true, unit: 'deg', tolRad: core.radians(0.5) },
      format: 'un angle en degrés',
      answer: txtDeg(core.degrees(expected)),
      hints: [
        `$h_1 - h_0 = ${deg(delta, 0)}$ : ramenez cette différence dans $]-180° ;\\ 180°]$ avant de la multiplier par $t$.`,
        `$\\operatorname{wrapPi}(${deg(delta, 0)}) = ${deg(wrapped, 0)}$.`,
      ],
      solution: `$\\operatorname{wrapPi}(h_1 - h_0) = \\operatorname{wrapPi}(${deg(delta, 0)}) = ${deg(wrapped, 0)}$, donc $h_t = ${deg(h0, 0)} + ${tTex} \\times (${deg(wrapped, 0)}) = ${deg(core.degrees(expected))}$. Sans wrapPi, on trouverait $${deg(core.degrees(naive))}$ : l’objet tournerait de $${deg(Math.abs(delta), 0)}$ au lieu de $${deg(Math.abs(wrapped), 0)}$.`,
      mistakes: [
        {
          value: naive,
          reason: 'sans-wrappi',
          message: 'C’est l’interpolation naïve : la différence h₁ − h₀ n’a pas été ramenée dans ]−180° ; 180°] par wrapPi.',
        },
      ],
      checks: {
        accepted: [txtDeg(core.degrees(expected) + 360), `${txt(expected)} rad`],
        rejected: [txtDeg(core.degrees(expected) + 10)],
        mistakes: [{ text: txtDeg(core.degrees(naive)), reason: 'sans-wrappi' }],
      },
    };
  },
};

// euler-avantages (lesson limites-euler): any triple is an orientation, the formulas hold as they are.
/** @type {Generator} */
export const tripletQuelconque = {
  id: 'triplet-quelconque',
  topic: 'euler-avantages',
  chapter: 2,
  title: 'Trois angles quelconques : où pointe le nez ?',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    // angles beyond the usual ranges, none with a pitch at a pole or a multiple of 180°
    const e = [
      g.pick([370, 400, 420, 450, 510, 600, -300, -390, -420]),
      g.pick([100, 120, 135, 150, 200, 240, -110, -120, -135, -200]),
      g.pick([30, -45, 400, 500, -270]),
    ];
    const noseOf = (/** @type {number[]} */ t) => {
      const M = core.eulerToMatrix(.../** @type {[number, number, number]} */ (t.map((x) => core.radians(x))));
      return [M[6], M[7], M[8]];
    };
    const nose = noseOf(e);
    const bounded = noseOf([e[0], Math.sign(e[1]) * Math.min(90, Math.abs(e[1])), e[2]]);
    const flipped = noseOf([e[0], -e[1], e[2]]);
    return {
      statement: `Un éditeur de niveau accepte n’importe quels angles. Un animateur tape l’orientation $(h\\ ;\\ p\\ ;\\ b) = ${eulerTex(e, 0)}$ (convention du cours : repère main gauche, $y$ vers le haut, $z$ vers l’avant, $M = B \\cdot P \\cdot H$). Est-ce une orientation ? Si oui, donnez la direction du nez de l’objet, son axe $+z$, dans le repère du monde.`,
      expected: nose,
      options: { tol: 0.01 },
      format: '(x ; y ; z)',
      answer: txtTuple(nose),
      hints: [
        'Tout triplet de réels est une orientation : les formules valent telles quelles, sans rien ramener dans un intervalle.',
        'Le nez est la troisième ligne de $M$ : $(\\sin h \\cos p\\ ;\\ -\\sin p\\ ;\\ \\cos h \\cos p)$ ; le roulis ne le déplace pas.',
      ],
      solution: `Oui, c’est une orientation, comme tout triplet. Le nez est la troisième ligne de $M$, $(\\sin h \\cos p\\ ;\\ -\\sin p\\ ;\\ \\cos h \\cos p) = ${tuple(nose)}$, calculée avec les angles tels quels.`,
      mistakes: [
        {
          value: bounded,
          reason: 'tangage-borne',
          message:
            'Vous avez borné le tangage à ±90° : un tangage au-delà de la verticale est valide, il fait passer le nez de l’autre côté.',
        },
        {
          value: flipped,
          reason: 'signe-tangage',
          message: 'Le signe du tangage est inversé : dans le cours, un tangage positif abaisse le nez, d’où le −sin p.',
        },
      ],
      checks: {
        accepted: [txtTuple(nose, 3)],
        rejected: [txtTuple([nose[0] + 0.1, nose[1], nose[2]])],
        mistakes: [
          { text: txtTuple(bounded), reason: 'tangage-borne' },
          { text: txtTuple(flipped), reason: 'signe-tangage' },
        ],
      },
    };
  },
};

// alias-euler (lesson limites-euler): which triple is an alias of a given one, decided by the core.
/** The candidate triples of alias-euler-choix: the half-turn alias and three look-alikes. */
const ALIAS_CANDIDATES = [
  { value: 'demi-tour', of: (/** @type {number[]} */ [h, p, b]) => [h + 180, 180 - p, b + 180] },
  { value: 'tangage-oppose', of: (/** @type {number[]} */ [h, p, b]) => [h + 180, -p, b + 180] },
  { value: 'roulis-oublie', of: (/** @type {number[]} */ [h, p, b]) => [h + 180, 180 - p, b] },
  { value: 'tangage-seul', of: (/** @type {number[]} */ [h, p, b]) => [h, 180 - p, b] },
];

/** @type {Generator} */
export const aliasEulerChoix = {
  id: 'alias-euler-choix',
  topic: 'alias-euler',
  chapter: 2,
  title: 'Reconnaître un alias d’un triplet d’angles d’Euler',
  kind: 'choice',
  make(seed, core) {
    const g = rng(seed);
    const e = [g.pick([30, 45, 60, 120, -30, -60, -120]), g.pick([20, 30, 45, 60, -30, -45]), g.pick([30, 60, 90, -30, -60])];
    const q = euler(core, e);
    // one more turn on one angle of the right answer, sometimes: it stays an alias
    const turn = g.pick([0, 0, 1, 2]);
    const candidates = ALIAS_CANDIDATES.map((c) => {
      const t = c.of(e);
      if (turn > 0) t[turn] -= 360;
      return { value: c.value, triple: t, same: core.quatAngle(q, euler(core, t)) < 1e-9 };
    });
    const right = candidates.filter((c) => c.same);
    if (right.length !== 1 || right[0].value !== 'demi-tour') throw new Error('alias-euler-choix : un seul candidat doit être un alias');
    const label = (/** @type {number[]} */ t) => `(${t.map((x) => txtDeg(x, 0)).join('\u00a0; ')})`;
    const shuffled = g.shuffle(candidates);
    return {
      statement: `Lequel de ces triplets $(h\\ ;\\ p\\ ;\\ b)$ décrit la même orientation que $${eulerTex(e, 0)}$ (convention du cours, $M = B \\cdot P \\cdot H$) ?`,
      expected: 'demi-tour',
      options: {},
      choices: shuffled.map((c) => ({ value: c.value, label: label(c.triple) })),
      format: 'un choix parmi quatre',
      answer: label(right[0].triple),
      hints: [
        'Un tour de plus sur un angle ne change rien.',
        'L’alias du demi-tour change les trois angles à la fois : $(h + 180^\\circ\\ ;\\ 180^\\circ - p\\ ;\\ b + 180^\\circ)$.',
      ],
      solution: `$${eulerTex(right[0].triple, 0)}$ est l’alias du demi-tour $(h + 180^\\circ\\ ;\\ 180^\\circ - p\\ ;\\ b + 180^\\circ)$${turn > 0 ? ', à un tour près' : ''} : le cœur trouve un angle nul entre les deux orientations. Les autres diffèrent d’un demi-tour : changer le signe du tangage, oublier le roulis ou ne changer que le tangage ne donne pas un alias.`,
      mistakes: [],
      checks: { accepted: ['demi-tour'], rejected: ['tangage-oppose', 'roulis-oublie', 'tangage-seul'], mistakes: [] },
    };
  },
};

// ── orientation-direction (lesson 01, helper A): a direction needs 2 numbers, an orientation 3 ──
const SITUATIONS = [
  { what: 'le faisceau d’un projecteur de poursuite, un cône de lumière symétrique autour de son axe', answer: 'direction' },
  { what: 'la normale d’une face d’un maillage (un vecteur unitaire perpendiculaire à la face)', answer: 'direction' },
  { what: 'la ligne de visée d’un pointeur laser', answer: 'direction' },
  { what: 'la direction d’où vient la lumière du soleil, pour éclairer une scène', answer: 'direction' },
  { what: 'l’axe autour duquel tourne une toupie', answer: 'direction' },
  { what: 'une caméra de cinéma, dont l’image a un haut et un bas', answer: 'orientation' },
  { what: 'un avion de ligne en vol, ailes comprises', answer: 'orientation' },
  { what: 'une manette de jeu tenue à la main, dont on suit chaque mouvement du poignet', answer: 'orientation' },
  { what: 'le casque de réalité virtuelle d’un joueur qui penche la tête', answer: 'orientation' },
  { what: 'un dé posé sur la table : quelle face est en haut, et comment elle est tournée', answer: 'orientation' },
];
const KINDS_OF = /** @type {Record<string, string>} */ ({
  direction: 'une direction : 2 nombres (par exemple un cap et un tangage)',
  orientation: 'une orientation : 3 nombres (par exemple un cap, un tangage et un roulis)',
});

/** @type {Generator} */
export const directionOuOrientation = {
  id: 'direction-ou-orientation',
  topic: 'orientation-direction',
  chapter: 2,
  title: 'Une direction ou une orientation ?',
  kind: 'choice',
  make(seed) {
    const g = rng(seed);
    const s = g.pick(SITUATIONS);
    const values = g.shuffle(['direction', 'orientation']);
    const why =
      s.answer === 'direction'
        ? 'tourner l’objet autour de son propre axe ne change rien à ce qu’il faut décrire : deux angles, un cap et un tangage, fixent son axe.'
        : 'l’objet n’est pas symétrique autour de son axe : après le cap et le tangage, il faut encore dire de combien il est tourné autour de cet axe, un troisième angle.';
    return {
      statement: `Pour décrire ${s.what}, faut-il une direction ou une orientation, et combien de nombres au minimum ?`,
      expected: s.answer,
      options: {},
      choices: values.map((v) => ({ value: v, label: KINDS_OF[v] })),
      format: 'un choix parmi deux',
      answer: KINDS_OF[s.answer],
      hints: [
        'Imaginez que vous tordez l’objet autour de son propre axe : voit-on une différence ?',
        'Une flèche tordue autour d’elle-même ne change pas ; un avion, si.',
      ],
      solution: `${KINDS_OF[s.answer][0].toUpperCase()}${KINDS_OF[s.answer].slice(1)} : ${why}`,
      mistakes: [],
      checks: { accepted: [s.answer], rejected: values.filter((v) => v !== s.answer), mistakes: [] },
    };
  },
};

// ── deplacement-angulaire (lesson 01, helper A): the displacement d with d·qA = qB, from Euler angles ──
/** @type {Generator} */
export const deplacementEntreOrientations = {
  id: 'deplacement-entre-orientations',
  topic: 'deplacement-angulaire',
  chapter: 2,
  title: 'Le déplacement angulaire entre deux orientations',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const kind = g.int(0, 2);
    /** @type {number[]} */
    let A;
    /** @type {number[]} */
    let B;
    if (kind === 0) {
      const [h1, h2] = g.shuffle([30, 60, 90, -30, -60, -90, 120, -120]).slice(0, 2);
      A = [h1, 0, 0];
      B = [h2, 0, 0];
    } else if (kind === 1) {
      // not 180°: there q_A⁻¹ q_B would be the conjugate of d
      const h = g.pick([90, -90, 45, -135]);
      A = [h, 0, 0];
      B = [h, g.pick([30, 45, 60, 90, -30, -45, -60]), 0];
    } else {
      const p = g.pick([30, 45, 60, -30, -45, -60]);
      A = [0, p, 0];
      B = [g.pick([45, 90, -90, 135]), p, 0];
    }
    const qa = euler(core, A);
    const qb = euler(core, B);
    const raw = core.quatDifference(qa, qb);
    // the short way: w ≥ 0 (−d is the same rotation)
    const d = raw[0] < 0 ? core.quatNegate(raw) : raw;
    const [nx, ny, nz, theta] = core.quatToAxisAngle(d);
    const left = core.quatMultiply(core.quatConjugate(qa), qb);
    const back = core.quatConjugate(d);
    const hint = [
      'Seul le cap change : $\\mathbf{d}$ tourne autour de l’axe vertical $y$ du monde, de $h_B - h_A$.',
      'Seul le tangage change : $\\mathbf{d}$ tourne autour de l’axe des ailes de l’avion dans l’orientation A, exprimé dans le monde (la première ligne de la matrice de A).',
      'Seul le cap change, et le cap tourne autour de l’axe vertical $y$ du monde, quel que soit le tangage déjà pris.',
    ][kind];
    return {
      statement: `L’avion passe de l’orientation A, $(h\\ ;\\ p\\ ;\\ b) = ${eulerTex(A, 0)}$, à l’orientation B, $${eulerTex(B, 0)}$. Donnez le quaternion unitaire du déplacement angulaire $\\mathbf{d}$ qui mène de A à B, au sens $\\mathbf{d}\\,\\mathbf{q}_A = \\mathbf{q}_B$ : la rotation appliquée après A, autour d’un axe du monde.`,
      expected: d,
      options: { form: 'quaternion', tolRad: core.radians(1) },
      format: '[w ; x ; y ; z] ou [w (x y z)]',
      answer: txtQuat(d),
      hints: [
        '$\\mathbf{d} = \\mathbf{q}_B\\,\\mathbf{q}_A^{-1}$, et pour un quaternion unitaire, $\\mathbf{q}_A^{-1} = \\mathbf{q}_A^*$.',
        hint,
      ],
      solution: `$\\mathbf{q}_A = ${quat(qa)}$ et $\\mathbf{q}_B = ${quat(qb)}$, donc $\\mathbf{d} = \\mathbf{q}_B\\,\\mathbf{q}_A^* = ${quat(d)}$ (ou son opposé) : la rotation de $${deg(core.degrees(theta))}$ autour de l’axe $${tuple([nx, ny, nz])}$ du monde.`,
      mistakes: [
        { value: back, reason: 'conjugue', message: 'C’est le déplacement inverse, de B vers A : d = q_B q_A⁻¹, et non q_A q_B⁻¹.' },
        {
          value: left,
          reason: 'ordre',
          message: 'C’est q_A⁻¹ q_B, le déplacement exprimé dans les axes de l’avion A : au sens d q_A = q_B, d = q_B q_A⁻¹.',
        },
      ],
      compare: eulerView(core),
      checks: {
        ...quatChecks(core, d),
        mistakes: [
          { text: txtQuat(back), reason: 'conjugue' },
          { text: txtQuat(left), reason: 'ordre' },
        ],
      },
    };
  },
};

// lesson 09 (quaternions): quaternion-axe-angle, quaternion-negation-identite, quaternion-norme-conjugue
/** Rotation angles (degrees) of the lesson-09 exercises: none at 0°, 180° or 360°, where q, −q or the halves meet. */
const L09_ANGLES = [40, 60, 100, 140, 160, 220, 260, 300];

/** @type {Generator} */
export const angleDUnQuaternion = {
  id: 'angle-d-un-quaternion',
  topic: 'quaternion-axe-angle',
  chapter: 2,
  title: 'Lire l’angle d’un quaternion unitaire',
  kind: 'angle',
  make(seed, core) {
    const g = rng(seed);
    const axis = g.pick(AXES);
    const t = g.pick(L09_ANGLES);
    const q = core.quatFromAxisAngle(axis.n, core.radians(t));
    const angle = core.quatAngle([1, 0, 0, 0], q);
    const mistakes = [
      { value: angle / 2, reason: 'demi-angle', message: 'C’est θ/2 : w = cos(θ/2), l’angle de la rotation est le double.' },
    ];
    // w < 0: 2·arccos(w) is the long way round, 360° − θ
    if (q[0] < 0)
      mistakes.push({
        value: 2 * Math.PI - angle,
        reason: 'signe',
        message: 'w est négatif : 2 arccos(w) dépasse 180°, c’est le grand tour ; −q donne la même orientation avec w > 0.',
      });
    return {
      statement: `Le quaternion unitaire $\\mathbf{q} = ${quat(q)}$ décrit une rotation autour d’un axe. De quel angle $\\theta$, entre $0°$ et $180°$, fait-elle tourner l’objet ?`,
      expected: angle,
      options: { modulo: false, unit: 'deg', tolRad: core.radians(0.5) },
      format: 'un angle en degrés, entre 0° et 180°',
      answer: txtDeg(core.degrees(angle)),
      hints: [
        '$w = \\cos(\\theta/2)$ : la partie scalaire donne le demi-angle.',
        'Si $w < 0$, prenez $-\\mathbf{q}$, qui décrit la même orientation : $\\theta = 2\\arccos\\lvert w \\rvert$.',
      ],
      solution: `$\\lvert w \\rvert = ${num(Math.abs(q[0]))}$, donc $\\theta/2 = \\arccos ${num(Math.abs(q[0]))} = ${deg(core.degrees(angle / 2))}$ et $\\theta = ${deg(core.degrees(angle))}$.`,
      mistakes,
      checks: {
        accepted: [`${txt(angle)} rad`],
        rejected: [txtDeg(core.degrees(angle) + 3)],
        mistakes: mistakes.map((m) => ({ text: txtDeg(core.degrees(m.value)), reason: m.reason })),
      },
    };
  },
};

/** @type {Generator} */
export const opposeDUnQuaternion = {
  id: 'oppose-d-un-quaternion',
  topic: 'quaternion-negation-identite',
  chapter: 2,
  title: 'L’angle du quaternion opposé',
  kind: 'angle',
  make(seed, core) {
    const g = rng(seed);
    const axis = g.pick(AXES);
    const t = g.pick(L09_ANGLES);
    const q = core.quatFromAxisAngle(axis.n, core.radians(t));
    const minus = core.quatNegate(q);
    const expected = core.radians(t + 360);
    const mistakes = [
      { value: core.radians(t), reason: 'signe', message: 'Cet angle donne q lui-même : −q est la rotation d’un tour de plus.' },
      {
        value: core.radians(t + 180),
        reason: 'demi-angle',
        message: 'Vous avez ajouté 180° à θ : c’est au demi-angle θ/2 qu’il faut ajouter 180°, donc 360° à θ.',
      },
    ];
    return {
      statement: `Le quaternion $\\mathbf{q} = ${quat(q, 4, { fixed: true })}$ est celui de la rotation de $${deg(t, 0)}$ autour de l’axe $\\hat{\\mathbf{n}} = ${axis.tex}$. Son opposé est $-\\mathbf{q} = ${quat(minus, 4, { fixed: true })}$. Quel angle $\\theta'$, entre $${deg(0, 0)}$ et $${deg(720, 0)}$, donne $-\\mathbf{q}$ par une rotation autour de ce même axe $\\hat{\\mathbf{n}}$ ?`,
      expected,
      options: { modulo: false, unit: 'deg', tolRad: core.radians(0.5) },
      format: 'un angle en degrés, entre 0° et 720°',
      answer: txtDeg(t + 360),
      hints: [
        '$\\cos(\\theta/2 + 180^\\circ) = -\\cos(\\theta/2)$ et $\\sin(\\theta/2 + 180^\\circ) = -\\sin(\\theta/2)$.',
        'Ajouter 180° au demi-angle, c’est ajouter 360° à l’angle.',
      ],
      solution: `$-\\mathbf{q} = [\\cos(\\theta'/2)\\ ;\\ \\sin(\\theta'/2)\\,\\hat{\\mathbf{n}}]$ avec $\\theta'/2 = ${deg(t / 2, 0)} + ${deg(180, 0)}$, donc $\\theta' = ${deg(t, 0)} + ${deg(360, 0)} = ${deg(t + 360, 0)}$ : la même orientation que $\\mathbf{q}$, un tour plus loin.`,
      mistakes,
      checks: {
        accepted: [`${txt(expected)} rad`],
        rejected: [txtDeg(t + 363)],
        mistakes: mistakes.map((m) => ({ text: txtDeg(core.degrees(m.value)), reason: m.reason })),
      },
    };
  },
};

/** @type {Generator} */
export const normaliserUnQuaternion = {
  id: 'normaliser-un-quaternion',
  topic: 'quaternion-norme-conjugue',
  chapter: 2,
  title: 'Norme d’un quaternion et quaternion unitaire',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    const q = g.shuffle(g.pick(NON_UNIT)).map((x) => x * g.sign());
    const n = core.quatNorm(q);
    const unit = core.quatNormalize(q);
    // q/‖q‖², the conjugate of the conjugate's inverse
    const bySquare = core.quatInverse(core.quatConjugate(q));
    return {
      statement: `Le quaternion $\\mathbf{q} = ${quat(q, 0)}$ n’est pas unitaire. Donnez le quaternion unitaire $\\mathbf{q}/\\lVert\\mathbf{q}\\rVert$ qui a la même direction.`,
      expected: Array.from(unit),
      options: { tol: 0.005, quaternion: true },
      format: '[w (x y z)] ou [w ; x ; y ; z], par exemple [0,5 (0,5 −0,5 0,5)]',
      answer: txtQuat(unit),
      hints: [
        '$\\lVert\\mathbf{q}\\rVert = \\sqrt{w^2 + x^2 + y^2 + z^2}$.',
        `Ici $\\lVert\\mathbf{q}\\rVert^2 = ${num(core.quatDot(q, q), 0)}$.`,
      ],
      solution: `$\\lVert\\mathbf{q}\\rVert = \\sqrt{${num(core.quatDot(q, q), 0)}} = ${num(n, 0)}$, donc $\\mathbf{q}/\\lVert\\mathbf{q}\\rVert = ${quat(unit, 4, { fixed: true })}$, de norme 1.`,
      mistakes: [
        { value: Array.from(bySquare), reason: 'norme', message: 'Vous avez divisé par ‖q‖² : pour normaliser, on divise par ‖q‖.' },
      ],
      checks: {
        accepted: [txtTuple(unit, 3)],
        rejected: [txtTuple(q)],
        mistakes: [{ text: txtTuple(bySquare), reason: 'norme' }],
      },
    };
  },
};

// quaternion-produit and quaternion-rotation-vecteur (lesson 10): « a puis b » is the single
// product ba, about the world's axes; on a vector, b (a p a⁻¹) b⁻¹ = (ba) p (ba)⁻¹.

/** Two rotations of the frame's axes that do not commute, with their TeX (lesson 10). */
function twoTurns(/** @type {Rng} */ g, /** @type {Core} */ core) {
  const [i, j] = g.shuffle([0, 1, 2]);
  const ta = g.pick([90, -90, 60, 120]);
  const tb = g.pick([90, -90, 45, 180]);
  return {
    a: core.quatFromAxisAngle(AXES[i].n, core.radians(ta)),
    b: core.quatFromAxisAngle(AXES[j].n, core.radians(tb)),
    texA: `${deg(ta, 0)}\\text{ autour de }${AXES[i].tex}`,
    texB: `${deg(tb, 0)}\\text{ autour de }${AXES[j].tex}`,
  };
}

/** @type {Generator} */
export const produitAPuisB = {
  id: 'produit-a-puis-b',
  topic: 'quaternion-produit',
  chapter: 2,
  title: 'Le quaternion de « a puis b »',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const { a, b, texA, texB } = twoTurns(g, core);
    const ba = core.quatMultiply(b, a);
    const ab = core.quatMultiply(a, b);
    return {
      statement: `On applique à l’avion la rotation $\\mathbf{a} = ${quat(a, 4, { fixed: true })}$ ($${texA}$), puis la rotation $\\mathbf{b} = ${quat(b, 4, { fixed: true })}$ ($${texB}$), toutes deux autour des axes du monde. Donnez le quaternion unitaire de la rotation unique qui fait les deux.`,
      expected: ba,
      options: { form: 'quaternion', tolRad: core.radians(1) },
      format: '[w ; x ; y ; z] ou [w (x y z)]',
      answer: txtQuat(ba),
      hints: [
        "Avec $\\mathbf{p}' = \\mathbf{q}\\,\\mathbf{p}\\,\\mathbf{q}^{-1}$, le facteur de droite agit le premier.",
        '$\\mathbf{b}\\,(\\mathbf{a}\\,\\mathbf{p}\\,\\mathbf{a}^{-1})\\,\\mathbf{b}^{-1} = (\\mathbf{b}\\,\\mathbf{a})\\,\\mathbf{p}\\,(\\mathbf{b}\\,\\mathbf{a})^{-1}$.',
      ],
      solution: `« $\\mathbf{a}$ puis $\\mathbf{b}$ » est le produit $\\mathbf{b}\\,\\mathbf{a} = ${quat(ba, 4, { fixed: true })}$ (ou son opposé). L’autre ordre, $\\mathbf{a}\\,\\mathbf{b} = ${quat(ab, 4, { fixed: true })}$, donne une autre orientation.`,
      mistakes: [{ value: ab, reason: 'ordre', message: 'C’est ab, qui applique b d’abord : « a puis b » est ba.' }],
      compare: eulerView(core),
      checks: { ...quatChecks(core, ba), mistakes: [{ text: txtQuat(ab), reason: 'ordre' }] },
    };
  },
};

/** @type {Generator} */
export const vecteurAPuisB = {
  id: 'vecteur-a-puis-b',
  topic: 'quaternion-rotation-vecteur',
  chapter: 2,
  title: 'Un vecteur tourné par a, puis par b',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    const { a, b, texA, texB } = twoTurns(g, core);
    const ba = core.quatMultiply(b, a);
    const ab = core.quatMultiply(a, b);
    // a vector that moves, and that the two orders send to different places
    const near = (/** @type {ArrayLike<number>} */ p, /** @type {ArrayLike<number>} */ q) =>
      Array.from(p).every((x, i) => Math.abs(x - q[i]) < 0.1);
    let v = [0, 0, 0];
    do v = [g.int(-2, 2), g.int(-2, 2), g.int(-2, 2)];
    while (near(core.quatRotateVector(ba, v), core.quatRotateVector(ab, v)) || near(core.quatRotateVector(ba, v), v));
    const w = core.quatRotateVector(ba, v);
    const other = core.quatRotateVector(ab, v);
    const first = core.quatRotateVector(a, v);
    return {
      statement: `Faites tourner le vecteur $\\mathbf{v} = ${tuple(v, 0)}$ par $\\mathbf{a} = ${quat(a, 4, { fixed: true })}$ ($${texA}$), puis par $\\mathbf{b} = ${quat(b, 4, { fixed: true })}$ ($${texB}$). Donnez le vecteur obtenu.`,
      expected: Array.from(w),
      options: { tol: 0.01 },
      format: '(x ; y ; z)',
      answer: txtTuple(w),
      hints: [
        `D’abord $\\mathbf{a}\\,[0\\ ;\\ \\mathbf{v}]\\,\\mathbf{a}^{-1} = ${quat([0, ...first], 4, { fixed: true })}$.`,
        'Puis $\\mathbf{b}$ sur ce résultat ; ou d’un coup, avec le produit $\\mathbf{b}\\,\\mathbf{a}$.',
      ],
      solution: `$\\mathbf{a}$ envoie $\\mathbf{v}$ en $${tuple(first)}$, puis $\\mathbf{b}$ en $${tuple(w)}$ : c’est $(\\mathbf{b}\\,\\mathbf{a})\\,[0\\ ;\\ \\mathbf{v}]\\,(\\mathbf{b}\\,\\mathbf{a})^{-1}$, avec $\\mathbf{b}\\,\\mathbf{a} = ${quat(ba, 4, { fixed: true })}$.`,
      mistakes: [{ value: Array.from(other), reason: 'ordre', message: 'C’est b d’abord, puis a : le produit ab. « a puis b » est ba.' }],
      checks: {
        accepted: [txtTuple(w, 3)],
        rejected: [txtTuple(v, 0)],
        mistakes: [{ text: txtTuple(other), reason: 'ordre' }],
      },
    };
  },
};

// quaternion-log-exp-puissance (lesson 12, log-exp-puissance): the logarithm of a unit
// quaternion, and the angle of a power qᵗ whose sign matters.
/** The vector part (x ; y ; z) of a quaternion [w, x, y, z]. */
const vectorPart = (/** @type {ArrayLike<number>} */ q) => [q[1], q[2], q[3]];
/** The real quaternion [k (0 0 0)], to scale a quaternion by a product in the core. */
const real = (/** @type {number} */ k) => new Float64Array([k, 0, 0, 0]);

/** @type {Generator} */
export const logarithmeQuaternion = {
  id: 'logarithme-d-un-quaternion',
  topic: 'quaternion-log-exp-puissance',
  chapter: 2,
  title: 'Le logarithme d’un quaternion unitaire',
  kind: 'vector',
  make(seed, core) {
    const g = rng(seed);
    const axis = g.pick(AXES);
    const theta = g.pick([60, 90, 120, 150, 240, 300]);
    const q = core.quatFromAxisAngle(axis.n, core.radians(theta));
    const log = core.quatLog(q);
    const v = vectorPart(log);
    const mistakes = [
      {
        value: vectorPart(core.quatMultiply(real(2), log)),
        reason: 'demi-angle',
        message: 'C’est θ n̂ : le logarithme porte le demi-angle, α = θ/2.',
      },
      {
        value: vectorPart(core.quatMultiply(real(core.degrees(1)), log)),
        reason: 'unite',
        message: 'Le demi-angle est en degrés : le logarithme le veut en radians.',
      },
    ];
    // w < 0: the half-angle is beyond 90°; the log of −q is the short way's, another vector
    if (q[0] < 0)
      mistakes.push({
        value: vectorPart(core.quatLog(core.quatNegate(q))),
        reason: 'signe',
        message: 'C’est le logarithme de −q : ici w < 0, et le demi-angle de q dépasse 90°.',
      });
    const off = vectorPart(core.quatLog(core.quatFromAxisAngle(axis.n, core.radians(theta + 12))));
    return {
      statement: `Donnez le logarithme $\\log\\mathbf{q} = [0\\ ;\\ \\alpha\\,\\hat{\\mathbf{n}}]$ du quaternion unitaire $\\mathbf{q} = ${quat(q)}$ : écrivez le vecteur $\\alpha\\,\\hat{\\mathbf{n}}$, $\\alpha$ en radians.`,
      expected: v,
      options: { tol: 0.01 },
      format: '(x ; y ; z)',
      answer: txtTuple(v),
      hints: [
        '$\\mathbf{q} = [\\cos\\alpha\\ ;\\ \\sin\\alpha\\,\\hat{\\mathbf{n}}]$ avec $0 \\le \\alpha \\le \\pi$ : lisez $\\alpha$ sur $w = \\cos\\alpha$.',
        '$\\hat{\\mathbf{n}}$ est la partie vectorielle divisée par $\\sin\\alpha$ ; la longueur du logarithme est $\\alpha$, pas $\\theta$.',
      ],
      solution: `$w = ${num(q[0])} = \\cos\\alpha$, donc $\\alpha = ${num(core.quatNorm(log))}$ rad, la moitié de la rotation de $${deg(theta, 0)}$ autour de $${axis.tex}$ : $\\log\\mathbf{q} = [0\\ ;\\ ${tuple(v)}]$.`,
      mistakes,
      checks: {
        accepted: [txtTuple(v, 3)],
        rejected: [txtTuple(off)],
        mistakes: mistakes.map((m) => ({ text: txtTuple(m.value), reason: m.reason })),
      },
    };
  },
};

/** @type {Generator} */
export const angleDUnePuissance = {
  id: 'angle-d-une-puissance',
  topic: 'quaternion-log-exp-puissance',
  chapter: 2,
  title: 'De quel angle tourne qᵗ ?',
  kind: 'angle',
  make(seed, core) {
    const g = rng(seed);
    const axis = g.pick(AXES);
    const theta = g.pick([60, 90, 120, 150, 210, 240, 270, 300]);
    const tt = g.pick([
      { t: 1 / 3, tex: '\\tfrac{1}{3}' },
      { t: 0.5, tex: '\\tfrac{1}{2}' },
      { t: 0.25, tex: '\\tfrac{1}{4}' },
      { t: -1 / 3, tex: '-\\tfrac{1}{3}' },
      { t: -0.5, tex: '-\\tfrac{1}{2}' },
    ]);
    const positive = core.quatFromAxisAngle(axis.n, core.radians(theta));
    // a third of the seeds write the orientation as −q: qᵗ depends on the sign of q
    const q = g.next() < 1 / 3 ? core.quatNegate(positive) : positive;
    const one = real(1);
    const angle = core.quatAngle(one, core.quatPow(q, tt.t));
    const [, , , turn] = core.quatToAxisAngle(q);
    const candidates = [
      {
        value: core.quatAngle(one, core.quatPow(core.quatNegate(q), tt.t)),
        reason: 'signe',
        message: 'C’est la puissance de −q, le plus court chemin : qᵗ suit le quaternion tel qu’il est écrit.',
      },
      {
        value: core.quatAngle(one, core.quatPow(q, tt.t / 2)),
        reason: 'demi-angle',
        message: 'Le demi-angle est pris deux fois : qᵗ tourne de t fois l’angle de q, pas de t fois son demi-angle.',
      },
    ];
    // two mistakes that land on one angle would be told apart by neither: keep the first
    const tol = core.radians(0.5);
    const mistakes = candidates.filter((m, i) => candidates.slice(0, i).every((o) => Math.abs(o.value - m.value) > 3 * tol));
    return {
      statement: `Le quaternion unitaire $\\mathbf{q} = ${quat(q)}$ est pris tel qu’il est écrit. De quel angle l’orientation $\\mathbf{q}^t$, pour $t = ${tt.tex}$, est-elle tournée par rapport à l’orientation de référence (en degrés, entre 0° et 180°) ?`,
      expected: angle,
      options: { modulo: false, unit: 'deg', tolRad: tol },
      format: 'un angle en degrés',
      answer: txtDeg(core.degrees(angle)),
      hints: [
        '$\\mathbf{q} = [\\cos\\alpha\\ ;\\ \\sin\\alpha\\,\\hat{\\mathbf{n}}]$ avec $0 \\le \\alpha \\le 180^\\circ$ : si $w < 0$, $\\alpha > 90^\\circ$ et la rotation $2\\alpha$ dépasse 180°.',
        '$\\mathbf{q}^t$ tourne de $t \\times 2\\alpha$ autour du même axe.',
      ],
      solution: `$\\mathbf{q}$ est la rotation de $${deg(core.degrees(turn))}$ autour de son axe ; $\\mathbf{q}^t$, de même axe, tourne de $t$ fois cet angle, soit $${deg(core.degrees(angle))}$, dans le sens ${tt.t > 0 ? 'de' : 'inverse de'} $\\mathbf{q}$.`,
      mistakes,
      checks: {
        accepted: [`${txt(angle)} rad`],
        rejected: [txtDeg(core.degrees(angle) + 4)],
        mistakes: mistakes.map((m) => ({ text: txtDeg(core.degrees(m.value)), reason: m.reason })),
      },
    };
  },
};

// ——— lesson 15 (nlerp): the ratio of nlerp's angular speeds, middle to ends ———

/** @type {Generator} */
export const nlerpVitesseMilieu = {
  id: 'nlerp-vitesse-milieu',
  topic: 'nlerp',
  chapter: 2,
  title: 'Nlerp : la vitesse au milieu et aux extrémités',
  kind: 'number',
  make(seed, core) {
    const g = rng(seed);
    const axis = g.pick(AXES);
    const total = g.pick([60, 90, 100, 120, 140, 150, 160, 180]);
    const q0 = core.quatFromAxisAngle([1, 0, 0], 0);
    const q1 = core.quatFromAxisAngle(axis.n, core.radians(total));
    // the speeds measured by the core on a tiny step of t: the angle between two nlerp samples
    const h = 1e-5;
    const step = (/** @type {number} */ a) => core.quatAngle(core.nlerp(q0, q1, a), core.nlerp(q0, q1, a + 2 * h));
    const ratio = step(0.5 - h) / step(0);
    const noSquare = Math.sqrt(ratio);
    return {
      statement: `De $\\mathbf{q}_0 = ${quat(q0)}$ (l’identité) à $\\mathbf{q}_1 = ${quat(q1)}$, une rotation de $${deg(total, 0)}$ autour de $${axis.tex}$, l’objet est orienté par $\\operatorname{nlerp}(\\mathbf{q}_0, \\mathbf{q}_1, t)$. Combien de fois sa vitesse angulaire au milieu, en $t = \\tfrac12$, est-elle plus grande qu’au départ, en $t = 0$ ?`,
      expected: ratio,
      options: { tol: 0.01 },
      format: 'un nombre sans unité (par exemple 1,5)',
      answer: txt(ratio, 3),
      hints: [
        "Sur l’arc, nlerp avance à $\\varphi'(t) = \\sin\\omega / \\lVert (1-t)\\,\\mathbf{q}_0 + t\\,\\mathbf{q}_1 \\rVert^2$, où $\\cos\\omega = \\mathbf{q}_0 \\cdot \\mathbf{q}_1$.",
        `Au départ la norme vaut 1 ; au milieu, $\\cos(\\omega/2)$. Et $\\omega$ est la moitié de la rotation : $${deg(total / 2, 0)}$.`,
      ],
      solution: `$\\omega = ${deg(total / 2, 0)}$, donc le rapport vaut $1/\\cos^2(\\omega/2) = 1/\\cos^2 ${deg(total / 4, 1)} \\approx ${num(ratio, 3)}$ : nlerp est plus lent aux extrémités qu’au milieu.`,
      mistakes: [
        { value: 1, reason: 'vitesse-constante', message: 'C’est la vitesse de slerp, constante ; celle de nlerp ne l’est pas.' },
        {
          value: noSquare,
          reason: 'carre-oublie',
          message: 'La vitesse est divisée par le carré de la norme de la corde, pas par la norme : $1/\\cos^2(\\omega/2)$.',
        },
      ],
      checks: {
        accepted: [txt(ratio, 3), txt(ratio, 2)],
        rejected: [txt(ratio + 0.2, 3)],
        mistakes: [
          { text: '1', reason: 'vitesse-constante' },
          { text: txt(noSquare, 3), reason: 'carre-oublie' },
        ],
      },
    };
  },
};

// ——— lesson 17 (euler-matrice), topics euler-vers-matrice and matrice-vers-euler: one cell of
// M = B·P·H from the angles, and one canonical angle read back from a matrix ———

/** The TeX names of the nine cells, row-major. */
const CELL_TEX = ['m_{11}', 'm_{12}', 'm_{13}', 'm_{21}', 'm_{22}', 'm_{23}', 'm_{31}', 'm_{32}', 'm_{33}'];
/** The same names in plain text, for the mistakes' messages. */
const CELL_TXT = ['m₁₁', 'm₁₂', 'm₁₃', 'm₂₁', 'm₂₂', 'm₂₃', 'm₃₁', 'm₃₂', 'm₃₃'];

/** @type {Generator} */
export const celluleDeM = {
  id: 'cellule-de-m',
  topic: 'euler-vers-matrice',
  chapter: 2,
  title: 'Une cellule de la matrice M = B·P·H',
  kind: 'number',
  make(seed, core) {
    const g = rng(seed);
    // an off-diagonal cell, clear of 0, of its transposed neighbour and of its opposite
    let e, M, k, t;
    do {
      e = niceEuler(g);
      M = core.eulerToMatrix(.../** @type {[number, number, number]} */ (e.map((x) => core.radians(x))));
      k = g.pick([1, 2, 3, 5, 6, 7]);
      t = 3 * (k % 3) + Math.floor(k / 3);
    } while (Math.abs(M[k]) < 0.05 || Math.abs(M[k] - M[t]) < 0.05 || Math.abs(M[k] + M[t]) < 0.05);
    const [i, j] = [Math.floor(k / 3) + 1, (k % 3) + 1];
    const formula = formulaTex(CELL_TERMS[k]);
    return {
      statement: `Pour l’orientation $(h\\ ;\\ p\\ ;\\ b) = ${eulerTex(e, 0)}$ (angles du cours, repère main gauche, vecteurs-lignes, $M = B \\cdot P \\cdot H$), donnez la cellule $${CELL_TEX[k]}$ de $M$ (ligne ${i}, colonne ${j}), à 0,001 près.`,
      expected: M[k],
      options: { tol: 1e-3 },
      format: 'un nombre décimal, par exemple −0,3536',
      answer: txt(M[k]),
      hints: [
        `La ligne ${i} de $M$ est l’axe ${['x′', 'y′', 'z′'][i - 1]} de l’objet ; la colonne ${j} est sa composante sur l’axe $${'xyz'[j - 1]}$ du monde.`,
        `$${CELL_TEX[k]} = ${formula}$.`,
      ],
      solution: `$${CELL_TEX[k]} = ${formula} = ${num(M[k])}$, d’après $M = ${mat(M)}$.`,
      mistakes: [
        {
          value: M[t],
          reason: 'transposee',
          message: `C’est ${CELL_TXT[t]}, la cellule de la transposée : la ligne ${i} est l’axe de l’objet, la colonne ${j} l’axe du monde.`,
        },
      ],
      checks: {
        accepted: [txt(M[k], 3)],
        rejected: [txt(M[k] + 0.1)],
        mistakes: [{ text: txt(M[t]), reason: 'transposee' }],
      },
    };
  },
};

/** @type {Generator} */
export const angleDUneMatrice = {
  id: 'angle-d-une-matrice',
  topic: 'matrice-vers-euler',
  chapter: 2,
  title: 'Un angle d’Euler lu dans la matrice',
  kind: 'angle',
  make(seed, core) {
    const g = rng(seed);
    // one seed in three at a pole, where the heading comes from m₁₃ and m₁₁ and b = 0
    const pole = g.next() < 1 / 3;
    const e = niceEuler(g, { gimbal: pole });
    const M = core.eulerToMatrix(.../** @type {[number, number, number]} */ (e.map((x) => core.radians(x))));
    const canon = core.matrixToEuler(M);
    const T = core.matrixToEuler(core.matrixTranspose(M));
    const which = pole || g.next() < 0.5 ? 0 : 2;
    const x = canon[which];
    const name = which === 0 ? 'cap $h$' : 'roulis $b$';
    const lhs = which === 0 ? 'h = \\operatorname{atan2}(m_{31}, m_{33})' : 'b = \\operatorname{atan2}(m_{12}, m_{22})';
    const formula = pole ? '$h = \\operatorname{atan2}(-m_{13}, m_{11})$, et $b = 0$' : `$${lhs}$`;
    const swapped = which === 0 ? core.atan2(M[8], M[6]) : core.atan2(M[4], M[1]);
    const mistakes = [
      { value: T[which], reason: 'transposee', message: 'C’est l’angle de la transposée de M : les lignes de M sont les axes de l’objet.' },
      // swapped arguments may give the transposed matrix's angle too: one reason for one value
      ...(pole || Math.abs(core.wrapPi(swapped - T[which])) < core.radians(1)
        ? []
        : [
            {
              value: swapped,
              reason: 'atan2-arguments',
              message: 'Les arguments d’atan2 sont échangés : atan2(y, x) prend le sinus d’abord.',
            },
          ]),
    ];
    return {
      statement: `L’orientation d’un avion a pour matrice $M = ${mat(M)}$ (objet vers monde, vecteurs-lignes, $M = B \\cdot P \\cdot H$). Donnez son ${name} canonique, en degrés.${pole ? ' Regardez d’abord $m_{32}$.' : ''}`,
      expected: x,
      options: { modulo: true, unit: 'deg', tolRad: core.radians(0.5) },
      format: 'un angle, par exemple −30° (un nombre seul est lu en degrés)',
      answer: txtDeg(core.degrees(x)),
      hints: [
        `$m_{32} = -\\sin p = ${num(M[7])}$ : ${pole ? 'le nez est vertical, c’est le blocage de cardan' : '$\\cos p > 0$, les formules générales s’appliquent'}.`,
        `${formula}.`,
      ],
      solution: pole
        ? `$\\lvert m_{32} \\rvert = 1$ : $p = ${deg(core.degrees(canon[1]), 0)}$, $b = 0$ et $h = \\operatorname{atan2}(-m_{13}, m_{11}) = \\operatorname{atan2}(${num(-M[2])}, ${num(M[0])}) = ${deg(core.degrees(x))}$.`
        : `$${lhs} = ${deg(core.degrees(x))}$ ; les trois angles canoniques sont $${eulerTex(Array.from(canon, (v) => core.degrees(v)))}$.`,
      mistakes,
      checks: {
        accepted: [`${txt(x)} rad`, txtDeg(core.degrees(x) + 360)],
        rejected: [txtDeg(core.degrees(x) + 10)],
        mistakes: mistakes.map((m) => ({ text: txtDeg(core.degrees(m.value)), reason: m.reason })),
      },
    };
  },
};

// Lesson 11 (difference-produit-scalaire): quaternion-difference, quaternion-produit-scalaire

/** Two rotations about two different axes of the frame, that do not commute (lesson 11). */
function twoApart(/** @type {Rng} */ g, /** @type {Core} */ core) {
  for (;;) {
    const { A, B } = twoRotations(g, core);
    const d = core.quatDifference(A, B);
    const e = core.quatMultiply(core.quatInverse(A), B);
    if (core.quatAngle(d, e) > core.radians(10)) return { A, B, d, e };
  }
}

/** @type {Generator} */
export const differenceRepereObjet = {
  id: 'difference-repere-objet',
  topic: 'quaternion-difference',
  chapter: 2,
  title: 'Le déplacement dans les axes de l’objet',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const { A, B, d, e } = twoApart(g, core);
    return {
      statement: `L’avion est dans l’orientation $\\mathbf{a} = ${quat(A)}$ et doit prendre l’orientation $\\mathbf{b} = ${quat(B)}$. Donnez le quaternion $\\mathbf{e}$ de la rotation à faire autour des axes de l’avion, tels qu’ils sont dans l’orientation $\\mathbf{a}$ : $\\mathbf{a}\\,\\mathbf{e} = \\mathbf{b}$.`,
      expected: e,
      options: { form: 'quaternion', tolRad: core.radians(1) },
      format: '[w ; x ; y ; z]',
      answer: txtQuat(e),
      hints: [
        'Multipliez $\\mathbf{a}\\,\\mathbf{e} = \\mathbf{b}$ à gauche par $\\mathbf{a}^{-1}$.',
        'Pour un quaternion unitaire, $\\mathbf{a}^{-1} = \\mathbf{a}^*$ ; le produit ne commute pas.',
      ],
      solution: `$\\mathbf{e} = \\mathbf{a}^{-1}\\mathbf{b} = ${quat(e)}$. Le quaternion $\\mathbf{b}\\,\\mathbf{a}^{-1} = ${quat(d)}$ est le même déplacement autour des axes du monde : même angle, autre axe.`,
      mistakes: [
        {
          value: d,
          reason: 'ordre',
          message: 'C’est b·a⁻¹, le déplacement autour des axes du monde : dans les axes de l’avion, e = a⁻¹·b.',
        },
      ],
      compare: eulerView(core),
      checks: { ...quatChecks(core, e), mistakes: [{ text: txtQuat(d), reason: 'ordre' }] },
    };
  },
};

/** @type {Generator} */
export const produitScalaireQuaternions = {
  id: 'produit-scalaire-de-quaternions',
  topic: 'quaternion-produit-scalaire',
  chapter: 2,
  title: 'Le produit scalaire de deux quaternions, et son signe',
  kind: 'number',
  make(seed, core) {
    const g = rng(seed);
    const { A, B } = twoRotations(g, core);
    // half the seeds turn b one more time: −b, the same orientation, a dot product of the other sign
    const b = g.next() < 0.5 ? core.quatNegate(B) : B;
    const dot = core.quatDot(A, b);
    const vector = core.quatDot(new Float64Array([0, A[1], A[2], A[3]]), b);
    const mistakes = [
      { value: vector, reason: 'sans-w', message: 'Vous avez oublié w₁w₂ : le produit scalaire compte les quatre composantes.' },
    ];
    if (Math.abs(dot) > 1e-9)
      mistakes.push({
        value: -dot,
        reason: 'signe',
        message: 'Le signe compte : a·b et a·(−b) sont opposés, et c’est ce signe que lit slerp.',
      });
    return {
      statement: `Calculez le produit scalaire $\\mathbf{a}\\cdot\\mathbf{b}$ des quaternions $\\mathbf{a} = ${quat(A)}$ et $\\mathbf{b} = ${quat(b)}$, avec son signe.`,
      expected: dot,
      options: { tol: 2e-3 },
      format: 'un nombre, par exemple 0,5 ou −√2/2',
      answer: txt(dot, 4),
      hints: [
        '$\\mathbf{a}\\cdot\\mathbf{b} = w_1 w_2 + x_1 x_2 + y_1 y_2 + z_1 z_2$, comme pour des vecteurs de dimension 4.',
        'Un signe négatif veut dire que $-\\mathbf{b}$ est plus proche de $\\mathbf{a}$ : slerp le remplacerait.',
      ],
      solution: `$\\mathbf{a}\\cdot\\mathbf{b} = ${num(dot)}$ ; la rotation qui sépare les deux orientations vaut $2\\arccos|\\mathbf{a}\\cdot\\mathbf{b}| = ${deg(core.degrees(core.quatAngle(A, b)))}$.`,
      mistakes,
      checks: {
        accepted: [txt(dot, 3)],
        rejected: [txt(dot + 0.05, 4)],
        mistakes: mistakes.map((m) => ({ text: txt(m.value, 4), reason: m.reason })),
      },
    };
  },
};

// ——— lesson 19 (euler-quaternion), topics euler-vers-quaternion and quaternion-vers-euler: one
// component of q = h·p·b from the angles, and the pitch read back from a quaternion ———

/** @type {Generator} */
export const composanteDeQ = {
  id: 'composante-de-q',
  topic: 'euler-vers-quaternion',
  chapter: 2,
  title: 'Une composante du quaternion q = h·p·b',
  kind: 'number',
  make(seed, core) {
    const g = rng(seed);
    // a component clear of 0, of the reversed order's and of the full angles' (each mistake its own value)
    let e, q, c, wrongOrder, fullAngles;
    do {
      e = niceEuler(g);
      q = euler(core, e);
      c = g.pick([0, 1, 2, 3]);
      wrongOrder = reversed(core, e)[c];
      fullAngles = euler(
        core,
        e.map((x) => 2 * x),
      )[c];
    } while (
      Math.abs(q[c]) < 0.05 ||
      Math.abs(q[c] - wrongOrder) < 0.02 ||
      Math.abs(q[c] - fullAngles) < 0.02 ||
      Math.abs(wrongOrder - fullAngles) < 0.02
    );
    const name = ['w', 'x', 'y', 'z'][c];
    const formula = componentTex(Q_TERMS[c]);
    const mistakes = [
      { value: wrongOrder, reason: 'ordre', message: `C’est la composante ${name} de b·p·h : le quaternion du cours est q = h·p·b.` },
      {
        value: fullAngles,
        reason: 'demi-angle',
        message: 'Les cosinus et sinus sont ceux des angles entiers : le quaternion prend les demi-angles, cos(h/2), sin(h/2)…',
      },
    ];
    return {
      statement: `Pour l’orientation $(h\\ ;\\ p\\ ;\\ b) = ${eulerTex(e, 0)}$ (angles du cours, repère main gauche), donnez la composante $${name}$ du quaternion $\\mathbf{q} = \\mathbf{h}\\,\\mathbf{p}\\,\\mathbf{b}$, à 0,001 près.`,
      expected: q[c],
      options: { tol: 1e-3 },
      format: 'un nombre décimal, par exemple −0,3536',
      answer: txt(q[c]),
      hints: [
        'Notez $c_h = \\cos(h/2)$, $s_h = \\sin(h/2)$, et de même pour $p$ et $b$ : ce sont des demi-angles.',
        `$${name} = ${formula}$.`,
      ],
      solution: `$${name} = ${formula} = ${num(q[c])}$, d’après $\\mathbf{q} = ${quat(q)}$.`,
      mistakes,
      checks: {
        accepted: [txt(q[c], 3)],
        rejected: [txt(q[c] + 0.1)],
        mistakes: mistakes.map((m) => ({ text: txt(m.value), reason: m.reason })),
      },
    };
  },
};

/** @type {Generator} */
export const tangageDUnQuaternion = {
  id: 'tangage-d-un-quaternion',
  topic: 'quaternion-vers-euler',
  chapter: 2,
  title: 'Le tangage lu dans un quaternion',
  kind: 'angle',
  make(seed, core) {
    const g = rng(seed);
    // one seed in three shows −q: same orientation, same pitch
    const opposite = g.next() < 1 / 3;
    const e = niceEuler(g);
    const q0 = euler(core, e);
    const q = opposite ? core.quatNegate(q0) : q0;
    const p = core.quaternionToEuler(q)[1];
    const pConj = core.quaternionToEuler(core.quatConjugate(q))[1];
    const mistakes = [
      { value: -p, reason: 'signe-tangage', message: 'C’est −p : sin p = 2(wx − yz) = −m₃₂, et non 2(yz − wx).' },
      // the inverse rotation's pitch, when it is neither p nor −p
      ...(Math.min(Math.abs(pConj - p), Math.abs(pConj + p)) > core.radians(2)
        ? [{ value: pConj, reason: 'conjugue', message: 'C’est le tangage de q*, la rotation inverse (monde vers objet).' }]
        : []),
    ];
    return {
      statement: `L’orientation d’un avion a pour quaternion $\\mathbf{q} = ${quat(q)}$ (repère main gauche du cours, $\\mathbf{q} = \\mathbf{h}\\,\\mathbf{p}\\,\\mathbf{b}$). Donnez son tangage $p$, en degrés.`,
      expected: p,
      options: { modulo: false, unit: 'deg', tolRad: core.radians(0.5) },
      format: 'un angle, par exemple −30° (un nombre seul est lu en degrés)',
      answer: txtDeg(core.degrees(p)),
      hints: [
        'Le tangage vient de la cellule $m_{32} = -\\sin p$ de la matrice, écrite avec les composantes : $m_{32} = 2(yz - wx)$.',
        `$\\sin p = 2(wx - yz) = ${num(core.polarToCartesian(1, p)[1])}$.`,
      ],
      solution: `$\\sin p = 2(wx - yz) = ${num(core.polarToCartesian(1, p)[1])}$, donc $p = ${deg(core.degrees(p))}$${opposite ? ' ; les signes de $\\mathbf{q}$ ne comptent pas, car chaque terme est un produit de deux composantes' : ''}.`,
      mistakes,
      checks: {
        accepted: [`${txt(p)} rad`, txtDeg(core.degrees(p) + 0.2)],
        rejected: [txtDeg(core.degrees(p) + 10)],
        mistakes: mistakes.map((m) => ({ text: txtDeg(core.degrees(m.value)), reason: m.reason })),
      },
    };
  },
};

// ——— lesson 20 (convertisseur), topic convertisseur: one number of the three.js line the
// converter writes, `object.quaternion.set(x, y, z, w)`, from the course's quaternion ———

const THREE_SLOTS = ['x', 'y', 'z', 'w'];

/** @type {Generator} */
export const quaternionVersThreejs = {
  id: 'quaternion-vers-threejs',
  topic: 'convertisseur',
  chapter: 2,
  title: 'Le quaternion du cours écrit pour three.js',
  kind: 'number',
  make(seed, core) {
    const g = rng(seed);
    const h = g.pick([-150, -120, -60, -30, 30, 60, 120, 150]);
    const p = g.pick([-60, -30, 30, 60]);
    const b = g.pick([-120, -45, 45, 120]);
    const q = core.eulerToQuaternion(core.radians(h), core.radians(p), core.radians(b));
    const three = core.toThreeQuaternion(q);
    const k = g.int(0, 3);
    const expected = three[k];
    const slot = THREE_SLOTS[k];
    const candidates = [
      {
        value: [q[1], q[2], q[3], q[0]][k],
        reason: 'sans-miroir',
        message:
          'C’est la composante du cours telle quelle : dans le repère main droite de three.js, le z du cours devient −z, ce qui change le signe de x et de y.',
      },
      {
        value: [q[0], -q[1], -q[2], q[3]][k],
        reason: 'ordre-composantes',
        message:
          'Le cours écrit [w (x y z)], w en premier ; three.js écrit (x, y, z, w), w en dernier. Vous avez pris la composante de même rang dans la mauvaise liste.',
      },
    ];
    /** @type {{ value: number, reason: string, message: string }[]} */
    const mistakes = [];
    for (const m of candidates) {
      const far = Math.abs(m.value - expected) > 0.01 && mistakes.every((o) => Math.abs(o.value - m.value) > 0.01);
      if (far) mistakes.push(m);
    }
    return {
      statement: `Dans le repère du cours (main gauche, $y$ en haut, $z$ vers l’avant), une orientation a pour quaternion $\\mathbf{q} = ${quat(q, 4, { fixed: true })}$, celui de $(h\\ ;\\ p\\ ;\\ b) = (${deg(h, 0)}\\ ;\\ ${deg(p, 0)}\\ ;\\ ${deg(b, 0)})$. three.js dessine le point $(x\\ ;\\ y\\ ;\\ z)$ du cours en $(x\\ ;\\ y\\ ;\\ -z)$ de son repère main droite. Le quaternion three.js de la même orientation s’écrit dans l’ordre $(x, y, z, w)$. Que vaut sa composante $${slot}$ ?`,
      expected,
      options: { tol: 2e-3 },
      format: 'un nombre, par exemple −0,25',
      answer: txt(expected, 4),
      hints: [
        'Un miroir qui retourne l’axe z change le sens des rotations autour de x et de y, pas autour de z.',
        'Le quaternion three.js de [w (x y z)] est (−x, −y, z, w), dans l’ordre x, y, z, w.',
      ],
      solution: `Le miroir $z \\to -z$ donne le quaternion $(-x, -y, z, w)$ ; avec $\\mathbf{q}$, c’est $(${Array.from(three, (v) => num(v, 4)).join('\\ ;\\ ')})$, donc $${slot} = ${num(expected, 4)}$.`,
      mistakes,
      checks: {
        accepted: [txt(expected, 3)],
        rejected: [txt(expected + 0.05, 4)],
        mistakes: mistakes.map((m) => ({ text: txt(m.value, 4), reason: m.reason })),
      },
    };
  },
};

// quaternion-avantages and comparaison (lesson 16): a quaternion that is not unit, used in
// q p q* as if it were, scales the object by ‖q‖²; the inverse of an Euler triple is not the
// opposite triple (the order of the three rotations reverses).

/** Norm factors of a drifted quaternion, and readable orientations to drift (lesson 16). */
const DRIFTS = [1.05, 1.1, 1.2, 1.25, 0.9, 0.8];

/** @type {Generator} */
export const quaternionNonNormalise = {
  id: 'quaternion-non-normalise',
  topic: 'quaternion-avantages',
  chapter: 2,
  title: 'Un quaternion non unitaire pris pour une rotation',
  kind: 'number',
  make(seed, core) {
    const g = rng(seed);
    const k = g.pick(DRIFTS);
    const unit = euler(core, niceEuler(g));
    const q = core.quatMultiply([k, 0, 0, 0], unit);
    const square = core.quatDot(q, q);
    const norm = core.quatNorm(q);
    const mistakes = [
      {
        value: norm,
        reason: 'norme',
        message: 'C’est ‖q‖ : q p q* multiplie par q à gauche et par q* à droite, chacun de norme ‖q‖, donc par ‖q‖².',
      },
      { value: 1, reason: 'sans-normaliser', message: 'Seul q p q⁻¹ garde les longueurs : q* n’est l’inverse de q que si ‖q‖ = 1.' },
    ];
    return {
      statement: `Un programme tourne les points par $\\mathbf{p}' = \\mathbf{q}\\,\\mathbf{p}\\,\\mathbf{q}^*$, une formule écrite pour des quaternions unitaires. Après une longue suite de produits, $\\mathbf{q} = ${quat(q)}$. Par quel nombre la longueur de chaque vecteur tourné est-elle multipliée ?`,
      expected: square,
      options: { tol: 2e-3 },
      format: 'un nombre, par exemple 1,21',
      answer: txt(square, 4),
      hints: [
        'La norme d’un produit est le produit des normes, et $\\lVert\\mathbf{q}^*\\rVert = \\lVert\\mathbf{q}\\rVert$.',
        '$\\lVert\\mathbf{q}\\rVert^2 = w^2 + x^2 + y^2 + z^2$.',
      ],
      solution: `$\\lVert\\mathbf{q}\\,\\mathbf{p}\\,\\mathbf{q}^*\\rVert = \\lVert\\mathbf{q}\\rVert^2 \\lVert\\mathbf{p}\\rVert$, avec $\\lVert\\mathbf{q}\\rVert^2 = ${num(square)}$ : les vecteurs sont tournés et multipliés par $${num(square)}$. Diviser $\\mathbf{q}$ par sa norme, $${num(norm)}$, répare la dérive sans changer la rotation.`,
      mistakes,
      checks: {
        accepted: [txt(square, 3)],
        rejected: [txt(square + 0.05, 4)],
        mistakes: mistakes.map((m) => ({ text: txt(m.value, 4), reason: m.reason })),
      },
    };
  },
};

/** @type {Generator} */
export const inverseEnEuler = {
  id: 'inverse-en-euler',
  topic: 'comparaison',
  chapter: 2,
  title: 'L’inverse d’une orientation en angles d’Euler',
  kind: 'orientation',
  make(seed, core) {
    const g = rng(seed);
    const e = niceEuler(g);
    const q = euler(core, e);
    const inverse = core.quatConjugate(q);
    const canon = eulerOf(core, inverse);
    const opposite = euler(core, [-e[0], -e[1], -e[2]]);
    // the opposite triple is named only where it is another orientation than the answer
    const far = core.quatAngle(opposite, inverse) > core.radians(5);
    return {
      statement: `L’avion est dans l’orientation $${eulerTex(e, 0)}$ (cap, tangage, roulis). Donnez des angles d’Euler $(h\\ ;\\ p\\ ;\\ b)$, en degrés, de la rotation inverse, celle qui le ramène à l’orientation de référence.`,
      expected: inverse,
      options: { form: 'euler', tolRad: core.radians(1) },
      format: '(h ; p ; b) en degrés',
      answer: eulerTxt(canon),
      hints: [
        'L’inverse de « h, puis p, puis b » est « −b, puis −p, puis −h » : l’ordre s’inverse, et le cours applique toujours h, puis p, puis b.',
        'Passez par le quaternion : $\\mathbf{q}^{-1} = \\mathbf{q}^*$, puis revenez aux angles d’Euler.',
      ],
      solution: `$\\mathbf{q} = ${quat(q)}$, donc $\\mathbf{q}^* = ${quat(inverse)}$, dont les angles canoniques sont $${eulerTex(canon)}$. Le triplet opposé $${eulerTex([-e[0], -e[1], -e[2]], 0)}$ applique les trois rotations inverses dans le mauvais ordre.`,
      mistakes: far
        ? [
            {
              value: opposite,
              reason: 'triplet-oppose',
              message: 'Le triplet opposé garde l’ordre h, p, b : l’inverse demande l’ordre inverse, b, p, h.',
            },
          ]
        : [],
      compare: eulerView(core),
      checks: {
        accepted: [eulerTxt(canon, 1)],
        rejected: [eulerTxt([canon[0], canon[1] + 10, canon[2]])],
        mistakes: far ? [{ text: eulerTxt([-e[0], -e[1], -e[2]], 0), reason: 'triplet-oppose' }] : [],
      },
    };
  },
};

/** The bank of chapter 2, in the order of the course. */

// ——— lesson 18 (quaternion-matrice), topics quaternion-vers-matrice and matrice-vers-quaternion:
// one cell of the matrix of a quaternion, and the component the largest-component method roots ———

/** Unit axes (normalized by the core) and their TeX, for the rotations of lesson 18. */
const AXES_18 = [
  { n: [1, 0, 0], tex: '(1\\ ;\\ 0\\ ;\\ 0)' },
  { n: [0, 1, 0], tex: '(0\\ ;\\ 1\\ ;\\ 0)' },
  { n: [0, 0, 1], tex: '(0\\ ;\\ 0\\ ;\\ 1)' },
  { n: [1, 1, 0], tex: '(1\\ ;\\ 1\\ ;\\ 0)' },
  { n: [0, 1, 1], tex: '(0\\ ;\\ 1\\ ;\\ 1)' },
  { n: [1, 0, -1], tex: '(1\\ ;\\ 0\\ ;\\ -1)' },
  { n: [1, 1, 1], tex: '(1\\ ;\\ 1\\ ;\\ 1)' },
];

/** @type {Generator} */
export const celluleDUnQuaternion = {
  id: 'cellule-d-un-quaternion',
  topic: 'quaternion-vers-matrice',
  chapter: 2,
  title: 'Une cellule de la matrice d’un quaternion',
  kind: 'number',
  make(seed, core) {
    const g = rng(seed);
    // an off-diagonal cell, clear of its transposed neighbour (whose w term has the other sign)
    let q, M, k, t;
    do {
      q = euler(core, niceEuler(g));
      M = core.quaternionToMatrix(q);
      k = g.pick([1, 2, 3, 5, 6, 7]);
      t = 3 * (k % 3) + Math.floor(k / 3);
    } while (Math.abs(M[k] - M[t]) < 0.05);
    const [i, j] = [Math.floor(k / 3) + 1, (k % 3) + 1];
    const formula = Q_CELLS[k].tex;
    return {
      statement: `Pour le quaternion unitaire $\\mathbf{q} = ${quat(q)}$ (repère main gauche, vecteurs-lignes), donnez la cellule $${CELL_TEX[k]}$ de sa matrice $M$ (ligne ${i}, colonne ${j}), à 0,001 près.`,
      expected: M[k],
      options: { tol: 1e-3 },
      format: 'un nombre décimal, par exemple −0,3536',
      answer: txt(M[k]),
      hints: [
        'Hors de la diagonale, chaque cellule est le double d’un produit de deux composantes parmi $x$, $y$, $z$, plus ou moins le double d’un produit par $w$.',
        `$${CELL_TEX[k]} = ${formula}$.`,
      ],
      solution: `$${CELL_TEX[k]} = ${formula} = ${num(M[k])}$, d’après $M = ${mat(M)}$.`,
      mistakes: [
        {
          value: M[t],
          reason: 'transposee',
          message: `C’est ${CELL_TXT[t]}, la cellule de la transposée (la matrice des vecteurs-colonnes, celle de q*) : le terme en w y a l’autre signe.`,
        },
      ],
      checks: {
        accepted: [txt(M[k], 3)],
        rejected: [txt(M[k] + 0.1)],
        mistakes: [{ text: txt(M[t]), reason: 'transposee' }],
      },
    };
  },
};

/** @type {Generator} */
export const plusGrandCarre = {
  id: 'plus-grand-carre',
  topic: 'matrice-vers-quaternion',
  chapter: 2,
  title: 'La composante choisie par la méthode du plus grand carré',
  kind: 'number',
  make(seed, core) {
    const g = rng(seed);
    // one seed in two close to a half turn, where the trace's w is small or zero
    const axis = g.pick(AXES_18);
    const theta = g.next() < 0.5 ? g.pick([150, 160, 170, 180]) : g.pick([40, 60, 90, 120]);
    const q = core.quatFromAxisAngle(new Float64Array(axis.n), core.radians(theta));
    const M = core.quaternionToMatrix(q);
    const c = readCandidates(core.matrixToQuaternionCandidates(M));
    const chosen = core.matrixToQuaternion(M);
    const name = Q_NAMES[c.chosen];
    const value = Math.abs(chosen[c.chosen]);
    const traceW = Math.abs(chosen[0]);
    const trap = c.chosen !== 0 && Math.abs(traceW - value) > 0.05;
    return {
      statement: `Par la méthode du plus grand carré, on convertit en quaternion la matrice de rotation $M = ${mat(M)}$ (vecteurs-lignes). Quelle composante prend-on pour racine, et que vaut-elle ? Donnez sa valeur, positive, à 0,001 près.`,
      expected: value,
      options: { tol: 1e-3 },
      format: 'un nombre décimal, par exemple 0,9659',
      answer: txt(value),
      hints: [
        '$4w^2 = m_{11} + m_{22} + m_{33} + 1$, $4x^2 = m_{11} - m_{22} - m_{33} + 1$, $4y^2 = -m_{11} + m_{22} - m_{33} + 1$, $4z^2 = -m_{11} - m_{22} + m_{33} + 1$.',
        'Prenez le plus grand des quatre carrés, puis sa racine.',
      ],
      solution: `Les quatre carrés valent $w^2 = ${num(c.squares[0])}$, $x^2 = ${num(c.squares[1])}$, $y^2 = ${num(c.squares[2])}$, $z^2 = ${num(c.squares[3])}$ ; le plus grand est $${name}^2$, donc $${name} = ${num(value)}$ (rotation de $${deg(theta, 0)}$ autour de $${axis.tex}$).`,
      mistakes: trap
        ? [
            {
              value: traceW,
              reason: 'trace-seule',
              message: 'C’est w, tiré de la trace : il faut d’abord comparer les quatre carrés et prendre le plus grand.',
            },
          ]
        : [],
      checks: {
        accepted: [txt(value, 3)],
        rejected: [txt(value + 0.1)],
        mistakes: trap ? [{ text: txt(traceW), reason: 'trace-seule' }] : [],
      },
    };
  },
};

export const CHAPITRE_2 = [
  nezAvion,
  orienterAvion,
  canoniqueEuler,
  matriceEnEuler,
  quaternionAxeAngle,
  inverseQuaternion,
  produitQuaternions,
  rotationVecteur,
  differenceOrientations,
  angleEntreOrientations,
  puissanceQuaternion,
  slerpEnT,
  nlerpVitesse,
  quelleRepresentation,
  eulerEnMatrice,
  eulerEnQuaternion,
  quaternionEnEuler,
  quaternionEnMatrice,
  matriceEnQuaternion,
  gramSchmidt,
  roulisAuBlocage,
  pointLerp,
  capWrapPi,
  tripletQuelconque,
  aliasEulerChoix,
  directionOuOrientation,
  deplacementEntreOrientations,
  angleDUnQuaternion,
  opposeDUnQuaternion,
  normaliserUnQuaternion,
  produitAPuisB,
  vecteurAPuisB,
  logarithmeQuaternion,
  angleDUnePuissance,
  nlerpVitesseMilieu,
  celluleDeM,
  angleDUneMatrice,
  differenceRepereObjet,
  produitScalaireQuaternions,
  celluleDUnQuaternion,
  plusGrandCarre,
  composanteDeQ,
  tangageDUnQuaternion,
  quaternionVersThreejs,
  quaternionNonNormalise,
  inverseEnEuler,
];
