// Numbers computed by the core at build time. A lesson writes the inputs, the build writes the
// results, so a worked example can never show a wrong value:
//
//   [[= eulerToQuaternion(30°, 45°, 60°) | quat 4 ]]   → [0,8224 (0,4397 0,0223 0,3604)]
//   $M = [[= eulerToMatrix(30°, 45°, 60°) | mat 4 ]]$    → a KaTeX matrix
//   [[= deg(canonicalEuler(30°, 100°, 20°)) | tuple 0 ]] → (−150 ; 80 ; −160)
//   [[= quaternionToEuler([0.5, 0.5, 0.5, 0.5])[0] | deg 1 ]]
//
// Expression: a call of any core function (arguments: numbers with a dot, angles with °,
// arrays […], nested calls), optionally indexed [i]; `deg(…)` converts radians to degrees.
// Format: `num` (default), `deg` (appends °), `tuple`, `quat`, `mat` (math only), then the
// number of decimals (at most; `4f` for exactly 4).
import { visit } from 'unist-util-visit';
import { core } from '../core/node.mjs';
import { fr, frDeg, frMath, frMatrixTex, frQuat, frTuple } from '../format.mjs';

const PATTERN = /\[\[=\s*([^|\]]+?)\s*(?:\|\s*([^\]]*?)\s*)?\]\]/g;

function tokenize(src) {
  const tokens = [];
  const re = /\s*(?:(-?\d+(?:\.\d+)?(?:e-?\d+)?)(°?)|([A-Za-z_][A-Za-z0-9_]*)|([()[\],]))/y;
  let m;
  while (re.lastIndex < src.length) {
    const at = re.lastIndex;
    if (!(m = re.exec(src))) throw new Error(`caractère inattendu en position ${at + 1} : « ${src.slice(at)} »`);
    if (m[1] !== undefined) tokens.push({ num: m[2] ? core.radians(Number(m[1])) : Number(m[1]) });
    else if (m[3]) tokens.push({ name: m[3] });
    else if (m[4]) tokens.push({ punct: m[4] });
    if (/^\s*$/.test(src.slice(re.lastIndex))) break;
  }
  return tokens;
}

const toDegrees = (v) => (typeof v === 'number' ? core.degrees(v) : Array.from(v, (x) => core.degrees(x)));

/** Evaluates an expression with the core. */
export function evaluate(src) {
  const tokens = tokenize(src);
  let i = 0;
  const expect = (p) => {
    if (tokens[i]?.punct !== p) throw new Error(`« ${p} » attendu dans « ${src} »`);
    i++;
  };
  const list = (close) => {
    const out = [];
    if (tokens[i]?.punct === close) return i++, out;
    for (;;) {
      out.push(value());
      if (tokens[i]?.punct === ',') i++;
      else break;
    }
    expect(close);
    return out;
  };
  const value = () => {
    const t = tokens[i++];
    if (!t) throw new Error(`expression incomplète : « ${src} »`);
    let v;
    if ('num' in t) v = t.num;
    else if (t.punct === '[') v = new Float64Array(list(']'));
    else if (t.name) {
      expect('(');
      const args = list(')');
      if (t.name === 'deg') v = toDegrees(args[0]);
      else {
        const f = core[t.name];
        if (typeof f !== 'function') throw new Error(`le cœur n’a pas de fonction « ${t.name} »`);
        v = f(...args);
      }
    } else throw new Error(`« ${t.punct} » inattendu dans « ${src} »`);
    while (tokens[i]?.punct === '[') {
      i++;
      const k = value();
      expect(']');
      v = v[k];
    }
    return v;
  };
  const v = value();
  if (i !== tokens.length) throw new Error(`reste inattendu dans « ${src} »`);
  return v;
}

/** Formats a computed value for text or for math. */
export function format(value, spec = '', math = false) {
  const parts = spec.split(/\s+/).filter(Boolean);
  const kind = parts.find((p) => /^[a-z]+$/.test(p)) ?? 'num';
  const d = parts.find((p) => /^\d+f?$/.test(p));
  const digits = d ? parseInt(d, 10) : 4;
  const fixed = d?.endsWith('f') ?? false;
  const one = (x) => (math ? frMath(x, digits, { fixed }) : fr(x, digits, { fixed }));
  switch (kind) {
    case 'num':
      return one(value);
    case 'deg':
      return math ? `${one(value)}^\\circ` : frDeg(value, digits);
    case 'tuple':
      return math ? `(${Array.from(value, one).join(';\\ ')})` : frTuple(value, digits);
    case 'quat':
      return math
        ? `[${one(value[0])}\\ (${Array.from(value.slice(1), one).join('\\ \\ ')})]`
        : frQuat(value, digits);
    case 'mat':
      if (!math) throw new Error('le format « mat » ne s’emploie que dans une formule ($…$)');
      return frMatrixTex(value, digits);
    default:
      throw new Error(`format inconnu « ${kind} »`);
  }
}

function substitute(text, math, file) {
  return text.replace(PATTERN, (_, expr, spec) => {
    try {
      return format(evaluate(expr), spec ?? '', math);
    } catch (e) {
      throw new Error(`${file} : valeur calculée « [[= ${expr} ]] » : ${e.message}`);
    }
  });
}

/** remark plugin: replaces every [[= … ]] in text, inline code excluded, and in math. */
export function remarkComputed() {
  return (tree, vfile) => {
    visit(tree, (node) => {
      if (node.type === 'text' && node.value.includes('[[=')) node.value = substitute(node.value, false, vfile.path);
      if ((node.type === 'inlineMath' || node.type === 'math') && node.value.includes('[[=')) {
        node.value = substitute(node.value, true, vfile.path);
        // remark-math also keeps the source in data.hChildren
        if (node.data?.hChildren?.[0]?.type === 'text') node.data.hChildren[0].value = node.value;
      }
    });
  };
}
