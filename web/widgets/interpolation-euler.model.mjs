// @ts-check
// interpolation-euler: one start and one end orientation, given by Euler angles (degrees), and
// three ways between them played together: the naive lerp of the three angles, the lerp after
// wrapPi (each angle the short way), and slerp of their quaternions. Each way's orientation at
// t, its gap to slerp, the total angle it turns from start to end, and the nose's path on the
// sphere. All from the core (lerpEuler, eulerToQuaternion, slerp, quatAngle, quatRotateVector).
import { fr } from '../format.mjs';
import { PLANE } from './plane.mjs';
import { axes3d, circle, polyline, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ h0: number, p0: number, b0: number, h1: number, p1: number, b1: number, t: number }} S  angles in degrees */
/** @typedef {'naif' | 'wrap' | 'slerp'} Method */

/** The three ways, in the order they are drawn (left to right) and listed. */
export const METHODS = /** @type {const} */ ([
  { id: 'naif', name: 'Euler naïf', short: 'lerp des angles' },
  { id: 'wrap', name: 'Euler + wrapPi', short: 'lerp après wrapPi' },
  { id: 'slerp', name: 'slerp', short: 'slerp des quaternions' },
]);

/** Samples of each path (the total angle and the nose's trail). */
export const SAMPLES = 120;

const angle = (/** @type {string} */ label, /** @type {number} */ def, min = -720, max = 720) =>
  /** @type {import('./fields.mjs').RangeField} */ ({ kind: 'range', label, min, max, step: 1, default: def, unit: 'deg' });

/** The two ends, in radians: [h, p, b] each. */
export function ends(/** @type {S} */ s, /** @type {Core} */ core) {
  const r = core.radians;
  return [new Float64Array([r(s.h0), r(s.p0), r(s.b0)]), new Float64Array([r(s.h1), r(s.p1), r(s.b1)])];
}

/**
 * The orientation of one way at t, as a unit quaternion [w, x, y, z].
 * @param {Method} method
 * @param {Float64Array} e0
 * @param {Float64Array} e1
 * @param {number} t
 * @param {Core} core
 */
export function orientation(method, e0, e1, t, core) {
  if (method === 'slerp') return core.slerp(core.eulerToQuaternion(e0[0], e0[1], e0[2]), core.eulerToQuaternion(e1[0], e1[1], e1[2]), t);
  const e = core.lerpEuler(e0, e1, t, method === 'wrap');
  return core.eulerToQuaternion(e[0], e[1], e[2]);
}

/** The Euler angles of one way at t (radians): the lerped triple, or slerp's canonical one. */
export function anglesAt(
  /** @type {Method} */ method,
  /** @type {Float64Array} */ e0,
  /** @type {Float64Array} */ e1,
  t = 0,
  /** @type {Core} */ core,
) {
  if (method === 'slerp') return core.quaternionToEuler(orientation('slerp', e0, e1, t, core));
  return core.lerpEuler(e0, e1, t, method === 'wrap');
}

/**
 * The camera's pitch (degrees, the course's sign: positive looks down) for a path of the nose
 * (flat course points on the sphere of `radius`): a path near a pole is seen from that pole (a
 * detour around it shows as an arc around the pole, the short way as a line through it); any
 * other from slightly above.
 * @param {ArrayLike<number>} nose
 * @param {number} radius
 */
export function viewPitch(nose, radius) {
  let y = 0;
  for (let i = 1; i < nose.length; i += 3) y += nose[i];
  const mean = y / (nose.length / 3) / radius;
  if (mean < -0.75) return -62;
  if (mean > 0.75) return 62;
  return 22;
}

/** @type {Map<string, { nose: Float64Array, total: number }>} */
const cache = new Map();

/**
 * One way's whole path: the nose's positions (flat [x, y, z, …], SAMPLES + 1 points, course
 * frame) and the total angle turned, the sum of the angles between successive samples.
 * @param {Method} method
 * @param {S} state
 * @param {Core} core
 */
export function pathOf(method, state, core) {
  const key = `${method}|${state.h0}|${state.p0}|${state.b0}|${state.h1}|${state.p1}|${state.b1}`;
  const hit = cache.get(key);
  if (hit) return hit;
  const [e0, e1] = ends(state, core);
  const nose = new Float64Array(3 * (SAMPLES + 1));
  const tip = new Float64Array(PLANE.nose);
  let prev = orientation(method, e0, e1, 0, core);
  let total = 0;
  for (let i = 0; i <= SAMPLES; i++) {
    const q = orientation(method, e0, e1, i / SAMPLES, core);
    if (i > 0) total += core.quatAngle(prev, q);
    nose.set(core.quatRotateVector(q, tip), 3 * i);
    prev = q;
  }
  const out = { nose, total };
  if (cache.size > 60) cache.clear();
  cache.set(key, out);
  return out;
}

/**
 * What one way shows at t: its quaternion, its Euler angles (radians), its gap to slerp and the
 * total angle it turns (radians).
 * @typedef {{ q: Float64Array, angles: Float64Array, gap: number, total: number }} Way
 */
/** @typedef {Record<string, number | Float64Array>} C  `<method>.q`, `.angles`, `.gap`, `.total`; q0, q1, apart */

/**
 * The three ways at the state's t, with the two ends and the angle between them, flat (keys
 * `naif.q`, `wrap.gap`, `slerp.total`…): read one way back with `way`.
 * @param {S} state
 * @param {Core} core
 * @returns {C}
 */
export function compute(state, core) {
  const [e0, e1] = ends(state, core);
  const q0 = core.eulerToQuaternion(e0[0], e0[1], e0[2]);
  const q1 = core.eulerToQuaternion(e1[0], e1[1], e1[2]);
  const ref = orientation('slerp', e0, e1, state.t, core);
  /** @type {C} */
  const out = { q0, q1, apart: core.quatAngle(q0, q1) };
  for (const { id } of METHODS) {
    const q = orientation(id, e0, e1, state.t, core);
    out[`${id}.q`] = q;
    out[`${id}.angles`] = anglesAt(id, e0, e1, state.t, core);
    out[`${id}.gap`] = core.quatAngle(q, ref);
    out[`${id}.total`] = pathOf(id, state, core).total;
  }
  return out;
}

/** One way of `compute`'s result. */
export function way(/** @type {C} */ c, /** @type {Method} */ id) {
  return /** @type {Way} */ ({ q: c[`${id}.q`], angles: c[`${id}.angles`], gap: c[`${id}.gap`], total: c[`${id}.total`] });
}

const deg = (/** @type {Core} */ core, /** @type {number} */ x, digits = 1) => `${fr(core.degrees(x), digits, { fixed: true })}°`;
/** Euler angles (radians) in degrees, one decimal each: `(382,5° ; 0,0° ; 0,0°)`. */
const triple = (/** @type {Core} */ core, /** @type {ArrayLike<number>} */ e) =>
  `(${Array.from(e, (x) => `${fr(core.degrees(x), 1, { fixed: true })}°`).join('\u00a0; ')})`;

/** The presets of the lesson: the deck's two examples and a case near the pole. */
export const PRESETS = [
  { id: 'cas-720', label: '720° → 45°', patch: { h0: 720, p0: 0, b0: 0, h1: 45, p1: 0, b1: 0 } },
  { id: 'cas-170', label: '−170° → 170°', patch: { h0: -170, p0: 0, b0: 0, h1: 170, p1: 0, b1: 0 } },
  {
    id: 'cas-pole',
    label: 'Près du pôle\u00a0: (0°\u00a0; 70°\u00a0; 0°) → (180°\u00a0; 70°\u00a0; 180°)',
    patch: { h0: 0, p0: 70, b0: 0, h1: 180, p1: 70, b1: 180 },
  },
];

/** @type {import('./types').Model<S, C>} */
const model = {
  id: 'interpolation-euler',
  title: 'Interpoler des angles d’Euler, ou des quaternions',
  fields: {
    h0: angle('h₀', -170),
    p0: angle('p₀', 0, -90, 90),
    b0: angle('b₀', 0),
    h1: angle('h₁', 170),
    p1: angle('p₁', 0, -90, 90),
    b1: angle('b₁', 0),
    t: { kind: 'range', label: 't', min: 0, max: 1, step: 0.01, default: 0.5, unit: '' },
  },
  groups: [
    { legend: 'Orientation de départ (h₀\u00a0; p₀\u00a0; b₀)', keys: ['h0', 'p0', 'b0'] },
    { legend: 'Orientation d’arrivée (h₁\u00a0; p₁\u00a0; b₁)', keys: ['h1', 'p1', 'b1'] },
  ],
  actions: [
    ...PRESETS.map(({ id, label, patch }) => ({ id, label, patch: () => ({ ...patch, t: 0.5 }) })),
    {
      id: 'animer',
      label: 'Jouer les trois (t de 0 à 1)',
      timeline: [{ ms: 4000, state: { t: [0, 1] }, steps: [0, 0.25, 0.5, 0.75, 1] }],
    },
  ],
  layout: 'wide',

  compute,

  readouts(state, core) {
    const c = compute(state, core);
    return [
      {
        key: 'apart',
        label: 'Rotation la plus courte',
        kind: 'value',
        text: deg(core, /** @type {number} */ (c.apart)),
      },
      { key: 't', label: 't', kind: 'value', text: fr(state.t, 2, { fixed: true }) },
      ...METHODS.map(({ id, name }) => ({
        key: `angles-${id}`,
        label: `(h\u00a0; p\u00a0; b) à t, ${name}`,
        kind: /** @type {const} */ ('value'),
        text: triple(core, way(c, id).angles),
      })),
      {
        key: 'ways',
        label: 'Les trois méthodes',
        kind: 'table',
        caption: 'L’écart avec slerp à t, et l’angle total parcouru de t = 0 à t = 1',
        head: ['Méthode', 'Écart avec slerp', 'Angle parcouru'],
        rows: METHODS.map(({ id, name }) => {
          const w = way(c, id);
          return [name, deg(core, w.gap), deg(core, w.total)];
        }),
        // slerp, the reference the gaps are measured from
        active: 2,
      },
    ];
  },

  describe(state, core) {
    const c = compute(state, core);
    const parts = METHODS.map(({ id, name }) => `${name}, ${deg(core, way(c, id).total, 0)} parcourus`);
    return `Trois vues côte à côte, repère main gauche du cours, y vers le haut\u00a0: le même avion va du départ à l’arrivée (en transparence), séparés de ${deg(core, /** @type {number} */ (c.apart), 0)}, par trois méthodes (${parts.join('\u00a0; ')})\u00a0; la ligne sur la sphère suit le nez, l’avion est dessiné à t = ${fr(state.t, 2)}.`;
  },

  poster(state, core) {
    const W = 200;
    let body = '';
    const c = compute(state, core);
    const radius = core.cartesianToSphericalHp(PLANE.nose[0], PLANE.nose[1], PLANE.nose[2])[0];
    const pitch = viewPitch(pathOf('slerp', state, core).nose, radius);
    METHODS.forEach(({ id, name }, k) => {
      const project = view3d(core, { pitch, scale: 44, cx: W * k + W / 2, cy: 160 });
      body += axes3d(project, 1.5);
      const { nose } = pathOf(id, state, core);
      const pts = [];
      for (let i = 0; i < nose.length; i += 3) pts.push(project([nose[i], nose[i + 1], nose[i + 2]]));
      body += polyline(pts, 'trail');
      const n = core.quatRotateVector(way(c, id).q, new Float64Array(PLANE.nose));
      body += circle(project(n), 5, 'point');
      body += text([W * k + 10, 24], name, 'label');
      body += text([W * k + 10, 300], `${deg(core, way(c, id).total, 0)} parcourus`, 'label');
    });
    body += text([10, 326], 'Repère main gauche, y vers le haut\u00a0; la ligne suit le nez de l’avion.', 'label');
    return svgDocument(3 * W, 336, 'Le chemin du nez de l’avion selon les trois méthodes d’interpolation', body);
  },
};

export default model;
