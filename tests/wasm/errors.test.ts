// Bad input throws a JS Error with a French message naming the function, the argument and
// the reason: never a silent NaN.
import { describe, expect, it } from 'vitest';
import { core } from '../helpers/core';

const NBSP = '\u00a0';

function errorOf(f: () => unknown): Error {
  try {
    const r = f();
    throw new Error(`no error thrown; returned ${JSON.stringify(Array.from(r as ArrayLike<number>))}`);
  } catch (e) {
    expect(e).toBeInstanceOf(Error);
    return e as Error;
  }
}

function expectFrench(f: () => unknown, func: string, arg: string, ...fragments: string[]) {
  const m = errorOf(f).message;
  expect(m.startsWith(`${func}${NBSP}: «${NBSP}${arg}${NBSP}»`), `message: ${m}`).toBe(true);
  for (const part of fragments) expect(m, `message: ${m}`).toContain(part);
  expect(m.endsWith('.'), `message: ${m}`).toBe(true);
  // French typography: no plain space before : ; ? !
  expect(/ [:;?!]/.test(m), `plain space before punctuation in: ${m}`).toBe(false);
}

describe('non-finite numbers', () => {
  it.each([
    [NaN, 'NaN'],
    [Infinity, '+∞'],
    [-Infinity, '−∞'],
  ])('eulerToMatrix(h = %s) is refused', (x, shown) => {
    expectFrench(() => core.eulerToMatrix(x as number, 0, 0), 'eulerToMatrix', 'h', 'doit être un nombre fini', shown);
  });
  it('a text where a number is expected is refused as a text, not read as NaN', () => {
    expectFrench(() => core.wrapPi('1,5' as unknown as number), 'wrapPi', 'a', 'doit être un nombre', 'le texte «\u00a01,5\u00a0»');
  });
  it('a non-finite entry of an array is located', () => {
    expectFrench(() => core.quatNorm(new Float64Array([1, NaN, 0, 0])), 'quatNorm', 'q', 'à l’indice 1');
  });
});

describe('arrays of the wrong length', () => {
  it('a quaternion of 3 numbers', () => {
    expectFrench(
      () => core.quatMultiply(new Float64Array(3), new Float64Array(4)),
      'quatMultiply',
      'a',
      'doit contenir 4 nombres [w, x, y, z], il en contient 3',
    );
  });
  it('a matrix of 8 numbers', () => {
    expectFrench(() => core.matrixToEuler(new Float64Array(8)), 'matrixToEuler', 'M', 'doit contenir 9 nombres');
  });
  it('a vector of 4 numbers', () => {
    expectFrench(
      () => core.quatRotateVector(new Float64Array([1, 0, 0, 0]), new Float64Array(4)),
      'quatRotateVector',
      'v',
      '3 nombres [x, y, z]',
    );
  });
});

describe('a zero quaternion where a rotation is needed', () => {
  it.each(['quaternionToMatrix', 'quaternionToEuler', 'quatNormalize', 'quatInverse', 'toThreeQuaternion'])('%s', (name) => {
    const f = (core as unknown as Record<string, (q: Float64Array) => unknown>)[name];
    expectFrench(() => f(new Float64Array(4)), name, 'q', 'quaternion nul', 'aucune rotation');
  });
  it('slerp with a zero end', () => {
    expectFrench(() => core.slerp(new Float64Array([1, 0, 0, 0]), new Float64Array(4), 0.5), 'slerp', 'q1', 'quaternion nul');
  });
  it('a zero rotation axis', () => {
    expectFrench(() => core.quatFromAxisAngle(new Float64Array(3), 1), 'quatFromAxisAngle', 'n', 'vecteur nul');
  });
});

describe('a matrix that is not a rotation', () => {
  it('scaled', () => {
    const m = core.eulerToMatrix(0.3, 0.2, 0.1).map((x) => 2 * x);
    expectFrench(() => core.matrixToQuaternion(m), 'matrixToQuaternion', 'M', 'orthonormées', '3', 'tolérance');
  });
  it('reflected', () => {
    expectFrench(
      () => core.matrixToEuler(new Float64Array([-1, 0, 0, 0, 1, 0, 0, 0, 1])),
      'matrixToEuler',
      'M',
      'déterminant vaut −1',
      'réflexion',
    );
  });
  it('zero', () => {
    expectFrench(() => core.matrixToEuler(new Float64Array(9)), 'matrixToEuler', 'M', 'matrice nulle');
  });
  it('uses a decimal comma in the numbers it reports', () => {
    const m = core.eulerToMatrix(0, 0, 0).map((x) => 1.5 * x);
    expect(errorOf(() => core.matrixToEuler(m)).message).toContain('1,25');
  });
});

describe('French numbers', () => {
  it.each([
    ['1,5', 1.5],
    ['−0,25', -0.25],
    ['√2/2', Math.SQRT1_2],
    ['π/4', Math.PI / 4],
    ['2π/3', (2 * Math.PI) / 3],
    ['(1+√3)/2', (1 + Math.sqrt(3)) / 2],
    ['1 000', 1000],
  ])('parseNumber(%s) = %d', (text, value) => {
    expect(Math.abs(core.parseNumber(text) - value)).toBeLessThan(1e-15);
  });
  it.each([
    ['45°', Math.PI / 4],
    ['π/4', Math.PI / 4],
    ['45', Math.PI / 4],
    ['0,5 rad', 0.5],
  ])('parseAngle(%s, degrees) = %d rad', (text, value) => {
    expect(Math.abs(core.parseAngle(text, true) - value)).toBeLessThan(1e-15);
  });
  it.each([
    ['1,2,3', 'qu’une seule virgule'],
    ['', 'vide'],
    ['2x', '«\u00a0x\u00a0» n’a pas de sens ici'],
    ['(1+2', 'n’est pas refermée'],
    ['1/0', 'division par zéro'],
    ['√−1', 'racine carrée d’un nombre négatif'],
  ])('parseNumber(%j) explains the problem', (text, why) => {
    const m = errorOf(() => core.parseNumber(text)).message;
    expect(m, m).toContain('ne se lit pas comme un nombre');
    expect(m, m).toContain(why);
  });
});

describe('counts and buffers', () => {
  it('a fractional count is refused with its range, thousands grouped', () => {
    const m = errorOf(() => core.driftExperiment(10.5, 4, 0.01, new Float64Array([0, 1, 0]), 0)).message;
    expect(m).toContain('doit être un nombre entier entre 1 et 10\u202f000\u202f000');
  });
  it('an output buffer of the wrong size is refused', () => {
    const a = new core.Float64Buffer(8),
      out = new core.Float64Buffer(4);
    expectFrench(() => core.quatMultiplyInto(a, a, out), 'quatMultiplyInto', 'out', 'doit contenir 8 nombres');
  });
});
