// @ts-check
// convertisseur: the rotation lab. One orientation, four editable representations: three Euler
// angles in any convention of the switcher (euler-systems.mjs), a matrix of 9 typed cells, a
// quaternion of 4 typed numbers, an axis and an angle; plus a field where a whole matrix or
// quaternion is pasted. The quaternion q is the state's truth (normalized): a reader's change of
// any representation carries the others, from the core (the model's `carry`). A matrix that is
// not a rotation, a zero quaternion, a zero axis or a malformed entry is refused in French and
// changes nothing. Lines of code for three.js, glam and Unity are shown and copied.
import { fr, frDeg, frQuat } from '../format.mjs';
import { cellsText, conversionPoster, f4, gapText, notRotation } from './conversion.mjs';
import { CONVENTION_FIELDS, conventionReadouts, howApplied, lettersOf, systemOf } from './euler-systems.mjs';
import { glamCode, quatFromSystem, representations, roundTrips, systemDegrees, threeCode, unityCode } from './rotation-lab.mjs';

/** @typedef {import('./types').Core} Core */
/**
 * @typedef {{ systeme: string, ordre: string, a1: number, a2: number, a3: number, M: number[],
 *   q: number[], aa: number[], coller: string }} S
 */

const NBSP = '\u00a0';
const SIX = (/** @type {number} */ x) => Math.round(x * 1e6) / 1e6 + 0;

/** The starting orientation: (h ; p ; b) = (30° ; 45° ; 60°) of the course. */
const START_Q = [0.822363, 0.43968, 0.02226, 0.360423];

/** Why a typed quaternion is refused, or '' (a zero quaternion is no rotation). */
export function notQuaternion(/** @type {Core} */ core, /** @type {number[]} */ q) {
  return core.quatNorm(new Float64Array(q)) < 1e-9
    ? `Le quaternion nul [0${NBSP}; 0${NBSP}; 0${NBSP}; 0] ne représente aucune rotation${NBSP}: il n’a pas de direction à normaliser. Il est refusé${NBSP}; l’orientation ne change pas.`
    : '';
}

/** Why a typed axis is refused, or '' (the zero vector has no direction). */
export function notAxis(/** @type {number[]} */ aa) {
  return aa[0] === 0 && aa[1] === 0 && aa[2] === 0
    ? `L’axe (0${NBSP}; 0${NBSP}; 0) n’a pas de direction${NBSP}: aucune rotation ne tourne autour de lui. Il est refusé${NBSP}; l’orientation ne change pas.`
    : '';
}

/** The unit quaternion of the state (identity, and why, when a link carries a bad one). */
export function orientationOf(/** @type {S} */ state, /** @type {Core} */ core) {
  const q = Array.isArray(state.q) && state.q.length === 4 && state.q.every(Number.isFinite) ? state.q : [0, 0, 0, 0];
  if (notQuaternion(core, q)) return { q: new Float64Array([1, 0, 0, 0]), bad: true };
  return { q: core.quatNormalize(new Float64Array(q)), bad: false };
}

/**
 * Every field of the state for the unit quaternion q, from the core (6 decimals, what a link
 * keeps): the matrix, the axis and angle, the chosen system's three angles in degrees.
 * @param {Core} core
 * @param {Float64Array} q
 * @param {Pick<S, 'systeme' | 'ordre'>} conv
 */
export function fieldsOf(core, q, conv) {
  const r = representations(core, q);
  const { degrees } = systemDegrees(core, r.M, conv.systeme, conv.ordre);
  return {
    M: Array.from(r.M, SIX),
    aa: [...r.axis, r.angle].map(SIX),
    a1: SIX(degrees[0]),
    a2: SIX(degrees[1]),
    a3: SIX(degrees[2]),
  };
}

/**
 * What the readout says of a pasted text that was read: applied when the orientation is the
 * pasted one (up to the sign of q), else read but not applied (a link's q comes first).
 * @param {{ q: Float64Array, what: string }} pasted
 * @param {Record<string, any>} state
 * @param {Core} core
 */
function pastedText(pasted, state, core) {
  const name = pasted.what === 'matrice' ? 'Matrice lue' : 'Quaternion lu';
  const applied = core.quatAngle(pasted.q, core.quatNormalize(new Float64Array(state.q))) < 1e-6;
  const done = pasted.what === 'matrice' ? 'appliquée' : 'appliqué';
  return applied
    ? `${name} et ${done}${NBSP}: les autres représentations suivent.`
    : `${name}, mais non ${done}${NBSP}: l’orientation est celle du quaternion q du lien.`;
}

/**
 * A pasted text read by the core: a matrix (rows separated by « | », entries by « ; » or
 * spaces) when it has a « | », else a quaternion; the unit q it gives, or the French reason.
 * @param {Core} core
 * @param {string} text
 * @returns {{ q: Float64Array, what: string } | { error: string } | null}
 */
export function readPasted(core, text) {
  if (!text.trim()) return null;
  const matrix = text.includes('|');
  let values;
  try {
    values = Array.from(core.parseValues(text, matrix ? 3 : 2, 0));
  } catch (e) {
    const message = String(/** @type {Error} */ (e).message ?? e).replace(/^parseValues\u00a0: «\u00a0.*?\u00a0» /, 'Le texte collé ');
    return { error: `${message} Rien n’a changé.` };
  }
  if (matrix) {
    const why = notRotation(core, values);
    if (why) return { error: why.replace('la figure garde la matrice précédente', 'rien n’a changé') };
    return { q: core.matrixToQuaternion(core.orthonormalize(new Float64Array(values))), what: 'matrice' };
  }
  const why = notQuaternion(core, values);
  if (why) return { error: why };
  return { q: core.quatNormalize(new Float64Array(values)), what: 'quaternion' };
}

/**
 * The unit quaternion a reader's patch stands for, or null when it changes no orientation (a
 * refused paste, a change of the convention read).
 * @param {Partial<S>} patch
 * @param {S} state
 * @param {Core} core
 */
function patchedQuaternion(patch, state, core) {
  const next = { ...state, ...patch };
  if ('coller' in patch) {
    const r = readPasted(core, String(patch.coller));
    return r && 'q' in r ? { q: r.q, pasted: true } : null;
  }
  if (patch.q) return notQuaternion(core, patch.q) ? null : { q: core.quatNormalize(new Float64Array(patch.q)) };
  if (patch.M) return notRotation(core, patch.M) ? null : { q: core.matrixToQuaternion(core.orthonormalize(new Float64Array(patch.M))) };
  if (patch.aa) {
    if (notAxis(patch.aa)) return null;
    return { q: core.quatFromAxisAngle(new Float64Array(patch.aa.slice(0, 3)), core.radians(patch.aa[3])) };
  }
  if ('a1' in patch || 'a2' in patch || 'a3' in patch) {
    return { q: quatFromSystem(core, next.systeme, next.ordre, [next.a1, next.a2, next.a3]), keepAngles: true };
  }
  return null;
}

/**
 * The representations of a state (a hand-written link) that do not describe q's orientation
 * (up to 5 × 10⁻³ rad: the sliders carry angles to 0,1°): their French names. A refused one (checked by
 * its field) is not listed here.
 * @param {S} state
 * @param {Float64Array} q
 * @param {Core} core
 */
export function disagreeing(state, q, core) {
  const off = (/** @type {Float64Array | null} */ r) => r !== null && core.quatAngle(r, q) > 5e-3;
  const names = [];
  if (!notRotation(core, state.M) && off(core.matrixToQuaternion(core.orthonormalize(new Float64Array(state.M)))))
    names.push('la matrice M');
  if (!notAxis(state.aa) && off(core.quatFromAxisAngle(new Float64Array(state.aa.slice(0, 3)), core.radians(state.aa[3]))))
    names.push('l’axe et l’angle');
  if (off(quatFromSystem(core, state.systeme, state.ordre, [state.a1, state.a2, state.a3]))) names.push('les trois angles');
  return names;
}

/** A quaternion, 4 decimals, the course's way: [w (x y z)] with « ; ». */
const quatText = (/** @type {ArrayLike<number>} */ q) => frQuat(q, 4, { fixed: true });
const deg2 = (/** @type {number} */ x) => frDeg(x, 2);

/** The conversion each representation comes from, and the lesson that explains it. */
const named = (/** @type {string} */ t) => `leçon «${NBSP}${t}${NBSP}»`;
const CONVERSIONS = [
  ['Matrice M', 'quaternionToMatrix(q)', 'matrixToQuaternion(M), la plus grande composante', named('Du quaternion à la matrice')],
  ['Angles du cours', 'quaternionToEuler(q)', 'eulerToQuaternion(h, p, b) = h·p·b', named('Des angles d’Euler au quaternion')],
  [
    'Autres conventions',
    'matrixToEulerOrder(M, ordre, repère)',
    'le produit des trois rotations autour des axes de la convention',
    named('Les angles d’Euler'),
  ],
  ['Axe et angle', 'quatToAxisAngle(q)', `quatFromAxisAngle(n, θ) = [cos θ/2${NBSP}; sin θ/2 n̂]`, named('Les quaternions')],
];

/**
 * A copy action: the line of code for a library, with a decimal point (it is code).
 * @param {string} id
 * @param {string} name
 * @param {(core: Core, q: Float64Array) => string} code
 * @returns {import('./types').Action<S>}
 */
function copyCode(id, name, code) {
  return {
    id,
    label: `Copier pour ${name}`,
    copy(state, core) {
      const text = code(core, orientationOf(state, core).q);
      return {
        text,
        done: `Copié${NBSP}: le code ${name} de cette orientation (nombres avec un point décimal, comme le veut le code).`,
        refused: `Le presse-papiers est refusé par le navigateur${NBSP}; sélectionnez et copiez ce code ${name}${NBSP}: ${text}`,
      };
    },
  };
}

/**
 * The whole state of an orientation given by Euler angles of the course, in degrees.
 * @param {Core} core
 * @param {S} state
 * @param {number} h
 * @param {number} p
 * @param {number} b
 */
function atEuler(core, state, h, p, b) {
  const q = core.eulerToQuaternion(core.radians(h), core.radians(p), core.radians(b));
  return { q: Array.from(q, SIX), ...fieldsOf(core, q, state), coller: '' };
}

/** @type {import('./types').Model<S, { q: Float64Array, M: Float64Array, e: Float64Array }>} */
const model = {
  id: 'convertisseur',
  title: 'Le convertisseur de rotations',
  fields: {
    systeme: { ...CONVENTION_FIELDS.systeme, label: 'Convention des trois angles', default: 'cours' },
    ordre: { ...CONVENTION_FIELDS.ordre },
    a1: { kind: 'range', label: '1er angle, autour de la 1re lettre (degrés)', min: -180, max: 180, step: 1, default: 30, unit: 'deg' },
    a2: { kind: 'range', label: '2e angle, autour de la 2e lettre (degrés)', min: -180, max: 180, step: 1, default: 45, unit: 'deg' },
    a3: { kind: 'range', label: '3e angle, autour de la 3e lettre (degrés)', min: -180, max: 180, step: 1, default: 60, unit: 'deg' },
    M: {
      kind: 'matrix',
      label: 'Matrice M (lignes = axes de l’objet)',
      default: [0.739199, 0.612372, 0.28033, -0.573223, 0.353553, 0.739199, 0.353553, -0.707107, 0.612372],
      check(values, core) {
        const why = notRotation(core, values);
        if (why) throw new Error(why.replace('la figure garde la matrice précédente', 'l’orientation ne change pas'));
      },
    },
    q: {
      kind: 'quaternion',
      label: 'Quaternion q = [w (x y z)]',
      default: START_Q,
      check(values, core) {
        const why = notQuaternion(core, values);
        if (why) throw new Error(why);
      },
    },
    aa: {
      kind: 'axis-angle',
      label: 'Axe (x\u00a0; y\u00a0; z) et angle θ',
      default: [0.772774, 0.039124, 0.633474, 69.355878],
      check(values) {
        const why = notAxis(values);
        if (why) throw new Error(why);
      },
    },
    coller: {
      kind: 'text',
      label: 'Coller une matrice (lignes séparées par «\u00a0|\u00a0», nombres par «\u00a0;\u00a0») ou un quaternion',
      default: '',
      maxLength: 200,
    },
  },
  groups: [
    { legend: 'Angles d’Euler', keys: ['systeme', 'ordre', 'a1', 'a2', 'a3'] },
    { legend: 'Matrice, quaternion, axe et angle', keys: ['M', 'q', 'aa', 'coller'] },
  ],
  actions: [
    { id: 'pole', label: 'Un pôle\u00a0: tangage 90°', patch: (s, core) => atEuler(core, s, 40, 90, 0) },
    { id: 'demi-tour', label: 'Un demi-tour autour de y', patch: (s, core) => atEuler(core, s, 180, 0, 0) },
    {
      id: 'oppose',
      label: 'Remplacer q par −q',
      patch: (s, core) => ({ q: Array.from(core.quatNegate(orientationOf(s, core).q), SIX), coller: '' }),
    },
    copyCode('copier-three', 'three.js', threeCode),
    copyCode('copier-glam', 'glam', glamCode),
    copyCode('copier-unity', 'Unity', unityCode),
  ],
  layout: 'wide',

  carry(patch, state, core) {
    const next = { ...state, ...patch };
    if (('systeme' in patch || 'ordre' in patch) && !('a1' in patch)) {
      const { q } = orientationOf(state, core);
      const f = fieldsOf(core, q, next);
      return { a1: f.a1, a2: f.a2, a3: f.a3 };
    }
    const found = patchedQuaternion(patch, state, core);
    if (!found) return {};
    const all = { q: Array.from(found.q, SIX), ...fieldsOf(core, found.q, next) };
    /** @type {Partial<S>} */
    const out = found.keepAngles ? { q: all.q, M: all.M, aa: all.aa } : all;
    if (!found.pasted) out.coller = '';
    return out;
  },

  compute(state, core) {
    const { q } = orientationOf(state, core);
    return { q, M: core.quaternionToMatrix(q), e: core.quaternionToEuler(q) };
  },

  readouts(state, core) {
    const { q, bad } = orientationOf(state, core);
    const r = representations(core, q);
    const trips = roundTrips(core, q);
    const pole = Math.abs(r.e[1]) === Math.PI / 2;
    const pasted = readPasted(core, String(state.coller ?? ''));
    const system = systemOf(state.systeme);
    const { letters, degrees } = systemDegrees(core, r.M, state.systeme, state.ordre);
    const { table } = conventionReadouts({ systeme: state.systeme, ordre: state.ordre }, core, r.M);
    const apart = bad ? [] : disagreeing(state, q, core);
    return [
      ...(apart.length
        ? [
            {
              key: 'desaccord',
              label: 'Lien incohérent',
              kind: /** @type {const} */ ('value'),
              text: `${apart.join(', ')} du lien ne ${apart.length > 1 ? 'décrivent' : 'décrit'} pas l’orientation de q${NBSP}: la figure suit q. Modifiez une écriture pour la reprendre.`,
              flag: /** @type {const} */ ('faux'),
            },
          ]
        : []),
      {
        key: 'collage',
        label: 'Texte collé',
        kind: 'value',
        text: bad
          ? `Le lien porte un quaternion nul ou illisible${NBSP}: l’orientation affichée est l’identité.`
          : pasted === null
            ? 'rien de collé'
            : 'error' in pasted
              ? pasted.error
              : pastedText(pasted, state, core),
        flag: pasted && 'error' in pasted ? 'faux' : '',
      },
      {
        key: 'convention',
        label: 'Les trois angles, dans la convention choisie',
        kind: 'value',
        text: `${[...letters].map((l, i) => `${l} = ${deg2(degrees[i])}`).join(`${NBSP}; `)} (${system.name}, ${howApplied(system, lettersOf(system, state.ordre))})`,
      },
      {
        key: 'euler',
        label: '(h\u00a0; p\u00a0; b) canoniques du cours',
        kind: 'value',
        text: `(${Array.from(r.e, (x) => deg2(core.degrees(x))).join(`${NBSP}; `)})${pole ? `${NBSP}: un pôle, p = ±90°, b est fixé à 0 (blocage de cardan)` : ''}`,
      },
      { key: 'M', label: 'M = quaternionToMatrix(q)', kind: 'matrix', cells: cellsText(r.M) },
      { key: 'q', label: 'q normalisé', kind: 'value', text: quatText(q) },
      { key: 'moins-q', label: '−q, la même orientation', kind: 'value', text: quatText(r.minus) },
      {
        key: 'axe',
        label: 'Axe et angle (quatToAxisAngle)',
        kind: 'value',
        text: `n̂ = (${r.axis.map((x) => f4(x)).join(`${NBSP}; `)}), θ = ${deg2(r.angle)}`,
      },
      {
        key: 'conversions',
        label: 'D’où vient chaque représentation',
        kind: 'value',
        text: `${CONVERSIONS.map((r) => `${r[0]}${NBSP}: ${r[1]}${NBSP}; en sens inverse, ${r[2]} (${r[3]})`).join('. ')}.`,
      },
      {
        key: 'retours',
        label: 'Allers-retours depuis q (écart maximal, au signe de q près)',
        kind: 'value',
        text: `matrice ${gapText(trips.matrix)}${NBSP}; angles ${gapText(trips.euler)}${NBSP}; axe et angle ${gapText(trips.axis)}`,
      },
      {
        key: 'code-three',
        label: 'three.js, point décimal (repère main droite, z vers l’observateur)',
        kind: 'value',
        text: threeCode(core, q),
      },
      {
        key: 'code-glam',
        label: 'glam, Rust, point décimal (repère de Bevy, main droite, y en haut)',
        kind: 'value',
        text: glamCode(core, q),
      },
      {
        key: 'code-unity',
        label: 'Unity, C#, point décimal (main gauche, y en haut, z vers l’avant, comme le cours)',
        kind: 'value',
        text: unityCode(core, q),
      },
      ...table,
    ];
  },

  describe(state, core) {
    const { q } = orientationOf(state, core);
    const r = representations(core, q);
    const system = systemOf(state.systeme);
    const { letters, degrees } = systemDegrees(core, r.M, state.systeme, state.ordre);
    const angles = [...letters].map((l, i) => `${l} ${deg2(degrees[i])}`).join(`${NBSP}; `);
    return `L’avion orienté par q = ${quatText(q)}, une rotation de ${deg2(r.angle)} autour de l’axe (${r.axis.map((x) => fr(x, 3)).join(`${NBSP}; `)}), ses axes x′, y′, z′ devant les axes x, y, z du monde (repère main gauche, y vers le haut)${NBSP}; ses trois angles dans la convention ${system.name}${NBSP}: ${angles}.`;
  },

  poster(state, core) {
    const { q } = orientationOf(state, core);
    return conversionPoster(core, core.quaternionToMatrix(q), [], 'L’avion dans l’orientation du convertisseur');
  },
};

export default model;
