// Exports whose checks used absolute thresholds or glam's unscaled formulas: tiny, huge and
// degenerate inputs that are valid get the right answer, not a refusal or NaN.
import { describe, expect, it } from 'vitest';
import { core } from '../helpers/core';

const f64 = (...xs: number[]) => new Float64Array(xs);
const close = (actual: number, expected: number, tol: number, what: string) =>
  expect(
    Math.abs(actual - expected),
    `${what}: expected ${expected}, actual ${actual}, difference ${actual - expected}`,
  ).toBeLessThanOrEqual(tol);

describe('matrixDeterminant scales its columns', () => {
  it('det(10²⁰⁰ · I) overflows for real, and the error says so in French', () => {
    expect(() => core.matrixDeterminant(f64(1e200, 0, 0, 0, 1e200, 0, 0, 0, 1e200))).toThrow(/dépasse les nombres représentables/);
  });
  it('det of rows 10⁻²⁰⁰, 10²⁰⁰, 10²⁰⁰ (on the diagonal) is 10²⁰⁰, though rows 2 × 3 overflow (glam: ∞)', () => {
    close(core.matrixDeterminant(f64(1e-200, 0, 0, 0, 1e200, 0, 0, 0, 1e200)) / 1e200, 1, 1e-15, 'det / 10²⁰⁰');
    close(core.matrixDeterminant(f64(0, 1e200, 0, 1e-200, 0, 0, 0, 0, 1e200)) / 1e200, -1, 1e-15, 'det / 10²⁰⁰ (rows swapped)');
  });
});

describe('orthonormalize judges parallel rows by their directions', () => {
  it('rows of size 10⁻²⁰⁰ that are independent are repaired, not refused', () => {
    const m = core.orthonormalize(f64(1e-200, 0, 0, 1e-201, 1e-200, 0, 0, 0, 1e-200));
    const expected = [1, 0, 0, 0, 1, 0, 0, 0, 1];
    m.forEach((x, i) => close(x, expected[i], 1e-12, `M[${i}]`));
  });
  it('rows of size 10²⁰⁰ are repaired too', () => {
    const m = core.orthonormalize(f64(0, 1e200, 0, 1e200, 1e199, 0, 0, 0, 1));
    const expected = [0, 1, 0, 1, 0, 0, 0, 0, -1];
    m.forEach((x, i) => close(x, expected[i], 1e-12, `M[${i}]`));
  });
  it('parallel rows are still refused in French', () => {
    expect(() => core.orthonormalize(f64(1, 2, 3, 2, 4, 6, 0, 0, 1))).toThrow(/parallèles ou nulles/);
  });
});

describe('slerpWeights at ω = 0', () => {
  it('gives lerp’s weights (1 − t, t), the limit of sin((1 − t)ω)/sin ω and sin(tω)/sin ω', () => {
    for (const t of [0, 0.25, 0.5, 1, 1.5, -0.5]) {
      const [k0, k1] = core.slerpWeights(0, t);
      close(k0, 1 - t, 1e-15, `k₀(ω = 0, t = ${t})`);
      close(k1, t, 1e-15, `k₁(ω = 0, t = ${t})`);
    }
  });
  it('refuses ω < 0 and ω ≥ π with the half-open interval in the message', () => {
    expect(() => core.slerpWeights(-0.1, 0.5)).toThrow(/compris entre 0 \(inclus\) et 3,1416 \(exclu\)/);
    expect(() => core.slerpWeights(Math.PI, 0.5)).toThrow(/\(exclu\)/);
  });
});
