// @ts-check
// quaternion-rotation-vecteur: a vector v turned by p′ = q p q⁻¹ (p = [0 v]), first by a, then by
// b; the single product ba gives the same vector in one sandwich (the course's order: ab
// applies b first), ab gives another. The step t from 0 to 2 plays a (0 → 1) then b (1 → 2).
// Every number from the core.
import { arc, axes3d, line, svgDocument, text, view3d } from './svg.mjs';
import { flatPolyline } from './orientations.mjs';
import { agree, quat4, rotation, sandwich, tuple4 } from './quaternion-products.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ vx: number, vy: number, vz: number, a: number[], b: number[], t: number }} S  a and b: [nx, ny, nz, θ°] */

const coord = (/** @type {string} */ label, /** @type {number} */ def) =>
  /** @type {import('./fields.mjs').RangeField} */ ({ kind: 'range', label, min: -2, max: 2, step: 0.1, default: def, unit: '' });

/** The vector part of a quaternion [w, x, y, z]. */
const vec = (/** @type {ArrayLike<number>} */ q) => new Float64Array([q[1], q[2], q[3]]);

/**
 * The quaternion of the fraction f (0 … 1) of an axis-angle field's rotation.
 * @param {Core} core
 * @param {number[]} aa  [nx, ny, nz, θ°]
 */
const part = (core, aa, f = 1) => rotation(core, aa.slice(0, 3), f * aa[3]);

/**
 * a, b, the steps v → v₁ = a p a⁻¹ → v′ = b p₁ b⁻¹, the single products ba and ab and what
 * each does to v, the check v M(ba), and the vector at the step t.
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const v = new Float64Array([state.vx, state.vy, state.vz]);
  const a = part(core, state.a);
  const b = part(core, state.b);
  const p1 = sandwich(core, a, v);
  const p2 = sandwich(core, b, vec(p1));
  const ba = core.quatMultiply(b, a);
  const ab = core.quatMultiply(a, b);
  const single = sandwich(core, ba, v);
  const other = sandwich(core, ab, v);
  const byMatrix = core.matrixApply(core.quaternionToMatrix(ba), v);
  return { v, a, b, p1, p2, ba, ab, single, other, byMatrix, now: at(state, core, state.t), zero: agree(v, [0, 0, 0], 0) };
}

/**
 * The vector at the step t: the fraction t of a for t ≤ 1, then a whole and the fraction t − 1 of b.
 * @param {S} state
 * @param {Core} core
 * @param {number} t
 */
export function at(state, core, t) {
  const v = new Float64Array([state.vx, state.vy, state.vz]);
  if (t <= 1) return core.quatRotateVector(part(core, state.a, t), v);
  const v1 = core.quatRotateVector(part(core, state.a), v);
  return core.quatRotateVector(part(core, state.b, t - 1), v1);
}

/**
 * The arc of the tip of v under a (`first`) or under b (flat [x, y, z, …], course frame).
 * @param {S} state
 * @param {Core} core
 * @param {boolean} first
 */
export function tipArc(state, core, first, n = 40) {
  return arc((f) => at(state, core, first ? f : 1 + f), n);
}

/** @type {import('./types').Model<S, { v: Float64Array, p1: Float64Array, p2: Float64Array, ba: Float64Array, single: Float64Array, other: Float64Array, now: Float64Array }>} */
const model = {
  id: 'quaternion-rotation-vecteur',
  title: 'Tourner un vecteur\u00a0: p′ = q p q⁻¹',
  fields: {
    // t first: the key control, next to the figure on every screen
    t: { kind: 'range', label: 't, étape (0 → 1\u00a0: a\u00a0; 1 → 2\u00a0: b)', min: 0, max: 2, step: 0.01, default: 2, unit: '' },
    a: { kind: 'axis-angle', label: 'a, la première rotation (axe et angle)', default: [0, 1, 0, 90] },
    b: { kind: 'axis-angle', label: 'b, la seconde rotation (axe et angle)', default: [0, 0, 1, 90] },
    vx: coord('x de v', 0),
    vy: coord('y de v', 1),
    vz: coord('z de v', 1),
  },
  groups: [{ legend: 'Le vecteur v', keys: ['vx', 'vy', 'vz'] }],
  actions: [
    {
      id: 'jouer',
      label: 'Jouer a puis b (t de 0 à 2)',
      timeline: [{ ms: 4000, state: { t: [0, 2] }, steps: [0, 0.5, 1, 1.5, 2] }],
      done: () => 'a puis b appliqués\u00a0: le vecteur est en v′ = (ba) p (ba)⁻¹.',
    },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    return { v: s.v, p1: s.p1, p2: s.p2, ba: s.ba, single: s.single, other: s.other, now: s.now };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const same = agree(vec(s.p2), vec(s.single), 1e-9);
    const differs = !agree(vec(s.other), vec(s.single), 1e-9);
    return [
      { key: 'a', label: 'a', kind: 'value', text: quat4(s.a) },
      { key: 'b', label: 'b', kind: 'value', text: quat4(s.b) },
      { key: 'p', label: 'p = [0 v]', kind: 'value', text: quat4([0, ...s.v]) },
      { key: 'p1', label: 'p₁ = a p a⁻¹ (v tourné par a)', kind: 'value', text: quat4(s.p1) },
      { key: 'p2', label: 'p₂ = b p₁ b⁻¹ (puis par b)', kind: 'value', text: quat4(s.p2) },
      { key: 'ba', label: 'ba, le produit de «\u00a0a puis b\u00a0»', kind: 'value', text: quat4(s.ba) },
      {
        key: 'single',
        label: '(ba) p (ba)⁻¹, en un seul produit',
        kind: 'value',
        text: `${quat4(s.single)}${same ? '\u00a0: égal à p₂' : '\u00a0: différent de p₂'}`,
        flag: same ? '' : 'faux',
      },
      {
        key: 'other',
        label: '(ab) p (ab)⁻¹, l’autre ordre',
        kind: 'value',
        text: `${quat4(s.other)}${differs ? '\u00a0: un autre vecteur' : '\u00a0: ici le même (a et b commutent)'}`,
      },
      { key: 'matrice', label: 'Vérification\u00a0: v M(ba)', kind: 'value', text: tuple4(s.byMatrix) },
      { key: 'now', label: 'Le vecteur à l’étape t', kind: 'value', text: tuple4(s.now) },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    return (
      `Repère main gauche, y vers le haut, z vers l’avant. Le vecteur v ${tuple4(s.v)} tourné par a devient v₁ ${tuple4(vec(s.p1))}, ` +
      `puis par b, v′ ${tuple4(vec(s.p2))}\u00a0; les arcs suivent sa pointe. En pointillé, le résultat de ab, l’autre ordre\u00a0: ${tuple4(vec(s.other))}.`
    );
  },

  poster(state, core) {
    const s = solve(state, core);
    const project = view3d(core, { scale: 60, cx: 170, cy: 160 });
    const o = project([0, 0, 0]);
    let body = axes3d(project, 1.7);
    if (!s.zero) {
      body +=
        flatPolyline(project, tipArc(state, core, true, 24), 'trail') + flatPolyline(project, tipArc(state, core, false, 24), 'trail');
      for (const [w, name, cls] of /** @type {const} */ ([
        [s.v, 'v', 'radius'],
        [vec(s.p1), 'v₁', 'radius'],
        [vec(s.p2), 'v′', 'radius'],
        [vec(s.other), 'ab', 'arc'],
      ])) {
        const tip = project(w);
        body += line(o, tip, cls) + text([tip[0] + 6, tip[1] - 6], name);
      }
    }
    body += text([12, 312], 'Repère main gauche, y vers le haut, z vers l’avant');
    return svgDocument(340, 320, 'Le vecteur v tourné par a puis par b, et par le produit ab', body);
  },
};

export default model;
