// @ts-check
// The construction of a polar pair (r ; θ), shared by the polar widgets (alias-polaires,
// forme-canonique-polaire): turn by θ, then walk r along that ray (backwards when r < 0). Its
// geometry for the views, its SVG for the posters, and the French wording of a pair. Every
// coordinate from the core.
import { fr, frDeg } from '../format.mjs';
import { circle, line, polygon, polyline, text } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {[number, number]} XY */

const NBSP = '\u00a0';

/** A polar pair as the course writes it: `(−2,5 ; 220°)` (θ in degrees). */
export function pair(/** @type {number} */ r, /** @type {number} */ thetaDeg, digits = 2) {
  return `(${fr(r, digits)}${NBSP}; ${frDeg(thetaDeg, digits)})`;
}

/** « avancer de 2,5 », « reculer de 2,5 », « rester au pôle »: how the walk of r reads. */
export function walkText(/** @type {number} */ r) {
  if (r === 0) return 'rester au pôle';
  return `${r > 0 ? 'avancer' : 'reculer'} de ${fr(Math.abs(r), 2)}`;
}

/**
 * The construction of (r ; θ), θ in degrees, in plane units: the ray turned by θ (from the
 * pole, `reach` long), the turning arc from the polar axis to θ (a spiral that moves out by
 * `growth` each full turn, so that θ and θ + 360° are told apart), the walk from the pole to
 * the point (backwards, behind the pole, when r < 0) and the direction of the walk at its end.
 * @param {Core} core
 * @param {number} r
 * @param {number} thetaDeg
 * @param {{ arc?: number, growth?: number, reach?: number }} [o]
 */
export function construction(core, r, thetaDeg, { arc = 0.6, growth = 0.35, reach = 4.3 } = {}) {
  const theta = core.radians(thetaDeg);
  const turns = Math.abs(thetaDeg) / 360;
  const n = Math.max(8, Math.ceil(Math.abs(thetaDeg) / 8));
  /** @type {XY[]} */
  const spiral = [];
  for (let i = 0; i <= n; i++) {
    const [x, y] = core.polarToCartesian(core.lerp(arc, arc + growth * turns, i / n), core.lerp(0, theta, i / n));
    spiral.push([x, y]);
  }
  const [ux, uy] = core.polarToCartesian(1, theta);
  const [px, py] = core.polarToCartesian(r, theta);
  const [rx, ry] = core.polarToCartesian(reach, theta);
  return {
    /** the ray the walker faces after turning */
    ray: /** @type {[XY, XY]} */ ([
      [0, 0],
      [rx, ry],
    ]),
    spiral,
    /** the end of the walk: the point */
    point: /** @type {XY} */ ([px, py]),
    /** the unit direction of the walk (the ray's, or its opposite when r < 0) */
    heading: /** @type {XY} */ (r < 0 ? [-ux, -uy] : [ux, uy]),
    backwards: r < 0,
    /** the unit vector of the ray */
    unit: /** @type {XY} */ ([ux, uy]),
  };
}

/**
 * An SVG canvas of the plane for the posters: grid, polar axis (x, to the right), y axis (up),
 * pole; returns the body and the map from plane units to the canvas.
 * @param {number} extent  half the width of the plane shown, in plane units
 */
export function planeSvg(extent, size = 320) {
  const S = (size / 2 - 14) / extent;
  const C = [size / 2, size / 2];
  const P = (/** @type {ArrayLike<number>} */ p) => [C[0] + S * p[0], C[1] - S * p[1]];
  const g = Math.floor(extent);
  let body = '';
  for (let k = -g; k <= g; k++) {
    body += line(P([k, -g]), P([k, g]), 'grid');
    body += line(P([-g, k]), P([g, k]), 'grid');
  }
  body += line(P([0, -extent + 0.2]), P([0, extent - 0.2]), 'axis axis-y').replace('/>', ' stroke-dasharray="7 4"/>');
  body += text([P([0, 0])[0] + 6, 16], 'y', 'label axis-label');
  body += line(P([-extent + 0.2, 0]), P([extent - 0.2, 0]), 'axis axis-polar');
  body += text([size - 8, P([0, 0])[1] + 18], 'axe polaire (x)', 'label label-end');
  body += circle(P([0, 0]), 4, 'pole');
  body += text([P([0, 0])[0] - 16, P([0, 0])[1] + 16], 'O');
  return { body, P, S };
}

/**
 * One construction as SVG: the faint ray, the spiral of the turn, the walk (dashed when it
 * goes backwards) and its arrowhead. `odd` draws it in the second accent colour.
 * @param {ReturnType<typeof construction>} c
 * @param {(p: ArrayLike<number>) => number[]} P
 * @param {{ odd?: boolean, faint?: boolean }} [o]
 */
export function constructionSvg(c, P, { odd = false, faint = false } = {}) {
  const dim = faint ? ' faint' : '';
  let s = line(P(c.ray[0]), P(c.ray[1]), `ray${dim}`);
  s += polyline(c.spiral.map(P), `arc${odd ? '' : ' arc-even'}${dim}`);
  const walk = line(P([0, 0]), P(c.point), `walk${odd ? ' walk-odd' : ''}${dim}`);
  s += c.backwards ? walk.replace('/>', ' stroke-dasharray="6 4"/>') : walk;
  s += polygon(arrowHead(c, P), `head${odd ? ' head-odd' : ''}${dim}`);
  return s;
}

/** The arrowhead at the end of a walk, pointing the way the walker moves (canvas units). */
function arrowHead(/** @type {ReturnType<typeof construction>} */ c, /** @type {(p: ArrayLike<number>) => number[]} */ P) {
  const [tx, ty] = P(c.point);
  const [ox, oy] = P([0, 0]);
  const [hx, hy] = P(c.heading);
  const dx = hx - ox,
    dy = hy - oy;
  const len = Math.hypot(dx, dy) || 1;
  const [ax, ay] = [(dx / len) * 11, (dy / len) * 11];
  return [
    [tx, ty],
    [tx - ax - ay * 0.5, ty - ay + ax * 0.5],
    [tx - ax + ay * 0.5, ty - ay - ax * 0.5],
  ];
}

/**
 * Points of the angle arc, from the polar axis to θ (degrees), at radius `radius`.
 * @param {number} thetaDeg
 * @param {Core} core
 * @param {number} radius
 */
export function arcPoints(thetaDeg, core, radius, n = 32) {
  const theta = core.radians(thetaDeg);
  const pts = [];
  for (let i = 0; i <= n; i++) {
    const [x, y] = core.polarToCartesian(radius, core.lerp(0, theta, i / n));
    pts.push([x, y]);
  }
  return pts;
}
