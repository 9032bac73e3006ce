// @ts-check
// spheriques-jeu: a point in the course's game convention (left-handed, y up, z forward;
// heading h about y, positive to the right; pitch p positive down), given as (r ; h ; p) or as
// (x ; y ; z), with the conversion both ways; beside it, the same point in the mathematicians'
// convention (right-handed, z up) with its (r ; θ ; φ). Every number from the core.
//
// The two frames describe the same space: x to the right, the game's z forward, the game's y
// up. The math frame (X, Y, Z) is right-handed with Z up, X to the right and Y forward, so the
// same point has (X ; Y ; Z) = (x ; z ; y): y and z exchanged, a relabelling and no arithmetic.
// Its angles are then θ = 90° − h (up to a whole turn) and φ = 90° + p.
import { fr, frDeg, frTuple } from '../format.mjs';
import { hpArcs } from './game-frame.mjs';
import { arc, circle, line, polyline, svgDocument, text, view3d, AXIS_DASH } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ mode: 'spherique' | 'cartesien', r: number, h: number, p: number, x: number, y: number, z: number }} S  angles in degrees */
/** @typedef {ArrayLike<number>} V */

/**
 * The math frame's coordinates (X ; Y ; Z) of the game frame's point (x ; y ; z): y and z
 * exchanged (X right, Y forward, Z up: right-handed), the same point of space.
 * @param {V} v
 */
export const toMathFrame = (v) => new Float64Array([v[0], v[2], v[1]]);

/**
 * The game frame's coordinates of a math-frame point (X ; Y ; Z): the same exchange.
 * @param {V} v
 */
export const fromMathFrame = (v) => new Float64Array([v[0], v[2], v[1]]);

/**
 * The azimuth arc (in the XY plane, from +X to θ) and the zenith arc (from +Z to φ) of
 * (θ ; φ), radius `radius`, drawn in the game frame (through fromMathFrame); radians.
 * @param {Core} core
 * @param {number} theta
 * @param {number} phi
 * @param {number} radius
 */
export function thetaPhiArcs(core, theta, phi, radius) {
  return {
    theta: arc((t) => fromMathFrame(core.sphericalToCartesian(radius, core.lerp(0, theta, t), core.radians(90)))),
    phi: arc((t) => fromMathFrame(core.sphericalToCartesian(radius, theta, core.lerp(0, phi, t)))),
  };
}

/**
 * The point of the state in the game frame, and its (r ; h ; p) and math (r ; θ ; φ) forms.
 * @param {S} state
 * @param {Core} core
 */
function solve(state, core) {
  const given = state.mode === 'cartesien';
  const v = given
    ? new Float64Array([state.x, state.y, state.z])
    : core.sphericalHpToCartesian(state.r, core.radians(state.h), core.radians(state.p));
  const hp = given
    ? core.cartesianToSphericalHp(v[0], v[1], v[2])
    : new Float64Array([state.r, core.radians(state.h), core.radians(state.p)]);
  const m = toMathFrame(v);
  const math = core.cartesianToSpherical(m[0], m[1], m[2]);
  return { v, hp, m, math };
}

const deg = (/** @type {Core} */ core, /** @type {number} */ rad) => frDeg(core.degrees(rad), 1);
const tuple3 = (/** @type {V} */ v) => frTuple(v, 3, { fixed: true });

/** @type {import('./types').Model<S, { x: number, y: number, z: number, r: number, h: number, p: number, theta: number, phi: number }>} */
const model = {
  id: 'spheriques-jeu',
  title: 'Cap et tangage\u00a0: le point en sphériques des jeux, et en sphériques des mathématiciens',
  fields: {
    mode: {
      kind: 'choice',
      label: 'Le point est donné par',
      values: ['spherique', 'cartesien'],
      labels: { spherique: 'ses sphériques (r\u00a0; h\u00a0; p)', cartesien: 'ses cartésiennes (x\u00a0; y\u00a0; z)' },
      default: 'spherique',
    },
    r: { kind: 'range', label: 'r (distance à l’origine)', min: 0, max: 3, step: 0.1, default: 2, unit: '' },
    h: { kind: 'range', label: 'h, cap (autour de y, positif vers la droite)', min: -180, max: 180, step: 1, default: -70, unit: 'deg' },
    p: { kind: 'range', label: 'p, tangage (positif vers le bas)', min: -90, max: 90, step: 1, default: -25, unit: 'deg' },
    x: { kind: 'range', label: 'x (vers la droite)', min: -3, max: 3, step: 0.1, default: 1, unit: '' },
    y: { kind: 'range', label: 'y (vers le haut)', min: -3, max: 3, step: 0.1, default: 1, unit: '' },
    z: { kind: 'range', label: 'z (vers l’avant)', min: -3, max: 3, step: 0.1, default: 1, unit: '' },
  },
  groups: [
    { legend: 'Saisie', keys: ['mode'] },
    { legend: 'Sphériques des jeux (r\u00a0; h\u00a0; p), quand le point est donné par elles', keys: ['r', 'h', 'p'] },
    { legend: 'Cartésiennes (x\u00a0; y\u00a0; z), quand le point est donné par elles', keys: ['x', 'y', 'z'] },
  ],
  layout: 'wide',

  // a change of input mode keeps the point: the other mode's inputs are set to it
  carry(patch, state, core) {
    if (!patch.mode || patch.mode === state.mode) return {};
    const { v, hp } = solve(state, core);
    return patch.mode === 'cartesien' ? { x: v[0], y: v[1], z: v[2] } : { r: hp[0], h: core.degrees(hp[1]), p: core.degrees(hp[2]) };
  },

  compute(state, core) {
    const { v, hp, math } = solve(state, core);
    return { x: v[0], y: v[1], z: v[2], r: hp[0], h: hp[1], p: hp[2], theta: math[1], phi: math[2] };
  },

  readouts(state, core) {
    const { v, hp, m, math } = solve(state, core);
    return [
      { key: 'xyz', label: '(x\u00a0; y\u00a0; z) = (r cos p sin h\u00a0; −r sin p\u00a0; r cos p cos h)', kind: 'value', text: tuple3(v) },
      {
        key: 'rhp',
        label: '(r\u00a0; h\u00a0; p), h = atan2(x, z), p = atan2(−y, √(x² + z²))',
        kind: 'value',
        text: `(${fr(hp[0], 3, { fixed: true })}\u00a0; ${deg(core, hp[1])}\u00a0; ${deg(core, hp[2])})`,
      },
      {
        key: 'XYZ',
        label: 'Repère des mathématiciens\u00a0: (X\u00a0; Y\u00a0; Z) = (x\u00a0; z\u00a0; y)',
        kind: 'value',
        text: tuple3(m),
      },
      {
        key: 'rtp',
        label: '(r\u00a0; θ\u00a0; φ), θ = 90° − h à un tour près, φ = 90° + p',
        kind: 'value',
        text: `(${fr(math[0], 3, { fixed: true })}\u00a0; ${deg(core, math[1])}\u00a0; ${deg(core, math[2])})`,
      },
    ];
  },

  describe(state, core) {
    const { v, hp, math } = solve(state, core);
    return (
      `À gauche, le repère main gauche du cours, y vers le haut et z vers l’avant\u00a0: le point P à la distance ${fr(hp[0], 2)}, ` +
      `au cap ${deg(core, hp[1])} et au tangage ${deg(core, hp[2])}, soit ${tuple3(v)}. ` +
      `À droite, le même point dans le repère main droite des mathématiciens, Z vers le haut\u00a0: θ = ${deg(core, math[1])}, φ = ${deg(core, math[2])}.`
    );
  },

  poster(state, core) {
    const { v, hp, math } = solve(state, core);
    let body = '';
    const panels = /** @type {const} */ ([
      [0, ['x', 'y', 'z'], 'Jeux\u00a0: main gauche, y en haut'],
      [340, ['X', 'Z', 'Y'], 'Maths\u00a0: main droite, Z en haut'],
    ]);
    for (const [dx, names, title] of panels) {
      const project = view3d(core, { scale: 50, cx: 170 + dx, cy: 175 });
      // the axes along the game frame's x, y, z, named in each frame (the math Z is the game y)
      [
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
      ].forEach((e, i) => {
        const end = project(e.map((c) => c * 2.6));
        const cls = `axis axis-${names[i].toLowerCase()}`;
        const dash = AXIS_DASH[/** @type {'x' | 'y' | 'z'} */ (names[i].toLowerCase())];
        body += line(project([0, 0, 0]), end, cls).replace('/>', dash ? ` stroke-dasharray="${dash}" stroke-linecap="round"/>` : '/>');
        body += text([end[0] + 4, end[1] - 4], names[i], `label axis-label axis-${names[i].toLowerCase()}`);
      });
      body += text([dx + 12, 22], title);
      const P = project(v);
      body += line(project([0, 0, 0]), P, 'radius');
      body += line(P, project([v[0], 0, v[2]]), 'ghost radius');
      const arcs = dx === 0 ? hpArcs(core, hp[1], hp[2], 0.9) : thetaPhiArcs(core, math[1], math[2], 0.9);
      for (const flat of Object.values(arcs)) {
        const pts = [];
        for (let i = 0; i < flat.length; i += 3) pts.push(project([flat[i], flat[i + 1], flat[i + 2]]));
        body += polyline(pts, 'arc');
      }
      body += circle(P, 5, 'point') + text([P[0] + 8, P[1] - 8], 'P');
    }
    return svgDocument(
      680,
      320,
      `Le point P (r = ${fr(hp[0], 2)}\u00a0; h = ${deg(core, hp[1])}\u00a0; p = ${deg(core, hp[2])}) dans les deux conventions`,
      body,
    );
  },
};

export default model;
