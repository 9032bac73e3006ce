// @ts-check
// polaire-vers-cartesien: one point of the plane, converted both ways on the same figure.
// « polaires → cartésiennes »: the reader sets r and θ, the core gives x = r cos θ and
// y = r sin θ (polarToCartesian), drawn as the point's projections onto the two axes.
// « cartésiennes → polaires »: the reader sets x and y, the core gives the canonical (r ; θ)
// (cartesianToPolar: r = hypot(x, y), θ = atan2(y, x)), drawn as the hypotenuse and the arc.
import { fr, frDeg } from '../format.mjs';
import { arcPoints } from './polar-construction.mjs';
import { circle, line, polyline, svgDocument, text } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ sens: 'polaire' | 'cartesien', r: number, theta: number, x: number, y: number }} S  θ in degrees */
/** @typedef {{ r: number, theta: number, x: number, y: number }} C  θ in radians */

/** The point of the state, both ways: the inputs of the chosen way, the rest from the core. */
export function point(/** @type {S} */ state, /** @type {Core} */ core) {
  if (state.sens === 'cartesien') {
    const [r, theta] = core.cartesianToPolar(state.x, state.y);
    return { r, theta, x: state.x, y: state.y };
  }
  const theta = core.radians(state.theta);
  const [x, y] = core.polarToCartesian(state.r, theta);
  return { r: state.r, theta, x, y };
}

/** The texts of the four numbers: the given ones « (donné) », the computed ones with their formula. */
export function texts(/** @type {S} */ state, /** @type {Core} */ core) {
  const { r, theta, x, y } = point(state, core);
  const given = (/** @type {string} */ s) => `${s} (donné)`;
  if (state.sens === 'cartesien') {
    return {
      r: `√(x² + y²) = ${fr(r, 3, { fixed: true })}`,
      theta: `atan2(y, x) = ${fr(core.degrees(theta), 1, { fixed: true })}°`,
      x: given(fr(x, 2)),
      y: given(fr(y, 2)),
    };
  }
  return {
    r: given(fr(r, 2)),
    theta: given(frDeg(state.theta, 2)),
    x: `r cos θ = ${fr(x, 3, { fixed: true })}`,
    y: `r sin θ = ${fr(y, 3, { fixed: true })}`,
  };
}

/** The state for a point of the plane (from a drag): the chosen way's inputs rounded to their steps, the others from the core. */
export function fromPlane(/** @type {S} */ state, /** @type {Core} */ core, /** @type {number} */ px, /** @type {number} */ py) {
  const clamp = (/** @type {number} */ v) => Math.min(4, Math.max(-4, v));
  if (state.sens === 'cartesien') {
    const x = Math.round(clamp(px) * 10) / 10,
      y = Math.round(clamp(py) * 10) / 10;
    const [r, theta] = core.cartesianToPolar(x, y);
    return { x, y, r: Math.min(4, Math.round(r * 100) / 100), theta: Math.round(core.degrees(theta) * 10) / 10 };
  }
  const [r0, t0] = core.cartesianToPolar(px, py);
  const r = Math.min(4, Math.round(r0 * 10) / 10);
  // rounding to 1° can leave the canonical range (−179,6° → −180°): the core brings it back
  const theta = Math.round(core.degrees(core.canonicalPolar(1, core.radians(Math.round(core.degrees(t0))))[1]));
  const [x, y] = core.polarToCartesian(r, core.radians(theta));
  return { r, theta, x: Math.round(x * 100) / 100, y: Math.round(y * 100) / 100 };
}

/**
 * The inputs of the other sense for the same point: the computed values, rounded (the carried
 * point moves by less than a slider's notch).
 * @param {S} state
 * @param {Core} core
 * @param {S['sens']} sens
 * @returns {Partial<S>}
 */
function samePoint(state, core, sens) {
  if (sens === state.sens) return {};
  const { r, theta, x, y } = point(state, core);
  return sens === 'cartesien'
    ? { x: Math.round(x * 100) / 100, y: Math.round(y * 100) / 100 }
    : { r: Math.round(r * 100) / 100, theta: Math.round(core.degrees(theta) * 10) / 10 };
}

/** @type {import('./types').Model<S, C>} */
const model = {
  id: 'polaire-vers-cartesien',
  title: 'Des polaires aux cartésiennes, et retour',
  fields: {
    sens: {
      kind: 'choice',
      label: 'Sens de la conversion',
      values: ['polaire', 'cartesien'],
      labels: { polaire: 'polaires → cartésiennes', cartesien: 'cartésiennes → polaires' },
      default: 'polaire',
    },
    r: { kind: 'range', label: 'r (distance au pôle, donnée)', min: 0, max: 4, step: 0.1, default: 3, unit: '' },
    theta: { kind: 'range', label: 'θ (angle depuis l’axe des x, donné)', min: -180, max: 180, step: 1, default: 50, unit: 'deg' },
    x: { kind: 'range', label: 'x (abscisse, donnée)', min: -4, max: 4, step: 0.1, default: -3, unit: '' },
    y: { kind: 'range', label: 'y (ordonnée, donnée)', min: -4, max: 4, step: 0.1, default: 2, unit: '' },
  },
  actions: [
    {
      id: 'inverser',
      label: 'Même point, sens inverse',
      // the other way starts from this very point: its inputs are the computed values, rounded
      patch(state, core) {
        const sens = state.sens === 'polaire' ? 'cartesien' : 'polaire';
        return { sens, ...samePoint(state, core, sens) };
      },
    },
  ],
  // a change of sense keeps the point: the other sense's inputs are set to it
  carry(patch, state, core) {
    return patch.sens ? samePoint(state, core, patch.sens) : {};
  },

  compute(state, core) {
    return point(state, core);
  },

  readouts(state, core) {
    const t = texts(state, core);
    return [
      {
        key: 'sens',
        label: 'Sens',
        kind: 'value',
        text: state.sens === 'cartesien' ? 'on donne x et y, le cœur calcule r et θ' : 'on donne r et θ, le cœur calcule x et y',
      },
      { key: 'r', label: 'r', kind: 'value', text: t.r },
      { key: 'theta', label: 'θ', kind: 'value', text: t.theta },
      { key: 'x', label: 'x', kind: 'value', text: t.x },
      { key: 'y', label: 'y', kind: 'value', text: t.y },
    ];
  },

  describe(state, core) {
    const { r, theta, x, y } = point(state, core);
    const polar = `r = ${fr(r, 3)}, θ = ${frDeg(core.degrees(theta), 1)}`;
    const cart = `x = ${fr(x, 3)}, y = ${fr(y, 3)}`;
    return state.sens === 'cartesien'
      ? `Repère du plan, x vers la droite, y vers le haut. Le point P (${cart}) est à la distance ${polar.replace(', θ =', ' du pôle, à l’angle θ =')} de l’axe des x positifs, compté dans le sens trigonométrique.`
      : `Repère du plan, x vers la droite, y vers le haut. Le point P (${polar}) se projette en ${cart.replace(', y =', ' sur l’axe des x et y =')} sur l’axe des y.`;
  },

  poster(state, core) {
    const S = 36,
      C = [170, 165];
    const P = (/** @type {ArrayLike<number>} */ p) => [C[0] + S * p[0], C[1] - S * p[1]];
    const { r, theta, x, y } = point(state, core);
    let body = '';
    for (let k = -4; k <= 4; k++) {
      body += line(P([k, -4]), P([k, 4]), 'grid');
      body += line(P([-4, k]), P([4, k]), 'grid');
    }
    body += line(P([-4.3, 0]), P([4.3, 0]), 'axis axis-x');
    body += line(P([0, -4.3]), P([0, 4.3]), 'axis axis-y').replace('/>', ' stroke-dasharray="7 4"/>');
    body += text(P([4.3, -0.45]), 'x', 'label axis-label axis-x');
    body += text(P([0.2, 4.3]), 'y', 'label axis-label axis-y');
    body += text(P([-0.45, -0.45]), 'O');
    // the projections: dashed from P to each axis, the segments along the axes
    body += line(P([x, y]), P([x, 0]), 'ghost radius');
    body += line(P([x, y]), P([0, y]), 'ghost radius');
    body += line(P([0, 0]), P([x, 0]), 'axis axis-x');
    body += line(P([0, 0]), P([0, y]), 'axis axis-y');
    // each coordinate's name at the foot of its projection, away from P
    body += text(P([x, y >= 0 ? -0.5 : 0.3]), `x = ${fr(x, 2)}`, x < 0 ? 'label label-end' : 'label');
    body += text(P([x >= 0 ? -0.15 : 0.15, y - 0.1]), `y = ${fr(y, 2)}`, x >= 0 ? 'label label-end' : 'label');
    if (r > 0) body += polyline(arcPoints(core.degrees(theta), core, 0.8).map(P), 'arc');
    body += line(P([0, 0]), P([x, y]), 'radius');
    body += circle(P([x, y]), 6, 'point');
    const [px, py] = P([x, y]);
    body += text([px + (x >= 0 ? 8 : -8), py - 8], 'P', x >= 0 ? 'label' : 'label label-end');
    body += text(
      [8, 338],
      `P\u00a0: r = ${fr(r, 2)}, θ = ${frDeg(core.degrees(theta), 1)}\u00a0; x = ${fr(x, 2)}, y = ${fr(y, 2)}`,
      'label',
    );
    body += text([8, 358], 'x vers la droite, y vers le haut', 'label');
    return svgDocument(
      340,
      366,
      `Le point P, ses coordonnées polaires (r = ${fr(r, 2)}\u00a0; θ = ${frDeg(core.degrees(theta), 1)}) et cartésiennes (x = ${fr(x, 2)}\u00a0; y = ${fr(y, 2)})`,
      body,
    );
  },
};

export default model;
