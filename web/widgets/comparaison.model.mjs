// @ts-check
// comparaison: the comparison table of the three representations (rows = tasks, columns =
// matrix, Euler angles, quaternion), the chosen row marked with aria-current; choosing a row
// runs that task on the three, side by side: three planes (matrix, Euler, quaternion) and a
// readout per representation, every number from the core. One slider s sets the heading of the
// orientation a = (h ; 30° ; 20°) the tasks work on.
import { fr } from '../format.mjs';
import { num4, quat4, tuple4 } from './quaternion-products.mjs';
import { PLANE, planeSvg } from './plane.mjs';
import { axes3d, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ tache: string, s: number }} S  the task (a row of the table) and the heading slider */

const NB = '\u00a0';

/** The table: id, task, then what the matrix, the Euler angles and the quaternion offer. */
export const TASKS = /** @type {const} */ ([
  ['tourner', 'Tourner des points', 'v·M, 9 multiplications', 'passer d’abord par M', `q p q⁻¹, 15 multiplications`],
  ['concatener', 'Concaténer', 'Ma·Mb, 27 multiplications', 'pas de formule directe', 'b·a, 16 multiplications'],
  ['inverser', 'Inverser', 'Mᵀ, rien à calculer', `(−b${NB}; −p${NB}; −h), ordre inversé`, 'q*, trois signes'],
  ['interpoler', 'Interpoler', 'pas cellule par cellule', 'possible, chemin faussé', 'slerp, lisse'],
  ['lire', 'Lire par un humain', 'difficile', 'immédiat', 'très difficile'],
  ['stocker', 'Stocker', '9 nombres', '3 nombres', '4 nombres'],
  ['unicite', 'Unicité', 'oui', 'non, des alias', 'deux, q et −q'],
  ['validite', 'Validité', 'invalide hors des 6 contraintes', 'toujours valide', 'invalide si ‖q‖ ≠ 1'],
]);

/** The second orientation of the concatenation: a quarter turn about the world's x axis. */
const B_TURN = 90;

/** q = h·p·b for angles in degrees. */
const euler = (/** @type {Core} */ core, /** @type {ArrayLike<number>} */ e) =>
  core.eulerToQuaternion(core.radians(e[0]), core.radians(e[1]), core.radians(e[2]));
/** Angles in degrees with one decimal: (120,0° ; 60,0° ; 150,0°). */
const degrees3 = (/** @type {ArrayLike<number>} */ e) => `(${Array.from(e, (x) => `${fr(x, 1, { fixed: true })}°`).join(`${NB}; `)})`;
/** An Euler triple in radians, in degrees. */
const tripleDeg = (/** @type {Core} */ core, /** @type {ArrayLike<number>} */ e) => degrees3(Array.from(e, (x) => core.degrees(x)));
/** A matrix row by row. */
const rows3 = (/** @type {ArrayLike<number>} */ M) => [0, 1, 2].map((i) => tuple4(Array.from(M).slice(3 * i, 3 * i + 3))).join(' ');
/** The orientation a of the state, in degrees: (h ; 30° ; 20°), h from −180° to 180°. */
export const tripleOf = (/** @type {S} */ s) => [Math.min(100, Math.max(0, s.s)) * 3.6 - 180, 30, 20];

/**
 * A task run on the three representations: the quaternion each panel is drawn with, and the
 * three readouts (label, text) and a summary.
 * @typedef {{ q: [Float64Array, Float64Array, Float64Array], notes: [string, string, string], cells: [[string, string], [string, string], [string, string]], bilan: string }} Run
 */

/** @type {Record<string, (e: number[], core: Core) => Run>} */
const RUN = {
  tourner(e, core) {
    const q = euler(core, e);
    const M = core.quaternionToMatrix(q);
    const v = new Float64Array(PLANE.nose);
    const fromEuler = core.eulerToMatrix(core.radians(e[0]), core.radians(e[1]), core.radians(e[2]));
    return {
      q: [q, q, q],
      notes: ['v·M', 'M d’abord', 'q p q⁻¹'],
      cells: [
        ['matrice : le nez (0 ; 0 ; 1,65) par v·M', tuple4(core.matrixApply(M, v))],
        ['Euler : convertir en M, puis v·M', tuple4(core.matrixApply(fromEuler, v))],
        ['quaternion : q p q⁻¹', tuple4(core.quatRotateVector(q, v))],
      ],
      bilan: 'le même point trois fois ; seule la matrice le donne en 9 multiplications, les angles d’Euler doivent d’abord la construire',
    };
  },
  concatener(e, core) {
    const qa = euler(core, e);
    const qb = core.quatFromAxisAngle(new Float64Array([1, 0, 0]), core.radians(B_TURN));
    const M = core.matrixMultiply(core.quaternionToMatrix(qa), core.quaternionToMatrix(qb));
    const eb = core.quaternionToEuler(qb);
    const sum = [0, 1, 2].map((i) => core.radians(e[i]) + eb[i]);
    const qsum = core.eulerToQuaternion(sum[0], sum[1], sum[2]);
    const ba = core.quatMultiply(qb, qa);
    return {
      q: [core.matrixToQuaternion(M), qsum, ba],
      notes: ['Ma·Mb', 'somme des angles : faux', 'b·a'],
      cells: [
        ['matrice : a puis b = Ma·Mb', rows3(M)],
        [
          'Euler : la somme des triplets, une autre orientation',
          `${tripleDeg(core, sum)}, à ${fr(core.degrees(core.quatAngle(qsum, ba)), 1, { fixed: true })}° de la bonne`,
        ],
        ['quaternion : a puis b = b·a', quat4(ba)],
      ],
      bilan: `b est un quart de tour autour de x du monde ; la matrice et le quaternion composent en un produit, les angles d’Euler ne s’additionnent pas : il faut passer par M ou q, qui donnent ${tripleDeg(core, core.quaternionToEuler(ba))}`,
    };
  },
  inverser(e, core) {
    const q = euler(core, e);
    const M = core.quaternionToMatrix(q);
    const inv = core.quatConjugate(q);
    const back = core.quaternionToEuler(inv);
    return {
      q: [core.matrixToQuaternion(core.matrixTranspose(M)), core.eulerToQuaternion(back[0], back[1], back[2]), inv],
      notes: ['Mᵀ', '(−b ; −p ; −h)', 'q*'],
      cells: [
        ['matrice : Mᵀ', rows3(core.matrixTranspose(M))],
        [`Euler : (−b${NB}; −p${NB}; −h) dans l’ordre b, p, h, réécrit en h, p, b`, tripleDeg(core, back)],
        ['quaternion : q*', quat4(inv)],
      ],
      bilan: `la même rotation inverse trois fois ; le triplet opposé ${degrees3(e.map((x) => -x))} dans l’ordre h, p, b en est une autre, à ${fr(
        core.degrees(
          core.quatAngle(
            euler(
              core,
              e.map((x) => -x),
            ),
            inv,
          ),
        ),
        1,
        { fixed: true },
      )}°`,
    };
  },
  interpoler(e, core) {
    const I = new Float64Array([1, 0, 0, 0]);
    const q = euler(core, e);
    const M = core.quaternionToMatrix(q);
    const mid = Float64Array.from(core.quaternionToMatrix(I), (x, i) => core.lerp(x, M[i], 0.5));
    const eMid = core.lerpEuler(new Float64Array(3), new Float64Array(e.map((x) => core.radians(x))), 0.5, false);
    const qs = core.slerp(I, q, 0.5);
    return {
      q: [core.matrixToQuaternion(core.orthonormalize(mid)), core.eulerToQuaternion(eMid[0], eMid[1], eMid[2]), qs],
      notes: ['dessinée après Gram-Schmidt', 'angle par angle', 'slerp'],
      cells: [
        [
          'matrice : moyenne des cellules, écart à l’orthonormalité',
          `${num4(core.matrixOrthonormalityError(mid))}, déterminant ${num4(core.matrixDeterminant(mid))} : pas une rotation`,
        ],
        [
          'Euler : milieu angle par angle, écart au milieu de slerp',
          `${tripleDeg(core, eMid)}, à ${fr(core.degrees(core.quatAngle(core.eulerToQuaternion(eMid[0], eMid[1], eMid[2]), qs)), 1, { fixed: true })}°`,
        ],
        [
          'quaternion : slerp à t = ½, rotation faite',
          `${quat4(qs)}, ${fr(core.degrees(core.quatAngle(I, qs)), 1, { fixed: true })}° sur ${fr(core.degrees(core.quatAngle(I, q)), 1, { fixed: true })}°`,
        ],
      ],
      bilan: 'le milieu entre l’orientation de référence et a : seul slerp donne une rotation à mi-chemin',
    };
  },
  lire(e, core) {
    const q = euler(core, e);
    return {
      q: [q, q, q],
      notes: ['9 cosinus', 'trois angles', 'demi-angles'],
      cells: [
        ['matrice : ses lignes, les axes de l’avion', rows3(core.quaternionToMatrix(q))],
        ['Euler : cap, tangage, roulis', degrees3(e)],
        ['quaternion', quat4(q)],
      ],
      bilan: 'la même orientation écrite trois fois ; seuls les angles d’Euler se lisent sans calcul',
    };
  },
  stocker(e, core) {
    const q = euler(core, e);
    return {
      q: [q, q, q],
      notes: ['9 nombres', '3 nombres', '4 nombres'],
      cells: [
        ['matrice : 9 nombres, 36 octets en flottants de 4 octets', Array.from(core.quaternionToMatrix(q), num4).join(`${NB}; `)],
        ['Euler : 3 nombres, 12 octets', degrees3(e)],
        ['quaternion : 4 nombres, 16 octets', quat4(q)],
      ],
      bilan: 'trois degrés de liberté : Euler en stocke le minimum, le quaternion un nombre de plus, la matrice six de plus',
    };
  },
  unicite(e, core) {
    const q = euler(core, e);
    const alias = [e[0] + 180, 180 - e[1], e[2] + 180];
    const qa = euler(core, alias);
    return {
      q: [q, qa, core.quatNegate(q)],
      notes: ['une seule', 'un alias', '−q'],
      cells: [
        ['matrice : une seule pour cette orientation', rows3(core.quaternionToMatrix(q))],
        [
          'Euler : un alias (h + 180° ; 180° − p ; b + 180°), même matrice à',
          `${degrees3(alias)}, ${num4(Math.max(...Array.from(core.quaternionToMatrix(qa), (x, i) => Math.abs(x - core.quaternionToMatrix(q)[i]))))} près`,
        ],
        ['quaternion : q et −q', `${quat4(q)} et ${quat4(core.quatNegate(q))}`],
      ],
      bilan: 'une orientation, une matrice ; une infinité de triplets (la forme canonique en choisit un) ; exactement deux quaternions',
    };
  },
  validite(e, core) {
    const q = euler(core, e);
    const M = core.quaternionToMatrix(q);
    const bad = Float64Array.from(M, (x, i) => (i === 0 ? x + 0.2 : x));
    const big = core.quatMultiply(new Float64Array([1.1, 0, 0, 0]), q);
    const any = [e[0] + 400, e[1] + 120, e[2] - 30];
    return {
      q: [core.matrixToQuaternion(core.orthonormalize(bad)), euler(core, any), big],
      notes: ['m11 + 0,2', 'tout triplet', '‖q‖ = 1,1'],
      cells: [
        [
          'matrice : m11 augmenté de 0,2, écart à l’orthonormalité',
          `${num4(core.matrixOrthonormalityError(bad))}, déterminant ${num4(core.matrixDeterminant(bad))} : plus une rotation`,
        ],
        [
          'Euler : un triplet quelconque, écart de sa matrice',
          `${degrees3(any)}, ${num4(core.matrixOrthonormalityError(core.eulerToMatrix(core.radians(any[0]), core.radians(any[1]), core.radians(any[2]))))} : une rotation`,
        ],
        ['quaternion : 1,1 q, norme', `${num4(core.quatNorm(big))} : à diviser par sa norme`],
      ],
      bilan:
        'neuf nombres quelconques ne font presque jamais une rotation, quatre doivent être normalisés, trois sont toujours une orientation',
    };
  },
};

/** The task of the state (an unknown id, from a hand-made link, falls back on the first). */
export function runTask(/** @type {S} */ state, /** @type {Core} */ core) {
  return (RUN[state.tache] ?? RUN.tourner)(tripleOf(state), core);
}

/** The index of the state's row in the table. */
const rowOf = (/** @type {S} */ s) =>
  Math.max(
    0,
    TASKS.findIndex((t) => t[0] === s.tache),
  );

/** @type {import('./types').Model<S, { matrice: Float64Array, euler: Float64Array, quaternion: Float64Array }>} */
const model = {
  id: 'comparaison',
  title: 'Matrices, angles d’Euler, quaternions\u00a0: chaque tâche sur les trois',
  layout: 'wide',
  fields: {
    tache: {
      kind: 'choice',
      label: 'La tâche (une ligne du tableau)',
      values: TASKS.map((t) => t[0]),
      labels: Object.fromEntries(TASKS.map((t) => [t[0], t[1]])),
      default: 'tourner',
    },
    s: {
      kind: 'range',
      label: 's, de 0 à 100\u00a0: le cap h = 3,6 s − 180° de l’orientation a = (h\u00a0; 30°\u00a0; 20°)',
      min: 0,
      max: 100,
      step: 1,
      default: 60,
      integer: true,
    },
  },

  compute(state, core) {
    const [matrice, euler_, quaternion] = runTask(state, core).q;
    return { matrice, euler: euler_, quaternion };
  },

  readouts(state, core) {
    const run = runTask(state, core);
    /** @type {import('./types').Readout[]} */
    const list = [
      {
        key: 'tableau',
        label: 'Le tableau comparatif (la ligne choisie est marquée)',
        kind: 'table',
        head: ['tâche', 'matrice', 'Euler', 'quaternion'],
        rows: TASKS.map((t) => [t[1], t[2], t[3], t[4]].map((c) => c.replace(/ ([:;])/g, `${NB}$1`))),
        active: rowOf(state),
      },
      { key: 'a', label: 'a = (h ; 30° ; 20°)'.replace(/ ;/g, `${NB};`), kind: 'value', text: degrees3(tripleOf(state)) },
      ...['matrice', 'euler', 'quaternion'].map((key, i) => ({
        key,
        label: run.cells[i][0],
        kind: /** @type {const} */ ('value'),
        text: run.cells[i][1],
      })),
      { key: 'bilan', label: 'Ce que montre la ligne', kind: 'value', text: run.bilan },
    ];
    return list.map((r) => ({ ...r, label: r.label.replace(/ ([:;])/g, `${NB}$1`), text: r.text?.replace(/ ([:;])/g, `${NB}$1`) }));
  },

  describe(state, core) {
    const run = runTask(state, core);
    const task = TASKS[rowOf(state)][1];
    return `Tâche « ${task} » : trois avions côte à côte, tournés par la matrice (${run.notes[0]}), par les angles d’Euler (${run.notes[1]}) et par le quaternion (${run.notes[2]}). ${run.bilan}.`
      .replace(/ ([:;])/g, `${NB}$1`)
      .replace(/« | »/g, (m) => (m === '« ' ? `«${NB}` : `${NB}»`));
  },

  poster(state, core) {
    const run = runTask(state, core);
    let body = '';
    ['matrice', 'Euler', 'quaternion'].forEach((name, i) => {
      const project = view3d(core, { scale: 36, cx: 75 + 150 * i, cy: 140 });
      body += axes3d(project, 1.4) + planeSvg(core, core.quatNormalize(run.q[i]), project);
      body += text([20 + 150 * i, 24], name);
    });
    body += text([10, 270], 'Repère main gauche, y vers le haut');
    return svgDocument(450, 280, `Tâche ${TASKS[rowOf(state)][1]}\u00a0: matrice, Euler et quaternion côte à côte`, body);
  },
};

export default model;
