// @ts-check
// polaire-2d: a point of the plane in polar coordinates (r, θ). The model: the state, what the
// core computes from it, and the poster. Shared by the build (static figure) and the browser.
import { fr, frDeg } from '../format.mjs';
import { arcPoints } from './polar-construction.mjs';
import { circle, line, polyline, svgDocument, text } from './svg.mjs';

export { arcPoints };

/** @typedef {import('./types').Core} Core */
/** @typedef {{ r: number, theta: number, unit: 'deg' | 'rad' }} S  r, θ in degrees, the unit shown */

/** The angle as the chosen unit shows it. */
export function angleText(/** @type {S} */ state, /** @type {Core} */ core) {
  return state.unit === 'rad' ? `${fr(core.radians(state.theta), 4)}\u00a0rad` : frDeg(state.theta, 1);
}

/** @type {import('./types').Model<S, { r: number, theta: number, x: number, y: number }>} */
const model = {
  id: 'polaire-2d',
  title: 'Un point du plan en coordonnées polaires',
  fields: {
    r: { kind: 'range', label: 'r (distance au pôle)', min: 0, max: 4, step: 0.1, default: 2.5, unit: '' },
    theta: { kind: 'range', label: 'θ (angle depuis l’axe polaire)', min: -360, max: 360, step: 1, default: 40, unit: 'deg' },
    unit: { kind: 'choice', label: 'Unité des angles', values: ['deg', 'rad'], labels: { deg: 'degrés', rad: 'radians' }, default: 'deg' },
  },
  actions: [
    {
      id: 'tourner-avancer',
      label: 'Tourner puis avancer',
      // phase 0 turns the ray from the polar axis to θ, phase 1 moves along it from 0 to r
      timeline: [
        { ms: 1400, pose: { phase: [0, 0], s: [0, 1] }, status: () => 'D’abord tourner de θ…' },
        { ms: 1400, pose: { phase: [1, 1], s: [0, 1] }, status: () => '… ensuite avancer de r.' },
      ],
      done: () => '',
    },
  ],
  angleUnit: (state) => (state.unit === 'rad' ? 'rad' : 'deg'),

  compute(state, core) {
    const theta = core.radians(state.theta);
    const [x, y] = core.polarToCartesian(state.r, theta);
    return { r: state.r, theta, x, y };
  },

  readouts(state, core) {
    const { r, x, y } = model.compute(state, core);
    return [
      { key: 'r', label: 'r', kind: 'value', text: fr(r, 2) },
      { key: 'theta', label: 'θ', kind: 'value', text: angleText(state, core) },
      { key: 'x', label: 'x = r cos θ', kind: 'value', text: fr(x, 3, { fixed: true }) },
      { key: 'y', label: 'y = r sin θ', kind: 'value', text: fr(y, 3, { fixed: true }) },
    ];
  },

  describe(state, core) {
    const { x, y } = model.compute(state, core);
    return `Le point P est à la distance ${fr(state.r, 2)} du pôle, à l’angle ${angleText(state, core)} de l’axe polaire\u00a0: x = ${fr(x, 3)}, y = ${fr(y, 3)}.`;
  },

  poster(state, core) {
    const S = 36,
      C = [170, 160];
    const P = (/** @type {ArrayLike<number>} */ p) => [C[0] + S * p[0], C[1] - S * p[1]];
    let body = '';
    for (let k = -4; k <= 4; k++) {
      body += line(P([k, -4]), P([k, 4]), 'grid');
      body += line(P([-4, k]), P([4, k]), 'grid');
    }
    body += line(P([0, 0]), P([4.3, 0]), 'axis axis-polar');
    body += text(P([3.1, -0.45]), 'axe polaire');
    body += circle(P([0, 0]), 4, 'pole');
    body += text(P([-0.9, -0.45]), 'pôle');
    const { x, y } = model.compute(state, core);
    const r = fr(state.r, 2);
    body += polyline(arcPoints(state.theta, core, 0.8).map(P), 'arc');
    body += line(P([0, 0]), P([x, y]), 'radius');
    body += circle(P([x, y]), 6, 'point');
    // the label reads away from the pole, so that it stays inside the figure on either side
    const [px, py] = P([x, y]);
    const label = `P (r = ${r}\u00a0; θ = ${angleText(state, core)})`;
    body += x > 0 ? text([px - 8, py - 10], label, 'label label-end') : text([px + 8, py - 10], label);
    return svgDocument(340, 320, `Le point P à la distance ${r} du pôle, à l’angle ${angleText(state, core)}`, body);
  },
};

export default model;
