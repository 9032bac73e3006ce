// @ts-check
// spheriques: a point in spherical coordinates, the mathematicians' convention (right-handed,
// z up): x = r sin φ cos θ, y = r sin φ sin θ, z = r cos φ, θ the azimuth, φ ∈ [0°, 180°] the
// zenith (polar) angle. Latitude and longitude read the right way round (the deck swaps them).
// Both ways of the conversion, by the core.
import { fr } from '../format.mjs';
import { circle, polyline, svgDocument, text } from './svg.mjs';
import { FRAME, SENS, arc, axesZUp, carrySens, dashed, deg1, n3, projectZUp } from './zup.mjs';

/** @typedef {import('./types').Core} Core */
/**
 * @typedef {{ sens: 'aller' | 'retour', r: number, theta: number, phi: number, x: number, y: number, z: number }} S
 * r, θ, φ (degrees) drive the point on the way there; x, y, z on the way back
 */
/** @typedef {{ r: number, theta: number, phi: number, x: number, y: number, z: number, latitude: number, longitude: number }} C  angles in radians */

/**
 * Latitude and longitude (radians) of a z-up point, by the core. The z-up point (x, y, z) is the
 * point (y, z, x) of the course's y-up frame turned so that its z axis is the meridian origin:
 * its heading is then the longitude, and minus its pitch (positive down) the latitude, 90° − φ.
 * @param {Core} core
 * @param {ArrayLike<number>} v
 */
export function latLon(core, v) {
  const [, h, p] = core.cartesianToSphericalHp(v[1], v[2], v[0]);
  return { latitude: -p, longitude: h };
}

/** @type {import('./types').Model<S, C>} */
const model = {
  id: 'spheriques',
  title: 'Coordonnées sphériques (r\u00a0; θ\u00a0; φ), z vers le haut',
  fields: {
    sens: {
      kind: 'choice',
      label: 'Sens de la conversion',
      values: [...SENS],
      labels: { aller: 'sphériques → cartésiennes', retour: 'cartésiennes → sphériques' },
      default: 'aller',
    },
    r: { kind: 'range', label: 'Aller\u00a0: r (distance à l’origine)', min: 0, max: 3, step: 0.1, default: 2, unit: '' },
    theta: { kind: 'range', label: 'Aller\u00a0: θ, azimut (depuis l’axe x)', min: -180, max: 180, step: 1, default: -50, unit: 'deg' },
    phi: { kind: 'range', label: 'Aller\u00a0: φ, angle zénithal (depuis l’axe z)', min: 0, max: 180, step: 1, default: 60, unit: 'deg' },
    x: { kind: 'range', label: 'Retour\u00a0: x', min: -3, max: 3, step: 0.1, default: 1, unit: '' },
    y: { kind: 'range', label: 'Retour\u00a0: y', min: -3, max: 3, step: 0.1, default: -1.2, unit: '' },
    z: { kind: 'range', label: 'Retour\u00a0: z', min: -3, max: 3, step: 0.1, default: 1.5, unit: '' },
  },

  // a change of sense keeps the point: the other sense's inputs are set to it
  carry(patch, state, core) {
    return carrySens(patch, state, model.compute(state, core), ['r', 'theta', 'phi'], core.degrees);
  },

  compute(state, core) {
    let r, theta, phi, v;
    if (state.sens === 'retour') {
      v = [state.x, state.y, state.z];
      [r, theta, phi] = core.cartesianToSpherical(state.x, state.y, state.z);
    } else {
      [r, theta, phi] = [state.r, core.radians(state.theta), core.radians(state.phi)];
      v = core.sphericalToCartesian(r, theta, phi);
    }
    const { latitude } = latLon(core, v);
    // the longitude is the azimuth θ (kept at a pole, where the core's canonical form sets it to 0)
    return { r, theta, phi, x: v[0], y: v[1], z: v[2], latitude, longitude: theta };
  },

  readouts(state, core) {
    const c = model.compute(state, core);
    const back = state.sens === 'retour';
    const value = /** @type {const} */ ('value');
    const rows = {
      x: { key: 'x', label: back ? 'x' : 'x = r sin φ cos θ', kind: value, text: n3(c.x) },
      y: { key: 'y', label: back ? 'y' : 'y = r sin φ sin θ', kind: value, text: n3(c.y) },
      z: { key: 'z', label: back ? 'z' : 'z = r cos φ', kind: value, text: n3(c.z) },
      r: { key: 'r', label: back ? 'r = √(x² + y² + z²)' : 'r', kind: value, text: n3(c.r) },
      theta: { key: 'theta', label: back ? 'θ, azimut = atan2(y, x)' : 'θ, azimut', kind: value, text: deg1(core, c.theta) },
      phi: { key: 'phi', label: back ? 'φ, angle zénithal = arccos(z/r)' : 'φ, angle zénithal', kind: value, text: deg1(core, c.phi) },
    };
    const geo = [
      { key: 'latitude', label: 'latitude = 90° − φ', kind: value, text: deg1(core, c.latitude) },
      { key: 'longitude', label: 'longitude = θ (l’azimut)', kind: value, text: deg1(core, c.longitude) },
    ];
    const order = back ? [rows.r, rows.theta, rows.phi, rows.x, rows.y, rows.z] : [rows.x, rows.y, rows.z, rows.r, rows.theta, rows.phi];
    return [...order, ...geo];
  },

  describe(state, core) {
    const c = model.compute(state, core);
    return `Dans un ${FRAME}, le point P (x = ${fr(c.x, 3)}\u00a0; y = ${fr(c.y, 3)}\u00a0; z = ${fr(c.z, 3)}) est sur la sphère de rayon ${fr(c.r, 3)}, à l’azimut θ = ${deg1(core, c.theta)} et à l’angle zénithal φ = ${deg1(core, c.phi)}\u00a0: latitude ${deg1(core, c.latitude)}, longitude ${deg1(core, c.longitude)}. Son méridien et son parallèle sont tracés.`;
  },

  poster(state, core) {
    const P = projectZUp(core, { scale: 50, cx: 175, cy: 170 });
    const c = model.compute(state, core);
    let body = axesZUp(P);
    if (c.r > 0) {
      body += polyline(arc(core, (s) => core.sphericalToCartesian(c.r, s, Math.PI / 2), -Math.PI, Math.PI, 48).map(P), 'grid');
      body += polyline(arc(core, (s) => core.sphericalToCartesian(c.r, c.theta, s), 0, Math.PI, 32).map(P), 'trail');
      body += polyline(arc(core, (s) => core.sphericalToCartesian(c.r, s, c.phi), -Math.PI, Math.PI, 48).map(P), 'trail');
    }
    const point = [c.x, c.y, c.z];
    // the construction: P's shadow (x ; y ; 0) on the xy plane, where θ is measured
    const shadow = [c.x, c.y, 0];
    body += polyline([P([0, 0, 0]), P(point)], 'radius');
    body += dashed(P(point), P(shadow));
    body += dashed(P([0, 0, 0]), P(shadow));
    body += polyline(arc(core, (s) => core.sphericalToCartesian(0.7, s, Math.PI / 2), 0, c.theta, 24).map(P), 'arc');
    body += polyline(arc(core, (s) => core.sphericalToCartesian(0.9, c.theta, s), 0, c.phi, 24).map(P), 'arc');
    body += circle(P(point), 6, 'point');
    const [px, py] = P(point);
    body += text([px + 8, py - 8], 'P');
    body += text([10, 18], FRAME);
    return svgDocument(
      340,
      320,
      `Le point P sur la sphère de rayon ${fr(c.r, 2)}, azimut ${deg1(core, c.theta)}, angle zénithal ${deg1(core, c.phi)}, avec son méridien et son parallèle, ${FRAME}`,
      body,
    );
  },
};

export default model;
