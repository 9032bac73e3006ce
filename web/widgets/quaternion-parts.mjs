// @ts-check
// Pure pieces shared by the widgets of lesson 09 (quaternion-axe-angle,
// quaternion-negation-identite, quaternion-norme-conjugue): a unit axis from its heading and
// pitch, the four components as a readout table and as bars on a poster, the arc a point
// follows under a rotation about an axis. Every number from the core.
import { fr } from '../format.mjs';
import { arc, line, polygon, text } from './svg.mjs';

/** @typedef {import('./types').Core} Core */

/** The names of a quaternion's four components, in the course's order [w (x y z)]. */
export const COMPONENTS = ['w', 'x', 'y', 'z'];

/**
 * The unit axis n̂ of heading `h` and pitch `p` (degrees, the game convention of chapter 1:
 * x = cos p sin h, y = −sin p, z = cos p cos h).
 * @param {Core} core
 * @param {number} h
 * @param {number} p
 */
export function axisOf(core, h, p) {
  return core.sphericalHpToCartesian(1, core.radians(h), core.radians(p));
}

/**
 * A readout table of quaternions, one row a quaternion, its four components with 4 decimals.
 * @param {string} key
 * @param {string} label
 * @param {[string, ArrayLike<number>][]} rows  the row's name and its quaternion
 * @param {number} [active]  the row marked as the one on view
 * @returns {import('./types').Readout}
 */
export function componentsTable(key, label, rows, active = 0) {
  return {
    key,
    label,
    kind: 'table',
    head: ['nom', ...COMPONENTS],
    rows: rows.map(([name, q]) => [name, ...Array.from(q, (v) => fr(v, 4, { fixed: true }))]),
    active,
  };
}

/**
 * A poster's bars of a quaternion's four components (−1 to 1), named below, from `x0` at the
 * zero line `y0`; `unit` drawing units for a component of 1.
 * @param {ArrayLike<number>} q
 * @param {number} x0
 * @param {number} y0
 * @param {number} unit
 */
export function barsSvg(q, x0, y0, unit = 40) {
  let out = line([x0 - 6, y0], [x0 + 4 * 26, y0], 'grid');
  Array.from(q).forEach((v, i) => {
    const a = x0 + i * 26;
    const top = y0 - Math.max(-1.2, Math.min(1.2, v)) * unit;
    out += polygon(
      [
        [a, y0],
        [a + 16, y0],
        [a + 16, top],
        [a, top],
      ],
      'plane',
    );
    out += text([a + 3, y0 + unit + 16], COMPONENTS[i]);
  });
  return out;
}

/**
 * The arc a course point follows under the rotation of angle `theta` (radians) about the unit
 * axis `n`, from 0 to theta: flat [x, y, z, …].
 * @param {Core} core
 * @param {Float64Array} n
 * @param {number} theta
 * @param {number[]} point
 */
export function turnArc(core, n, theta, point, steps = 48) {
  const v = new Float64Array(point);
  return arc((t) => core.quatRotateVector(core.quatFromAxisAngle(n, t * theta), v), steps);
}

/** The axes a widget offers in a choice: the frame's three and an oblique one (heading 40°, pitch −50°). */
export const AXIS_CHOICES = /** @type {const} */ ({
  y: { label: 'y, vertical (le cap)', hp: [0, -90] },
  x: { label: 'x, les ailes (le tangage)', hp: [90, 0] },
  z: { label: 'z, le nez (le roulis)', hp: [0, 0] },
  oblique: { label: 'oblique (cap 40°, tangage −50°)', hp: [40, -50] },
});

/** @typedef {keyof typeof AXIS_CHOICES} AxisChoice */

/**
 * The unit axis of a choice of AXIS_CHOICES, from the core.
 * @param {Core} core
 * @param {AxisChoice} choice
 */
export function chosenAxis(core, choice) {
  const [h, p] = (AXIS_CHOICES[choice] ?? AXIS_CHOICES.y).hp;
  return axisOf(core, h, p);
}

/** The field of an axis choice. */
export function axisField(/** @type {AxisChoice} */ def = 'y') {
  /** @type {import('./fields.mjs').ChoiceField} */
  const f = {
    kind: 'choice',
    label: 'Axe n̂ de la rotation',
    values: Object.keys(AXIS_CHOICES),
    labels: Object.fromEntries(Object.entries(AXIS_CHOICES).map(([k, v]) => [k, v.label])),
    default: def,
  };
  return f;
}
