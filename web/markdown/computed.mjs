// @ts-check
// Numbers computed by the core at build time. A lesson writes the inputs, the build writes the
// results, so a worked example can never show a wrong value:
//
//   [[= eulerToQuaternion(30°, 45°, 60°) | quat 4 ]]   → [0,8224 (0,4397 0,0223 0,3604)]
//   $M = [[= eulerToMatrix(30°, 45°, 60°) | mat 4 ]]$    → a KaTeX matrix (also in $$ … $$)
//   [[= deg(canonicalEuler(30°, 100°, 20°)) | tuple 0 ]] → (−150 ; 80 ; −160)
//   [[= quaternionToEuler([0.5, 0.5, 0.5, 0.5])[0] | deg 1 ]]    → 90°
//   [[= quatDot([1, 0, 0, 0], eulerToQuaternion(90°, 0, 0)) | 4 ]]
//
// Expression: a call of any core function (arguments: numbers with a dot, angles with °,
// arrays […], `true` and `false` for a flag, nested calls), optionally indexed [i]; `deg(…)` converts radians to degrees.
// In a table cell, write the separator `\|` (GFM would end the cell at a bare `|`).
// Format: `num` (default), `sci` (scientific, `1,8 × 10⁻²`; the decimals of the mantissa, 1 by default), `deg` (an angle in radians, as the core returns it, shown in degrees
// with °), `tuple`, `quat`, `mat` (math only), then the number of decimals (at most; `4f` for
// exactly 4). `deg(…)` is for tuples of angles: `deg(…) | deg` would convert twice, and fails.
// Every number comes from the core: this module parses, calls and formats, it does no math.
// A value that cannot be computed or shown (unknown function, bad argument, NaN, an array where
// a number is expected, an unclosed `[[=`) fails the build with the file and the expression.
import { SKIP, visit } from 'unist-util-visit';
import { core } from '../core/node.mjs';
import { fr, frMath, frMatrixTex, frQuat, frSci, frTuple } from '../format.mjs';

const OPEN = '[[=';

/**
 * @typedef {import('mdast').Root} Root
 * @typedef {import('mdast-util-math').InlineMath} InlineMath  (also registers remark-math's nodes)
 * @typedef {import('vfile').VFile} VFile
 * @typedef {number | Float64Array | number[]} Value  a computed value: a number, or the numbers of an array
 * @typedef {Float64Array | number[]} Numbers
 * @typedef {{ start: number, end: number, source: string, expr: string, spec: string }} Computed
 * @typedef {{ num: number, name?: never, punct?: never } | { name: string, punct?: never } | { punct: string, name?: never }} Token  a number (an angle already in radians), a name or a punctuation mark
 * @typedef {{ type: string, value?: string, children?: HastText[] }} HastText  a hast node, read for its text
 * @typedef {{ type: string, value?: string, data?: import('mdast').Data, children?: import('unist').Node[] }} Rewritten  an mdast node given this module's own type (computedText), rendered through data.hName
 */

/**
 * Finds every `[[= expression | format ]]` in `text`, brackets in the expression nested
 * (`f([1, 0])[2]`): `{ start, end, source, expr, spec }`, `end` exclusive.
 * Throws on a `[[=` without its `]]` or with unbalanced brackets.
 * @param {string} text
 * @returns {Computed[]}
 */
export function findComputed(text) {
  const found = [];
  for (let start = text.indexOf(OPEN); start >= 0; start = text.indexOf(OPEN, start + 1)) {
    const stack = [];
    let bar = -1;
    let i = start + OPEN.length;
    for (; i < text.length; i++) {
      const c = text[i];
      if (c === '(' || c === '[') stack.push(c);
      else if (c === ')' || (c === ']' && stack.length)) {
        if (stack.pop() !== (c === ')' ? '(' : '[')) throw new Error(`parenthèses mal appariées dans « ${text.slice(start, i + 1)} »`);
      } else if (c === ']') break;
      else if (c === '|' && !stack.length && bar < 0) bar = i;
      // in a table cell the separator is written \| (math keeps the backslash, text does not)
      else if (c === '\\' && text[i + 1] === '|' && !stack.length && bar < 0) bar = i++;
    }
    if (text.slice(i, i + 2) !== ']]') {
      const shown = text.slice(start, start + 80).replace(/\s+/g, ' ');
      throw new Error(`« ${OPEN} » sans « ]] » qui le ferme : « ${shown} »`);
    }
    const end = i + 2;
    const inner = text.slice(start + OPEN.length, i);
    const expr = (bar < 0 ? inner : text.slice(start + OPEN.length, bar)).trim();
    const spec = bar < 0 ? '' : text.slice(bar + (text[bar] === '\\' ? 2 : 1), i).trim();
    found.push({ start, end, source: text.slice(start, end), expr, spec });
    start = end - 1;
  }
  return found;
}

/**
 * @param {string} src
 * @returns {Token[]}
 */
function tokenize(src) {
  const tokens = [];
  const re = /\s*(?:([-\u2212]?\d+(?:\.\d+)?(?:e[-+]?\d+)?)(°?)|([A-Za-z_][A-Za-z0-9_]*)|([()[\],]))/y;
  let m;
  while (!/^\s*$/.test(src.slice(re.lastIndex))) {
    const at = re.lastIndex;
    m = re.exec(src);
    if (!m) throw new Error(`caractère inattendu en position ${at + 1} : « ${src.slice(at).trim()} »`);
    if (m[1] !== undefined) {
      const n = Number(m[1].replace('\u2212', '-'));
      tokens.push({ num: m[2] ? core.radians(n) : n });
    } else if (m[3]) tokens.push({ name: m[3] });
    else tokens.push({ punct: m[4] });
  }
  return tokens;
}

/**
 * @param {unknown} v
 * @returns {v is Numbers}
 */
const isArrayLike = (v) => Array.isArray(v) || ArrayBuffer.isView(v);
const toDegrees = (/** @type {Value} */ v) => (typeof v === 'number' ? core.degrees(v) : Float64Array.from(v, (x) => core.degrees(x)));

/**
 * The core function called `name`: exported, lower-case, not the loader.
 * @param {string} name
 * @returns {(...args: Value[]) => unknown} what it returns is checked by the caller
 */
function coreFunction(name) {
  const f = /** @type {Record<string, unknown>} */ (core)[name];
  if (typeof f !== 'function' || !/^[a-z]/.test(name) || name === 'initSync') {
    throw new Error(`le cœur n’a pas de fonction « ${name} »`);
  }
  return /** @type {(...args: Value[]) => unknown} */ (f);
}

/**
 * Evaluates an expression with the core: calls, number and array literals, indexing.
 * Returns a number or a Float64Array; throws (in French) on anything else.
 * @param {string} src
 * @returns {Value}
 */
export function evaluate(src) {
  const tokens = tokenize(src);
  let i = 0;
  const where = () => `dans « ${src} »`;
  const expect = (/** @type {string} */ p) => {
    if (tokens[i]?.punct !== p) throw new Error(`« ${p} » attendu ${where()}`);
    i++;
  };
  /** @type {(close: string) => Value[]} */
  const list = (close) => {
    /** @type {Value[]} */
    const out = [];
    if (tokens[i]?.punct === close) return (i++, out);
    for (;;) {
      out.push(value());
      if (tokens[i]?.punct === ',') i++;
      else break;
    }
    expect(close);
    return out;
  };
  /** @type {() => Value} */
  const value = () => {
    const t = tokens[i++];
    if (!t) throw new Error(`expression incomplète : « ${src} »`);
    let v;
    if ('num' in t) v = t.num;
    // a flag argument (lerpAngle's and lerpEuler's `wrapped`): passed to the call as it is
    else if ((t.name === 'true' || t.name === 'false') && tokens[i]?.punct !== '(')
      v = /** @type {Value} */ (/** @type {unknown} */ (t.name === 'true'));
    else if (t.punct === '[') {
      const items = list(']');
      if (!items.every((x) => typeof x === 'number')) throw new Error(`un tableau ne contient que des nombres ${where()}`);
      v = Float64Array.from(items);
    } else if (t.name) {
      expect('(');
      const args = list(')');
      if (t.name === 'deg') {
        if (args.length !== 1) throw new Error(`deg(…) prend un seul argument ${where()}`);
        v = toDegrees(args[0]);
      } else {
        v = coreFunction(t.name)(...args);
      }
      if (typeof v !== 'number' && !isArrayLike(v)) throw new Error(`${t.name}(…) ne rend ni un nombre ni un tableau`);
    } else throw new Error(`« ${t.punct} » inattendu ${where()}`);
    while (tokens[i]?.punct === '[') {
      i++;
      const k = value();
      expect(']');
      if (!isArrayLike(v)) throw new Error(`indice [${k}] sur un nombre ${where()}`);
      if (typeof k !== 'number' || !Number.isInteger(k) || k < 0 || k >= v.length)
        throw new Error(`indice [${k}] hors de 0…${v.length - 1} ${where()}`);
      v = v[k];
    }
    return v;
  };
  const v = value();
  if (i !== tokens.length) throw new Error(`reste inattendu ${where()}`);
  return v;
}

/**
 * Checks that `value` has the shape `kind` shows, and that every number in it is finite.
 * @param {Value} value
 * @param {string} kind
 */
function checkShape(value, kind) {
  const wanted = /** @type {Record<string, number | undefined>} */ ({ num: 0, sci: 0, deg: 0, tuple: -1, quat: 4, mat: 9 })[kind];
  if (wanted === undefined) throw new Error(`format inconnu « ${kind} » (num, sci, deg, tuple, quat, mat)`);
  if (wanted === 0 && typeof value !== 'number') {
    throw new Error(
      `le format « ${kind} » attend un nombre, la valeur est un tableau de ${value.length} : indexez-la ([i]) ou choisissez tuple, quat, mat`,
    );
  }
  if (wanted !== 0 && !isArrayLike(value)) throw new Error(`le format « ${kind} » attend un tableau, la valeur est un nombre`);
  // wanted > 0: an array (checked above)
  if (wanted > 0 && /** @type {Numbers} */ (value).length !== wanted)
    throw new Error(`le format « ${kind} » attend ${wanted} nombres, la valeur en a ${/** @type {Numbers} */ (value).length}`);
  const numbers = typeof value === 'number' ? [value] : Array.from(value);
  if (!numbers.every(Number.isFinite)) throw new Error(`valeur non finie : ${numbers.join(', ')}`);
}

/**
 * Formats a computed value for text or for math (`math`: KaTeX source).
 * @param {Value} value
 * @param {string} [spec]
 * @param {boolean} [math]
 * @returns {string}
 */
export function format(value, spec = '', math = false) {
  const parts = spec.split(/\s+/).filter(Boolean);
  const unknown = parts.find((p) => !/^[a-z]+$/.test(p) && !/^\d+f?$/.test(p));
  if (unknown) throw new Error(`format illisible « ${spec} » (attendu : type puis décimales, « quat 4 »)`);
  const kind = parts.find((p) => /^[a-z]+$/.test(p)) ?? 'num';
  const d = parts.find((p) => /^\d+f?$/.test(p));
  const digits = d ? parseInt(d, 10) : 4;
  const fixed = d?.endsWith('f') ?? false;
  checkShape(value, kind);
  const one = (/** @type {number} */ x) => (math ? frMath(x, digits, { fixed }) : fr(x, digits, { fixed }));
  switch (kind) {
    case 'num':
      return one(/** @type {number} */ (value));
    case 'sci':
      return frSci(/** @type {number} */ (value), d ? digits : 1, { math });
    case 'deg': {
      const degrees = core.degrees(/** @type {number} */ (value));
      return math ? `${one(degrees)}^\\circ` : `${one(degrees)}°`;
    }
    case 'tuple':
      return math
        ? `(${Array.from(/** @type {Numbers} */ (value), one).join('\\ ;\\ ')})`
        : frTuple(/** @type {Numbers} */ (value), digits, { fixed });
    case 'quat':
      return math
        ? `[${one(/** @type {Numbers} */ (value)[0])}\\ (${Array.from(/** @type {Numbers} */ (value).slice(1), one).join('\\ \\ ')})]`
        : frQuat(/** @type {Numbers} */ (value), digits, { fixed });
    default: // mat
      if (!math) throw new Error('le format « mat » ne s’emploie que dans une formule ($…$ ou $$…$$)');
      return frMatrixTex(/** @type {Numbers} */ (value), digits, { fixed });
  }
}

/**
 * `text` with every computed value replaced by its formatted value.
 * @param {string} text
 * @param {boolean} math
 * @param {string} file
 * @returns {string}
 */
export function substitute(text, math, file) {
  return substituteParts(text, file, math)
    .map((p) => (typeof p === 'string' ? p : p.value))
    .join('');
}

/**
 * `text` cut into its plain pieces (strings) and its formatted values (`{ value }`).
 * @param {string} text
 * @param {string} file
 * @param {boolean} [math]
 * @returns {(string | { value: string })[]}
 */
function substituteParts(text, file, math = false) {
  let found;
  try {
    found = findComputed(text);
  } catch (e) {
    throw new Error(`${file} : valeur calculée : ${/** @type {Error} */ (e).message}`);
  }
  const out = [];
  let last = 0;
  for (const c of found) {
    try {
      if (/^deg\s*\(/.test(c.expr) && /(^|\s)deg(\s|$)/.test(c.spec)) {
        throw new Error('deg(…) rend des degrés, que le format « deg » convertirait une seconde fois : gardez l’un des deux');
      }
      if (c.start > last) out.push(text.slice(last, c.start));
      out.push({ value: format(evaluate(c.expr), c.spec, math) });
    } catch (e) {
      throw new Error(`${file} : valeur calculée « ${c.source} » : ${/** @type {Error} */ (e).message}`);
    }
    last = c.end;
  }
  if (last < text.length) out.push(text.slice(last));
  return out;
}

/**
 * Sets the text of a hast tree built by remark-math (`data.hChildren`) to `value`.
 * @param {HastText[] | undefined} children
 * @param {string} value
 */
function setHastText(children, value) {
  for (const child of children ?? []) {
    if (child.type === 'text') child.value = value;
    else setHastText(child.children, value);
  }
}

/**
 * remark plugin: replaces every [[= … ]] in text (inline code excluded), in inline math and in
 * display math. remark-math keeps a copy of the TeX in `data.hChildren` (a text node for
 * `$…$`, `pre > code > text` for `$$…$$`), which is what rehype-katex renders: both are set.
 * @returns {(tree: Root, vfile: VFile) => void}
 */
export function remarkComputed() {
  return (tree, vfile) => {
    const file = vfile.path ?? vfile.history?.[0] ?? 'leçon';
    visit(tree, (node) => {
      if (node.type === 'text' && node.value.includes(OPEN)) {
        // each value in a span that does not break (a tuple or a quaternion stays on one line)
        const span = /** @type {Rewritten} */ (node); // the text node, made a span
        span.type = 'computedText';
        span.data = { hName: 'span' };
        span.children = substituteParts(node.value, file).map((part) =>
          typeof part === 'string'
            ? { type: 'text', value: part }
            : {
                type: 'computedValue',
                data: { hName: 'span', hProperties: { className: ['nobr'] } },
                children: [{ type: 'text', value: part.value }],
              },
        );
        delete span.value;
        return SKIP;
      }
      if ((node.type === 'inlineMath' || node.type === 'math') && node.value.includes(OPEN)) {
        node.value = substitute(node.value, true, file);
        setHastText(node.data?.hChildren, node.value);
      }
    });
  };
}
