// A rejected call leaves the module as it found it: 100,000 rejected calls of every export, in
// one module instance, then every export still gives the value it gave before, its memory has
// not grown, and the buffers of rejected calls are not left borrowed.
import { beforeAll, describe, expect, it } from 'vitest';
import { goodArgs, loadCore, type Signature, signatures } from './signatures';

const NBSP = '\u00a0';
type Core = Awaited<ReturnType<typeof loadCore>>;
let core: Core;
const sigs = signatures();

beforeAll(async () => {
  core = await loadCore();
});

const buffer = (values: number[]) => core.buffer(values);

/** The result of a call as plain data: numbers, or the contents of the `out` buffer. */
function call(sig: Signature, args: unknown[]): number[] {
  const r = core.fn(sig.name)(...args);
  if (sig.returns === 'void') {
    const out = args[args.length - 1] as { ptr: number; length: number };
    return Array.from(new Float64Array(core.memory.buffer, out.ptr, out.length));
  }
  return typeof r === 'number' ? [r] : Array.from(r as Float64Array);
}

/** Bad values for any kind of parameter, in turn. */
function badValues(): unknown[] {
  const freed = new core.mod.Float64Buffer(4);
  freed.free();
  return [undefined, null, Number.NaN, -Infinity, 'x', 10n, [], {}, [Number.NaN, 0, 0, 0], new Float64Array(2), freed];
}

/** Each export with one argument replaced by a bad value: every pair, in turn. */
function badCalls(): [Signature, unknown[]][] {
  const calls: [Signature, unknown[]][] = [];
  const bad = badValues();
  for (const sig of sigs) {
    for (let i = 0; i < sig.params.length; i++) {
      for (const v of bad) {
        const args = goodArgs(sig, buffer);
        args[i] = v;
        calls.push([sig, args]);
      }
    }
    // and a zero quaternion, or a wrong-length array, where arrays are expected
    const args = goodArgs(sig, buffer).map((a) => (Array.isArray(a) ? [0, 0, 0, 0, 0] : a));
    if (sig.params.some((p) => p.kind === 'array')) calls.push([sig, args]);
  }
  return calls;
}

describe('100,000 rejected calls in one module instance', () => {
  it('every export still returns what it returned before, and the memory has not grown', () => {
    const before = new Map(sigs.map((s) => [s.name, call(s, goodArgs(s, buffer))]));
    const calls = badCalls();
    const bytes = core.memory.buffer.byteLength;
    let rejected = 0;
    for (let n = 0; n < 100_000; n++) {
      const [sig, args] = calls[n % calls.length];
      try {
        core.fn(sig.name)(...args);
      } catch (e) {
        const m = (e as Error).message;
        if (!m.startsWith(`${sig.name}${NBSP}: `)) {
          throw new Error(`call ${n}: ${sig.name}(${args.map(String).join(', ')}) threw a non-French error: ${m}`);
        }
        rejected++;
        continue;
      }
      throw new Error(`call ${n}: ${sig.name}(${args.map(String).join(', ')}) was not rejected`);
    }
    expect(rejected).toBe(100_000);
    for (const sig of sigs) {
      const after = call(sig, goodArgs(sig, buffer));
      expect(after, `${sig.name}: expected ${before.get(sig.name)}, got ${after}`).toEqual(before.get(sig.name));
    }
    const grown = core.memory.buffer.byteLength - bytes;
    expect(grown, `memory grew by ${grown} bytes over 100,000 rejected calls`).toBeLessThanOrEqual(1 << 20);
  });

  it('known values are right after 40,000 more texts and 12,000 zero quaternions refused', () => {
    const refusals = (n: number, f: () => unknown, why: string) => {
      for (let i = 0; i < n; i++) {
        try {
          f();
        } catch (e) {
          if (!(e as Error).message.includes(why)) throw new Error(`refusal ${i}: expected "${why}", got: ${e}`);
          continue;
        }
        throw new Error(`refusal ${i}: not refused`);
      }
    };
    refusals(40_000, () => core.fn('parseNumber')('x'), 'ne se lit pas');
    refusals(12_000, () => core.fn('quatNormalize')([0, 0, 0, 0]), 'quaternion nul');
    expect(core.fn('parseNumber')('1,5')).toBe(1.5);
    expect(Array.from(core.fn('quatNormalize')([2, 0, 0, 0]) as Float64Array)).toEqual([1, 0, 0, 0]);
    expect(core.fn('wrapPi')(3 * Math.PI)).toBeCloseTo(Math.PI, 15);
  });
});

describe('big arrays of a rejected call', () => {
  it('are not copied into the module, nor left there', () => {
    const big = new Float64Array(1 << 20); // 8 MiB
    const bytes = core.memory.buffer.byteLength;
    for (let i = 0; i < 100; i++) {
      expect(() => core.fn('quatNorm')(big)).toThrow(/il en contient 1\u202f048\u202f576/);
      expect(() => core.fn('matrixApply')(big, [0, 0, 1])).toThrow(/«\u00a0M\u00a0»/);
    }
    const grown = core.memory.buffer.byteLength - bytes;
    expect(grown, `memory grew by ${grown} bytes over 200 rejected calls with 8 MiB arrays`).toBeLessThanOrEqual(1 << 20);
  });
});

describe('buffers of a rejected call', () => {
  it('are not left borrowed: each can then be an output', () => {
    const a = buffer([1, 0, 0, 0, 1, 0, 0, 0]);
    const b = buffer([1, 0, 0, 0, 1, 0, 0, 0]);
    const short = buffer([0, 0, 0, 0]);
    expect(() => core.fn('quatMultiplyInto')(a, b, short)).toThrow(/«\u00a0out\u00a0»/);
    for (const out of [a, b]) {
      const other = out === a ? b : a;
      core.fn('quatMultiplyInto')(other, other, out);
      const got = Array.from(new Float64Array(core.memory.buffer, out.ptr, 8));
      expect(got, `output ${out === a ? 'a' : 'b'}`).toEqual([1, 0, 0, 0, 1, 0, 0, 0]);
    }
  });
});
