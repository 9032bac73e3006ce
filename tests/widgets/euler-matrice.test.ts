// The formulas the conversion widgets of lesson 17 show, checked against the core: the nine cells
// of M = B·P·H as the euler-vers-matrice table spells them, the general and gimbal-lock branches
// of matrice-vers-euler, and the refusal of a typed matrix that is not a rotation.
import { describe, expect, it } from 'vitest';
import { core } from '../helpers/core';
import { notRotation, rotationField } from '../../web/widgets/conversion.mjs';
import { CELL_TERMS, anglesUsed, formulaText } from '../../web/widgets/euler-cells.mjs';
import matriceVersEuler, { BRANCHES, START, solve } from '../../web/widgets/matrice-vers-euler.model.mjs';

const rad = (d: number) => core.radians(d);
/** A grid of orientations in degrees, poles included. */
const GRID: [number, number, number][] = [];
for (let h = -170; h <= 180; h += 50) for (let p = -90; p <= 90; p += 30) for (let b = -165; b <= 180; b += 55) GRID.push([h, p, b]);

/** A cell's formula evaluated with the core's cosines and sines (points of the unit circle). */
function evaluate(k: number, angles: Record<string, number>): number {
  return CELL_TERMS[k].reduce((sum, t) => {
    const product = t.factors.reduce((acc, [f, a]) => {
      const [c, s] = core.polarToCartesian(1, rad(angles[a]));
      return acc * (f === 'cos' ? c : s);
    }, 1);
    return sum + t.sign * product;
  }, 0);
}

describe('euler-vers-matrice: the nine formulas', () => {
  it(`each cell’s formula equals the core’s eulerToMatrix cell, on ${GRID.length} orientations`, () => {
    const worst = { gap: 0, at: '' };
    for (const [h, p, b] of GRID) {
      const M = core.eulerToMatrix(rad(h), rad(p), rad(b));
      for (let k = 0; k < 9; k++) {
        const gap = Math.abs(evaluate(k, { h, p, b }) - M[k]);
        if (gap > worst.gap) Object.assign(worst, { gap, at: `(${h}, ${p}, ${b}) cell ${k}` });
      }
    }
    expect(worst.gap, `largest gap at ${worst.at}`).toBeLessThan(1e-14);
  });

  it('names the angles each cell uses: m₃₂ only p, the third row no b, the second column no h', () => {
    expect(formulaText(CELL_TERMS[7])).toBe('−sin p');
    expect(anglesUsed(CELL_TERMS[7])).toEqual(['p']);
    for (const k of [6, 7, 8]) expect(anglesUsed(CELL_TERMS[k]), `cell ${k}`).not.toContain('b');
    for (const k of [1, 4, 7]) expect(anglesUsed(CELL_TERMS[k]), `cell ${k}`).not.toContain('h');
    expect(anglesUsed(CELL_TERMS[0])).toEqual(['h', 'p', 'b']);
  });
});

describe('matrice-vers-euler: the branches', () => {
  it('the general formulas give the core’s canonical angles away from the poles', () => {
    for (const [h, p, b] of GRID.filter(([, p]) => Math.abs(p) < 90)) {
      const M = core.eulerToMatrix(rad(h), rad(p), rad(b));
      const e = core.matrixToEuler(M);
      const [r] = core.cartesianToPolar(M[8], M[6]);
      expect(core.atan2(-M[7], r), `p of (${h}, ${p}, ${b})`).toBeCloseTo(e[1], 12);
      expect(core.wrapPi(core.atan2(M[6], M[8]) - e[0]), `h of (${h}, ${p}, ${b})`).toBeCloseTo(0, 12);
      expect(core.wrapPi(core.atan2(M[1], M[4]) - e[2]), `b of (${h}, ${p}, ${b})`).toBeCloseTo(0, 12);
    }
    expect(BRANCHES.general.h.cells).toEqual([6, 8]);
  });

  it('at the poles, b = 0 and h = atan2(−m₁₃, m₁₁), as the core returns; the model says which branch', () => {
    for (const [h, p, b] of GRID.filter(([, p]) => Math.abs(p) === 90)) {
      const M = core.eulerToMatrix(rad(h), rad(p), rad(b));
      const e = core.matrixToEuler(M);
      expect(e[2], `b of (${h}, ${p}, ${b})`).toBe(0);
      expect(core.wrapPi(core.atan2(-M[2], M[0]) - e[0]), `h of (${h}, ${p}, ${b})`).toBeCloseTo(0, 12);
      const typed = Array.from(M, (v) => Math.round(v * 1e6) / 1e6);
      expect(solve({ M: typed, sortie: 'h' }, core as never).pole, `pole of (${h}, ${p}, ${b}) typed to 6 decimals`).toBe(true);
    }
    expect(solve({ M: START, sortie: 'h' }, core as never).pole).toBe(false);
  });
});

describe('a typed matrix that is not a rotation', () => {
  const field = rotationField('M', START);
  it('is refused in French: a shear, a reflection, a zero matrix', () => {
    const shear = [1, 0, 0, 0.5, 1, 0, 0, 0, 1];
    const mirror = [-1, 0, 0, 0, 1, 0, 0, 0, 1];
    expect(() => field.check(shear, core)).toThrow(/n’est pas une rotation\u00a0: ses lignes ne sont pas unitaires/);
    expect(() => field.check(mirror, core)).toThrow(/déterminant vaut −1,0000/);
    expect(() => field.check([0, 0, 0, 0, 0, 0, 0, 0, 0], core)).toThrow(/n’est pas une rotation/);
  });

  it('is accepted with 4 typed decimals, and re-orthonormalized by the core before the conversion', () => {
    const typed = [0.7071, 0, -0.7071, 0, 1, 0, 0.7071, 0, 0.7071];
    expect(notRotation(core, typed)).toBe('');
    const s = solve({ M: typed, sortie: 'h' }, core as never);
    expect(core.matrixOrthonormalityError(s.M)).toBeLessThan(1e-15);
    expect(core.degrees(s.e[0])).toBeCloseTo(45, 3);
  });

  it('from a link, the model throws the French reason (the host shows it) instead of drawing another state', () => {
    expect(() => matriceVersEuler.readouts({ M: [1, 0, 0, 0.5, 1, 0, 0, 0, 1], sortie: 'h' }, core as never)).toThrow(
      /n’est pas une rotation/,
    );
  });
});
