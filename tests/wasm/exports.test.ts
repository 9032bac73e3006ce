// Every name of CONVENTIONS.md §3 is exported, with the array layouts of §2.
import { describe, expect, it } from 'vitest';
import { core } from '../helpers/core';

const STABLE_NAMES = [
  'atan2',
  'wrapPi',
  'polarToCartesian',
  'cartesianToPolar',
  'canonicalPolar',
  'cylindricalToCartesian',
  'cartesianToCylindrical',
  'sphericalToCartesian',
  'cartesianToSpherical',
  'sphericalHpToCartesian',
  'cartesianToSphericalHp',
  'canonicalSphericalHp',
  'eulerToMatrix',
  'matrixToEuler',
  'quaternionToEuler',
  'canonicalEuler',
  'eulerToQuaternion',
  'quaternionToMatrix',
  'matrixToQuaternion',
  'quatMultiply',
  'quatConjugate',
  'quatInverse',
  'quatNorm',
  'quatNormalize',
  'quatDot',
  'quatNegate',
  'quatFromAxisAngle',
  'quatToAxisAngle',
  'quatLog',
  'quatExp',
  'quatPow',
  'quatDifference',
  'quatRotateVector',
  'slerp',
  'nlerp',
  'toThreeQuaternion',
];

const q90y = [Math.SQRT1_2, 0, Math.SQRT1_2, 0];
const M90y = [0, 0, -1, 0, 1, 0, 1, 0, 0];

/** name → [arguments, expected result length (0 for a number)] */
const CALLS: Record<string, [unknown[], number]> = {
  atan2: [[1, 1], 0],
  wrapPi: [[7], 0],
  polarToCartesian: [[1, 0.5], 2],
  cartesianToPolar: [[1, 1], 2],
  canonicalPolar: [[-1, 0.5], 2],
  cylindricalToCartesian: [[1, 0.5, 2], 3],
  cartesianToCylindrical: [[1, 1, 2], 3],
  sphericalToCartesian: [[1, 0.5, 0.5], 3],
  cartesianToSpherical: [[1, 1, 1], 3],
  sphericalHpToCartesian: [[1, 0.5, 0.5], 3],
  cartesianToSphericalHp: [[1, 1, 1], 3],
  canonicalSphericalHp: [[1, 4, 2], 3],
  eulerToMatrix: [[0.1, 0.2, 0.3], 9],
  matrixToEuler: [[new Float64Array(M90y)], 3],
  quaternionToEuler: [[new Float64Array(q90y)], 3],
  canonicalEuler: [[4, 2, 1], 3],
  eulerToQuaternion: [[0.1, 0.2, 0.3], 4],
  quaternionToMatrix: [[new Float64Array(q90y)], 9],
  matrixToQuaternion: [[new Float64Array(M90y)], 4],
  quatMultiply: [[new Float64Array(q90y), new Float64Array(q90y)], 4],
  quatConjugate: [[new Float64Array(q90y)], 4],
  quatInverse: [[new Float64Array(q90y)], 4],
  quatNorm: [[new Float64Array(q90y)], 0],
  quatNormalize: [[new Float64Array([2, 0, 0, 0])], 4],
  quatDot: [[new Float64Array(q90y), new Float64Array(q90y)], 0],
  quatNegate: [[new Float64Array(q90y)], 4],
  quatFromAxisAngle: [[new Float64Array([0, 1, 0]), 1], 4],
  quatToAxisAngle: [[new Float64Array(q90y)], 4],
  quatLog: [[new Float64Array(q90y)], 4],
  quatExp: [[new Float64Array([0, 0, 0.5, 0])], 4],
  quatPow: [[new Float64Array(q90y), 0.5], 4],
  quatDifference: [[new Float64Array(q90y), new Float64Array([1, 0, 0, 0])], 4],
  quatRotateVector: [[new Float64Array(q90y), new Float64Array([0, 0, 1])], 3],
  slerp: [[new Float64Array([1, 0, 0, 0]), new Float64Array(q90y), 0.5], 4],
  nlerp: [[new Float64Array([1, 0, 0, 0]), new Float64Array(q90y), 0.5], 4],
  toThreeQuaternion: [[new Float64Array(q90y)], 4],
};

describe('the stable names of CONVENTIONS.md §3', () => {
  it.each(STABLE_NAMES)('%s is exported and returns the documented layout', (name) => {
    const fn = (core as Record<string, unknown>)[name];
    expect(typeof fn, `${name} is not a function`).toBe('function');
    const [args, length] = CALLS[name];
    const r = (fn as (...a: unknown[]) => unknown)(...args);
    if (length === 0) {
      expect(typeof r, `${name} should return a number`).toBe('number');
      expect(Number.isFinite(r as number)).toBe(true);
    } else {
      expect(r, `${name} should return a Float64Array`).toBeInstanceOf(Float64Array);
      expect((r as Float64Array).length, `${name} length`).toBe(length);
      expect((r as Float64Array).every(Number.isFinite)).toBe(true);
    }
  });

  it('accepts plain arrays as well as Float64Array', () => {
    expect(Array.from(core.quatNegate([1, 2, 3, 4] as unknown as Float64Array))).toEqual([-1, -2, -3, -4]);
  });
});

describe('parseValues, the one export that reads lists, quaternions and matrices', () => {
  it.each([
    [0, '(1 ; 2,5 ; −3)', 0, [1, 2.5, -3]],
    [0, '(2 ; 0,5)', 0b10, [2, 0.5]],
    [1, '(2 ; 90)', 0b10, [2, Math.PI / 2]],
    [2, '[0,5 (0,5 −0,5 0,5)]', 0, [0.5, 0.5, -0.5, 0.5]],
    [3, '1 0 0 | 0 1 0 | 0 0 1', 0, [1, 0, 0, 0, 1, 0, 0, 0, 1]],
  ])('kind %d reads %j (angles %d) as %j', (kind, text, angles, expected) => {
    const r = core.parseValues(text as string, kind as number, angles as number);
    expect(r).toBeInstanceOf(Float64Array);
    expect(Array.from(r).map((x) => Math.round(x * 1e12) / 1e12)).toEqual((expected as number[]).map((x) => Math.round(x * 1e12) / 1e12));
  });
  it('refuses a kind outside 0–3 with a French message', () => {
    expect(() => core.parseValues('1', 4, 0)).toThrow(/«\u00a0kind\u00a0» doit être un nombre entier entre 0 et 3/);
  });
});
