// The seeded generator: the same seed gives the same draws (in any engine: 32-bit integer
// operations only), draws stay in their bounds and spread evenly.
import { describe, expect, it } from 'vitest';
import { mulberry32, rng } from '../../web/exercises/rng.mjs';

describe('rng', () => {
  it('gives the same sequence for the same seed, another for another seed', () => {
    const a = mulberry32(42),
      b = mulberry32(42),
      c = mulberry32(43);
    const seq = (f: () => number) => Array.from({ length: 8 }, f);
    const sa = seq(a);
    expect(seq(b)).toEqual(sa);
    expect(seq(c)).not.toEqual(sa);
    // pinned: a change of the generator would silently change every seeded exercise and link
    expect(Math.round(mulberry32(0)() * 2 ** 32)).toBe(1144304738);
  });

  it('draws integers within their bounds, each value about equally often', () => {
    const g = rng(7);
    const counts = new Map<number, number>();
    for (let i = 0; i < 60000; i++) {
      const k = g.int(-2, 3);
      counts.set(k, (counts.get(k) ?? 0) + 1);
    }
    expect([...counts.keys()].sort((x, y) => x - y)).toEqual([-2, -1, 0, 1, 2, 3]);
    for (const n of counts.values()) expect(Math.abs(n - 10000)).toBeLessThan(500);
  });

  it('shuffles without losing or adding items', () => {
    expect(rng(3).shuffle([1, 2, 3, 4, 5]).sort()).toEqual([1, 2, 3, 4, 5]);
  });
});
