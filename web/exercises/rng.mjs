// @ts-check
// The exercises' seeded pseudo-random numbers: mulberry32 (Tommy Ettinger's 32-bit generator,
// public domain): one 32-bit state, a Weyl step (+0x6D2B79F5) then an xorshift-multiply mix. It
// passes gjrand's tests for the few thousand draws an exercise needs, is four lines long, and
// gives the same sequence in Node and in every browser (only 32-bit integer operations). The
// same seed always gives the same exercise; a seed is an integer in [0, 2³²).

/** The largest seed, plus one. */
export const SEEDS = 2 ** 32;

/**
 * A generator of uniform numbers in [0, 1) for a seed.
 * @param {number} seed
 * @returns {() => number}
 */
export function mulberry32(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * What a generator draws its parameters with.
 * @typedef {{ next(): number, int(min: number, max: number): number, pick<T>(items: readonly T[]): T, sign(): 1 | -1, shuffle<T>(items: readonly T[]): T[] }} Rng
 */

/**
 * The drawing helpers over mulberry32(seed).
 * @param {number} seed
 * @returns {Rng}
 */
export function rng(seed) {
  const next = mulberry32(seed);
  /** @type {Rng} */
  const r = {
    next,
    int: (min, max) => min + Math.floor(next() * (max - min + 1)),
    pick: (items) => items[Math.floor(next() * items.length)],
    sign: () => (next() < 0.5 ? -1 : 1),
    shuffle: (items) => {
      const out = [...items];
      for (let i = out.length - 1; i > 0; i--) {
        const j = Math.floor(next() * (i + 1));
        [out[i], out[j]] = [out[j], out[i]];
      }
      return out;
    },
  };
  return r;
}

/**
 * A fresh seed, for « Un autre exercice du même type » (not reproducible on purpose).
 * @param {number} [avoid]  the current seed, never drawn again at once
 */
export function freshSeed(avoid) {
  const buf = new Uint32Array(1);
  do globalThis.crypto.getRandomValues(buf);
  while (buf[0] === avoid);
  return buf[0];
}
