// @ts-check
// quaternion-difference: two orientations a and b of the plane, each typed as an axis and an
// angle, and the difference d = b·a⁻¹ (the core's quatDifference), the displacement that
// takes a to b about the world's axes: d·a = b. It is drawn as an axis and an angle (the arc
// the nose follows under dᵗ·a). −d is the same displacement: (−d)·a = −b, the same orientation
// as b, but its path dᵗ goes the other way round. The real part of d is the dot product a·b.
// Every number from the core.
import { fr, frDeg } from '../format.mjs';
import { along, flatPolyline, NO_TURN } from './orientations.mjs';
import { PLANE, planeOutline, planeSvg } from './plane.mjs';
import { agree, num4, quat4, rotation, tuple4 } from './quaternion-products.mjs';
import { arc, axes3d, line, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ a: number[], b: number[], signe: 'd' | 'moins-d', t: number }} S  a and b: [nx, ny, nz, θ°] */

/** The length of the axis arrow (course units). */
export const AXIS = 2.2;

/**
 * The axis n̂ and angle θ (radians, 0 … 2π) of a quaternion, from the core; `none` when it is
 * (close to) ±1, a rotation of 0° or 360° whose axis is not defined.
 * @param {Core} core
 * @param {Float64Array} q
 */
export function axisAngle(core, q) {
  const aa = core.quatToAxisAngle(q);
  const none = aa[3] < NO_TURN || aa[3] > 2 * Math.PI - NO_TURN;
  return { axis: new Float64Array([aa[0], aa[1], aa[2]]), angle: aa[3], none };
}

/**
 * a, b, d = b·a⁻¹ and −d with their axes and angles, the checks d·a and (−d)·a, the other
 * order a⁻¹b applied after a, the dot product a·b, and the orientation at the fraction t of
 * the chosen sign of d: dᵗ·a.
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const qa = rotation(core, state.a.slice(0, 3), state.a[3]);
  const qb = rotation(core, state.b.slice(0, 3), state.b[3]);
  const d = core.quatDifference(qa, qb);
  const md = core.quatNegate(d);
  const used = state.signe === 'moins-d' ? md : d;
  const wrong = core.quatMultiply(core.quatMultiply(core.quatInverse(qa), qb), qa);
  return {
    qa,
    qb,
    d,
    md,
    used,
    ofD: axisAngle(core, d),
    ofMd: axisAngle(core, md),
    ofUsed: axisAngle(core, used),
    check: core.quatMultiply(d, qa),
    checkMd: core.quatMultiply(md, qa),
    local: core.quatMultiply(core.quatInverse(qa), qb),
    wrong,
    wrongGap: core.quatAngle(wrong, qb),
    dot: core.quatDot(qa, qb),
    qt: along(core, used, qa, state.t),
  };
}

/**
 * The path of a point of the plane (course frame) under qᵗ·a for t from 0 to 1, q being d or
 * −d: flat [x, y, z, …], an arc of a circle about the axis of q.
 * @param {Core} core
 * @param {Float64Array} q
 * @param {Float64Array} qa
 * @param {number[]} point
 */
export function pathOf(core, q, qa, point, n = 48) {
  const v = new Float64Array(point);
  return arc((t) => core.quatRotateVector(along(core, q, qa, t), v), n);
}

/** « axe (…), angle … ° » of an axis and an angle, or the identity when there is no axis. */
function turnText(/** @type {Core} */ core, /** @type {ReturnType<typeof axisAngle>} */ aa) {
  const deg = `${fr(core.degrees(aa.angle), 2, { fixed: true })}°`;
  return aa.none ? `angle ${deg}\u00a0: aucun axe, c’est l’identité (ou son opposé)` : `axe ${tuple4(aa.axis)}, angle ${deg}`;
}

/** @type {import('./types').Model<S, { qa: Float64Array, qb: Float64Array, d: Float64Array, md: Float64Array, dot: number, qt: Float64Array }>} */
const model = {
  id: 'quaternion-difference',
  title: 'La différence de deux orientations\u00a0: d = b a⁻¹',
  fields: {
    a: { kind: 'axis-angle', label: 'a, orientation de départ (axe et angle)', default: [0, 1, 0, 90] },
    b: { kind: 'axis-angle', label: 'b, orientation d’arrivée (axe et angle)', default: [1, 0, 0, 90] },
    signe: {
      kind: 'choice',
      label: 'Quaternion appliqué à a',
      values: ['d', 'moins-d'],
      labels: { d: 'd = b a⁻¹', 'moins-d': '−d, son opposé' },
      default: 'd',
    },
    t: { kind: 'range', label: 't, fraction du déplacement appliquée à a', min: 0, max: 1, step: 0.01, default: 1, unit: '' },
  },
  actions: [
    {
      id: 'appliquer',
      label: 'Appliquer le déplacement à a (t de 0 à 1)',
      timeline: [{ ms: 3000, state: { t: [0, 1] }, steps: [0, 0.25, 0.5, 0.75, 1] }],
      done: () => 'Déplacement appliqué à a en entier\u00a0: l’avion est dans l’orientation b.',
    },
    { id: 'signe', label: 'Changer le signe de d', patch: (state) => ({ signe: state.signe === 'd' ? 'moins-d' : 'd' }) },
    { id: 'reference', label: 'a = orientation de référence', patch: () => ({ a: [0, 1, 0, 0] }) },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    return { qa: s.qa, qb: s.qb, d: s.d, md: s.md, dot: s.dot, qt: s.qt };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const commute = s.wrongGap < 1e-9;
    return [
      { key: 'qa', label: 'a', kind: 'value', text: quat4(s.qa) },
      { key: 'qb', label: 'b', kind: 'value', text: quat4(s.qb) },
      { key: 'd', label: 'd = b a⁻¹', kind: 'value', text: quat4(s.d) },
      { key: 'axe-d', label: 'd, en axe et angle (repère du monde)', kind: 'value', text: turnText(core, s.ofD) },
      {
        key: 'verif',
        label: 'Vérification\u00a0: d a',
        kind: 'value',
        text: `${quat4(s.check)}${agree(s.check, s.qb, 1e-12) ? ' = b' : ''}`,
      },
      { key: 'md', label: '−d', kind: 'value', text: quat4(s.md) },
      { key: 'axe-md', label: '−d, en axe et angle', kind: 'value', text: turnText(core, s.ofMd) },
      {
        key: 'verif-md',
        label: 'Vérification\u00a0: (−d) a',
        kind: 'value',
        text: `${quat4(s.checkMd)} = −b, la même orientation que b`,
      },
      { key: 'w', label: 'Partie réelle de d = a·b, le produit scalaire', kind: 'value', text: num4(s.dot) },
      {
        key: 'autre-ordre',
        label: 'L’autre ordre\u00a0: a⁻¹b, appliqué après a',
        kind: 'value',
        text: commute
          ? `${quat4(s.local)}\u00a0: ici a et b commutent, le résultat est b`
          : `${quat4(s.local)}\u00a0: (a⁻¹b) a est à ${fr(core.degrees(s.wrongGap), 2, { fixed: true })}° de b`,
        flag: commute ? '' : 'faux',
      },
      { key: 'qt', label: 'L’avion opaque, à la fraction t\u00a0: dᵗ a', kind: 'value', text: quat4(s.qt) },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    const name = state.signe === 'moins-d' ? '−d' : 'd';
    const turn = s.ofUsed.none
      ? `${name} est l’identité ou son opposé\u00a0: aucun déplacement.`
      : `${name} est une rotation de ${frDeg(core.degrees(s.ofUsed.angle), 1)} autour de l’axe ${tuple4(s.ofUsed.axis)}, dessiné par une flèche issue de l’origine\u00a0; l’arc suit le nez de a à b, l’arc en pointillé celui de l’autre signe.`;
    return (
      `Repère main gauche, y vers le haut, z vers l’avant. En transparence, l’avion dans l’orientation a et dans l’orientation b\u00a0; ` +
      `l’avion opaque est à la fraction t = ${fr(state.t, 2)} du déplacement. ${turn}`
    );
  },

  poster(state, core) {
    const s = solve(state, core);
    const project = view3d(core, { scale: 52, cx: 190, cy: 175 });
    let body = axes3d(project, 1.7);
    if (!s.ofUsed.none) {
      const o = project([0, 0, 0]);
      const tip = project(Array.from(s.ofUsed.axis, (v) => v * 2));
      body += line(o, tip, 'radius') + text([tip[0] + 6, tip[1] - 6], 'n̂');
      body += flatPolyline(project, pathOf(core, s.used, s.qa, PLANE.nose, 32), 'trail');
    }
    body += planeSvg(core, s.qa, project, 'plane ghost') + planeSvg(core, s.qb, project, 'plane ghost');
    body += planeSvg(core, s.qt, project);
    const na = planeOutline(core, s.qa, project).nose;
    const nb = planeOutline(core, s.qb, project).nose;
    body += text([na[0] + 6, na[1] + 14], 'a') + text([nb[0] + 6, nb[1] + 14], 'b');
    body += text([12, 312], 'Repère main gauche, y vers le haut, z vers l’avant');
    return svgDocument(380, 320, 'Les orientations a et b de l’avion et la différence d = b a⁻¹, en axe et angle', body);
  },
};

export default model;
