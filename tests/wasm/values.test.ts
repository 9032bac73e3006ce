// JS values of the wrong kind are refused, never converted: `null`, `undefined`, a text, a
// BigInt, an array where a number is expected, a text or `null` inside an array, a wrong or
// freed Float64Buffer, an output buffer that is also an input. Each gives a French message that
// names the function and the argument and says what was received.
import { beforeAll, describe, expect, it } from 'vitest';
import { goodArgs, loadCore, shownName, signatures } from './signatures';

const NBSP = '\u00a0';
type Core = Awaited<ReturnType<typeof loadCore>>;
let core: Core;
const sigs = signatures();

beforeAll(async () => {
  core = await loadCore();
});

const buffer = (values: number[]) => core.buffer(values);

/** The message of the error `f` throws (fails if it returns). */
function messageOf(f: () => unknown): string {
  let r: unknown;
  try {
    r = f();
  } catch (e) {
    expect(e, `threw ${String(e)}`).toBeInstanceOf(Error);
    return (e as Error).message;
  }
  throw new Error(`no error thrown; returned ${r instanceof Float64Array ? `[${Array.from(r)}]` : String(r)}`);
}

/** The French form `func : « arg » …` and French typography. */
function expectNames(m: string, func: string, arg: string, ...fragments: string[]) {
  expect(m.startsWith(`${func}${NBSP}: «${NBSP}${arg}${NBSP}» `), `expected "${func} : « ${arg} » …", got: ${m}`).toBe(true);
  for (const f of fragments) expect(m, `expected "${f}" in: ${m}`).toContain(f);
  expect(/ [:;?!»]|« /.test(m), `plain space in French punctuation: ${m}`).toBe(false);
}

/** What the message says of each bad value. */
const BAD: [string, () => unknown, string][] = [
  ['null', () => null, 'null'],
  ['undefined', () => undefined, 'undefined'],
  ['a text', () => '1', `le texte «${NBSP}1${NBSP}»`],
  ['a BigInt', () => 1n, 'le BigInt 1n'],
  ['an empty array', () => [], 'un tableau vide'],
  ['an object', () => ({ valueOf: () => 1 }), 'un objet'],
];

describe('every parameter of every export refuses values of the wrong kind', () => {
  const cases = sigs.flatMap((sig) =>
    sig.params.flatMap((p, i) =>
      BAD.filter(([what]) => !(p.kind === 'string' && what === 'a text') && !(p.kind === 'array' && what === 'an empty array')).map(
        ([what, value, shown]) => [`${sig.name}(${p.name} = ${what})`, sig, i, value, shown] as const,
      ),
    ),
  );
  it.each(cases)('%s', (_, sig, i, value, shown) => {
    const args = goodArgs(sig, buffer);
    args[i] = value();
    const p = sig.params[i];
    const m = messageOf(() => core.fn(sig.name)(...args));
    const kind = {
      number: 'un nombre',
      array: 'un tableau de nombres',
      boolean: 'un booléen',
      string: 'un texte',
      buffer: 'un Float64Buffer',
    }[p.kind];
    expectNames(m, sig.name, shownName(sig.name, p.name), `doit être ${kind}`, shown);
  });
});

describe('arrays hold JS numbers only', () => {
  it.each([
    ['a text', ['1', 0, 0, 0], `le texte «${NBSP}1${NBSP}»`],
    ['null', [0, null, 0, 0], 'null'],
    ['a BigInt', [0, 0, 1n, 0], 'le BigInt 1n'],
  ])('quatNorm refuses %s inside q, at its index', (_, q, shown) => {
    const i = (q as unknown[]).findIndex((x) => typeof x !== 'number');
    expectNames(
      messageOf(() => core.fn('quatNorm')(q)),
      'quatNorm',
      'q',
      `à l’indice ${i} il y a ${shown}`,
    );
  });
  it('a Float32Array is read like an array', () => {
    expect(core.fn('quatNorm')(new Float32Array([0, 3, 0, 4]))).toBe(5);
  });
});

describe('Float64Buffers', () => {
  it('a freed buffer is refused, naming the argument', () => {
    const a = buffer([1, 0, 0, 0]);
    a.free();
    const m = messageOf(() => core.fn('quatMultiplyInto')(a, buffer([1, 0, 0, 0]), buffer([0, 0, 0, 0])));
    expectNames(m, 'quatMultiplyInto', 'a', 'déjà libéré');
  });
  it('an array where a buffer is expected is refused', () => {
    const m = messageOf(() => core.fn('eulerToQuaternionInto')([0, 0, 0], buffer([0, 0, 0, 0])));
    expectNames(m, 'eulerToQuaternionInto', 'eulers', 'doit être un Float64Buffer', 'un tableau de 3 éléments');
  });
  it.each([
    ['a', 0],
    ['b', 1],
  ])('the output cannot be the input %s', (name, i) => {
    const ins = [buffer([1, 0, 0, 0]), buffer([1, 0, 0, 0])];
    const m = messageOf(() => core.fn('quatMultiplyInto')(ins[0], ins[1], ins[i]));
    expectNames(m, 'quatMultiplyInto', 'out', `le même Float64Buffer que «${NBSP}${name}${NBSP}»`);
  });
  it('the same buffer may be both inputs', () => {
    const a = buffer([0, 1, 0, 0]);
    const out = buffer([0, 0, 0, 0]);
    core.fn('quatMultiplyInto')(a, a, out);
    expect(Array.from(new Float64Array(core.memory.buffer, out.ptr, 4))).toEqual([-1, 0, 0, 0]);
  });
  it('a buffer length must be a number', () => {
    expectNames(
      messageOf(() => new core.mod.Float64Buffer('4')),
      'Float64Buffer',
      'length',
      `le texte «${NBSP}4${NBSP}»`,
    );
  });
});

describe('the errors carry their reason as data', () => {
  it('func, arg, code and the numbers', () => {
    let e: (Error & Record<string, unknown>) | undefined;
    try {
      core.fn('quatMultiply')(new Float64Array(3), new Float64Array(4));
    } catch (x) {
      e = x as Error & Record<string, unknown>;
    }
    expect(e?.message).toBe(`quatMultiply${NBSP}: «${NBSP}a${NBSP}» doit contenir 4 nombres [w, x, y, z], il en contient 3.`);
    expect({ func: e?.func, arg: e?.arg, code: e?.code, a: e?.a, b: e?.b }).toEqual({
      func: 'quatMultiply',
      arg: 'a',
      code: 2,
      a: 4,
      b: 3,
    });
  });
  it('a parse error gives its kind and position', () => {
    let e: (Error & Record<string, unknown>) | undefined;
    try {
      core.fn('parseNumber')('2x');
    } catch (x) {
      e = x as Error & Record<string, unknown>;
    }
    expect({ func: e?.func, code: e?.code, a: e?.a, b: e?.b, detail: e?.detail }).toEqual({
      func: 'parseNumber',
      code: 16,
      a: 4,
      b: 2,
      detail: 'x',
    });
  });
});
