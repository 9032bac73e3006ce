// @ts-check
// quaternion-produit-scalaire: two orientations of the plane, a typed as an axis and an angle,
// b turning about a chosen axis by an angle from −360° to 360° (so that b passes through −b's
// values); the dot product a·b = cos ω (ω the angle between the quaternions), the angle of the
// rotation between the orientations 2 arccos|a·b| (the core's quatAngle), the sign of a·b and
// what slerp does with it (it replaces b by −b when a·b < 0), and the curve of a·b as b turns.
// Every number from the core.
import { fr, frDeg } from '../format.mjs';
import { planeOutline, planeSvg } from './plane.mjs';
import { axisField, num4, quat4, rotation } from './quaternion-products.mjs';
import { arc, axes3d, circle, line, polyline, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {import('./quaternion-products.mjs').AxisName} AxisName */
/** @typedef {{ a: number[], axeB: AxisName, tb: number }} S  a: [nx, ny, nz, θ°]; tb in degrees */

/** The range of b's angle, in degrees: two turns, so that b meets −b. */
export const SWEEP = 360;

/**
 * a, b, their dot product, the angle ω between the quaternions (the norm of log(b a⁻¹)), the
 * rotation between the orientations, the end slerp starts towards (b or −b) and the orientation
 * halfway along slerp.
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const qa = rotation(core, state.a.slice(0, 3), state.a[3]);
  const qb = rotation(core, state.axeB, state.tb);
  const dot = core.quatDot(qa, qb);
  const target = dot < 0 ? core.quatNegate(qb) : qb;
  return {
    qa,
    qb,
    dot,
    omega: core.quatNorm(core.quatLog(core.quatDifference(qa, qb))),
    theta: core.quatAngle(qa, qb),
    target,
    dotTarget: core.quatDot(qa, target),
    mid: core.slerp(qa, qb, 0.5),
  };
}

/**
 * The curve of a·b as b's angle goes from −SWEEP to SWEEP degrees about b's axis: flat
 * [θ°, a·b, …], from the core.
 * @param {S} state
 * @param {Core} core
 */
export function curve(state, core, n = 96) {
  const qa = rotation(core, state.a.slice(0, 3), state.a[3]);
  const out = new Float64Array(2 * (n + 1));
  for (let i = 0; i <= n; i++) {
    const deg = core.lerp(-SWEEP, SWEEP, i / n);
    out[2 * i] = deg;
    out[2 * i + 1] = core.quatDot(qa, rotation(core, state.axeB, deg));
  }
  return out;
}

/**
 * The path of a point of the plane (course frame) along slerp from a to b, t from 0 to 1:
 * flat [x, y, z, …], the short way.
 * @param {Core} core
 * @param {Float64Array} qa
 * @param {Float64Array} qb
 * @param {number[]} point
 */
export function slerpPath(core, qa, qb, point, n = 40) {
  const v = new Float64Array(point);
  return arc((t) => core.quatRotateVector(core.slerp(qa, qb, t), v), n);
}

/** The French word of the sign of a·b. */
export function signOf(/** @type {number} */ dot) {
  if (Math.abs(dot) < 1e-12) return 'nul';
  return dot > 0 ? 'positif' : 'négatif';
}

/** @type {import('./types').Model<S, { qa: Float64Array, qb: Float64Array, dot: number, omega: number, theta: number, target: Float64Array }>} */
const model = {
  id: 'quaternion-produit-scalaire',
  title: 'Le produit scalaire de deux quaternions\u00a0: a·b = cos(ω)',
  fields: {
    a: { kind: 'axis-angle', label: 'a, orientation fixe (axe et angle)', default: [0, 1, 0, 0] },
    axeB: axisField('Axe de b', 'y'),
    tb: { kind: 'range', label: 'α, angle de b autour de son axe', min: -SWEEP, max: SWEEP, step: 1, default: 90, unit: 'deg' },
  },
  actions: [
    {
      id: 'tourner',
      label: 'Faire tourner b de −360° à 360°',
      timeline: [{ ms: 6000, state: { tb: [-SWEEP, SWEEP] }, steps: [-360, -180, 0, 180, 360] }],
      done: () => 'b a fait deux tours\u00a0: a·b est revenu à sa valeur de départ.',
    },
    {
      id: 'oppose',
      label: 'Remplacer b par −b (un tour de plus)',
      patch: (state) => ({ tb: state.tb > 0 ? state.tb - 360 : state.tb + 360 }),
    },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    return { qa: s.qa, qb: s.qb, dot: s.dot, omega: s.omega, theta: s.theta, target: s.target };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const deg2 = (/** @type {number} */ r) => `${fr(core.degrees(r), 2, { fixed: true })}°`;
    return [
      { key: 'qa', label: 'a', kind: 'value', text: quat4(s.qa) },
      { key: 'qb', label: 'b', kind: 'value', text: quat4(s.qb) },
      { key: 'dot', label: 'a·b = w₁w₂ + x₁x₂ + y₁y₂ + z₁z₂', kind: 'value', text: `${num4(s.dot)}\u00a0: ${signOf(s.dot)}` },
      { key: 'omega', label: 'ω, l’angle entre les quaternions (cos(ω) = a·b)', kind: 'value', text: deg2(s.omega) },
      { key: 'abs', label: '|a·b| = cos(θ/2)', kind: 'value', text: num4(Math.abs(s.dot)) },
      { key: 'theta', label: 'θ, la rotation qui sépare les deux orientations', kind: 'value', text: deg2(s.theta) },
      {
        key: 'slerp',
        label: 'slerp de a vers b part vers',
        kind: 'value',
        text: s.dot < 0 ? `−b = ${quat4(s.target)}, car a·b < 0\u00a0; a·(−b) = ${num4(s.dotTarget)}` : `b tel quel, car a·b ≥ 0`,
      },
      { key: 'mid', label: 'slerp(a, b, ½), à mi-chemin', kind: 'value', text: quat4(s.mid) },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    return (
      `Repère main gauche, y vers le haut, z vers l’avant. En transparence, l’avion dans l’orientation a\u00a0; opaque, dans l’orientation b, ` +
      `tournée de ${frDeg(state.tb, 0)} autour de ${state.axeB === 'd' ? 'la diagonale' : state.axeB}. Le produit scalaire a·b vaut ${fr(s.dot, 4)} (${signOf(s.dot)})\u00a0; ` +
      `les deux orientations sont séparées par une rotation de ${frDeg(core.degrees(s.theta), 1)}. La courbe trace a·b quand l’angle de b va de −360° à 360°\u00a0; le point marque l’angle choisi.`
    );
  },

  poster(state, core) {
    const s = solve(state, core);
    const project = view3d(core, { scale: 46, cx: 130, cy: 160 });
    let body = axes3d(project, 1.6);
    body += planeSvg(core, s.qa, project, 'plane ghost') + planeSvg(core, s.qb, project);
    const na = planeOutline(core, s.qa, project).nose;
    const nb = planeOutline(core, s.qb, project).nose;
    body += text([na[0] + 6, na[1] + 14], 'a') + text([nb[0] + 6, nb[1] + 14], 'b');
    // the curve of a·b against b's angle, on the right
    const [x0, y0, half, unit] = [270, 150, 110, 70];
    const place = (/** @type {number} */ deg, /** @type {number} */ v) => [x0 + (deg / SWEEP) * half, y0 - v * unit];
    const c = curve(state, core, 48);
    const pts = [];
    for (let i = 0; i + 1 < c.length; i += 2) pts.push(place(c[i], c[i + 1]));
    body += line(place(-SWEEP, 0), place(SWEEP, 0), 'grid') + line(place(0, -1), place(0, 1), 'grid');
    body += polyline(pts, 'trail') + circle(place(state.tb, s.dot), 5, 'point');
    body += text([x0 - half, y0 - unit - 10], 'a·b') + text([x0 + half - 40, y0 + 16], 'α de b');
    body += text([12, 292], 'Repère main gauche, y vers le haut, z vers l’avant');
    return svgDocument(400, 300, 'L’avion dans les orientations a et b, et la courbe du produit scalaire a·b', body);
  },
};

export default model;
