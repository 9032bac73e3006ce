// @ts-check
// quaternion-produit: two quaternions a and b (an axis, an angle and a norm each), the products
// ab and ba applied to two copies of the plane (they differ), associativity (ab)c = a(bc)
// with a third quaternion c typed as an axis and an angle, and ‖ab‖ = ‖a‖‖b‖. The course's
// order: p′ = q p q⁻¹, so ab applies b first, then a, about the world's axes. All from the core.
import { fr, frDeg } from '../format.mjs';
import { planeSvg } from './plane.mjs';
import { agree, angleField, axisField, num4, quat4, rotation, scaled } from './quaternion-products.mjs';
import { axes3d, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {import('./quaternion-products.mjs').AxisName} AxisName */
/** @typedef {{ axeA: AxisName, ta: number, na: number, axeB: AxisName, tb: number, nb: number, c: number[] }} S  angles in degrees; c = [nx, ny, nz, θ°] */

const norm = (/** @type {string} */ label) =>
  /** @type {import('./fields.mjs').RangeField} */ ({ kind: 'range', label, min: 0.5, max: 2, step: 0.1, default: 1, unit: '' });

/**
 * a, b, c, the products ab and ba, (ab)c and a(bc), the norms, and the angle between the
 * orientations of ab and ba (0° when they commute).
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const a = scaled(core, state.na, rotation(core, state.axeA, state.ta));
  const b = scaled(core, state.nb, rotation(core, state.axeB, state.tb));
  const c = rotation(core, state.c.slice(0, 3), state.c[3]);
  const ab = core.quatMultiply(a, b);
  const ba = core.quatMultiply(b, a);
  const abc1 = core.quatMultiply(ab, c);
  const abc2 = core.quatMultiply(a, core.quatMultiply(b, c));
  return {
    a,
    b,
    c,
    ab,
    ba,
    abc1,
    abc2,
    normA: core.quatNorm(a),
    normB: core.quatNorm(b),
    normAb: core.quatNorm(ab),
    gap: core.quatAngle(ab, ba),
  };
}

/** @type {import('./types').Model<S, { a: Float64Array, b: Float64Array, ab: Float64Array, ba: Float64Array, abc1: Float64Array, abc2: Float64Array, normAb: number, gap: number }>} */
const model = {
  id: 'quaternion-produit',
  title: 'Le produit de deux quaternions\u00a0: ab et ba',
  fields: {
    axeA: axisField('Axe de a', 'y'),
    ta: angleField('θ, angle de a', 90),
    na: norm('‖a‖, norme de a'),
    axeB: axisField('Axe de b', 'z'),
    tb: angleField('θ, angle de b', 90),
    nb: norm('‖b‖, norme de b'),
    c: { kind: 'axis-angle', label: 'c, axe et angle (associativité)', default: [1, 0, 0, 45] },
  },
  groups: [
    { legend: 'Quaternion a', keys: ['axeA', 'ta', 'na'] },
    { legend: 'Quaternion b', keys: ['axeB', 'tb', 'nb'] },
  ],
  actions: [
    { id: 'unitaires', label: 'Normes à 1', patch: () => ({ na: 1, nb: 1 }) },
    { id: 'meme-axe', label: 'b sur l’axe de a', patch: (state) => ({ axeB: state.axeA }) },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    return { a: s.a, b: s.b, ab: s.ab, ba: s.ba, abc1: s.abc1, abc2: s.abc2, normAb: s.normAb, gap: s.gap };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const commute = s.gap < 1e-9;
    const assoc = agree(s.abc1, s.abc2, 1e-12);
    return [
      { key: 'a', label: 'a', kind: 'value', text: quat4(s.a) },
      { key: 'b', label: 'b', kind: 'value', text: quat4(s.b) },
      { key: 'ab', label: 'ab (b d’abord, puis a, autour des axes du monde)', kind: 'value', text: quat4(s.ab) },
      { key: 'ba', label: 'ba (a d’abord, puis b, autour des axes du monde)', kind: 'value', text: quat4(s.ba) },
      {
        key: 'ecart',
        label: 'Rotation qui sépare les orientations de ab et de ba',
        kind: 'value',
        text: commute
          ? '0,00°\u00a0: ici ab et ba donnent la même orientation'
          : `${fr(core.degrees(s.gap), 2, { fixed: true })}°\u00a0: ab ≠ ba`,
      },
      { key: 'abc1', label: '(ab)c', kind: 'value', text: quat4(s.abc1) },
      {
        key: 'abc2',
        label: 'a(bc)',
        kind: 'value',
        text: `${quat4(s.abc2)}${assoc ? '\u00a0: égal à (ab)c' : '\u00a0: différent de (ab)c'}`,
        flag: assoc ? '' : 'faux',
      },
      { key: 'normes', label: '‖a‖ × ‖b‖', kind: 'value', text: `${num4(s.normA)} × ${num4(s.normB)} = ${num4(s.normA * s.normB)}` },
      { key: 'normAb', label: '‖ab‖', kind: 'value', text: num4(s.normAb) },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    const same = s.gap < 1e-9;
    return (
      `Repère main gauche, y vers le haut, z vers l’avant. À gauche, l’avion tourné par ab (b d’abord, puis a)\u00a0; à droite, par ba (a d’abord, puis b)\u00a0; ` +
      `en transparence, l’orientation de référence. a\u00a0: ${frDeg(state.ta, 0)} autour de ${state.axeA}\u00a0; b\u00a0: ${frDeg(state.tb, 0)} autour de ${state.axeB}. ` +
      (same
        ? 'Les deux avions ont la même orientation.'
        : `Les deux orientations diffèrent d’une rotation de ${frDeg(core.degrees(s.gap), 1)}.`)
    );
  },

  poster(state, core) {
    const s = solve(state, core);
    let body = '';
    for (const [q, cx, name] of /** @type {const} */ ([
      [s.ab, 100, 'ab\u00a0: b puis a'],
      [s.ba, 300, 'ba\u00a0: a puis b'],
    ])) {
      const project = view3d(core, { scale: 42, cx, cy: 150 });
      body += axes3d(project, 1.6);
      body += planeSvg(core, core.quatNormalize(q), project);
      body += text([cx - 60, 30], name);
    }
    body += text([12, 292], 'Repère main gauche, y vers le haut, z vers l’avant');
    return svgDocument(400, 300, 'L’avion tourné par ab à gauche et par ba à droite', body);
  },
};

export default model;
