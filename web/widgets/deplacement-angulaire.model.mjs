// @ts-check
// deplacement-angulaire: two orientations A and B of the plane (Euler angles, the course's
// convention) and the angular displacement d that takes A to B, d·qA = qB (d = qB·qA⁻¹, the
// core's quatDifference, applied after A about the world's axes), drawn the way a vector joins
// two points: its axis n̂ through the origin and the arc the nose follows, from A to B. The
// fraction t of d is dᵗ·qA. Every number from the core.
import { fr, frDeg, frQuat, frTuple } from '../format.mjs';
import { along, displacement, flatPolyline, quatOfDegrees } from './orientations.mjs';
import { PLANE, planeOutline, planeSvg } from './plane.mjs';
import { arc, axes3d, line, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ ha: number, pa: number, ba: number, hb: number, pb: number, bb: number, t: number }} S  angles in degrees */

/** The length of the axis arrow (course units). */
export const AXIS = 2.6;

const angle = (/** @type {string} */ label, /** @type {number} */ def, min = -180, max = 180) =>
  /** @type {import('./fields.mjs').RangeField} */ ({ kind: 'range', label, min, max, step: 1, default: def, unit: 'deg' });
const quat = (/** @type {ArrayLike<number>} */ q) => frQuat(q, 4, { fixed: true });
const tuple = (/** @type {ArrayLike<number>} */ v) => frTuple(v, 4, { fixed: true });

/**
 * The two orientations, the displacement d from A to B (the short way), and the orientation
 * at the fraction t of it.
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const qa = quatOfDegrees(core, state.ha, state.pa, state.ba);
  const qb = quatOfDegrees(core, state.hb, state.pb, state.bb);
  const disp = displacement(core, qa, qb);
  return { qa, qb, ...disp, qt: along(core, disp.d, qa, state.t) };
}

/**
 * The path of a point of the plane (course frame) under dᵗ·qA for t from 0 to 1: flat
 * [x, y, z, …]; an arc of a circle about the axis n̂.
 * @param {S} state
 * @param {Core} core
 * @param {number[]} point
 */
export function pathOf(state, core, point, n = 40) {
  const { qa, d } = solve(state, core);
  const v = new Float64Array(point);
  return arc((t) => core.quatRotateVector(along(core, d, qa, t), v), n);
}

/** @type {import('./types').Model<S, { qa: Float64Array, qb: Float64Array, d: Float64Array, axis: Float64Array, angle: number, qt: Float64Array }>} */
const model = {
  id: 'deplacement-angulaire',
  title: 'Deux orientations et le déplacement angulaire qui les joint',
  fields: {
    ha: angle('h, cap de A', -60),
    pa: angle('p, tangage de A', 20, -90, 90),
    ba: angle('b, roulis de A', 0),
    hb: angle('h, cap de B', 40),
    pb: angle('p, tangage de B', -30, -90, 90),
    bb: angle('b, roulis de B', 60),
    t: { kind: 'range', label: 't, fraction du déplacement appliquée à A', min: 0, max: 1, step: 0.01, default: 1, unit: '' },
  },
  groups: [
    { legend: 'Orientation de départ A', keys: ['ha', 'pa', 'ba'] },
    { legend: 'Orientation d’arrivée B', keys: ['hb', 'pb', 'bb'] },
  ],
  actions: [
    {
      id: 'appliquer',
      label: 'Appliquer d à A (t de 0 à 1)',
      timeline: [{ ms: 3000, state: { t: [0, 1] }, steps: [0, 0.25, 0.5, 0.75, 1] }],
      done: () => 'd appliqué à A en entier\u00a0: l’avion est dans l’orientation B.',
    },
    {
      id: 'reference',
      label: 'A = orientation de référence',
      patch: () => ({ ha: 0, pa: 0, ba: 0 }),
    },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    return { qa: s.qa, qb: s.qb, d: s.d, axis: s.axis, angle: s.angle, qt: s.qt };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const check = core.quatMultiply(s.d, s.qa);
    const same = core.quatDot(check, s.qb) >= 0;
    const own = displacement(core, quatOfDegrees(core, 0, 0, 0), s.qb);
    return [
      { key: 'qa', label: 'A\u00a0: q(A) = h·p·b', kind: 'value', text: quat(s.qa) },
      { key: 'qb', label: 'B\u00a0: q(B) = h·p·b', kind: 'value', text: quat(s.qb) },
      { key: 'd', label: 'Déplacement d = q(B)·q(A)⁻¹ (signe choisi\u00a0: w ≥ 0)', kind: 'value', text: quat(s.d) },
      {
        key: 'axe',
        label: 'Axe n̂ de d, dans le repère du monde',
        kind: 'value',
        text: s.none ? 'aucun\u00a0: A et B sont la même orientation, d est l’identité' : tuple(s.axis),
      },
      {
        key: 'angle',
        label: 'Angle θ de d (le plus court, 0° ≤ θ ≤ 180°)',
        kind: 'value',
        text: `${fr(core.degrees(s.angle), 2, { fixed: true })}°`,
      },
      {
        key: 'verif',
        label: 'Vérification\u00a0: d·q(A)',
        kind: 'value',
        text: `${quat(check)}${same ? ' = q(B)' : ' = −q(B), la même orientation que q(B)'}`,
      },
      { key: 'qt', label: 'L’avion opaque, à la fraction t\u00a0: dᵗ·q(A)', kind: 'value', text: quat(s.qt) },
      {
        key: 'depuis-reference',
        label: 'Le déplacement de l’orientation de référence à B',
        kind: 'value',
        text: own.none
          ? 'aucun déplacement\u00a0: B est l’orientation de référence'
          : `axe ${tuple(own.axis)}, angle ${frDeg(core.degrees(own.angle), 2)}`,
      },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    const d = (/** @type {number} */ x) => frDeg(x, 0);
    const turn = s.none
      ? 'A et B sont la même orientation\u00a0: aucun déplacement.'
      : `Le déplacement qui mène de A à B est une rotation de ${frDeg(core.degrees(s.angle), 1)} autour de l’axe ${tuple(s.axis)}, dessiné par une flèche issue de l’origine\u00a0; l’arc fléché suit le nez de A à B.`;
    return (
      `Repère main gauche, y vers le haut, z vers l’avant. En transparence, l’avion dans l’orientation A (${d(state.ha)}\u00a0; ${d(state.pa)}\u00a0; ${d(state.ba)}) ` +
      `et dans l’orientation B (${d(state.hb)}\u00a0; ${d(state.pb)}\u00a0; ${d(state.bb)})\u00a0; l’avion opaque est à la fraction t = ${fr(state.t, 2)} du déplacement. ${turn}`
    );
  },

  poster(state, core) {
    const s = solve(state, core);
    const project = view3d(core, { scale: 52, cx: 190, cy: 175 });
    let body = axes3d(project, 1.7);
    if (!s.none) {
      const o = project([0, 0, 0]);
      const tip = project(Array.from(s.axis, (v) => v * 2));
      body += line(o, tip, 'radius') + text([tip[0] + 6, tip[1] - 6], 'n̂');
      body += flatPolyline(project, pathOf(state, core, PLANE.nose, 32), 'trail');
    }
    body += planeSvg(core, s.qa, project, 'plane ghost') + planeSvg(core, s.qb, project, 'plane ghost');
    body += planeSvg(core, s.qt, project);
    const na = planeOutline(core, s.qa, project).nose;
    const nb = planeOutline(core, s.qb, project).nose;
    body += text([na[0] + 6, na[1] + 14], 'A') + text([nb[0] + 6, nb[1] + 14], 'B');
    body += text([12, 312], 'Repère main gauche, y vers le haut, z vers l’avant');
    return svgDocument(380, 320, `Les orientations A et B de l’avion et le déplacement angulaire d qui mène de A à B`, body);
  },
};

export default model;
