// @ts-check
// quaternion-log-exp-puissance: a unit quaternion q set by an axis and an angle θ (or its
// opposite −q, the same orientation), its logarithm log q = [0 ; (θ/2) n̂] drawn as a 3D vector
// along the axis, and the power qᵗ = exp(t log q) for t from −1 to 3: a third of the rotation,
// twice the rotation, the reverse. The other sign's power (−q)ᵗ is another orientation (the
// double cover), and slerp from the identity to q follows the power of the short way's sign.
// Every number from the core (quatLog, quatExp, quatPow, slerp).
import { fr, frDeg } from '../format.mjs';
import { PLANE, planeOutline, planeSvg } from './plane.mjs';
import { flatPolyline } from './orientations.mjs';
import { barsSvg } from './quaternion-parts.mjs';
import { agree, angleField, axisField, quat4, rotation, scaled, tuple4 } from './quaternion-products.mjs';
import { arc, axes3d, line, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ axe: import('./quaternion-products.mjs').AxisName, theta: number, signe: 'plus' | 'moins', t: number }} S  θ in degrees */

const IDENTITY = new Float64Array([1, 0, 0, 0]);
/** The unit vector of the nose, the course's z axis. */
const NOSE = new Float64Array([0, 0, 1]);
/** Closer than this counts as equal (radians between orientations, or entries). */
const SAME = 1e-9;
/** The course's vector part of a quaternion [w, x, y, z]. */
const vec = (/** @type {ArrayLike<number>} */ q) => new Float64Array([q[1], q[2], q[3]]);

/**
 * q (with the chosen sign), the other sign −q, their logarithms, t log q, qᵗ by exp and by
 * quatPow, the rotation qᵗ makes (axis and angle), the other sign's power, the angle between
 * the two powers, and slerp from the identity to q at t.
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const positive = rotation(core, state.axe, state.theta);
  const minus = state.signe === 'moins';
  const q = minus ? core.quatNegate(positive) : positive;
  const other = minus ? positive : core.quatNegate(positive);
  const log = core.quatLog(q);
  const alpha = core.quatNorm(log);
  const tlog = scaled(core, state.t, log);
  const byExp = core.quatExp(tlog);
  const qt = core.quatPow(q, state.t);
  const otherT = core.quatPow(other, state.t);
  const [nx, ny, nz, angle] = core.quatToAxisAngle(qt);
  const slerped = core.slerp(IDENTITY, q, state.t);
  return {
    q,
    other,
    log,
    alpha,
    tlog,
    byExp,
    qt,
    otherT,
    axis: new Float64Array([nx, ny, nz]),
    angle,
    gap: core.quatAngle(qt, otherT),
    slerped,
    slerpIsPower: core.quatAngle(slerped, qt) < SAME,
    zeroLog: alpha < SAME,
  };
}

/**
 * The unit direction of log q (the rotation's axis n̂ signed as log q points), from the core;
 * null when log q is the zero vector (q = [1 (0 0 0)]).
 * @param {Core} core
 * @param {Float64Array} log
 */
export function logDirection(core, log) {
  if (core.quatNorm(log) < SAME) return null;
  return vec(core.quatNormalize(new Float64Array([0, log[1], log[2], log[3]])));
}

/**
 * The arc the nose follows from the upright orientation to qᵗ, through the powers q^(f·t) for f
 * from 0 to 1 (flat [x, y, z, …], course frame).
 * @param {Core} core
 * @param {Float64Array} q
 * @param {number} t
 */
export function noseArc(core, q, t, n = 48) {
  const nose = new Float64Array(PLANE.nose);
  return arc((f) => core.quatRotateVector(core.quatPow(q, f * t), nose), n);
}

/** Degrees with exactly 2 decimals: `40,00°`. */
const deg2 = (/** @type {number} */ d) => `${fr(d, 2, { fixed: true })}°`;

/** An angle in radians, and in degrees: `1,0472 rad (60,00°)`. */
const radDeg = (/** @type {Core} */ core, /** @type {number} */ a) => `${fr(a, 4, { fixed: true })}\u00a0rad (${deg2(core.degrees(a))})`;

/** The French sentence of what log q is, the identity's case said in words. */
function logText(/** @type {S} */ state, /** @type {ReturnType<typeof solve>} */ s) {
  if (s.zeroLog) return `${quat4(s.log)}\u00a0: le logarithme de l’identité est nul, et qᵗ = [1 (0 0 0)] pour tout t`;
  if (state.theta % 360 === 0 && state.signe === 'moins')
    return `${quat4(s.log)}\u00a0: q = [−1 (0 0 0)], de norme π\u00a0; son axe est arbitraire (le cœur prend x)`;
  return quat4(s.log);
}

/** @type {import('./types').Model<S, { q: Float64Array, log: Float64Array, qt: Float64Array, otherT: Float64Array, alpha: number, angle: number, gap: number }>} */
const model = {
  id: 'quaternion-log-exp-puissance',
  title: 'Logarithme, exponentielle et puissance d’un quaternion',
  fields: {
    axe: axisField('Axe n̂ de q', 'y'),
    theta: { ...angleField('θ, angle de q', 120), min: 0, max: 360 },
    signe: {
      kind: 'choice',
      label: 'Signe de q',
      values: ['plus', 'moins'],
      labels: { plus: 'q', moins: '−q (la même orientation)' },
      default: 'plus',
    },
    t: { kind: 'range', label: 't, l’exposant', min: -1, max: 3, step: 0.01, default: 0.5, unit: '' },
  },
  actions: [
    { id: 'tiers', label: 'Un tiers (t = 1/3)', patch: () => ({ t: 1 / 3 }) },
    { id: 'double', label: 'Deux fois (t = 2)', patch: () => ({ t: 2 }) },
    { id: 'inverse', label: 'L’inverse (t = −1)', patch: () => ({ t: -1 }) },
    {
      id: 'balayer',
      label: 'Balayer t de −1 à 3',
      timeline: [{ ms: 6000, state: { t: [-1, 3] }, steps: [-1, 0, 1, 2, 3] }],
      done: () => 't = 3\u00a0: l’avion a tourné trois fois de θ.',
    },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    return { q: s.q, log: s.log, qt: s.qt, otherT: s.otherT, alpha: s.alpha, angle: s.angle, gap: s.gap };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const exact = agree(s.byExp, s.qt, 1e-12);
    return [
      { key: 'q', label: state.signe === 'moins' ? 'q (ici l’opposé −q)' : 'q', kind: 'value', text: quat4(s.q) },
      { key: 'log', label: 'log q = [0\u00a0; α n̂]', kind: 'value', text: logText(state, s) },
      { key: 'alpha', label: 'α = ‖log q‖, le demi-angle', kind: 'value', text: radDeg(core, s.alpha) },
      { key: 'tlog', label: 't log q', kind: 'value', text: quat4(s.tlog) },
      {
        key: 'exp',
        label: 'exp(t log q)',
        kind: 'value',
        text: `${quat4(s.byExp)}${exact ? '\u00a0: égal à qᵗ' : '\u00a0: différent de qᵗ'}`,
        flag: exact ? '' : 'faux',
      },
      { key: 'qt', label: 'qᵗ', kind: 'value', text: quat4(s.qt) },
      {
        key: 'rotation',
        label: 'La rotation de qᵗ',
        kind: 'value',
        text: s.angle < SAME ? '0,00°\u00a0: l’orientation de référence' : `${deg2(core.degrees(s.angle))} autour de ${tuple4(s.axis)}`,
      },
      { key: 'nez', label: 'Le nez (0\u00a0; 0\u00a0; 1) tourné par qᵗ', kind: 'value', text: tuple4(core.quatRotateVector(s.qt, NOSE)) },
      {
        key: 'autre',
        label: state.signe === 'moins' ? 'qᵗ pour l’autre signe, +q' : '(−q)ᵗ, l’autre signe',
        kind: 'value',
        text: quat4(s.otherT),
      },
      {
        key: 'ecart',
        label: 'Écart entre les deux orientations',
        kind: 'value',
        text: s.gap < SAME ? '0,00°\u00a0: ici la même orientation' : `${deg2(core.degrees(s.gap))}\u00a0: deux orientations différentes`,
      },
      {
        key: 'slerp',
        label: 'slerp([1 (0 0 0)], q, t), le plus court chemin',
        kind: 'value',
        text: `${quat4(s.slerped)}\u00a0: ${s.slerpIsPower ? 'l’orientation de qᵗ' : 'l’orientation de la puissance de l’autre signe'}`,
      },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    const dir = logDirection(core, s.log);
    return (
      `Repère main gauche, y vers le haut, z vers l’avant. En transparence, l’avion tourné par q, ${fr(state.theta, 0)}° autour de l’axe\u00a0; ` +
      `en plein, l’avion tourné par qᵗ pour t = ${fr(state.t, 3)}, une rotation de ${frDeg(core.degrees(s.angle), 2)}. ` +
      (dir
        ? `La flèche log q, de longueur ${fr(s.alpha, 2)}, part de l’origine dans la direction ${tuple4(dir)}.`
        : 'Le logarithme de l’identité est le vecteur nul\u00a0: pas de flèche.')
    );
  },

  poster(state, core) {
    const s = solve(state, core);
    const project = view3d(core, { scale: 46, cx: 160, cy: 170 });
    let body = axes3d(project, 1.7);
    const dir = logDirection(core, s.log);
    if (dir) {
      const o = project([0, 0, 0]);
      const tip = project(Array.from(dir, (v) => v * 0.8 * s.alpha));
      body += line(o, tip, 'radius') + text([tip[0] + 6, tip[1] - 6], 'log q');
    }
    body += flatPolyline(project, noseArc(core, s.q, state.t, 32), 'trail');
    body += planeSvg(core, s.q, project, 'plane ghost') + planeSvg(core, s.qt, project);
    const nose = planeOutline(core, s.qt, project).nose;
    body += text([nose[0] + 6, nose[1] + 14], 'qᵗ');
    body += text([340, 40], `qᵗ, t = ${fr(state.t, 2)}`) + barsSvg(s.qt, 340, 140, 40);
    body += text([12, 312], 'Repère main gauche, y vers le haut, z vers l’avant\u00a0; transparent\u00a0: q');
    return svgDocument(480, 320, `L’avion tourné par q en transparence et par qᵗ, t = ${fr(state.t, 2)}`, body);
  },
};

export default model;
