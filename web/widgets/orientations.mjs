// @ts-check
// Pure pieces shared by the widgets of lesson 01 (orientation-direction, deplacement-angulaire):
// an orientation from Euler angles in degrees, the twist arc about the plane's own nose axis,
// the angular displacement between two orientations (axis and angle, the short way), and a
// poster's polyline through course points. Every number from the core.
import { arc, polyline } from './svg.mjs';

/** @typedef {import('./types').Core} Core */

/**
 * The unit quaternion q = h·p·b of Euler angles given in degrees (the course's convention).
 * @param {Core} core
 * @param {number} h
 * @param {number} p
 * @param {number} b
 */
export function quatOfDegrees(core, h, p, b) {
  return core.eulerToQuaternion(core.radians(h), core.radians(p), core.radians(b));
}

/**
 * The arc swept by a twist of `b` degrees about the nose axis of the orientation (h ; p ; 0):
 * the point at `radius` above the axis (object's +y), `along` units forward on it, turned by a
 * bank going from 0 to b. Flat [x, y, z, …], course frame.
 * @param {Core} core
 * @param {number} h  degrees
 * @param {number} p  degrees
 * @param {number} b  degrees
 * @param {number} radius
 * @param {number} along
 */
export function twistArc(core, h, p, b, radius, along) {
  const ref = new Float64Array([0, radius, along]);
  return arc((t) => core.quatRotateVector(quatOfDegrees(core, h, p, core.lerp(0, b, t)), ref), 40);
}

/** Below this rotation angle (radians), the displacement has no axis to show. */
export const NO_TURN = 1e-9;

/**
 * The angular displacement d that takes orientation a to orientation b, d·a = b (d = b·a⁻¹,
 * the core's quatDifference), with its sign chosen so that w ≥ 0: the shortest rotation, of
 * angle θ ∈ [0, π], about the unit axis n̂ expressed in the world (upright) frame.
 * @param {Core} core
 * @param {Float64Array} a
 * @param {Float64Array} b
 */
export function displacement(core, a, b) {
  const raw = core.quatDifference(a, b);
  const d = raw[0] < 0 ? core.quatNegate(raw) : raw;
  const aa = core.quatToAxisAngle(d);
  return { d, axis: new Float64Array([aa[0], aa[1], aa[2]]), angle: aa[3], none: aa[3] < NO_TURN };
}

/**
 * The orientation a fraction t of the way along the displacement d from a: dᵗ·a.
 * @param {Core} core
 * @param {Float64Array} d
 * @param {Float64Array} a
 * @param {number} t
 */
export function along(core, d, a, t) {
  return core.quatMultiply(core.quatPow(d, t), a);
}

/**
 * A poster's polyline through flat course points [x, y, z, …], projected.
 * @param {(v: ArrayLike<number>) => number[]} project
 * @param {ArrayLike<number>} flat
 * @param {string} cls
 */
export function flatPolyline(project, flat, cls) {
  const pts = [];
  for (let i = 0; i + 2 < flat.length; i += 3) pts.push(project([flat[i], flat[i + 1], flat[i + 2]]));
  return polyline(pts, cls);
}
