// The extras the widgets use: steps, candidates, drift, zero-copy buffers.
import { describe, expect, it } from 'vitest';
import { core, exports } from '../helpers/core';
import { DEG, expectClose, expectQuatClose } from '../helpers/close';

describe('canonicalization step by step', () => {
  it('Euler (30°, −90°, 20°): the gimbal step adds bank to heading when pitch is −90°', () => {
    const s = core.canonicalEulerSteps(30 * DEG, -90 * DEG, 20 * DEG);
    expect(s.length % 6).toBe(0);
    const steps = Array.from({ length: s.length / 6 }, (_, i) => Array.from(s.slice(6 * i, 6 * i + 6)));
    const gimbal = steps.find((st) => st[0] === 7)!;
    expect(gimbal[1], 'gimbal step applied').toBe(1);
    expectClose(
      'state after',
      gimbal.slice(3).map((x) => x / DEG),
      [50, -90, 0],
      1e-12,
    );
  });
  it('polar (−5, −720°): negative radius then two turns', () => {
    const s = core.canonicalPolarSteps(-5, -720 * DEG);
    const steps = Array.from({ length: s.length / 5 }, (_, i) => Array.from(s.slice(5 * i, 5 * i + 5)));
    expect(steps.map((st) => [st[0], st[1]])).toEqual([
      [1, 0],
      [2, 1],
      [3, 1],
    ]);
    expect(steps[2][2], 'turns added').toBe(2);
    expectClose('final', [steps[2][3], steps[2][4] / DEG], [5, 180], 1e-12);
  });
  it('spherical (h, p) = (30°, 90°): the pole step sets h = 0', () => {
    const s = core.canonicalSphericalHpSteps(2, 30 * DEG, 90 * DEG);
    const last = Array.from(s.slice(s.length - 6));
    expect(last[0]).toBe(6);
    expect(last[1]).toBe(1);
    expectClose('final', [last[3], last[4], last[5] / DEG], [2, 0, 90], 1e-12);
  });
});

describe('matrix → quaternion candidates', () => {
  it('heading 180°: w² = 0, y chosen, the w branch impossible', () => {
    const c = core.matrixToQuaternionCandidates(core.eulerToMatrix(Math.PI, 0, 0));
    expectClose('w², x², y², z²', c.slice(0, 4), [0, 0, 1, 0], 1e-15);
    expect(c[4]).toBe(2);
    expect(c[5], 'w branch valid').toBe(0);
    expect(c[15], 'y branch valid').toBe(1);
    expectQuatClose('y branch', c.slice(16, 20), [0, 0, 1, 0], 1e-15);
  });
});

describe('drift experiment', () => {
  it('f32 drifts far more than f64, and renormalizing stops it', () => {
    const curve = core.driftExperiment(100_000, 10, 0.01, new Float64Array([1, 2, 3]), 0);
    expect(curve.length).toBe(90);
    const last = curve.slice(81, 90);
    expect(last[0]).toBe(100_000);
    expect(Math.abs(last[3]), `‖q‖ − 1 f32 = ${last[3]}`).toBeGreaterThan(1e-5);
    expect(Math.abs(last[4]), `‖q‖ − 1 f64 = ${last[4]}`).toBeLessThan(1e-12);
    const fixed = core.driftExperiment(100_000, 10, 0.01, new Float64Array([1, 2, 3]), 100);
    expect(Math.abs(fixed[81 + 3])).toBeLessThan(1e-6);
  });
});

describe('zero-copy buffers', () => {
  const view = (b: { ptr: number; length: number }) => new Float64Array(exports.memory.buffer, b.ptr, b.length);

  it('quatMultiplyInto, eulerToQuaternionInto, slerpSamplesInto, rotateVectorInto agree with the scalar forms', () => {
    const n = 64;
    const e = new core.Float64Buffer(3 * n);
    view(e).set(Array.from({ length: 3 * n }, (_, i) => Math.sin(i) * 3));
    const q = new core.Float64Buffer(4 * n);
    core.eulerToQuaternionInto(e, q);
    const qq = new core.Float64Buffer(4 * n);
    core.quatMultiplyInto(q, q, qq);
    const pts = new core.Float64Buffer(3 * n);
    core.rotateVectorInto(q, new Float64Array([0, 0, 1]), pts);
    const ev = view(e),
      qv = view(q),
      qqv = view(qq),
      pv = view(pts);
    for (let i = 0; i < n; i++) {
      const one = core.eulerToQuaternion(ev[3 * i], ev[3 * i + 1], ev[3 * i + 2]);
      expectClose(`q[${i}]`, qv.slice(4 * i, 4 * i + 4), one, 1e-15);
      expectClose(`q·q[${i}]`, qqv.slice(4 * i, 4 * i + 4), core.quatMultiply(one, one), 1e-15);
      expectClose(`v[${i}]`, pv.slice(3 * i, 3 * i + 3), core.quatRotateVector(one, new Float64Array([0, 0, 1])), 1e-15);
    }
    const s = new core.Float64Buffer(4 * 5);
    const q0 = new Float64Array([1, 0, 0, 0]),
      q1 = core.eulerToQuaternion(1, 0, 0);
    core.slerpSamplesInto(q0, q1, false, false, s);
    for (let i = 0; i < 5; i++) expectClose(`sample ${i}`, view(s).slice(4 * i, 4 * i + 4), core.slerp(q0, q1, i / 4), 1e-15);
    core.slerpSamplesInto(q0, q1, false, true, s);
    for (let i = 0; i < 5; i++) expectClose(`nlerp sample ${i}`, view(s).slice(4 * i, 4 * i + 4), core.nlerp(q0, q1, i / 4), 1e-15);
    for (const b of [e, q, qq, pts, s]) b.free();
  });
});
