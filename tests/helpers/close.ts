// Assertions on numbers that print what was expected, what came, and the difference.

export function maxDiff(actual: ArrayLike<number>, expected: ArrayLike<number>): number {
  if (actual.length !== expected.length) return Infinity;
  let d = 0;
  for (let i = 0; i < actual.length; i++) d = Math.max(d, Math.abs(actual[i] - expected[i]));
  return d;
}

export function expectClose(
  label: string,
  actual: number | ArrayLike<number>,
  expected: number | ArrayLike<number>,
  tolerance: number,
): void {
  const a = typeof actual === 'number' ? [actual] : Array.from(actual);
  const e = typeof expected === 'number' ? [expected] : Array.from(expected);
  const d = maxDiff(a, e);
  if (!(d <= tolerance)) {
    throw new Error(
      `${label}:\n  expected ${JSON.stringify(e)}\n  actual   ${JSON.stringify(a)}\n` + `  difference ${d} > tolerance ${tolerance}`,
    );
  }
}

/** q and −q are the same rotation: compare up to sign. */
export function expectQuatClose(label: string, actual: ArrayLike<number>, expected: ArrayLike<number>, tolerance: number): void {
  const neg = Array.from(expected, (x) => -x);
  const d = Math.min(maxDiff(actual, expected), maxDiff(actual, neg));
  if (!(d <= tolerance)) {
    throw new Error(
      `${label} (q or −q):\n  expected ±${JSON.stringify(Array.from(expected))}\n  actual   ${JSON.stringify(Array.from(actual))}\n` +
        `  difference ${d} > tolerance ${tolerance}`,
    );
  }
}

export const DEG = Math.PI / 180;
