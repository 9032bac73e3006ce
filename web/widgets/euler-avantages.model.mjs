// @ts-check
// euler-avantages: any three numbers are an orientation. The plane is oriented by a triple
// (h ; p ; b) taken as it is, however large (a random button draws one); its matrix is always
// a rotation (orthonormality error and determinant from the core); three numbers stored, against
// four for a quaternion and nine for a matrix; and the two weaknesses previewed: the canonical
// form is another triple of the same orientation (aliases), and a canonical pitch of ±90° loses
// a degree of freedom (gimbal lock). Every number from the core.
import { fr, frDeg, frQuat } from '../format.mjs';
import { tripleRadians, tripleText, tripleTextRad, eulerTrail, trailPoints } from './euler-triples.mjs';
import { PLANE, planeOutline, planeSvg } from './plane.mjs';
import { axes3d, polyline, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ h: number, p: number, b: number }} S  heading, pitch, bank in degrees, any values */

/** The fields' bound, in degrees: two turns either way. */
export const LIMIT = 720;

/** A whole number of degrees drawn uniformly in [−720°, 720°]: a triple nobody would choose. */
const anyAngle = () => Math.floor(Math.random() * (2 * LIMIT + 1)) - LIMIT;

/** The triple of the state in radians. */
export const radiansOf = (/** @type {S} */ s, /** @type {Core} */ core) => tripleRadians(core, [s.h, s.p, s.b]);

/** The rows of the storage table: what each representation stores and must satisfy. */
export const STORAGE = [
  ['Euler', '3', 'aucune'],
  ['quaternion', '4', '1\u00a0: ‖q‖ = 1'],
  ['matrice', '9', '6\u00a0: MᵀM = I'],
];

/** Whether the canonical pitch (radians) is at a pole, as the core's canonical form sets it exactly. */
const atPole = (/** @type {Core} */ core, /** @type {number} */ p) => Math.abs(core.degrees(p)) === 90;

/** @type {import('./types').Model<S, { M: Float64Array, q: Float64Array, canon: Float64Array, error: number, det: number, norm: number }>} */
const model = {
  id: 'euler-avantages',
  title: 'Trois nombres quelconques, une orientation',
  fields: {
    h: { kind: 'range', label: 'h, cap (autour de y), de −720° à 720°', min: -LIMIT, max: LIMIT, step: 1, default: 400, unit: 'deg' },
    p: { kind: 'range', label: 'p, tangage (autour de x), de −720° à 720°', min: -LIMIT, max: LIMIT, step: 1, default: 120, unit: 'deg' },
    b: { kind: 'range', label: 'b, roulis (autour de z), de −720° à 720°', min: -LIMIT, max: LIMIT, step: 1, default: -30, unit: 'deg' },
  },
  actions: [
    { id: 'hasard', label: 'Trois nombres au hasard', patch: () => ({ h: anyAngle(), p: anyAngle(), b: anyAngle() }) },
    { id: 'pole', label: 'Tangage à 90°', patch: () => ({ p: 90 }) },
    { id: 'zero', label: 'Remettre à zéro', reset: true, patch: () => ({ h: 0, p: 0, b: 0 }) },
  ],

  compute(state, core) {
    const [h, p, b] = radiansOf(state, core);
    const M = core.eulerToMatrix(h, p, b);
    const q = core.eulerToQuaternion(h, p, b);
    return {
      M,
      q,
      canon: core.canonicalEuler(h, p, b),
      error: core.matrixOrthonormalityError(M),
      det: core.matrixDeterminant(M),
      norm: core.quatNorm(q),
    };
  },

  readouts(state, core) {
    const { M, q, canon, error, det, norm } = model.compute(state, core);
    const given = tripleText([state.h, state.p, state.b]);
    const canonText = tripleTextRad(core, canon);
    const same = canonText === given;
    return [
      { key: 'triplet', label: 'Le triplet saisi (h\u00a0; p\u00a0; b)', kind: 'value', text: given },
      {
        key: 'valide',
        label: 'Est-ce une orientation\u00a0?',
        kind: 'value',
        text: `oui\u00a0: M est une rotation (écart à l’orthonormalité ${fr(error, 4, { fixed: true })}, déterminant ${fr(det, 4, { fixed: true })})`,
      },
      {
        key: 'stockage',
        label: 'Ce que chaque représentation stocke',
        kind: 'table',
        head: ['forme', 'nombres', 'contraintes'],
        rows: STORAGE,
        active: 0,
      },
      {
        key: 'q',
        label: 'q = h·p·b, 4 nombres',
        kind: 'value',
        text: `${frQuat(q, 4, { fixed: true })}, de norme ${fr(norm, 4, { fixed: true })}`,
      },
      {
        key: 'M',
        label: 'M, 9 nombres',
        kind: 'matrix',
        caption: 'Matrice objet vers monde, lignes = axes de l’objet',
        cells: Array.from(M, (v) => fr(v, 4, { fixed: true })),
      },
      {
        key: 'alias',
        label: 'Faiblesse 1, les alias\u00a0: la forme canonique',
        kind: 'value',
        text: same
          ? `${canonText}\u00a0: le triplet est déjà canonique, mais (h + 360°\u00a0; p\u00a0; b) donne la même orientation`
          : `${canonText}\u00a0: un autre triplet pour la même orientation`,
      },
      {
        key: 'blocage',
        label: 'Faiblesse 2, le blocage de cardan',
        kind: 'value',
        text: atPole(core, canon[1])
          ? `tangage canonique ${frDeg(core.degrees(canon[1]), 0)}\u00a0: le cap et le roulis tournent autour du même axe, un degré de liberté est perdu`
          : `tangage canonique ${frDeg(core.degrees(canon[1]), 0)}\u00a0: le blocage survient quand il vaut ±90°`,
      },
    ];
  },

  describe(state, core) {
    const { canon } = model.compute(state, core);
    return `L’avion orienté par le triplet ${tripleText([state.h, state.p, state.b])}, pris tel quel, et le chemin de son nez pendant les trois rotations\u00a0; la même orientation s’écrit ${tripleTextRad(core, canon)} en forme canonique.`;
  },

  poster(state, core) {
    const project = view3d(core, { scale: 62, cx: 170, cy: 150 });
    const { q } = model.compute(state, core);
    let body = axes3d(project, 1.7);
    body += polyline(trailPoints(eulerTrail(core, radiansOf(state, core), PLANE.nose)).map(project), 'arc');
    body += planeSvg(core, q, project);
    const nose = planeOutline(core, q, project).nose;
    body += text([nose[0] + 6, nose[1] - 6], 'nez');
    body += text([10, 20], `(h\u00a0; p\u00a0; b) = ${tripleText([state.h, state.p, state.b])}`);
    body += text([10, 290], 'Repère main gauche, y vers le haut');
    return svgDocument(340, 300, `L’avion orienté par ${tripleText([state.h, state.p, state.b])}, et le chemin de son nez`, body);
  },
};

export default model;
