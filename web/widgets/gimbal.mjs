// @ts-check
// Three nested gimbal rings carrying the plane, in the course's frame (left-handed, y up, z
// forward): the outer ring turns by the heading h about the vertical y, the middle ring by the
// pitch p about the outer ring's x, the inner ring by the bank b about the middle ring's z (the
// nose), and the plane is fixed in the inner ring. At rest the rings' planes are mutually
// perpendicular; at p = ±90° the outer and middle rings lie in one plane and the inner ring's
// axis (the nose) lies along the outer one's (the vertical): a degree of freedom is lost.
// Pure: every orientation and point comes from the core; shared by the model and the view.

/** @typedef {import('./types').Core} Core */
/** @typedef {[number, number, number]} Triple  (h, p, b) in radians */

/**
 * The rings, outermost first: radius (course units; the plane reaches 1.65), the name of the
 * angle that turns it, the axis it turns about in its own frame, and the normal of its own
 * plane in its own frame (z, y, x: mutually perpendicular at rest).
 */
export const RINGS = /** @type {const} */ ([
  { key: 'h', name: 'cap', radius: 2.55, axis: [0, 1, 0], normal: [0, 0, 1], start: [1, 0, 0] },
  { key: 'p', name: 'tangage', radius: 2.2, axis: [1, 0, 0], normal: [0, 1, 0], start: [0, 0, 1] },
  { key: 'b', name: 'roulis', radius: 1.85, axis: [0, 0, 1], normal: [1, 0, 0], start: [0, 1, 0] },
]);

/**
 * The orientation of each ring, outermost first, as unit quaternions [w, x, y, z]: the outer
 * ring has turned by h only, the middle one by h then p, the inner one (and the plane) by h,
 * p, b.
 * @param {Core} core
 * @param {Triple} e
 */
export function ringQuaternions(core, [h, p, b]) {
  return [core.eulerToQuaternion(h, 0, 0), core.eulerToQuaternion(h, p, 0), core.eulerToQuaternion(h, p, b)];
}

/**
 * The three rings' axes in the world, outermost first: the vertical (heading), the wings' axis
 * after the heading (pitch), the nose (bank).
 * @param {Core} core
 * @param {Triple} e
 */
export function ringAxes(core, e) {
  return ringQuaternions(core, e).map((q, i) => core.quatRotateVector(q, new Float64Array(RINGS[i].axis)));
}

/**
 * Points of ring i's circle in the world, flat [x, y, z, …], n + 1 of them (closed): the
 * ring's start point turned about its normal, then by the ring's orientation.
 * @param {Core} core
 * @param {Float64Array} q  the ring's orientation
 * @param {number} i
 */
export function ringPoints(core, q, i, n = 48) {
  const ring = RINGS[i];
  const start = new Float64Array(ring.start.map((v) => v * ring.radius));
  const normal = new Float64Array(ring.normal);
  const out = new Float64Array(3 * (n + 1));
  const turn = core.radians(360);
  for (let k = 0; k <= n; k++) {
    const local = core.quatRotateVector(core.quatFromAxisAngle(normal, core.lerp(0, turn, k / n)), start);
    out.set(core.quatRotateVector(q, local), 3 * k);
  }
  return out;
}

/** The angle of the test turn about the lost axis. */
export const NUDGE_DEG = 10;

/**
 * What gimbal lock does to the triple e: the determinant of the ring axes (pitch ; heading ; bank),
 * cos p (1 at rest, 0 at the lock: the axes no longer span space), the axis that is lost at the lock (horizontal,
 * perpendicular to the heading and pitch axes: the plane's own y′ there), and the triple the
 * core needs for the plane turned by NUDGE_DEG about that axis, with the largest change of an
 * angle it takes (radians, each difference wrapped into (−π, π]).
 * @param {Core} core
 * @param {Triple} e
 */
export function lockInfo(core, e) {
  const axes = ringAxes(core, e);
  // in the order (pitch ; heading ; bank), (x ; y ; z) at rest: 1 at rest, cos p in general
  const det = core.matrixDeterminant(Float64Array.from([...axes[1], ...axes[0], ...axes[2]]));
  const lost = core.matrixApply(core.eulerToMatrix(e[0], 0, 0), new Float64Array([0, 0, 1]));
  const M = core.eulerToMatrix(...e);
  const turn = core.quaternionToMatrix(core.quatFromAxisAngle(lost, core.radians(NUDGE_DEG)));
  const target = /** @type {Triple} */ ([...core.matrixToEuler(core.matrixMultiply(M, turn))]);
  const jump = Math.max(...target.map((t, i) => Math.abs(core.wrapPi(t - e[i]))));
  return { det, lost, target, jump };
}
