// @ts-check
// cylindriques: a point in cylindrical coordinates (r ; θ ; z), the mathematicians' frame
// (right-handed, z up): polar coordinates in the xy plane, then a height. The way there
// (cylindrical → Cartesian) and the way back (Cartesian → cylindrical), both by the core.
import { fr } from '../format.mjs';
import { circle, polyline, svgDocument, text } from './svg.mjs';
import { FRAME, SENS, arc, axesZUp, carrySens, dashed, deg1, n3, projectZUp } from './zup.mjs';

/** @typedef {import('./types').Core} Core */
/**
 * @typedef {{ sens: 'aller' | 'retour', r: number, theta: number, z: number, x: number, y: number }} S
 * r, θ (degrees), z drive the point on the way there; x, y and the same z on the way back
 */
/** @typedef {{ r: number, theta: number, x: number, y: number, z: number }} C  θ in radians, canonical on the way back */

/** @type {import('./types').Model<S, C>} */
const model = {
  id: 'cylindriques',
  title: 'Coordonnées cylindriques (r\u00a0; θ\u00a0; z)',
  fields: {
    sens: {
      kind: 'choice',
      label: 'Sens de la conversion',
      values: [...SENS],
      labels: { aller: 'cylindriques → cartésiennes', retour: 'cartésiennes → cylindriques' },
      default: 'aller',
    },
    r: { kind: 'range', label: 'Aller\u00a0: r (distance à l’axe z)', min: 0, max: 3, step: 0.1, default: 2, unit: '' },
    theta: { kind: 'range', label: 'Aller\u00a0: θ (angle depuis l’axe x)', min: -180, max: 180, step: 1, default: 50, unit: 'deg' },
    x: { kind: 'range', label: 'Retour\u00a0: x', min: -3, max: 3, step: 0.1, default: -1.5, unit: '' },
    y: { kind: 'range', label: 'Retour\u00a0: y', min: -3, max: 3, step: 0.1, default: 1, unit: '' },
    z: { kind: 'range', label: 'z (hauteur, dans les deux sens)', min: -2, max: 2, step: 0.1, default: 1.5, unit: '' },
  },

  // a change of sense keeps the point: the other sense's inputs are set to it (z is shared)
  carry(patch, state, core) {
    return carrySens(patch, state, model.compute(state, core), ['r', 'theta', 'z'], core.degrees);
  },

  compute(state, core) {
    if (state.sens === 'retour') {
      const [r, theta, z] = core.cartesianToCylindrical(state.x, state.y, state.z);
      return { r, theta, z, x: state.x, y: state.y };
    }
    const theta = core.radians(state.theta);
    const [x, y, z] = core.cylindricalToCartesian(state.r, theta, state.z);
    return { r: state.r, theta, x, y, z };
  },

  readouts(state, core) {
    const c = model.compute(state, core);
    const rows = {
      r: { key: 'r', label: state.sens === 'retour' ? 'r = √(x² + y²)' : 'r', kind: /** @type {const} */ ('value'), text: n3(c.r) },
      theta: {
        key: 'theta',
        label: state.sens === 'retour' ? 'θ = atan2(y, x)' : 'θ',
        kind: /** @type {const} */ ('value'),
        text: deg1(core, c.theta),
      },
      x: { key: 'x', label: state.sens === 'retour' ? 'x' : 'x = r cos θ', kind: /** @type {const} */ ('value'), text: n3(c.x) },
      y: { key: 'y', label: state.sens === 'retour' ? 'y' : 'y = r sin θ', kind: /** @type {const} */ ('value'), text: n3(c.y) },
      z: { key: 'z', label: 'z', kind: /** @type {const} */ ('value'), text: n3(c.z) },
    };
    // the results first: what the chosen sense computes
    return state.sens === 'retour' ? [rows.r, rows.theta, rows.z, rows.x, rows.y] : [rows.x, rows.y, rows.z, rows.r, rows.theta];
  },

  describe(state, core) {
    const c = model.compute(state, core);
    const cyl = `(r = ${fr(c.r, 3)}\u00a0; θ = ${deg1(core, c.theta)}\u00a0; z = ${fr(c.z, 3)})`;
    const cart = `(x = ${fr(c.x, 3)}\u00a0; y = ${fr(c.y, 3)}\u00a0; z = ${fr(c.z, 3)})`;
    return `Dans un ${FRAME}, le point P ${state.sens === 'retour' ? `${cart} a pour coordonnées cylindriques ${cyl}` : `${cyl} a pour coordonnées cartésiennes ${cart}`}\u00a0: il est sur le cylindre d’axe z et de rayon ${fr(c.r, 3)}, à la hauteur ${fr(c.z, 3)}.`;
  },

  poster(state, core) {
    const P = projectZUp(core, { scale: 52, cx: 170, cy: 175 });
    const c = model.compute(state, core);
    const ring = (/** @type {number} */ h) => arc(core, (s) => core.cylindricalToCartesian(c.r, s, h), -Math.PI, Math.PI, 48).map(P);
    let body = axesZUp(P);
    body += polyline(ring(0), 'grid');
    body += polyline(ring(c.z), 'grid');
    const foot = core.cylindricalToCartesian(c.r, c.theta, 0);
    const point = core.cylindricalToCartesian(c.r, c.theta, c.z);
    body += dashed(P([0, 0, 0]), P(foot), 'radius');
    body += dashed(P(foot), P(point), 'radius');
    body += polyline(arc(core, (s) => core.cylindricalToCartesian(0.6, s, 0), 0, c.theta, 24).map(P), 'arc');
    body += circle(P(point), 6, 'point');
    const [px, py] = P(point);
    body += text([px + 8, py - 8], 'P');
    body += text([10, 18], FRAME);
    return svgDocument(
      340,
      320,
      `Le point P à la distance ${fr(c.r, 2)} de l’axe z, à l’angle ${deg1(core, c.theta)} depuis l’axe x et à la hauteur ${fr(c.z, 2)}, ${FRAME}`,
      body,
    );
  },
};

export default model;
