// Findings of a hostile review, each with the call that showed it.
import { describe, expect, it } from 'vitest';
import { core } from '../helpers/core';

const NBSP = '\u00a0';

/** The Error `f` throws (fails, showing the value, when it returns). */
function errorOf(f: () => unknown): Error & { code?: number; a?: number; b?: number; arg?: string } {
  let r: unknown;
  try {
    r = f();
  } catch (e) {
    expect(e, 'expected an Error').toBeInstanceOf(Error);
    return e as Error;
  }
  throw new Error(`expected an error, got ${JSON.stringify(r instanceof Float64Array ? Array.from(r) : r)}`);
}

const closeTo = (actual: ArrayLike<number>, expected: number[]) =>
  expect(
    Array.from(actual).map((x) => Math.round(x * 1e12) / 1e12),
    `expected ${expected}, got ${Array.from(actual)}`,
  ).toEqual(expected);

describe('two spaces between digits are an error, never a product', () => {
  it.each([
    ['1  000', 2],
    ['2  500', 2],
    ['12  345', 3],
    ['1 000  000', 6],
    ['1  2', 2],
    ['1\u202f\u202f000', 2],
  ])('parseNumber(%j) is refused at character %d', (text, at) => {
    const e = errorOf(() => core.parseNumber(text));
    expect({ code: e.code, kind: e.a, at: e.b }, e.message).toEqual({ code: 16, kind: 13, at });
    expect(e.message).toContain('ne peut séparer que des groupes de trois chiffres');
    expect(e.message).toContain(`(caractère ${at})`);
  });
  it('spaces around operators stay free', () => {
    expect(core.parseNumber('1 000  +  2')).toBe(1002);
    expect(core.parseNumber('2  ×  500')).toBe(1000);
  });
});

describe('a JS exception while reading an argument leaves no error behind', () => {
  const throwsOn = (key: string, target: number[]) =>
    new Proxy(target, {
      get(t, k) {
        if (k === key) throw Error('x');
        return (t as unknown as Record<string | symbol, unknown>)[k];
      },
    });
  const next: [string, () => void][] = [
    [
      'eulerToQuaternion',
      () =>
        closeTo(
          core.eulerToQuaternion(Math.PI / 2, 0, 0),
          [Math.SQRT1_2, 0, Math.SQRT1_2, 0].map((x) => Math.round(x * 1e12) / 1e12),
        ),
    ],
    ['new Float64Buffer', () => new core.Float64Buffer(8).free()],
    ['degrees', () => expect(core.degrees(1)).toBeCloseTo(57.29577951308232, 12)],
  ];
  it.each(next)('an entry getter that throws, then %s works', (_, good) => {
    const e = errorOf(() => core.quatMultiply([NaN, 0, 0], throwsOn('0', [1, 2, 3, 4])));
    expect(e.message).toContain('«\u00a0a\u00a0» contient une valeur non finie (NaN)');
    good();
  });
  it.each(next)('a length getter that throws, then %s works', (_, good) => {
    errorOf(() => core.quatMultiply([NaN, 0, 0], throwsOn('length', [1, 2, 3, 4])));
    good();
  });
  it('the unreadable argument gets a French error naming it and the exception', () => {
    const e = errorOf(() => core.quatMultiply([1, 0, 0, 0], throwsOn('length', [1, 2, 3, 4])));
    expect(e.message).toBe(
      `quatMultiply${NBSP}: «${NBSP}b${NBSP}» ne peut pas être lu${NBSP}: sa lecture lève l’exception «${NBSP}x${NBSP}».`,
    );
    const r = Proxy.revocable([1, 0, 0, 0], {});
    r.revoke();
    expect(errorOf(() => core.quatNorm(r.proxy)).message).toContain('«\u00a0q\u00a0» ne peut pas être lu');
    expect(core.quatNorm([0, 3, 4, 0])).toBe(5);
  });
});

describe('only real Float64Buffers pass', () => {
  it.each([
    ['{ __wbg_ptr: 8 }', () => ({ __wbg_ptr: 8 }), 'un objet'],
    [
      'a Proxy that throws',
      () =>
        new Proxy(
          {},
          {
            getPrototypeOf() {
              throw Error('x');
            },
          },
        ),
      'une valeur illisible',
    ],
  ])('%s is refused with the French error', (_, fake, shown) => {
    const out = new core.Float64Buffer(4);
    const e = errorOf(() => core.eulerToQuaternionInto(fake() as unknown as InstanceType<typeof core.Float64Buffer>, out));
    expect(e.message).toContain(`«${NBSP}eulers${NBSP}» doit être un Float64Buffer, pas ${shown}.`);
    const eulers = new core.Float64Buffer(3);
    const e2 = errorOf(() => core.eulerToQuaternionInto(eulers, { __wbg_ptr: 16 } as unknown as InstanceType<typeof core.Float64Buffer>));
    expect(e2.message).toContain(`«${NBSP}out${NBSP}» doit être un Float64Buffer, pas un objet`);
    expect(core.eulerToQuaternionInto(eulers, out)).toBeUndefined(); // real ones still work
    eulers.free();
    out.free();
  });
  it('a freed buffer is still named as one', () => {
    const b = new core.Float64Buffer(3),
      out = new core.Float64Buffer(4);
    b.free();
    expect(errorOf(() => core.eulerToQuaternionInto(b, out)).message).toContain('déjà libéré par free()');
    out.free();
  });
});

describe('the degree sign where a number is expected', () => {
  it.each([
    ['10^2°', 5],
    ['45°', 3],
  ])('parseNumber(%j) points at the ° (character %d)', (text, at) => {
    const e = errorOf(() => core.parseNumber(text));
    expect({ kind: e.a, at: e.b }, e.message).toEqual({ kind: 10, at });
  });
});
