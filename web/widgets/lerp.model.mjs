// @ts-check
// lerp: two points a and b of the plane, the point l = lerp(a, b, β) = (1 − β) a + β b at the
// fraction β of the segment, and the frames of an animation from a to b that lasts 2 s at
// `fps` images per second (60 at 30 FPS): the core's lerpPoint and lerpFrames.
import { fr, frTuple } from '../format.mjs';
import { circle, line, svgDocument, text } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ ax: number, ay: number, bx: number, by: number, beta: number, fps: number }} S */
/** @typedef {{ a: Float64Array, b: Float64Array, l: Float64Array, frames: Float64Array, count: number, frame: number, step: number }} C */

/** The animation's length, in seconds (the deck's example: 2 s). */
export const SECONDS = 2;

const coord = (/** @type {string} */ label, /** @type {number} */ def) =>
  /** @type {import('./fields.mjs').RangeField} */ ({ kind: 'range', label, min: -4, max: 4, step: 0.1, default: def, unit: '' });

/** The points a, b (z = 0) and l = lerp(a, b, β), from the core. */
export function points(/** @type {S} */ state, /** @type {Core} */ core) {
  const a = new Float64Array([state.ax, state.ay, 0]);
  const b = new Float64Array([state.bx, state.by, 0]);
  return { a, b, l: core.lerpPoint(a, b, state.beta) };
}

/**
 * Everything the widget shows: the points, the `count` frames after the start (flat
 * [x, y, z, …], the last one is b), the frame nearest β and the distance between two frames.
 * @param {S} state
 * @param {Core} core
 * @returns {C}
 */
export function compute(state, core) {
  const { a, b, l } = points(state, core);
  const count = Math.round(SECONDS * state.fps);
  const frames = core.lerpFrames(a, b, count);
  const frame = Math.round(state.beta * count);
  const first = core.lerpPoint(a, b, 1 / count);
  const step = core.cartesianToPolar(first[0] - a[0], first[1] - a[1])[0];
  return { a, b, l, frames, count, frame, step };
}

const pair = (/** @type {ArrayLike<number>} */ p, digits = 2) => frTuple([p[0], p[1]], digits, { fixed: true });

/** @type {import('./types').Model<S, C>} */
const model = {
  id: 'lerp',
  title: 'L’interpolation linéaire entre deux points',
  fields: {
    ax: coord('x de a', -3),
    ay: coord('y de a', -1.5),
    bx: coord('x de b', 3),
    by: coord('y de b', 2),
    beta: { kind: 'range', label: 'β (fraction du segment parcourue)', min: 0, max: 1, step: 0.01, default: 0.25, unit: '' },
    fps: { kind: 'range', label: 'Images par seconde (animation de 2 s)', min: 1, max: 60, step: 1, default: 30, unit: '', integer: true },
  },
  groups: [
    { legend: 'Point de départ a', keys: ['ax', 'ay'] },
    { legend: 'Point d’arrivée b', keys: ['bx', 'by'] },
  ],
  actions: [
    {
      id: 'animer',
      label: 'Jouer l’animation (β de 0 à 1 en 2\u00a0s)',
      timeline: [{ ms: SECONDS * 1000, state: { beta: [0, 1] }, steps: [0, 0.25, 0.5, 0.75, 1] }],
    },
  ],

  compute,

  readouts(state, core) {
    const c = compute(state, core);
    const b = fr(state.beta, 2, { fixed: true });
    const rest = fr(1 - state.beta, 2, { fixed: true });
    return [
      { key: 'l', label: `l = (1 − β) a + β b = ${rest} a + ${b} b`, kind: 'value', text: pair(c.l, 3) },
      {
        key: 'count',
        label: 'Images après le départ',
        kind: 'value',
        text: `${c.count} (${SECONDS}\u00a0s × ${state.fps} images par seconde)`,
      },
      {
        key: 'frame',
        label: 'Image la plus proche de β',
        kind: 'value',
        text: `n°\u00a0${c.frame} sur ${c.count}, à ${fr(c.frame / state.fps, 3)}\u00a0s`,
      },
      { key: 'step', label: 'Distance entre deux images', kind: 'value', text: fr(c.step, 4, { fixed: true }) },
    ];
  },

  describe(state, core) {
    const c = compute(state, core);
    return `Repère du plan, x vers la droite, y vers le haut. Le segment de a ${pair(c.a, 1)} à b ${pair(c.b, 1)}, les ${c.count} positions d’une animation de ${SECONDS} s à ${state.fps} images par seconde, régulièrement espacées, et le point l ${pair(c.l, 3)} à la fraction β = ${fr(state.beta, 2)} du segment.`;
  },

  poster(state, core) {
    const S = 36,
      O = [170, 160];
    const P = (/** @type {ArrayLike<number>} */ p) => [O[0] + S * p[0], O[1] - S * p[1]];
    const c = compute(state, core);
    let body = '';
    for (let k = -4; k <= 4; k++) body += line(P([k, -4]), P([k, 4]), 'grid') + line(P([-4, k]), P([4, k]), 'grid');
    body += line(P([-4.3, 0]), P([4.3, 0]), 'axis axis-x');
    body += line(P([0, -4.3]), P([0, 4.3]), 'axis axis-y').replace('/>', ' stroke-dasharray="7 4"/>');
    body += text(P([4.3, -0.45]), 'x', 'label axis-label axis-x') + text(P([0.2, 4.3]), 'y', 'label axis-label axis-y');
    body += line(P(c.a), P(c.b), 'ghost radius');
    for (let i = 0; i < c.frames.length; i += 3) body += circle(P([c.frames[i], c.frames[i + 1]]), 2, 'arc');
    body += circle(P(c.a), 5, 'point') + circle(P(c.b), 5, 'point') + circle(P(c.l), 6, 'point');
    const [ax, ay] = P(c.a),
      [bx, by] = P(c.b),
      [lx, ly] = P(c.l);
    body += text([ax - 14, ay + 16], 'a') + text([bx + 8, by - 8], 'b') + text([lx + 8, ly + 16], 'l');
    body += text([8, 332], `l = ${pair(c.l, 3)}, β = ${fr(state.beta, 2)}\u00a0; ${c.count} images en ${SECONDS} s`, 'label');
    body += text([8, 352], 'x vers la droite, y vers le haut', 'label');
    return svgDocument(
      340,
      360,
      `Le point l à la fraction β = ${fr(state.beta, 2)} du segment de a à b, et les ${c.count} images de l’animation`,
      body,
    );
  },
};

export default model;
