// @ts-check
// quaternion-axe-angle: a unit axis n̂ (its heading and pitch, dragged on a sphere) and an angle
// θ; the unit quaternion q = [cos(θ/2) ; sin(θ/2) n̂] live, its four components as bars, and
// the plane turned by q from the upright orientation, the nose's arc drawn about n̂. Every
// number from the core (quatFromAxisAngle, quatRotateVector, quatNorm).
import { fr, frQuat, frTuple } from '../format.mjs';
import { PLANE, planeOutline, planeSvg } from './plane.mjs';
import { axisOf, barsSvg, componentsTable, turnArc } from './quaternion-parts.mjs';
import { flatPolyline } from './orientations.mjs';
import { axes3d, line, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ ah: number, ap: number, theta: number }} S  degrees */

/** The radius of the sphere the axis is dragged on (course units). */
export const SPHERE = 2.2;

const quat = (/** @type {ArrayLike<number>} */ q) => frQuat(q, 4, { fixed: true });
const tuple = (/** @type {ArrayLike<number>} */ v) => frTuple(v, 4, { fixed: true });
const deg = (/** @type {number} */ x) => `${fr(x, 2, { fixed: true })}°`;

/**
 * The axis n̂, the angle θ (radians), the quaternion q, and sin(θ/2) read back from q (its
 * vector part along n̂).
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const n = axisOf(core, state.ah, state.ap);
  const theta = core.radians(state.theta);
  const q = core.quatFromAxisAngle(n, theta);
  const sinHalf = core.quatDot(q, new Float64Array([0, n[0], n[1], n[2]]));
  return { n, theta, q, sinHalf };
}

/** @type {import('./types').Model<S, { n: Float64Array, q: Float64Array, norm: number }>} */
const model = {
  id: 'quaternion-axe-angle',
  title: 'Le quaternion d’un axe et d’un angle',
  fields: {
    ah: { kind: 'range', label: 'Cap de l’axe n̂', min: -180, max: 180, step: 1, default: 40, unit: 'deg' },
    ap: { kind: 'range', label: 'Tangage de l’axe n̂', min: -90, max: 90, step: 1, default: -50, unit: 'deg' },
    theta: { kind: 'range', label: 'θ, angle de la rotation', min: -360, max: 360, step: 1, default: 120, unit: 'deg' },
  },
  groups: [{ legend: 'L’axe n̂ (glissez-le aussi sur la sphère, à la souris)', keys: ['ah', 'ap'] }],
  actions: [
    {
      id: 'tourner',
      label: 'Faire tourner θ de 0° à 360°',
      timeline: [{ ms: 4000, state: { theta: [0, 360] }, steps: [0, 90, 180, 270, 360] }],
      done: () => 'θ = 360°\u00a0: l’avion est revenu, et q vaut [−1 (0 0 0)].',
    },
    { id: 'vertical', label: 'Axe vertical (y)', patch: () => ({ ah: 0, ap: -90 }) },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    return { n: s.n, q: s.q, norm: core.quatNorm(s.q) };
  },

  readouts(state, core) {
    const s = solve(state, core);
    return [
      { key: 'axe', label: 'Axe unitaire n̂', kind: 'value', text: tuple(s.n) },
      { key: 'demi', label: 'Demi-angle θ/2', kind: 'value', text: deg(state.theta / 2) },
      { key: 'cos', label: 'w = cos(θ/2)', kind: 'value', text: fr(s.q[0], 4, { fixed: true }) },
      { key: 'sin', label: 'sin(θ/2)', kind: 'value', text: fr(s.sinHalf, 4, { fixed: true }) },
      { key: 'q', label: 'q = [cos(θ/2)\u00a0; sin(θ/2) n̂]', kind: 'value', text: quat(s.q) },
      componentsTable('composantes', 'Les quatre composantes (les barres de la figure)', [['q', s.q]]),
      { key: 'norme', label: '‖q‖', kind: 'value', text: fr(core.quatNorm(s.q), 4, { fixed: true }) },
      {
        key: 'nez',
        label: 'Nez de l’avion tourné par q',
        kind: 'value',
        text: tuple(core.quatRotateVector(s.q, new Float64Array([0, 0, 1]))),
      },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    return (
      `Repère main gauche, y vers le haut, z vers l’avant. L’axe n̂ ${tuple(s.n)} part de l’origine jusqu’à une sphère\u00a0; ` +
      `l’avion en transparence est dans l’orientation de référence, l’avion opaque est tourné de ${fr(state.theta, 0)}° autour de n̂, ` +
      `et l’arc suit son nez. Quatre barres montrent les composantes de q = ${quat(s.q)}.`
    );
  },

  poster(state, core) {
    const s = solve(state, core);
    const project = view3d(core, { scale: 48, cx: 170, cy: 170 });
    let body = axes3d(project, 1.7);
    const o = project([0, 0, 0]);
    const tip = project(Array.from(s.n, (v) => v * SPHERE));
    body += line(o, tip, 'radius') + text([tip[0] + 6, tip[1] - 6], 'n̂');
    body += flatPolyline(project, turnArc(core, s.n, s.theta, PLANE.nose, 32), 'trail');
    body += planeSvg(core, core.quatFromAxisAngle(s.n, 0), project, 'plane ghost');
    body += planeSvg(core, s.q, project);
    const nose = planeOutline(core, s.q, project).nose;
    body += text([nose[0] + 6, nose[1] + 14], 'q');
    body += barsSvg(s.q, 330, 120, 60);
    body += text([12, 312], 'Repère main gauche, y vers le haut, z vers l’avant');
    return svgDocument(450, 320, `L’avion tourné de ${fr(state.theta, 0)}° autour de l’axe n̂, et les quatre composantes de q`, body);
  },
};

export default model;
