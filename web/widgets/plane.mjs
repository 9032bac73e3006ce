// @ts-check
// A small plane whose orientation is obvious: the nose along +z (the course's forward), the
// wings along x, the fin up (+y), the right wing tip marked, in the course's left-handed frame.
// Shared by the 3D scene and the posters, with the posters' SVG drawing of it.
import { circle, line, polygon } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {(v: ArrayLike<number>) => number[]} Project */

const S = 1.5;
const scale = (/** @type {number[]} */ p) => p.map((v) => v * S);

export const PLANE = {
  /** Points of the outline, course frame. */
  nose: scale([0, 0, 1.1]),
  tail: scale([0, 0, -0.8]),
  wings: [
    [-1, 0, -0.15],
    [0, 0, 0.45],
    [1, 0, -0.15],
    [0, 0, -0.05],
  ].map(scale),
  fin: [
    [0, 0, -0.8],
    [0, 0.45, -0.85],
    [0, 0, -0.45],
  ].map(scale),
  rightWingTip: scale([1, 0, -0.15]),
};

/**
 * The plane's outline rotated by the unit quaternion q ([w, x, y, z]), then projected.
 * @param {Core} core
 * @param {Float64Array} q
 * @param {Project} project
 */
export function planeOutline(core, q, project) {
  return planeOutlineBy((v) => core.quatRotateVector(q, v), project);
}

/**
 * The plane's outline mapped by `map` (a point of the course frame to its image, from the core:
 * a rotation, or any matrix, even one that is no longer a rotation), then projected.
 * @param {(v: Float64Array) => ArrayLike<number>} map
 * @param {Project} project
 */
export function planeOutlineBy(map, project) {
  const rot = (/** @type {number[]} */ v) => project(map(new Float64Array(v)));
  return {
    wings: PLANE.wings.map(rot),
    fin: PLANE.fin.map(rot),
    nose: rot(PLANE.nose),
    tail: rot(PLANE.tail),
  };
}

/**
 * The plane rotated by q, as SVG: wings, body, fin and nose, each with class `cls`.
 * @param {Core} core
 * @param {Float64Array} q
 * @param {Project} project
 */
export function planeSvg(core, q, project, cls = 'plane') {
  return outlineSvg(planeOutline(core, q, project), cls);
}

/**
 * A plane outline (from `planeOutline` or `planeOutlineBy`) as SVG, each part with class `cls`.
 * @param {ReturnType<typeof planeOutlineBy>} o
 */
export function outlineSvg(o, cls = 'plane') {
  return (
    polygon(o.wings, `${cls} wing`) + line(o.tail, o.nose, `${cls} body`) + polygon(o.fin, `${cls} fin`) + circle(o.nose, 4, `${cls} nose`)
  );
}
