// @ts-check
// The pieces lesson 19's two conversions share (euler-vers-quaternion, quaternion-vers-euler),
// next to the conversion shell of lesson 17 (conversion.mjs): the four components of
// q = h·p·b spelled term by term in the half-angle cosines and sines, each term's value read
// from the core as a product of the parts of h, p and b; a quaternion field that refuses the
// zero quaternion in French; the canonical angles as text; the round trip back to a quaternion,
// which may be −q. Formulas as text; every number from the core.
import { frDeg } from '../format.mjs';
import { f4, gapText, largestGap } from './conversion.mjs';
import { planeSvg } from './plane.mjs';
import { barsSvg } from './quaternion-parts.mjs';
import { axes3d, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {'h' | 'p' | 'b'} Angle */
/** @typedef {['cos' | 'sin', Angle]} Factor  cos or sin of the HALF angle */
/** @typedef {{ sign: 1 | -1, factors: Factor[] }} Term */

const NBSP = '\u00a0';

/** The names of a quaternion's four components, in the course's order [w (x y z)]. */
export const PARTS = /** @type {const} */ (['w', 'x', 'y', 'z']);

/** Each angle's elementary rotation axis in the course's frame: h about y, p about x, b about z. */
export const AXIS_OF = /** @type {const} */ ({ h: [0, 1, 0], p: [1, 0, 0], b: [0, 0, 1] });

/** Shorthand for the cosine and sine of half an angle: ch = cos(h/2), sb = sin(b/2). */
const term = (/** @type {1 | -1} */ sign, /** @type {string} */ spec) => ({
  sign,
  factors: /** @type {Factor[]} */ (spec.split(' ').map((f) => [f[0] === 'c' ? 'cos' : 'sin', /** @type {Angle} */ (f[1])])),
});

/**
 * The four components of q = h·p·b (w, x, y, z), each the sum of two of the eight products that
 * pick either the cosine (the real part) or the sine (the vector part) of each half angle.
 * @type {Term[][]}
 */
export const Q_TERMS = [
  [term(1, 'ch cp cb'), term(1, 'sh sp sb')],
  [term(1, 'ch sp cb'), term(1, 'sh cp sb')],
  [term(1, 'sh cp cb'), term(-1, 'ch sp sb')],
  [term(1, 'ch cp sb'), term(-1, 'sh sp cb')],
];

/** A term's product as text: `ch cp cb`. */
export const termText = (/** @type {Term} */ t) => t.factors.map(([f, a]) => `${f[0]}${a}`).join(' ');

/** A component's formula as text: `ch cp cb + sh sp sb`, `sh cp cb − ch sp sb`. */
export function componentText(/** @type {Term[]} */ terms) {
  return terms.map((t, k) => `${k === 0 ? (t.sign < 0 ? '−' : '') : t.sign < 0 ? ' − ' : ' + '}${termText(t)}`).join('');
}

/** A component's formula in TeX: `c_h c_p c_b + s_h s_p s_b`. */
export function componentTex(/** @type {Term[]} */ terms) {
  return componentText(terms)
    .replace(/([cs])([hpb])/g, '$1_$2')
    .replace(/−/g, '-');
}

/**
 * The three elementary quaternions of angles in degrees, from the core: h about y, p about x,
 * b about z; each is [cos(a/2) ; sin(a/2) n̂].
 * @param {Core} core
 * @param {{ h: number, p: number, b: number }} angles
 */
export function elementary(core, angles) {
  /** @type {Record<Angle, Float64Array>} */
  const out = /** @type {any} */ ({});
  for (const a of /** @type {const} */ (['h', 'p', 'b'])) out[a] = core.quatFromAxisAngle([...AXIS_OF[a]], core.radians(angles[a]));
  return out;
}

/**
 * The real part [c ; (0 0 0)] (for cos) or the vector part [0 ; s n̂] (for sin) of an
 * elementary quaternion: its own components, picked, not computed.
 * @param {Float64Array} q
 * @param {'cos' | 'sin'} f
 */
function part(q, f) {
  return f === 'cos' ? [q[0], 0, 0, 0] : [0, q[1], q[2], q[3]];
}

/**
 * The value of one term of component `c`, signed: component c of the core's product of the
 * chosen parts of h, p and b (in this order), e.g. sh sp sb is the w of [0 ; sh ŷ][0 ; sp x̂][0 ; sb ẑ].
 * @param {Core} core
 * @param {Record<Angle, Float64Array>} q  the elementary quaternions
 * @param {Term} t
 * @param {number} c  0 … 3
 */
export function termValue(core, q, t, c) {
  const [[fh], [fp], [fb]] = t.factors;
  return core.quatMultiply(core.quatMultiply(part(q.h, fh), part(q.p, fp)), part(q.b, fb))[c];
}

/** The six half-angle factors as text, from the elementary quaternions: `ch = cos(h/2) = 0,9659`. */
export function factorsText(/** @type {Record<Angle, Float64Array>} */ q) {
  const axis = { h: 2, p: 1, b: 3 };
  return /** @type {Angle[]} */ (['h', 'p', 'b'])
    .flatMap((a) => [`c${a} = cos(${a}/2) = ${f4(q[a][0])}`, `s${a} = sin(${a}/2) = ${f4(q[a][axis[a]])}`])
    .join(`${NBSP}; `);
}

/** Canonical Euler angles (radians) as text, in degrees: `(30°\u00a0; 45°\u00a0; 60°)`. */
export function anglesText(/** @type {Core} */ core, /** @type {ArrayLike<number>} */ e) {
  return `(${Array.from(e, (x) => frDeg(core.degrees(x), 2)).join(`${NBSP}; `)})`;
}

/** Below this norm a typed quaternion is refused: it stands for no orientation. */
export const ZERO_NORM = 1e-6;

/** Why a typed quaternion is refused, in French, or '' when it is accepted (its norm from the core). */
export function notOrientation(/** @type {Core} */ core, /** @type {ArrayLike<number>} */ values) {
  const n = core.quatNorm(new Float64Array(values));
  if (n >= ZERO_NORM) return '';
  return `Ce quaternion est nul (norme ${f4(n)})${NBSP}: il ne représente aucune orientation, et on ne peut pas le normaliser. Il est refusé${NBSP}; la figure garde le quaternion précédent.`;
}

/**
 * A quaternion field [w, x, y, z] that refuses the zero quaternion with the French reason
 * (`check` throws it; the controls show it and keep the state).
 * @param {string} label
 * @param {number[]} start
 * @returns {import('./fields.mjs').QuaternionField}
 */
export function orientationField(label, start) {
  return /** @type {import('./fields.mjs').QuaternionField} */ ({
    kind: 'quaternion',
    label,
    default: start,
    check(/** @type {number[]} */ values, /** @type {Core} */ core) {
      const why = notOrientation(core, values);
      if (why) throw new Error(why);
    },
  });
}

/**
 * The round trip from canonical angles e back to a quaternion (eulerToQuaternion), compared
 * with the unit quaternion u it came from: the same, or its opposite −u (the same orientation),
 * and the gap to the nearer of the two.
 * @param {Core} core
 * @param {ArrayLike<number>} e
 * @param {Float64Array} u
 */
export function roundTrip(core, e, u) {
  const back = core.eulerToQuaternion(e[0], e[1], e[2]);
  const opposite = core.quatDot(back, u) < 0;
  const gap = largestGap(back, opposite ? core.quatNegate(u) : u);
  return { back, opposite, gap, gapText: gapText(gap) };
}

/**
 * The poster of a quaternion conversion: the world's axes, the upright ghost, the plane turned
 * by q (the core's quatRotateVector) and the bars of q's four components.
 * @param {Core} core
 * @param {Float64Array} q  a unit quaternion
 * @param {string} title
 * @param {string} [note]  a line under the figure (the branch taken)
 */
export function quaternionPoster(core, q, title, note = '') {
  const project = view3d(core, { scale: 44, cx: 170, cy: 170 });
  let body = axes3d(project, 1.7);
  body += planeSvg(core, new Float64Array([1, 0, 0, 0]), project, 'plane ghost');
  body += planeSvg(core, q, project);
  body += barsSvg(q, 340, 130, 50);
  if (note) body += text([12, 292], note);
  body += text([12, 312], 'Repère main gauche, y vers le haut, z vers l’avant');
  return svgDocument(460, 320, title, body);
}
