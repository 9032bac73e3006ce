// Lesson 19's two conversions, in Node against the core: the four components of q = h·p·b as
// the euler-vers-quaternion table spells them (each term read from the core as a product of
// parts, their sum the core's component), the product h·p·b against eulerToQuaternion, the
// general and gimbal-lock branches of quaternion-vers-euler, the refusal of the zero quaternion,
// the normalisation of a non-unit one, and the round trip that may land on −q.
import { describe, expect, it } from 'vitest';
import { core } from '../helpers/core';
import eulerVersQuaternion, { solve as solveEQ } from '../../web/widgets/euler-vers-quaternion.model.mjs';
import { componentText, elementary, notOrientation, Q_TERMS, termValue } from '../../web/widgets/euler-quaternion-terms.mjs';
import quaternionVersEuler, { BRANCHES, quaternionOf, START, solve as solveQE } from '../../web/widgets/quaternion-vers-euler.model.mjs';

const ANGLES = [-180, -135, -90, -60, -30, 0, 20, 45, 90, 120, 180];

describe('euler-vers-quaternion: the four components', () => {
  it('spells w, x, y, z as the lesson writes them', () => {
    expect(Q_TERMS.map(componentText)).toEqual([
      'ch cp cb + sh sp sb',
      'ch sp cb + sh cp sb',
      'sh cp cb − ch sp sb',
      'ch cp sb − sh sp cb',
    ]);
  });

  it('sums each component’s two terms (read from the core) to the core’s component, for many angles', () => {
    for (const h of ANGLES)
      for (const p of [-90, -45, 0, 30, 90])
        for (const b of ANGLES) {
          const q = core.eulerToQuaternion(core.radians(h), core.radians(p), core.radians(b));
          const parts = elementary(core, { h, p, b });
          Q_TERMS.forEach((terms, c) => {
            const sum = terms.reduce((acc, t) => acc + termValue(core, parts, t, c), 0);
            expect(sum, `component ${c} of (${h}, ${p}, ${b})`).toBeCloseTo(q[c], 14);
          });
        }
  });

  it('finds h·p·b (quatMultiply, in this order) equal to eulerToQuaternion, and b·p·h different', () => {
    const s = solveEQ({ h: 30, p: 45, b: 60, composante: 'w' }, core);
    expect(s.productGap).toBeLessThan(1e-15);
    const reversed = core.quatMultiply(core.quatMultiply(s.parts.b, s.parts.p), s.parts.h);
    expect(Math.max(...Array.from(reversed, (v, i) => Math.abs(v - s.q[i])))).toBeGreaterThan(0.1);
  });

  it('comes back to q through the canonical angles, or to −q at the pole (20° ; 90° ; 50°)', () => {
    expect(solveEQ({ h: 30, p: 45, b: 60, composante: 'w' }, core).trip.opposite).toBe(false);
    const pole = solveEQ({ h: 20, p: 90, b: 50, composante: 'w' }, core);
    expect(pole.trip.gap).toBeLessThan(1e-12);
    expect(core.degrees(pole.back[2])).toBe(0);
    const text = eulerVersQuaternion.readouts({ h: 20, p: 90, b: 50, composante: 'y' }, core).map((r) => ('text' in r ? r.text : ''));
    expect(text.join(' ')).not.toMatch(/NaN|undefined/);
  });
});

describe('quaternion-vers-euler: the branches', () => {
  it('starts on [0,8 ; 0,4 ; 0,2 ; 0,4] in the general branch, p = asin(−m₃₂) as the core', () => {
    const s = solveQE({ q: START, sortie: 'h' }, core);
    expect(s.branch).toBe('general');
    expect(Math.asin(-s.M[7])).toBeCloseTo(s.e[1], 12);
    expect(core.atan2(s.M[6], s.M[8])).toBeCloseTo(s.e[0], 12);
    expect(core.atan2(s.M[1], s.M[4])).toBeCloseTo(s.e[2], 12);
  });

  it('takes the gimbal-lock branch at both poles: b = 0, h from the core’s half-angle formula', () => {
    const north = solveQE({ q: quaternionOf(core, 20, 90, 50), sortie: 'h' }, core);
    expect(north.branch).toBe('north');
    expect(north.e[2]).toBe(0);
    const [w, x, y, z] = north.u;
    expect(2 * core.atan2(y - z, w + x)).toBeCloseTo(north.e[0], 12);
    const south = solveQE({ q: quaternionOf(core, 30, -90, 20), sortie: 'h' }, core);
    expect(south.branch).toBe('south');
    const [w2, x2, y2, z2] = south.u;
    expect(core.wrapPi(2 * core.atan2(y2 + z2, w2 - x2))).toBeCloseTo(south.e[0], 12);
    expect(BRANCHES.south.b.formula).toContain('0');
    // 89,9° is not a pole
    expect(solveQE({ q: quaternionOf(core, 40, 89.9, 10), sortie: 'p' }, core).branch).toBe('general');
  });

  it('refuses the zero quaternion in French; a link carrying one falls back to the start', () => {
    expect(notOrientation(core, [0, 0, 0, 0])).toContain('nul');
    expect(notOrientation(core, START)).toBe('');
    expect(() => quaternionVersEuler.fields.q.check?.([0, 0, 0, 0], core)).toThrow(/refusé/);
    const s = solveQE({ q: [0, 0, 0, 0], sortie: 'h' }, core);
    expect(s.refused).toBe(true);
    const keys = quaternionVersEuler.readouts({ q: [0, 0, 0, 0], sortie: 'h' }, core).map((r) => r.key);
    expect(keys[0]).toBe('refus');
  });

  it('normalises a non-unit q and says so; −q gives the same angles and the round trip says −q', () => {
    const two = quaternionVersEuler.readouts({ q: [1.6, 0.8, 0.4, 0.8], sortie: 'h' }, core);
    expect(two.find((r) => r.key === 'norme')).toMatchObject({ text: expect.stringContaining('n’est pas unitaire') });
    const plus = solveQE({ q: START, sortie: 'h' }, core);
    const minus = solveQE({ q: START.map((v) => -v), sortie: 'h' }, core);
    plus.e.forEach((v, i) => expect(minus.e[i], `angle ${i} of −q`).toBeCloseTo(v, 12));
    expect(plus.trip.opposite !== minus.trip.opposite).toBe(true);
    expect(minus.trip.gap).toBeLessThan(1e-15);
  });
});
