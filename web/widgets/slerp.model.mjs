// @ts-check
// slerp: two orientations q0 and q1 (given by Euler angles), the orientation slerp(q0, q1, t)
// between them, the path of the nose, the short or the long way. All from the core.
import { fr, frQuat } from '../format.mjs';
import { angleField as angle, ends } from './orientation-pair.mjs';
import { PLANE, planeOutline, planeSvg } from './plane.mjs';
import { axes3d, polyline, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ h0: number, p0: number, b0: number, h1: number, p1: number, b1: number, t: number, way: 'court' | 'long' }} S  angles in degrees */

/** A quaternion with exactly 4 decimals: `[0,9238 (0,0000 0,3827 0,0000)]`. */
const quat = (/** @type {ArrayLike<number>} */ q) => frQuat(q, 4, { fixed: true });

export { ends };

/** Below this angle (radians) between q0 and q1, the long way is not defined. */
const SAME = 1e-6;

/**
 * q0 and q1, checked for the chosen way: the long way from q to ±q is not unique (every great
 * circle through q and −q is one). The core stays total there (it takes the full turn about
 * the vertical axis, see `slerpLong`), but the figure says the truth: a French error.
 * @param {S} state
 * @param {Core} core
 */
export function path(state, core) {
  const [q0, q1] = ends(state, core);
  if (state.way === 'long' && core.quatAngle(q0, q1) < SAME) {
    throw new Error(
      'le chemin le plus long n’est pas défini quand q₀ et q₁ donnent la même orientation\u00a0: choisissez deux orientations différentes, ou le chemin le plus court',
    );
  }
  return [q0, q1];
}

/**
 * slerp(q0, q1, t), the short or the long way (unit quaternion [w, x, y, z]).
 * @param {S} state
 * @param {Core} core
 */
export function at(state, core, t = state.t) {
  const [q0, q1] = path(state, core);
  return state.way === 'long' ? core.slerpLong(q0, q1, t) : core.slerp(q0, q1, t);
}

/**
 * The nose's path, n points (course frame, flat [x, y, z, …]), with the core's batch forms.
 * @param {S} state
 * @param {Core} core
 */
export function nosePath(state, core, n = 64) {
  const [q0, q1] = path(state, core);
  const samples = new core.Float64Buffer(4 * n);
  const points = new core.Float64Buffer(3 * n);
  try {
    core.slerpSamplesInto(q0, q1, state.way === 'long', false, samples);
    core.rotateVectorInto(samples, new Float64Array(PLANE.nose), points);
    return Float64Array.from(new Float64Array(core.memory.buffer, points.ptr, points.length));
  } finally {
    samples.free();
    points.free();
  }
}

/** @type {import('./types').Model<S, { q0: Float64Array, q1: Float64Array, dot: number, omega: number, rotation: number, t: number, q: Float64Array }>} */
const model = {
  id: 'slerp',
  title: 'Slerp entre deux orientations',
  fields: {
    h0: angle('h₀', 0),
    p0: angle('p₀', 0, -90, 90),
    b0: angle('b₀', 0),
    h1: angle('h₁', 150),
    p1: angle('p₁', -30, -90, 90),
    b1: angle('b₁', 60),
    t: { kind: 'range', label: 't', min: 0, max: 1, step: 0.01, default: 0.35, unit: '' },
    way: {
      kind: 'choice',
      label: 'Chemin',
      values: ['court', 'long'],
      labels: { court: 'le plus court', long: 'le plus long' },
      default: 'court',
    },
  },
  groups: [
    { legend: 'Orientation de départ q₀', keys: ['h0', 'p0', 'b0'] },
    { legend: 'Orientation d’arrivée q₁', keys: ['h1', 'p1', 'b1'] },
  ],
  actions: [
    {
      id: 'animer',
      label: 'Lancer l’animation (t de 0 à 1)',
      timeline: [{ ms: 3000, state: { t: [0, 1] }, steps: [0, 0.25, 0.5, 0.75, 1] }],
    },
  ],
  layout: 'wide',

  /**
   * ω is the arc of the 4D path taken: cos ω = q₀·q₁ once q₁'s sign is chosen (≥ 0 the short
   * way, ≤ 0 the long way); the plane turns by 2ω.
   */
  compute(state, core) {
    const [q0, q1] = ends(state, core);
    const half = core.quatAngle(q0, q1) / 2;
    const omega = state.way === 'long' ? Math.PI - half : half;
    return { q0, q1, dot: core.quatDot(q0, q1), omega, rotation: 2 * omega, t: state.t, q: at(state, core) };
  },

  readouts(state, core) {
    const c = model.compute(state, core);
    const deg = (/** @type {number} */ x) => `${fr(core.degrees(x), 2, { fixed: true })}°`;
    return [
      { key: 'q0', label: 'q₀', kind: 'value', text: quat(c.q0) },
      { key: 'q1', label: 'q₁', kind: 'value', text: quat(c.q1) },
      { key: 'dot', label: 'q₀ · q₁', kind: 'value', text: fr(c.dot, 4, { fixed: true }) },
      { key: 'omega', label: 'ω, l’arc de q₀ à q₁ (cos ω = ±q₀ · q₁)', kind: 'value', text: deg(c.omega) },
      { key: 'angle', label: 'Rotation de q₀ à q₁ = 2ω', kind: 'value', text: deg(c.rotation) },
      { key: 't', label: 't', kind: 'value', text: fr(c.t, 2, { fixed: true }) },
      { key: 'q', label: 'slerp(q₀, q₁, t)', kind: 'value', text: quat(c.q) },
    ];
  },

  describe(state) {
    return `L’avion à t = ${fr(state.t, 2)} sur le chemin ${state.way === 'long' ? 'le plus long' : 'le plus court'} entre l’orientation de départ et celle d’arrivée, représentées en transparence\u00a0; la ligne pointillée suit le nez.`;
  },

  poster(state, core) {
    const project = view3d(core, { scale: 62, cx: 170, cy: 150 });
    const [q0, q1] = ends(state, core);
    const q = at(state, core);
    let body = axes3d(project, 1.7);
    const path = nosePath(state, core, 48);
    const pts = [];
    for (let i = 0; i < path.length; i += 3) pts.push(project([path[i], path[i + 1], path[i + 2]]));
    body += polyline(pts, 'trail');
    body += planeSvg(core, q0, project, 'plane ghost');
    body += planeSvg(core, q1, project, 'plane ghost');
    body += planeSvg(core, q, project, 'plane');
    const n0 = planeOutline(core, q0, project).nose;
    const n1 = planeOutline(core, q1, project).nose;
    body += text([n0[0] + 6, n0[1] + 14], 'q₀') + text([n1[0] + 6, n1[1] + 14], 'q₁');
    return svgDocument(340, 300, `L’avion à t = ${fr(state.t, 2)} entre les orientations q₀ et q₁, et le chemin de son nez`, body);
  },
};

export default model;
