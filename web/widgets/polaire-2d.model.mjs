// polaire-2d: a point of the plane in polar coordinates (r, θ). The model: the state, what the
// core computes from it, and the poster. Shared by the build (static figure) and the browser.
import { fr, frDeg } from '../format.mjs';
import { parseState } from './state.mjs';
import { circle, line, polyline, svgDocument, text } from './svg.mjs';

export const id = 'polaire-2d';
export const title = 'Un point du plan en coordonnées polaires';

export const fields = {
  r: { kind: 'number', label: 'r (distance au pôle)', min: 0, max: 4, step: 0.1, default: 2.5, unit: '' },
  theta: { kind: 'number', label: 'θ (angle depuis l’axe polaire)', min: -360, max: 360, step: 1, default: 40, unit: 'deg' },
  unit: { kind: 'choice', label: 'Unité des angles', values: ['deg', 'rad'], labels: { deg: 'degrés', rad: 'radians' }, default: 'deg' },
};

export const parse = (raw) => parseState(fields, raw);

/** The buttons; the view module runs them. */
export const actions = [{ id: 'tourner-avancer', label: 'Tourner puis avancer' }];

export const angleUnit = (state) => (state.unit === 'rad' ? 'rad' : 'deg');

/** What the figure shows, for screen readers. */
export function describe(state, core) {
  const { x, y } = compute(state, core);
  return `Le point P est à la distance ${fr(state.r, 2)} du pôle, à l’angle ${angleText(state, core)} de l’axe polaire\u00a0: x = ${fr(x, 3)}, y = ${fr(y, 3)}.`;
}

/** Everything the figure shows, from the core. */
export function compute(state, core) {
  const theta = core.radians(state.theta);
  const [x, y] = core.polarToCartesian(state.r, theta);
  return { theta, x, y };
}

/** The angle as the chosen unit shows it. */
export function angleText(state, core) {
  return state.unit === 'rad' ? `${fr(core.radians(state.theta), 4)}\u00a0rad` : frDeg(state.theta, 1);
}

export function readouts(state, core) {
  const { x, y } = compute(state, core);
  return [
    { key: 'r', label: 'r', kind: 'value', text: fr(state.r, 2) },
    { key: 'theta', label: 'θ', kind: 'value', text: angleText(state, core) },
    { key: 'x', label: 'x = r cos θ', kind: 'value', text: fr(x, 3) },
    { key: 'y', label: 'y = r sin θ', kind: 'value', text: fr(y, 3) },
  ];
}

/** Points of the angle arc, from the polar axis to θ, at radius `radius`. */
export function arcPoints(state, core, radius, n = 32) {
  const theta = core.radians(state.theta);
  const pts = [];
  for (let i = 0; i <= n; i++) {
    const [x, y] = core.polarToCartesian(radius, core.lerp(0, theta, i / n));
    pts.push([x, y]);
  }
  return pts;
}

export function poster(state, core) {
  const S = 36, C = [170, 160];
  const P = ([x, y]) => [C[0] + S * x, C[1] - S * y];
  let body = '';
  for (let k = -4; k <= 4; k++) {
    body += line(P([k, -4]), P([k, 4]), 'grid');
    body += line(P([-4, k]), P([4, k]), 'grid');
  }
  body += line(P([0, 0]), P([4.3, 0]), 'axis axis-polar');
  body += text(P([3.1, -0.45]), 'axe polaire');
  body += circle(P([0, 0]), 4, 'pole');
  body += text(P([-0.9, -0.45]), 'pôle');
  const { x, y } = compute(state, core);
  body += polyline(arcPoints(state, core, 0.8).map(P), 'arc');
  body += line(P([0, 0]), P([x, y]), 'radius');
  body += circle(P([x, y]), 6, 'point');
  body += text([P([x, y])[0] + 8, P([x, y])[1] - 8], `P (r = ${fr(state.r, 2)} ; θ = ${angleText(state, core)})`);
  return svgDocument(340, 320, `Le point P à la distance ${fr(state.r, 2)} du pôle, à l’angle ${angleText(state, core)}`, body);
}
