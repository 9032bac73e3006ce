// @ts-check
// quaternion-negation-identite: θ swept from 0° to 720° about an axis n̂. The plane is back
// at 360°, the quaternion q = [cos(θ/2) ; sin(θ/2) n̂] only at 720° (at 360° it is [−1 (0 0 0)]);
// q and −q turn the plane the same way; q·[1 (0 0 0)] = q but q·[−1 (0 0 0)] = −q. The
// quaternion's point runs on the circle of w and sin(θ/2). Every number from the core.
import { fr, frQuat, frTuple } from '../format.mjs';
import { PLANE, planeOutline, planeSvg } from './plane.mjs';
import { flatPolyline } from './orientations.mjs';
import { axisField, barsSvg, chosenAxis, componentsTable, turnArc } from './quaternion-parts.mjs';
import { arc, axes3d, circle, line, polyline, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ theta: number, axe: import('./quaternion-parts.mjs').AxisChoice }} S  θ in degrees */

const quat = (/** @type {ArrayLike<number>} */ q) => frQuat(q, 4, { fixed: true });
const tuple = (/** @type {ArrayLike<number>} */ v) => frTuple(v, 4, { fixed: true });
/** Closer than this (radians, or on a dot product) counts as equal. */
const SAME = 1e-9;
const IDENTITY = new Float64Array([1, 0, 0, 0]);
const MINUS_IDENTITY = new Float64Array([-1, 0, 0, 0]);

/**
 * The axis, q, −q, the point of q on the circle (w ; sin(θ/2)), and whether the plane and the
 * quaternion are back where they started.
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const n = chosenAxis(core, state.axe);
  const theta = core.radians(state.theta);
  const q = core.quatFromAxisAngle(n, theta);
  const minus = core.quatNegate(q);
  const sinHalf = core.quatDot(q, new Float64Array([0, n[0], n[1], n[2]]));
  const turned = core.quatAngle(IDENTITY, q);
  const toOne = core.quatDot(q, IDENTITY);
  return { n, theta, q, minus, sinHalf, turned, planeBack: turned < SAME, quatBack: toOne > 1 - SAME, quatOpposite: toOne < -1 + SAME };
}

/** The point of the circle of q for the angle θ (radians): (cos(θ/2) ; sin(θ/2)), from the core's quaternion. */
export function circlePoint(/** @type {Core} */ core, /** @type {Float64Array} */ n, /** @type {number} */ theta) {
  const q = core.quatFromAxisAngle(n, theta);
  return [q[0], core.quatDot(q, new Float64Array([0, n[0], n[1], n[2]]))];
}

/** @type {import('./types').Model<S, { q: Float64Array, minus: Float64Array, turned: number }>} */
const model = {
  id: 'quaternion-negation-identite',
  title: 'De 0° à 720°\u00a0: q, −q et les deux quaternions identité',
  fields: {
    theta: { kind: 'range', label: 'θ, angle de la rotation', min: 0, max: 720, step: 1, default: 300, unit: 'deg' },
    axe: axisField('y'),
  },
  actions: [
    {
      id: 'balayer',
      label: 'Balayer θ de 0° à 720°',
      timeline: [{ ms: 6000, state: { theta: [0, 720] }, steps: [0, 180, 360, 540, 720] }],
      done: () => 'θ = 720°\u00a0: l’avion et le quaternion sont tous deux revenus au départ.',
    },
    { id: 'tour', label: 'θ = 360°', patch: () => ({ theta: 360 }) },
    { id: 'deux-tours', label: 'θ = 720°', patch: () => ({ theta: 720 }) },
  ],

  compute(state, core) {
    const s = solve(state, core);
    return { q: s.q, minus: s.minus, turned: s.turned };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const nose = new Float64Array([0, 0, 1]);
    const quatState = s.quatBack
      ? 'oui\u00a0: q = [1 (0 0 0)]'
      : s.quatOpposite
        ? 'non\u00a0: q = [−1 (0 0 0)], l’opposé du départ'
        : 'non';
    return [
      { key: 'theta', label: 'θ, et le demi-angle θ/2', kind: 'value', text: `${fr(state.theta, 0)}° et ${fr(state.theta / 2, 1)}°` },
      componentsTable('q', 'q et −q', [
        ['q', s.q],
        ['−q', s.minus],
      ]),
      { key: 'nez-q', label: 'Nez tourné par q', kind: 'value', text: tuple(core.quatRotateVector(s.q, nose)) },
      { key: 'nez-moins-q', label: 'Nez tourné par −q', kind: 'value', text: tuple(core.quatRotateVector(s.minus, nose)) },
      {
        key: 'avion',
        label: 'L’avion est-il revenu à l’orientation de référence\u00a0?',
        kind: 'value',
        text: s.planeBack ? 'oui' : `non\u00a0: il en est à ${fr(core.degrees(s.turned), 2, { fixed: true })}°`,
      },
      { key: 'quaternion', label: 'Le quaternion est-il revenu à [1 (0 0 0)]\u00a0?', kind: 'value', text: quatState },
      { key: 'fois-un', label: 'q [1 (0 0 0)]', kind: 'value', text: quat(core.quatMultiply(s.q, IDENTITY)) },
      { key: 'fois-moins-un', label: 'q [−1 (0 0 0)]', kind: 'value', text: quat(core.quatMultiply(s.q, MINUS_IDENTITY)) },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    return (
      `Repère main gauche, y vers le haut, z vers l’avant. L’avion a tourné de ${fr(state.theta, 0)}° autour de l’axe n̂ ${tuple(s.n)}\u00a0; ` +
      `${s.planeBack ? 'il est revenu à l’orientation de référence' : 'il n’est pas à l’orientation de référence'}. ` +
      `Sur le cercle, le point du quaternion est à (${fr(s.q[0], 2)}\u00a0; ${fr(s.sinHalf, 2)}), ` +
      `${s.quatBack ? 'revenu à [1 (0 0 0)]' : s.quatOpposite ? 'à [−1 (0 0 0)], à l’opposé du départ' : 'en chemin'}.`
    );
  },

  poster(state, core) {
    const s = solve(state, core);
    const project = view3d(core, { scale: 46, cx: 160, cy: 170 });
    let body = axes3d(project, 1.7);
    const o = project([0, 0, 0]);
    const tip = project(Array.from(s.n, (v) => v * 2.2));
    body += line(o, tip, 'radius') + text([tip[0] + 6, tip[1] - 6], 'n̂');
    body += flatPolyline(project, turnArc(core, s.n, Math.min(s.theta, 2 * Math.PI), PLANE.nose, 32), 'trail');
    body += planeSvg(core, IDENTITY, project, 'plane ghost') + planeSvg(core, s.q, project);
    const nose = planeOutline(core, s.q, project).nose;
    body += text([nose[0] + 6, nose[1] + 14], 'q et −q');
    // the circle of the quaternion's point: w across, sin(θ/2) up
    const c = [390, 110];
    const R = 60;
    const at2 = (/** @type {number[]} */ [w, y]) => [c[0] + R * w, c[1] - R * y];
    body += circle(c, R, 'grid') + line([c[0] - R - 8, c[1]], [c[0] + R + 8, c[1]], 'grid');
    const run = arc((t) => [...circlePoint(core, s.n, t * s.theta), 0], 48);
    const pts = [];
    for (let i = 0; i + 2 < run.length; i += 3) pts.push(at2([run[i], run[i + 1]]));
    body += polyline(pts, 'arc') + circle(at2([s.q[0], s.sinHalf]), 5, 'point');
    body += text([c[0] + R + 4, c[1] + 16], '[1 (0 0 0)]') + text([c[0] - R - 70, c[1] + 16], '[−1 (0 0 0)]');
    body += text([c[0] - 20, c[1] - R - 8], 'sin(θ/2)') + text([c[0] + R + 12, c[1] - 4], 'w');
    body += barsSvg(s.q, 340, 250, 40);
    body += text([12, 312], 'Repère main gauche, y vers le haut, z vers l’avant');
    return svgDocument(480, 320, `L’avion tourné de ${fr(state.theta, 0)}° autour de n̂, et le point de q sur son cercle`, body);
  },
};

export default model;
