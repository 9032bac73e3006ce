// @ts-check
// Reading and grading a student's answer. One module for every exercise generator, usable in
// the browser (core from web/core/index.ts loadCore()) and in Node (web/core/node.mjs), so the
// core object comes as the last parameter. All the math goes through the core: this module
// only compares numbers (|a − b| ≤ tol) and words the verdict in French.
//
// The answer syntax is the core's (crates/maths3d/src/input.rs): French numbers (`1,5`,
// `√2/2`, `π/4`, `45°`, `45 deg`, `0,5 rad`, `1 000`); lists with `;` between the components
// since the comma is decimal (`(1 ; 2,5 ; −3)`, brackets optional; `(1, 2, 3)` is refused as
// ambiguous); quaternions `[w (x y z)]`, `[w ; x ; y ; z]` or `w + xi + yj + zk`; 3×3 matrices,
// rows on lines or separated by `|`, entries separated by `;` or spaces.
//
// Every grader `gradeX(expected, text, options, core)` returns a Verdict and never throws on
// what the student typed:
//   { correct, reason, message, tolerance, value?, echo?, position? }
// `message` is French, for the student; `tolerance` is the tolerance used, in French, for the
// UI to show (the message states it too); `value` is the answer as read (radians for angles),
// `echo` its KaTeX source (see echoTeX), `position` (with reason 'syntaxe') the index of the
// offending character in code points (`[...text][position]`), from 0.
//
// Reasons (`reason`), in the order the graders test them:
//   'juste'          right (q or −q, any alias, within the tolerance)
//   'syntaxe'        the text does not read; `message` says why and where
//   'forme'          it reads, but has the wrong number of components
//   'norme'          a quaternion of the right orientation that is not unit (|‖q‖ − 1| > 0,01)
//   'non-canonique'  the right point or orientation, not in the canonical form asked for
//   'tour'           an angle right up to whole turns, when the question wants the angle itself
//   'unite'          right once degrees and radians are swapped
//   'convention'     spherical: the math convention (r ; θ ; φ) applied to the same point
//   'conjugue'       the conjugate (the inverse rotation)
//   'transposee'     the transposed matrix (the inverse rotation)
//   'ordre'          the elementary rotations composed in the wrong order (b·p·h for h·p·b)
//   'signe'          right but for a sign (the opposite number, vector or angle)
//   'tolerance'      close, but beyond the tolerance (within 10 times it): not precise enough
//   'faux'           wrong
import { fr, frMath, frMatrixTex } from '../format.mjs';

/** @typedef {import('../core/index').Core} Core */
/** @typedef {Float64Array | number[]} Arr  an array of numbers, as the core takes them */
/** @typedef {'number' | 'angle' | 'vector' | 'polar' | 'spherical' | 'euler' | 'quaternion' | 'matrix'} Kind */
/**
 * @typedef {{ correct: boolean, reason: string, message: string, tolerance: string,
 *   value?: number | Float64Array, echo?: string, position?: number }} Verdict
 */
/** @typedef {{ error: string, position: number }} ParseFailure */

const NBSP = '\u00a0';

/** Every reason a verdict may give, with its meaning in French (for a legend or a report). */
export const REASONS = Object.freeze({
  juste: 'réponse juste',
  syntaxe: 'réponse illisible',
  forme: 'mauvais nombre de composantes',
  norme: 'quaternion non unitaire',
  'non-canonique': 'forme non canonique',
  tour: 'angle juste à un nombre entier de tours près',
  unite: 'degrés et radians confondus',
  convention: 'convention mathématique au lieu de celle du cours',
  conjugue: 'quaternion conjugué (rotation inverse)',
  transposee: 'matrice transposée (rotation inverse)',
  ordre: 'rotations composées dans le mauvais ordre',
  signe: 'erreur de signe',
  tolerance: 'trop imprécise',
  faux: 'réponse fausse',
});

/** Which components of a list kind are angles (bit i: component i), for the core's parser. */
const ANGLES = { vector: 0, polar: 0b10, spherical: 0b110, euler: 0b111 };

/** Whether `v` is what parseAnswer returns for a text that does not read. */
export function isParseFailure(/** @type {unknown} */ v) {
  return typeof v === 'object' && v !== null && 'error' in v;
}

/**
 * The French sentence and the position (from 0, in characters) of a core parse error.
 * @param {unknown} e
 * @returns {ParseFailure}
 */
function failure(e) {
  const err = /** @type {{ message?: string, func?: string, arg?: string, code?: number, a?: number, b?: number }} */ (e ?? {});
  const message = String(err.message ?? e);
  if (err.code === 26) {
    const n = fr(err.a ?? 0);
    return { error: `Votre réponse est trop longue${NBSP}: ${n}${NBSP}caractères, au plus ${fr(err.b ?? 0)}.`, position: 0 };
  }
  const prefix = `${err.func}${NBSP}: «${NBSP}${err.arg}${NBSP}» `;
  const rest = message.startsWith(prefix) ? message.slice(prefix.length) : message;
  const position = err.code === 16 && typeof err.b === 'number' ? err.b - 1 : 0;
  return { error: `Votre réponse ${rest}`, position };
}

/**
 * Reads the student's text as `kind`, through the core: a number (`number`; `angle` in
 * radians), or a Float64Array (`vector` of any length; `polar` [r, θ]; `spherical` [r, h, p];
 * `euler` [h, p, b], angles in radians; `quaternion` [w, x, y, z]; `matrix` row-major), or,
 * when the text does not read, `{ error, position }`: the French sentence and the index (from
 * 0, in characters: `[...text][position]`) of the offending character. Never throws on any
 * text. `unit` says how a bare number in an angle position is read ('deg' by default).
 * @param {Kind} kind
 * @param {string} text
 * @param {Core} core
 * @param {{ unit?: 'deg' | 'rad' }} [options]
 * @returns {number | Float64Array | ParseFailure}
 */
export function parseAnswer(kind, text, core, { unit = 'deg' } = {}) {
  const degrees = unit === 'deg';
  try {
    switch (kind) {
      case 'number':
        return core.parseNumber(text);
      case 'angle':
        return core.parseAngle(text, degrees);
      case 'quaternion':
        return core.parseValues(text, 2, 0);
      case 'matrix':
        return core.parseValues(text, 3, 0);
      case 'vector':
      case 'polar':
      case 'spherical':
      case 'euler':
        return core.parseValues(text, degrees ? 1 : 0, ANGLES[kind]);
    }
  } catch (e) {
    return failure(e);
  }
  throw new Error(`parseAnswer${NBSP}: type de réponse inconnu «${NBSP}${kind}${NBSP}»`);
}

/**
 * An angle for KaTeX: in degrees when the core is given (`45^\circ`), in radians otherwise.
 * @param {number} a radians
 * @param {Core} [core]
 */
function angleTeX(a, core) {
  return core ? `${frMath(core.degrees(a), 2)}^\\circ` : `${frMath(a, 4)}\\,\\mathrm{rad}`;
}

/**
 * The KaTeX source of a value parseAnswer returned, so that the UI can echo the answer as
 * read, typeset, before grading: decimal commas (web/format.mjs), `;` between components,
 * angles in degrees when `core` is given (radians otherwise), quaternions `[w\,(x\ y\ z)]`,
 * matrices as a bmatrix.
 * @param {Kind} kind
 * @param {number | Arr} value
 * @param {Core} [core]
 */
export function echoTeX(kind, value, core) {
  if (typeof value === 'number') return kind === 'angle' ? angleTeX(value, core) : frMath(value, 4);
  const v = Array.from(value);
  if (kind === 'matrix') return frMatrixTex(v, 4);
  if (kind === 'quaternion') {
    const [w, x, y, z] = v.map((c) => frMath(c, 4));
    return `\\left[${w}\\;\\left(${x}\\;\\;${y}\\;\\;${z}\\right)\\right]`;
  }
  const mask = kind in ANGLES ? ANGLES[/** @type {keyof typeof ANGLES} */ (kind)] : 0;
  const parts = v.map((c, i) => ((mask >> i) & 1 ? angleTeX(c, core) : frMath(c, 4)));
  return `\\left(${parts.join('\\;;\\;')}\\right)`;
}

/** The largest |a_i − b_i| (Infinity when the lengths differ). */
function gap(/** @type {Arr} */ a, /** @type {Arr} */ b) {
  if (a.length !== b.length) return Infinity;
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

/**
 * Whether `v` is in canonical form up to the tolerances: an angle that passes a bound of its
 * interval by less than `tolA` counts as on the bound (π + 10⁻⁵ is π, a pitch of 90,2° with a
 * tolerance of 1° is 90°: a right answer rounded is still canonical; −180° stays the excluded
 * bound of (−180°, 180°]), then the core's canonical
 * form of that is compared with it, component by component. `kinds` says, per component, 'r' (a
 * length, within `tolR`), 'wrap' (an angle of (−π, π]) or 'pitch' (an angle of [−π/2, π/2]).
 * @param {Arr} v
 * @param {('r' | 'wrap' | 'pitch')[]} kinds
 * @param {(v: Arr) => Arr} canonicalForm
 * @param {number} tolR
 * @param {number} tolA
 */
function canonicalWithin(v, kinds, canonicalForm, tolR, tolA) {
  const snapped = Array.from(v, (x, i) => {
    // a pitch past ±90° by less than the tolerance: ±90°
    if (kinds[i] === 'pitch' && Math.abs(x) > Math.PI / 2 && Math.abs(x) - Math.PI / 2 <= tolA) return Math.sign(x) * (Math.PI / 2);
    // past π, by a rounding: π; at or below −π it is the excluded bound (write 180°, not −180°)
    if (kinds[i] === 'wrap' && x > Math.PI && x - Math.PI <= tolA) return Math.PI;
    return x;
  });
  const c = canonicalForm(Float64Array.from(snapped));
  // not modulo a turn: 390° is the same direction as 30°, but not its canonical form
  return snapped.every((x, i) => Math.abs(c[i] - x) <= (kinds[i] === 'r' ? tolR : tolA));
}

/** `±0,001`: a tolerance on numbers, as the UI shows it. */
const plusMinus = (/** @type {number} */ tol) => `±${fr(tol, 6)}`;

/** `0,1°`: an angular tolerance, in degrees. */
const degreesText = (/** @type {number} */ rad, /** @type {Core} */ core) => `${fr(core.degrees(rad), 3)}°`;

/**
 * A verdict.
 * @param {string} reason
 * @param {string} message
 * @param {string} tolerance
 * @param {{ value?: number | Float64Array, echo?: string, position?: number }} [extra]
 * @returns {Verdict}
 */
function verdict(reason, message, tolerance, extra = {}) {
  return { correct: reason === 'juste', reason, message, tolerance, ...extra };
}

/** The verdict for a text that does not read. */
function syntax(/** @type {ParseFailure} */ f, /** @type {string} */ tolerance) {
  return verdict('syntaxe', f.error, tolerance, { position: f.position });
}

/** The verdict for a list with the wrong number of components. */
function wrongCount(/** @type {number} */ want, /** @type {string} */ layout, /** @type {number} */ got, /** @type {string} */ tolerance) {
  const n = got === 1 ? 'une seule' : fr(got);
  return verdict(
    'forme',
    `La réponse attendue a ${fr(want)}${NBSP}composantes ${layout}, séparées par «${NBSP};${NBSP}»${NBSP}: la vôtre en a ${n}.`,
    tolerance,
  );
}

/**
 * Grades a number: right within ±`tol` (absolute, 0,001 by default); the opposite is 'signe',
 * within 10·tol 'tolerance'.
 * @param {number} x the expected value
 * @param {string} text
 * @param {{ tol?: number }} options
 * @param {Core} core
 * @returns {Verdict}
 */
export function gradeNumber(x, text, { tol = 1e-3 } = {}, core) {
  const tolerance = plusMinus(tol);
  const v = parseAnswer('number', text, core);
  if (typeof v !== 'number') return syntax(/** @type {ParseFailure} */ (v), tolerance);
  const extra = { value: v, echo: echoTeX('number', v) };
  const d = Math.abs(v - x);
  if (d <= tol) return verdict('juste', `Juste, à ${tolerance} près.`, tolerance, extra);
  if (Math.abs(v + x) <= tol) return verdict('signe', `Erreur de signe${NBSP}: la valeur attendue est de signe opposé.`, tolerance, extra);
  return closeOrWrong(d, tol, tolerance, extra);
}

/** 'tolerance' within 10·tol, 'faux' beyond. */
function closeOrWrong(
  /** @type {number} */ d,
  /** @type {number} */ tol,
  /** @type {string} */ tolerance,
  /** @type {{ value?: number | Float64Array, echo?: string }} */ extra,
) {
  if (d <= 10 * tol) {
    return verdict(
      'tolerance',
      `Presque${NBSP}: votre réponse est proche, mais pas à ${tolerance} près. Gardez plus de décimales.`,
      tolerance,
      extra,
    );
  }
  return verdict('faux', `Ce n’est pas la valeur attendue (tolérance${NBSP}: ${tolerance}).`, tolerance, extra);
}

/**
 * Grades an angle (`rad`, radians). `modulo`: any angle of the same direction (±360°) is
 * right; otherwise one that is off by whole turns is 'tour'. `unit`: how a bare number is read
 * ('deg' by default). `tolRad`: the tolerance (0,1° by default). A degrees/radians mix-up
 * (the other reading of a bare number, `0,785°` for 0,785 rad, `45 rad` for 45°) is 'unite'.
 * @param {number} rad
 * @param {string} text
 * @param {{ modulo?: boolean, unit?: 'deg' | 'rad', tolRad?: number }} options
 * @param {Core} core
 * @returns {Verdict}
 */
export function gradeAngle(rad, text, { modulo = false, unit = 'deg', tolRad } = {}, core) {
  const tol = tolRad ?? core.radians(0.1);
  const tolerance = `±${degreesText(tol, core)}`;
  const a = parseAnswer('angle', text, core, { unit });
  if (typeof a !== 'number') return syntax(/** @type {ParseFailure} */ (a), tolerance);
  const extra = { value: a, echo: echoTeX('angle', a, core) };
  const off = (/** @type {number} */ b) => Math.abs(modulo ? core.wrapPi(b - rad) : b - rad);
  if (off(a) <= tol) return verdict('juste', `Juste, à ${tolerance} près${modulo ? ' (à un tour près)' : ''}.`, tolerance, extra);
  if (!modulo && Math.abs(core.wrapPi(a - rad)) <= tol) {
    return verdict(
      'tour',
      `C’est la bonne direction, mais à un nombre entier de tours près${NBSP}: la question demande l’angle lui-même.`,
      tolerance,
      extra,
    );
  }
  const other = core.parseAngle(text, unit !== 'deg');
  if ([other, core.radians(a), core.degrees(a)].some((b) => off(b) <= tol)) {
    return verdict(
      'unite',
      `Degrés et radians confondus${NBSP}: le nombre est juste, pas son unité. Précisez «${NBSP}°${NBSP}» ou «${NBSP}rad${NBSP}».`,
      tolerance,
      extra,
    );
  }
  if (off(-a) <= tol) return verdict('signe', `Erreur de signe${NBSP}: l’angle attendu est de sens opposé.`, tolerance, extra);
  return closeOrWrong(off(a), tol, tolerance, extra);
}

/**
 * How far the coordinates `v` are from `expected`, both put in canonical form by the core
 * (`canonicalForm`), in units of the tolerances: `tol` on r, `tolRad` on each angle (compared
 * modulo 360°); at the origin the angles do not count, nor, with `poleFree`, the heading at a
 * pole. At most 1: the same point.
 * @param {Arr} v
 * @param {Arr} expected
 * @param {(v: Arr) => Arr} canonicalForm
 * @param {boolean} poleFree
 * @param {number} tol
 * @param {number} tolRad
 * @param {Core} core
 */
function pointError(v, expected, canonicalForm, poleFree, tol, tolRad, core) {
  const [a, b] = [canonicalForm(v), canonicalForm(expected)];
  let worst = Math.abs(a[0] - b[0]) / tol;
  if (b[0] <= tol) return worst;
  const atPole = poleFree && Math.abs(b[2]) >= Math.PI / 2 - tolRad;
  for (let i = atPole ? 2 : 1; i < a.length; i++) worst = Math.max(worst, Math.abs(core.wrapPi(a[i] - b[i])) / tolRad);
  return worst;
}

/**
 * What the polar and spherical graders share: the answer read as a list of `n` components,
 * compared with `expected` by pointError; `mistakes` are tried in order on a wrong answer.
 * @param {{ kind: Kind, n: number, layout: string, canonicalRule: string, poleFree: boolean, kinds: ('r' | 'wrap' | 'pitch')[],
 *   canonicalForm: (v: Arr) => Arr, mistakes: [string, string, (v: Float64Array) => Arr][] }} how
 * @param {Arr} expected
 * @param {string} text
 * @param {{ canonical?: boolean, unit?: 'deg' | 'rad', tol?: number, tolRad?: number }} options
 * @param {Core} core
 * @returns {Verdict}
 */
function gradePoint(how, expected, text, { canonical = false, unit = 'deg', tol = 1e-3, tolRad }, core) {
  const aTol = tolRad ?? core.radians(0.1);
  const tolerance = `${plusMinus(tol)} sur r, ±${degreesText(aTol, core)} sur les angles`;
  const v = parseAnswer(how.kind, text, core, { unit });
  if (!(v instanceof Float64Array)) return syntax(/** @type {ParseFailure} */ (v), tolerance);
  if (v.length !== how.n) return wrongCount(how.n, how.layout, v.length, tolerance);
  const extra = { value: v, echo: echoTeX(how.kind, v, core) };
  const error = (/** @type {Arr} */ w) => pointError(w, expected, how.canonicalForm, how.poleFree, tol, aTol, core);
  const e = error(v);
  if (e <= 1) {
    if (canonical && !canonicalWithin(v, how.kinds, how.canonicalForm, tol, aTol)) {
      return verdict(
        'non-canonique',
        `C’est bien le même point, mais pas sous la forme canonique demandée (${how.canonicalRule}).`,
        tolerance,
        extra,
      );
    }
    return verdict('juste', `Juste${NBSP}: c’est le point attendu (${tolerance}).`, tolerance, extra);
  }
  const otherUnit = parseAnswer(how.kind, text, core, { unit: unit === 'deg' ? 'rad' : 'deg' });
  if (otherUnit instanceof Float64Array && error(otherUnit) <= 1) {
    return verdict(
      'unite',
      `Degrés et radians confondus${NBSP}: précisez l’unité des angles («${NBSP}°${NBSP}» ou «${NBSP}rad${NBSP}»).`,
      tolerance,
      extra,
    );
  }
  for (const [reason, message, as] of how.mistakes) if (error(as(v)) <= 1) return verdict(reason, message, tolerance, extra);
  if (e <= 10) {
    return verdict(
      'tolerance',
      `Presque${NBSP}: votre réponse est proche, mais pas à ${tolerance} près. Gardez plus de décimales.`,
      tolerance,
      extra,
    );
  }
  return verdict('faux', `Ce n’est pas le point attendu (tolérance${NBSP}: ${tolerance}).`, tolerance, extra);
}

/**
 * Grades a polar pair [r, θ] (θ in radians): any alias of the same point is right, unless
 * `canonical`, where an alias is 'non-canonique' (r ≥ 0, −180° < θ ≤ 180°, r = 0 ⇒ θ = 0,
 * checked with the core's canonicalPolar). Both pairs are put in canonical form by the core and
 * compared within ±`tol` (0,001) on r and ±`tolRad` (0,1°) on θ, modulo 360°; `unit` reads bare
 * angles ('deg'). (r ; −θ) is 'signe'.
 * @param {Arr} expected [r, θ]
 * @param {string} text
 * @param {{ canonical?: boolean, unit?: 'deg' | 'rad', tol?: number, tolRad?: number }} options
 * @param {Core} core
 * @returns {Verdict}
 */
export function gradePolar(expected, text, options = {}, core) {
  return gradePoint(
    {
      kind: 'polar',
      n: 2,
      layout: '(r\u00a0; θ)',
      canonicalRule: 'r ≥ 0, −180° < θ ≤ 180°, θ = 0 si r = 0',
      kinds: ['r', 'wrap'],
      poleFree: false,
      canonicalForm: (v) => core.canonicalPolar(v[0], v[1]),
      mistakes: [['signe', `Erreur de signe sur θ${NBSP}: le sens trigonométrique est le sens positif.`, (v) => [v[0], -v[1]]]],
    },
    expected,
    text,
    options,
    core,
  );
}

/**
 * Grades spherical coordinates [r, h, p] in the course's heading/pitch convention (angles in
 * radians; x = r cos p sin h, y = −r sin p, z = r cos p cos h, as the core's
 * sphericalHpToCartesian). Any alias is right unless `canonical` ('non-canonique': r ≥ 0,
 * −180° < h ≤ 180°, −90° ≤ p ≤ 90°, h = 0 at a pole, r = 0 ⇒ h = p = 0: the core's
 * canonicalSphericalHp). The math convention (r ; θ ; φ) of the same Cartesian point
 * (sphericalToCartesian) is 'convention'. Tolerances as gradePolar; at a pole h does not count.
 * @param {Arr} expected [r, h, p]
 * @param {string} text
 * @param {{ canonical?: boolean, unit?: 'deg' | 'rad', tol?: number, tolRad?: number }} options
 * @param {Core} core
 * @returns {Verdict}
 */
export function gradeSpherical(expected, text, options = {}, core) {
  /** The course's (r, h, p) of the point whose math coordinates are `v`. */
  const fromMath = (/** @type {Arr} */ v) => {
    const [x, y, z] = core.sphericalToCartesian(v[0], v[1], v[2]);
    return core.cartesianToSphericalHp(x, y, z);
  };
  return gradePoint(
    {
      kind: 'spherical',
      n: 3,
      layout: '(r\u00a0; h\u00a0; p)',
      canonicalRule: 'r ≥ 0, −180° < h ≤ 180°, −90° ≤ p ≤ 90°, h = 0 si |p| = 90°, h = p = 0 si r = 0',
      kinds: ['r', 'wrap', 'pitch'],
      poleFree: true,
      canonicalForm: (v) => core.canonicalSphericalHp(v[0], v[1], v[2]),
      mistakes: [
        [
          'convention',
          `Ce sont les coordonnées sphériques de la convention mathématique (r${NBSP}; θ${NBSP}; φ), axe z vertical${NBSP}: ` +
            'le cours demande le cap h et le tangage p (repère main gauche, y vers le haut).',
          fromMath,
        ],
      ],
    },
    expected,
    text,
    options,
    core,
  );
}

/**
 * Grades a vector (any length) component by component within ±`tol` (0,001); −v is 'signe'.
 * With `quaternion`, the text is read as a quaternion (four components, in the course's forms).
 * @param {Arr} expected
 * @param {string} text
 * @param {{ tol?: number, quaternion?: boolean }} options
 * @param {Core} core
 * @returns {Verdict}
 */
export function gradeVector(expected, text, { tol = 1e-3, quaternion = false } = {}, core) {
  const tolerance = `${plusMinus(tol)} sur chaque composante`;
  // a quaternion that need not be unit (an inverse, a product): read in every form the course
  // writes, [w (x y z)] and w + xi + yj + zk included, then compared entry by entry
  const v = parseAnswer(quaternion ? 'quaternion' : 'vector', text, core);
  if (!(v instanceof Float64Array)) return syntax(/** @type {ParseFailure} */ (v), tolerance);
  if (v.length !== expected.length) return wrongCount(expected.length, 'entre parenthèses', v.length, tolerance);
  const extra = { value: v, echo: echoTeX('vector', v) };
  const d = gap(v, expected);
  if (d <= tol) return verdict('juste', `Juste, à ${plusMinus(tol)} près sur chaque composante.`, tolerance, extra);
  if (
    gap(
      v.map((x) => -x),
      expected,
    ) <= tol
  )
    return verdict('signe', `Erreur de signe${NBSP}: c’est le vecteur opposé.`, tolerance, extra);
  return closeOrWrong(d, tol, tolerance, extra);
}

/**
 * The course's q = h·p·b of the Euler angles `e`, and the product in the wrong order b·p·h.
 * @param {Arr} e
 * @param {Core} core
 */
function wrongOrder(e, core) {
  const [qh, qp, qb] = [core.eulerToQuaternion(e[0], 0, 0), core.eulerToQuaternion(0, e[1], 0), core.eulerToQuaternion(0, 0, e[2])];
  return core.quatMultiply(core.quatMultiply(qb, qp), qh);
}

/**
 * Grades an orientation; `expected` is its unit quaternion [w, x, y, z]. `form`:
 * - 'quaternion' (default): compared by the angle between the orientations (the core's
 *   quatAngle: q and −q are the same), within `tolRad` (0,5°); not unit: 'norme';
 * - 'euler': a triple (h ; p ; b), in degrees unless `unit` is 'rad', compared by the
 *   orientation it gives (eulerToQuaternion), so every alias and gimbal-lock case is right,
 *   unless `canonical` ('non-canonique', the core's canonicalEuler); the other unit 'unite',
 *   a single angle's sign 'signe';
 * - 'matrix': entry by entry within ±`tol` (0,001) against quaternionToMatrix(expected);
 *   the transpose is 'transposee'.
 * Everywhere: the conjugate (inverse rotation) is 'conjugue', the product b·p·h of the Euler
 * angles `euler` (default: the core's quaternionToEuler(expected)) 'ordre'.
 * @param {Arr} expected
 * @param {string} text
 * @param {{ form?: 'euler' | 'quaternion' | 'matrix', tolRad?: number, tol?: number, canonical?: boolean,
 *   unit?: 'deg' | 'rad', euler?: Arr }} options
 * @param {Core} core
 * @returns {Verdict}
 */
export function gradeOrientation(expected, text, options = {}, core) {
  const { form = 'quaternion' } = options;
  if (form === 'matrix') return gradeMatrix(expected, text, options, core);
  if (form === 'euler') return gradeEuler(expected, text, options, core);
  const tol = options.tolRad ?? core.radians(0.5);
  const tolerance = `${degreesText(tol, core)} sur l’angle entre les deux orientations`;
  const v = parseAnswer('quaternion', text, core);
  if (!(v instanceof Float64Array)) return syntax(/** @type {ParseFailure} */ (v), tolerance);
  const extra = { value: v, echo: echoTeX('quaternion', v) };
  const norm = core.quatNorm(v);
  if (norm === 0) return verdict('faux', `Le quaternion nul ne représente aucune orientation.`, tolerance, extra);
  const angle = core.quatAngle(v, expected);
  if (angle <= tol) {
    if (Math.abs(norm - 1) > 0.01) {
      return verdict(
        'norme',
        `C’est la bonne orientation, mais ce quaternion n’est pas unitaire (norme ${fr(norm, 4)})${NBSP}: divisez-le par sa norme.`,
        tolerance,
        extra,
      );
    }
    const negated = core.quatDot(v, expected) < 0 ? ` C’est −q, qui représente la même orientation que q.` : '';
    return verdict('juste', `Juste, à ${degreesText(tol, core)} près.${negated}`, tolerance, extra);
  }
  const mistake = rotationMistake(v, expected, options, tol, core);
  if (mistake) return verdict(mistake[0], mistake[1], tolerance, extra);
  return closeOrWrong(angle, tol, tolerance, extra);
}

/**
 * The conjugate or the wrong order, recognized by the angle to the answer `q`.
 * @param {Float64Array} q
 * @param {Arr} expected
 * @param {{ euler?: Arr }} options
 * @param {number} tol
 * @param {Core} core
 * @returns {[string, string] | null}
 */
function rotationMistake(q, expected, options, tol, core) {
  if (core.quatAngle(q, core.quatConjugate(expected)) <= tol) {
    return ['conjugue', `C’est le conjugué du quaternion attendu${NBSP}: la rotation inverse.`];
  }
  if (core.quatAngle(q, wrongOrder(options.euler ?? core.quaternionToEuler(expected), core)) <= tol) return ORDER;
  return null;
}

/** @type {[string, string]} The reason and message for rotations composed in the wrong order. */
const ORDER = [
  'ordre',
  `Les rotations sont composées dans le mauvais ordre${NBSP}: le cours applique le cap h, puis le tangage p, puis le roulis b.`,
];

/**
 * gradeOrientation with form 'matrix'.
 * @param {Arr} expected
 * @param {string} text
 * @param {{ tol?: number, euler?: Arr }} options
 * @param {Core} core
 * @returns {Verdict}
 */
function gradeMatrix(expected, text, options, core) {
  const tol = options.tol ?? 1e-3;
  const tolerance = `${plusMinus(tol)} sur chaque coefficient`;
  const m = parseAnswer('matrix', text, core);
  if (!(m instanceof Float64Array)) return syntax(/** @type {ParseFailure} */ (m), tolerance);
  const extra = { value: m, echo: echoTeX('matrix', m) };
  const target = core.quaternionToMatrix(expected);
  const d = gap(m, target);
  if (d <= tol) return verdict('juste', `Juste, à ${plusMinus(tol)} près sur chaque coefficient.`, tolerance, extra);
  if (gap(m, core.matrixTranspose(target)) <= tol) {
    return verdict(
      'transposee',
      `C’est la transposée de la matrice attendue${NBSP}: la rotation inverse. Les lignes de M sont les axes de l’objet.`,
      tolerance,
      extra,
    );
  }
  const reversed = core.quaternionToMatrix(wrongOrder(options.euler ?? core.quaternionToEuler(expected), core));
  if (gap(m, reversed) <= tol) {
    return verdict(
      'ordre',
      `Les rotations sont composées dans le mauvais ordre${NBSP}: avec les vecteurs lignes, M = B·P·H.`,
      tolerance,
      extra,
    );
  }
  return closeOrWrong(d, tol, tolerance, extra);
}

/**
 * gradeOrientation with form 'euler'.
 * @param {Arr} expected
 * @param {string} text
 * @param {{ tolRad?: number, canonical?: boolean, unit?: 'deg' | 'rad', euler?: Arr }} options
 * @param {Core} core
 * @returns {Verdict}
 */
function gradeEuler(expected, text, options, core) {
  const { canonical = false, unit = 'deg' } = options;
  const tol = options.tolRad ?? core.radians(0.5);
  const tolerance = `${degreesText(tol, core)} sur l’angle entre les deux orientations`;
  const e = parseAnswer('euler', text, core, { unit });
  if (!(e instanceof Float64Array)) return syntax(/** @type {ParseFailure} */ (e), tolerance);
  if (e.length !== 3) return wrongCount(3, '(h\u00a0; p\u00a0; b)', e.length, tolerance);
  const extra = { value: e, echo: echoTeX('euler', e, core) };
  const toQ = (/** @type {Arr} */ a) => core.eulerToQuaternion(a[0], a[1], a[2]);
  const angle = core.quatAngle(toQ(e), expected);
  if (angle <= tol) {
    if (canonical && !canonicalWithin(e, ['wrap', 'pitch', 'wrap'], (v) => core.canonicalEuler(v[0], v[1], v[2]), tol, tol)) {
      return verdict(
        'non-canonique',
        `C’est la bonne orientation, mais pas sous la forme canonique (−180° < h ≤ 180°, −90° ≤ p ≤ 90°, −180° < b ≤ 180°, b = 0 si |p| = 90°).`,
        tolerance,
        extra,
      );
    }
    return verdict('juste', `Juste${NBSP}: ces angles donnent l’orientation attendue, à ${degreesText(tol, core)} près.`, tolerance, extra);
  }
  const other = parseAnswer('euler', text, core, { unit: unit === 'deg' ? 'rad' : 'deg' });
  if (other instanceof Float64Array && core.quatAngle(toQ(other), expected) <= tol) {
    return verdict(
      'unite',
      `Degrés et radians confondus${NBSP}: précisez l’unité des angles («${NBSP}°${NBSP}» ou «${NBSP}rad${NBSP}»).`,
      tolerance,
      extra,
    );
  }
  // the conjugate, the answer of the wrong-order product, or angles that give the expected
  // orientation once composed in the wrong order
  const mistake =
    rotationMistake(toQ(e), expected, options, tol, core) ?? (core.quatAngle(wrongOrder(e, core), expected) <= tol ? ORDER : null);
  if (mistake) return verdict(mistake[0], mistake[1], tolerance, extra);
  for (let i = 0; i < 3; i++) {
    const flipped = Array.from(e, (a, j) => (j === i ? -a : a));
    if (core.quatAngle(toQ(flipped), expected) <= tol) {
      return verdict(
        'signe',
        `Erreur de signe sur ${['le cap h', 'le tangage p', 'le roulis b'][i]}${NBSP}: les trois angles suivent la règle de la main gauche.`,
        tolerance,
        extra,
      );
    }
  }
  return closeOrWrong(angle, tol, tolerance, extra);
}
