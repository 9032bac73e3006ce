// @ts-check
// Displaying numbers the French way: decimal comma, true minus sign, narrow no-break space
// between thousands, `;` between coordinates (the comma is taken). Display only: every value
// shown comes from the core.

const NNBSP = '\u202f';
const NBSP = '\u00a0';

// Intl.NumberFormat is costly to build and the widgets format every frame: one per setting.
/** @type {Map<string, Intl.NumberFormat>} */
const formatters = new Map();
/**
 * @param {number} digits
 * @param {boolean} fixed
 */
function formatter(digits, fixed) {
  const key = `${digits}${fixed ? 'f' : ''}`;
  let f = formatters.get(key);
  if (!f) {
    f = new Intl.NumberFormat('fr-FR', { maximumFractionDigits: digits, minimumFractionDigits: fixed ? digits : 0 });
    formatters.set(key, f);
  }
  return f;
}

/**
 * A number with at most `digits` decimals (`fixed`: exactly `digits`).
 * @param {number} x
 * @param {number} [digits]
 * @param {{ fixed?: boolean }} [options]
 */
export function fr(x, digits = 4, { fixed = false } = {}) {
  if (Number.isNaN(x)) return 'NaN';
  if (!Number.isFinite(x)) return x > 0 ? '+∞' : '−∞';
  let s = formatter(digits, fixed).format(x);
  // −0 and values that round to 0 show as 0
  if (/^-?0([,.]0*)?$/.test(s.replace('\u2212', '-'))) s = s.replace(/^[-\u2212]/, '');
  return s.replace(/[\u00a0\u202f ]/g, NNBSP).replace('-', '−');
}

/**
 * The same number for KaTeX: `{,}` keeps the decimal comma from spacing like punctuation.
 * @param {number} x
 * @param {number} [digits]
 * @param {{ fixed?: boolean }} [options]
 */
export function frMath(x, digits = 4, options = {}) {
  // the decimal comma first: the thousands' `\,` has a comma too
  return fr(x, digits, options)
    .replace('−', '-')
    .replace(',', '{,}')
    .replace(/\u202f/g, '\\,');
}

/**
 * An angle in degrees: `45°`.
 * @param {number} x
 * @param {number} [digits]
 */
export function frDeg(x, digits = 1) {
  return `${fr(x, digits)}°`;
}

/**
 * Coordinates: `(1,5 ; −2 ; 0)`.
 * @param {ArrayLike<number>} values
 * @param {number} [digits]
 * @param {{ fixed?: boolean }} [options] `fixed`: exactly `digits` decimals in every component
 */
export function frTuple(values, digits = 4, options = {}) {
  return `(${Array.from(values, (v) => fr(v, digits, options)).join(`${NBSP}; `)})`;
}

/**
 * A quaternion as the course writes it: `[w (x y z)]`.
 * @param {ArrayLike<number>} q
 * @param {number} [digits]
 * @param {{ fixed?: boolean }} [options]
 */
export function frQuat(q, digits = 4, options = {}) {
  const [w, x, y, z] = Array.from(q, (v) => fr(v, digits, options));
  return `[${w} (${x} ${y} ${z})]`;
}

/**
 * A 3×3 matrix (row-major) as a KaTeX bmatrix.
 * @param {ArrayLike<number>} m
 * @param {number} [digits]
 * @param {{ fixed?: boolean }} [options]
 */
export function frMatrixTex(m, digits = 4, options = {}) {
  const rows = [0, 1, 2].map((i) => [0, 1, 2].map((j) => frMath(m[3 * i + j], digits, options)).join(' & '));
  return `\\begin{bmatrix} ${rows.join(' \\\\ ')} \\end{bmatrix}`;
}

const SUPERSCRIPT = /** @type {Record<string, string>} */ ({
  '-': '⁻',
  0: '⁰',
  1: '¹',
  2: '²',
  3: '³',
  4: '⁴',
  5: '⁵',
  6: '⁶',
  7: '⁷',
  8: '⁸',
  9: '⁹',
});

/**
 * A number in scientific notation, the French way: `1,8 × 10⁻²` (`math`: `1{,}8 \times
 * 10^{-2}` for KaTeX), `digits` decimals in the mantissa; 0 is `0`. Display only: the mantissa
 * and exponent are read off the number's decimal writing.
 * @param {number} x
 * @param {number} [digits]
 * @param {{ math?: boolean }} [options]
 */
export function frSci(x, digits = 1, { math = false } = {}) {
  if (x === 0 || !Number.isFinite(x)) return math ? frMath(x) : fr(x);
  const [m, e] = x.toExponential(digits).split('e');
  const exp = String(Number(e));
  if (math) return `${frMath(Number(m), digits, { fixed: true })} \\times 10^{${exp}}`;
  return `${fr(Number(m), digits, { fixed: true })}\u00a0×\u00a010${superscript(Number(exp))}`;
}

/**
 * An integer written in superscript digits (−4 → `⁻⁴`): the exponent of `frSci`, and of a
 * log scale's ticks (`10⁻⁴`).
 * @param {number} e
 */
export function superscript(e) {
  return [...String(e)].map((c) => SUPERSCRIPT[c]).join('');
}
