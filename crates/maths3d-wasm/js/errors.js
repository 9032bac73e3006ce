// The French messages of the core's errors. The wasm layer reports what went wrong as a code
// and a few numbers (see src/check.rs); this module writes the sentence and builds the Error,
// which the wasm layer returns and wasm-bindgen's glue throws, so the text lives in one place
// and the .wasm carries no strings nor formatting code. It also reads the JS values the wasm
// layer cannot see: arrays of numbers (readNumbers) and Float64Buffers (bufferHandle).
//
// Nothing here throws into the wasm module: a JS exception crossing it would skip its
// destructors and its stack pointer, and leave the call's first error recorded (src/check.rs)
// for the next, unrelated call. A value whose reading throws (a Proxy, a getter) is reported as
// unreadable (code 30), with the exception's message.
//
// Typography: a no-break space (U+00A0) before « : ; ? ! » and inside « guillemets »; numbers
// with a decimal comma; a narrow no-break space (U+202F) between groups of thousands.

const NBSP = '\u00a0';
const q = (s) => `«${NBSP}${s}${NBSP}»`;

/** The French number format (made once: `toLocaleString` would make one per call). */
const FRENCH = new Intl.NumberFormat('fr-FR', { maximumFractionDigits: 4, useGrouping: true });

/** A number the French way: decimal comma, at most 4 decimals, scientific when tiny or huge. */
export function frenchNumber(x) {
  if (Number.isNaN(x)) return 'NaN';
  if (x === Infinity) return '+∞';
  if (x === -Infinity) return '−∞';
  const a = Math.abs(x);
  if (a !== 0 && (a < 1e-3 || (a >= 1e6 && !Number.isInteger(x)) || a >= 1e15)) {
    const [m, e] = x.toExponential(1).split('e');
    const sup = { '-': '⁻', '+': '', 0: '⁰', 1: '¹', 2: '²', 3: '³', 4: '⁴', 5: '⁵', 6: '⁶', 7: '⁷', 8: '⁸', 9: '⁹' };
    const mantissa = m.replace(/\.0$/, '').replace('.', ',').replace('-', '−');
    return `${mantissa} × 10${[...e].map((c) => sup[c]).join('')}`;
  }
  return FRENCH.format(x)
    .replace(/\u00a0/g, '\u202f')
    .replace('-', '−');
}

const nonFinite = (x) => (Number.isNaN(x) ? 'NaN' : x > 0 ? '+∞' : '−∞');

/** The module's Float64Buffer class, told by the wasm layer at the first `new Float64Buffer`. */
let BufferClass = null;

/** Called by the wasm layer with a Float64Buffer it made (then freed): learns its class. */
export function bufferClass(probe) {
  BufferClass = probe.constructor;
  probe.free();
}

/** Whether `v` is a Float64Buffer of this module (live or freed), not a look-alike. */
const isHandle = (v) => BufferClass !== null && v instanceof BufferClass;

/** A value whose reading threw (see readNumbers), for describe. */
const UNREADABLE = {};

/** The message of the last exception thrown while reading a value. */
let thrown = '';

/** What a JS value is, in French, for the messages (short: a long text is cut). */
export function describe(v) {
  if (v === UNREADABLE) return 'une valeur illisible';
  if (v === null) return 'null';
  if (v === undefined) return 'undefined (argument absent)';
  switch (typeof v) {
    case 'string':
      return `le texte ${q(v.length > 20 ? `${v.slice(0, 20)}…` : v)}`;
    case 'number':
      return `le nombre ${frenchNumber(v)}`;
    case 'bigint':
      return `le BigInt ${v}n`;
    case 'boolean':
      return `le booléen ${v}`;
    case 'symbol':
      return 'un symbole';
    case 'function':
      return 'une fonction';
  }
  if (isHandle(v)) return v.__wbg_ptr === 0 ? 'un Float64Buffer déjà libéré par free()' : 'un Float64Buffer';
  if (Array.isArray(v)) return v.length === 0 ? 'un tableau vide' : `un tableau de ${v.length} éléments`;
  if (ArrayBuffer.isView(v)) return `un ${v.constructor.name}`;
  return 'un objet';
}

/** The entry `i` of an array, described (for code 21). */
const entry = (v, i) => describe(v?.[i]);

/** The reasons of the core's rejections; parse errors have their own table. */
const REASONS = {
  1: (a) => `doit être un nombre fini, pas ${nonFinite(a)}`,
  2: (a, b, d) => `doit contenir ${a} nombres ${d}, il en contient ${frenchNumber(b)}`,
  3: (a, b) => `contient une valeur non finie (${nonFinite(b)}) à l’indice ${a}`,
  4: () => `ne convient pas${NBSP}: c’est le quaternion nul [0, 0, 0, 0]${NBSP}; il ne représente aucune rotation`,
  5: () => `ne convient pas${NBSP}: c’est le vecteur nul${NBSP}; il n’a pas de direction`,
  6: () => `ne convient pas${NBSP}: c’est la matrice nulle${NBSP}; elle ne représente aucune rotation`,
  7: (a) =>
    `ne convient pas${NBSP}: son déterminant vaut ${frenchNumber(a)}${NBSP}: c’est une réflexion (repère retourné), pas une rotation`,
  8: (a, b) =>
    `ne convient pas${NBSP}: ce n’est pas une matrice de rotation, ses lignes ne sont pas ` +
    `orthonormées (écart maximal de MᵀM à l’identité${NBSP}: ${frenchNumber(a)}, ` +
    `tolérance${NBSP}: ${frenchNumber(b)})`,
  9: (a, b, d) => `doit contenir des groupes de ${a} nombres ${d}, mais sa longueur ${frenchNumber(b)} ` + `n’est pas un multiple de ${a}`,
  10: (a) => `contient le quaternion nul (groupe ${a}), qui ne représente aucune rotation`,
  11: (a, b) => `doit être un nombre entier entre ${frenchNumber(a)} et ${frenchNumber(b)}`,
  12: (a, b, d) => `doit contenir autant d’éléments que ${q(d)} (${frenchNumber(a)}), il en contient ${frenchNumber(b)}`,
  13: (a, b) => `doit contenir ${frenchNumber(a)} nombres, il en contient ${frenchNumber(b)}`,
  14: () => `a deux premières lignes parallèles ou nulles${NBSP}: on ne peut pas la réorthonormer`,
  15: () => `est trop grand${NBSP}: son exponentielle dépasse les nombres représentables`,
  17: (a) => `doit avoir une longueur multiple de ${a}`,
  19: (a, b, d, v) => `doit être un nombre, pas ${describe(v)}`,
  20: (a, b, d, v) => `doit être un tableau de nombres (Array ou Float64Array), pas ${describe(v)}`,
  21: (a, b, d, v) => `doit contenir des nombres, mais à l’indice ${a} il y a ${entry(v, a)}`,
  22: (a, b, d, v) => (isHandle(v) ? 'est un Float64Buffer déjà libéré par free()' : `doit être un Float64Buffer, pas ${describe(v)}`),
  23: (a, b, d) =>
    `est le même Float64Buffer que ${q(d)}${NBSP}: le résultat ne peut pas être écrit dans une entrée, prenez un autre Float64Buffer`,
  24: (a, b, d, v) => `doit être un texte, pas ${describe(v)}`,
  25: (a, b, d, v) => `doit être un booléen (true ou false), pas ${describe(v)}`,
  26: (a, b) => `est trop long${NBSP}: ${frenchNumber(a)} caractères, au plus ${frenchNumber(b)}`,
  29: (a, b) => `doit être compris entre ${frenchNumber(a)} (inclus) et ${frenchNumber(b)} (exclu)`,
  30: () => `ne peut pas être lu${NBSP}: sa lecture lève l’exception ${q(thrown)}`,
};

/** Why a result is refused (code 27): it has no argument to name. */
const result = (a, b) =>
  `le résultat dépasse les nombres représentables (il vaudrait ${nonFinite(b)}, ` +
  `valeur d’indice ${a})${NBSP}: ces arguments sont trop grands ou trop petits pour ce calcul`;

/** The characters a student cannot see (spaces, joiners, marks, controls), named in French. */
const INVISIBLE = {
  0x09: 'la tabulation',
  0x0a: 'le saut de ligne',
  0x0d: 'le retour chariot',
  0x20: 'l’espace',
  0xa0: 'l’espace insécable',
  0xad: 'le trait d’union conditionnel',
  0x2007: 'l’espace tabulaire',
  0x2009: 'l’espace fine',
  0x200a: 'l’espace ultrafine',
  0x200b: 'l’espace sans chasse',
  0x200c: 'l’antiliant sans chasse',
  0x200d: 'le liant sans chasse',
  0x200e: 'la marque gauche-à-droite',
  0x200f: 'la marque droite-à-gauche',
  0x202f: 'l’espace fine insécable',
  0x2060: 'le gluon de mots',
  0x3000: 'l’espace idéographique',
  0xfeff: 'l’indicateur d’ordre des octets',
};

/** `U+200B`: a code point as Unicode writes it. */
const codePoint = (cp) => `U+${cp.toString(16).toUpperCase().padStart(4, '0')}`;

/** The French name of an invisible character (with its article), or null if it is visible. */
function invisibleName(c) {
  const cp = c.codePointAt(0);
  if (INVISIBLE[cp]) return INVISIBLE[cp];
  if (cp < 0x20 || (cp >= 0x7f && cp < 0xa0)) return 'un caractère de contrôle';
  if (/^\p{White_Space}$/u.test(c)) return 'une espace';
  if (/^\p{Cf}$/u.test(c)) return 'un caractère de mise en forme';
  return null;
}

/**
 * A character as a message shows it: quoted when it is visible (le caractère « x »), named
 * with its code point when it is not (l’espace sans chasse (U+200B, invisible)): quoting it
 * would show the student nothing.
 */
function shown(c) {
  if (!c) return 'un caractère';
  const name = invisibleName(c);
  return name === null ? `le caractère ${q(c)}` : `${name} (${codePoint(c.codePointAt(0))}, invisible)`;
}

/** A space as a message shows it: une espace (the one of the space bar), l’espace insécable (U+00A0). */
function shownSpace(c) {
  const name = c && c !== ' ' ? invisibleName(c) : null;
  return name === null ? 'une espace' : `${name} (${codePoint(c.codePointAt(0))})`;
}

/** What went wrong while reading a number (code 16), by kind; `c` is the character found. */
const PARSE = {
  1: () => 'la réponse est vide',
  2: () => 'il manque un nombre à la fin',
  3: () => 'une parenthèse ouverte n’est pas refermée',
  4: (c) => `${shown(c)} n’a pas de sens ici`,
  5: () => 'division par zéro',
  6: () => 'la racine carrée d’un nombre négatif n’existe pas',
  7: () => 'il manque des chiffres après la virgule',
  8: () => 'un nombre ne peut avoir qu’une seule virgule',
  9: () => 'le résultat n’est pas un nombre fini',
  10: () => 'un nombre est attendu ici, pas un angle en degrés',
  11: () => 'un angle ne peut pas être à la fois en degrés et en radians',
  12: () => 'seules les puissances entières (entre −64 et 64) sont acceptées',
  13: (c) =>
    `${shownSpace(c)} ne peut séparer que des groupes de trois ` +
    `chiffres, comme dans 1\u202f000 ou 12\u202f345,5${NBSP}; écrivez le nombre sans espace, ` +
    `regroupez ses chiffres par trois, ou séparez les composantes par ${q(';')}`,
  14: () => 'l’expression est trop imbriquée (plus de 64 parenthèses, signes ou racines emboîtés)',
  15: () => 'un nombre sans unité est attendu ici, pas un angle en radians',
  16: () =>
    `la virgule est le séparateur décimal${NBSP}; séparez les composantes par ${q(';')}, ` + `comme dans (1${NBSP}; 2,5${NBSP}; −3)`,
  17: () => 'il manque une composante ici',
  18: () => `un quaternion a quatre composantes, écrites [w (x y z)], [w${NBSP}; x${NBSP}; y${NBSP}; z] ou w + xi + yj + zk`,
  19: () => `une matrice 3${NBSP}×${NBSP}3 a trois lignes, écrites sur trois lignes ou séparées par ${q('|')}`,
  20: () => `chaque ligne d’une matrice 3${NBSP}×${NBSP}3 a trois coefficients, séparés par ${q(';')} ou par des espaces`,
  21: () => 'ce terme apparaît deux fois (un seul terme sans unité, un seul en i, en j et en k)',
};

/** What a text fails to read as, by export (parseValues reads several shapes: none named). */
const READ_AS = { parseNumber: ' comme un nombre', parseAngle: ' comme un nombre' };

/** The message of an error, without throwing it (also used by the site to show it). */
export function message(func, arg, code, a, b, detail, value) {
  if (code === 16) {
    const why = (PARSE[a] ?? (() => 'erreur de lecture'))(detail);
    return `${func}${NBSP}: ${q(arg)} ne se lit pas${READ_AS[func] ?? ''}${NBSP}: ${why} (caractère ${b}).`;
  }
  if (code === 27) return `${func}${NBSP}: ${result(a, b)}.`;
  if (code === 28) return `${func}${NBSP}: la mémoire du module est épuisée, le résultat demandé est trop grand.`;
  const why = (REASONS[code] ?? (() => `est invalide (code ${code})`))(a, b, detail, value);
  return `${func}${NBSP}: ${q(arg)} ${why}.`;
}

/**
 * Called by the wasm layer: builds (does not throw) the French Error. Besides its message, it
 * carries the reason as data, so that a caller need not read the sentence: `func` (the
 * export), `arg` (the argument; '' for a result, codes 27 and 28), `code` (the reason, as in
 * REASONS; 16 for a text that does not read as a number), `a`, `b` (its numbers: for code 16
 * the kind of PARSE and the position, from 1) and `detail` (its text, '' when none).
 */
export function error(func, arg, code, a, b, detail, value) {
  let text;
  try {
    text = message(func, arg, code, a, b, detail, value);
  } catch {
    text = message(func, arg, code, a, b, detail, UNREADABLE); // describing `value` threw
  }
  const e = new Error(text);
  return Object.assign(e, { func, arg, code, a, b, detail });
}

/**
 * Called by the wasm layer: copies the array of numbers `v` (an Array or a typed array) into
 * `out` when it fits, and returns its length; NaN when `v` is not an array, −(i + 1) when its
 * entry i is not a JS number (a text, null, a BigInt… are not converted); −∞ when reading
 * `v` throws (its message is kept for code 30).
 */
export function readNumbers(v, out) {
  try {
    return read(v, out);
  } catch (e) {
    try {
      thrown = String(e?.message ?? e);
    } catch {
      thrown = '?';
    }
    return -Infinity;
  }
}

function read(v, out) {
  if (v instanceof Float64Array) {
    if (v.length <= out.length) out.set(v);
    return v.length;
  }
  if (!Array.isArray(v) && !(ArrayBuffer.isView(v) && !(v instanceof DataView))) return NaN;
  const n = v.length;
  if (n > out.length) return n;
  for (let i = 0; i < n; i++) {
    const x = v[i];
    if (typeof x !== 'number') return -(i + 1);
    out[i] = x;
  }
  return n;
}

/** Called by the wasm layer: `v` if it is a JS number, NaN otherwise (nothing converted). */
export function numberOf(v) {
  return typeof v === 'number' ? v : Number.NaN;
}

/** Called by the wasm layer: the handle of a live Float64Buffer, 0 for any other value. */
export function bufferHandle(v) {
  try {
    return isHandle(v) ? v.__wbg_ptr : 0;
  } catch {
    return 0;
  }
}
