// Every export, called with finite arguments from the whole f64 range (subnormals, ±0, ±1e308,
// huge and tiny exponents), either returns finite numbers or throws a French Error that says
// why. A seeded generator (xorshift128+) makes the run reproducible: a failure prints the seed,
// the call and what came back.
import { beforeAll, describe, expect, it } from 'vitest';
import { arrayLength, goodArgs, loadCore, type Param, type Signature, signatures } from './signatures';

const NBSP = '\u00a0';
const SEED = 20261214;
const CALLS_PER_EXPORT = 250;
type Core = Awaited<ReturnType<typeof loadCore>>;
let core: Core;

beforeAll(async () => {
  core = await loadCore();
});

/** xorshift128+ on two 32-bit halves: uniform 32-bit integers, reproducible from a seed. */
function generator(seed: number) {
  let a = seed >>> 0 || 1;
  let b = (seed * 2654435761) >>> 0 || 2;
  const next = () => {
    let t = a ^ (a << 11);
    a = b;
    b = (b ^ (b >>> 19) ^ (t ^ (t >>> 8))) >>> 0;
    t = 0;
    return b;
  };
  const below = (n: number) => next() % n;
  const SPECIAL = [
    0,
    -0,
    1,
    -1,
    0.5,
    Math.PI,
    -Math.PI / 2,
    1e308,
    -1e308,
    Number.MAX_VALUE,
    -Number.MAX_VALUE,
    Number.MIN_VALUE,
    -Number.MIN_VALUE,
    2.2250738585072014e-308,
    1e-310,
    1e-300,
    1e300,
    1e200,
    1e-200,
    1e15,
    1e-15,
  ];
  /** A finite double: a special value, a small one, or any bit pattern of exponent −1074..1023. */
  const number = (): number => {
    switch (below(4)) {
      case 0:
        return SPECIAL[below(SPECIAL.length)];
      case 1:
        return (next() / 2 ** 32 - 0.5) * 20;
      default: {
        const mantissa = 1 + next() / 2 ** 32;
        const exponent = below(2098) - 1074;
        const x = (below(2) ? -1 : 1) * mantissa * 2 ** exponent;
        return Number.isFinite(x) ? x : Number.MAX_VALUE;
      }
    }
  };
  return { number, below };
}

const buffer = (values: number[]) => core.buffer(values);

/** Random arguments of the right kinds and lengths (buffers of the lengths the call needs). */
function randomArgs(sig: Signature, g: ReturnType<typeof generator>): unknown[] {
  const good = goodArgs(sig, buffer);
  return sig.params.map((p: Param, i) => {
    switch (p.kind) {
      case 'number':
        return g.below(8) === 0 ? good[i] : g.number();
      case 'boolean':
        return g.below(2) === 0;
      case 'string':
        return String(g.number()).replace('.', ',');
      case 'array':
        return Array.from({ length: sig.name === 'quatExp' ? 3 + g.below(2) : arrayLength(sig.name, p.name) }, g.number);
      case 'buffer': {
        const b = good[i] as { length: number };
        return buffer(Array.from({ length: b.length }, g.number));
      }
    }
  });
}

const show = (v: unknown): string =>
  Array.isArray(v) ? `[${v.map(show).join(', ')}]` : typeof v === 'object' && v ? 'Float64Buffer' : Object.is(v, -0) ? '-0' : String(v);

describe('finite arguments give finite results or a French error', () => {
  const sigs = signatures();
  it.each(sigs.map((s) => [s.name, s] as const))('%s', (_, sig) => {
    const g = generator(SEED + sig.name.length * 7919 + sig.name.charCodeAt(0));
    for (let n = 0; n < CALLS_PER_EXPORT; n++) {
      const args = randomArgs(sig, g);
      const call = `${sig.name}(${args.map(show).join(', ')})`;
      let r: unknown;
      try {
        r = core.fn(sig.name)(...args);
      } catch (e) {
        const m = e instanceof Error ? e.message : String(e);
        expect(
          e instanceof Error && m.startsWith(`${sig.name}${NBSP}: `) && typeof (e as { code?: unknown }).code === 'number',
          `seed ${SEED}, call ${n}: ${call} threw a non-French error: ${m}`,
        ).toBe(true);
        continue;
      }
      const out = args[args.length - 1] as { ptr: number; length: number };
      const numbers =
        sig.returns === 'void'
          ? Array.from(new Float64Array(core.memory.buffer, out.ptr, out.length))
          : typeof r === 'number'
            ? [r]
            : Array.from(r as Float64Array);
      const bad = numbers.findIndex((x) => !Number.isFinite(x));
      expect(bad, `seed ${SEED}, call ${n}: ${call} returned [${numbers}], entry ${bad} not finite`).toBe(-1);
    }
  });
});
