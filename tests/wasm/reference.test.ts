// The reference values of CONVENTIONS.md §4, through the JS bindings.
import { describe, it } from 'vitest';
import { core } from '../helpers/core';
import { DEG, expectClose, expectQuatClose } from '../helpers/close';

const TABLE: [number[], number[], number[]][] = [
  [
    [90, 0, 0],
    [0.7071068, 0, 0.7071068, 0],
    [0, 0, -1, 0, 1, 0, 1, 0, 0],
  ],
  [
    [0, 90, 0],
    [0.7071068, 0.7071068, 0, 0],
    [1, 0, 0, 0, 0, 1, 0, -1, 0],
  ],
  [
    [0, 0, 90],
    [0.7071068, 0, 0, 0.7071068],
    [0, 1, 0, -1, 0, 0, 0, 0, 1],
  ],
  [
    [30, 45, 60],
    [0.8223632, 0.4396797, 0.02226, 0.3604234],
    [0.7391989, 0.6123724, 0.2803301, -0.5732233, 0.3535534, 0.7391989, 0.3535534, -0.7071068, 0.6123724],
  ],
  [
    [180, 0, 0],
    [0, 0, 1, 0],
    [-1, 0, 0, 0, 1, 0, 0, 0, -1],
  ],
];
const rad = (e: number[]) => e.map((x) => x * DEG) as [number, number, number];
const deg = (e: ArrayLike<number>) => Array.from(e, (x) => x / DEG);

describe('reference table (h, p, b) → q, M and back', () => {
  it.each(TABLE)('(%j): q = [w, x, y, z] and M row-major', (e, q, m) => {
    expectClose('eulerToQuaternion', core.eulerToQuaternion(...rad(e)), q, 5e-8);
    expectClose('eulerToMatrix', core.eulerToMatrix(...rad(e)), m, 5e-8);
    expectClose('quaternionToMatrix', core.quaternionToMatrix(new Float64Array(q)), m, 2e-7);
    expectQuatClose('matrixToQuaternion', core.matrixToQuaternion(new Float64Array(core.eulerToMatrix(...rad(e)))), q, 5e-8);
    expectClose('matrixToEuler', deg(core.matrixToEuler(core.eulerToMatrix(...rad(e)))), e, 1e-10);
    expectClose('quaternionToEuler', deg(core.quaternionToEuler(core.eulerToQuaternion(...rad(e)))), e, 1e-10);
  });
});

describe('canonical forms', () => {
  it.each([
    [
      [30, 90, 20],
      [10, 90, 0],
    ],
    [
      [30, -90, 20],
      [50, -90, 0],
    ],
    [
      [30, 100, 20],
      [-150, 80, -160],
    ],
    [
      [0, 450, 0],
      [0, 90, 0],
    ],
    [
      [200, 0, -190],
      [-160, 0, 170],
    ],
  ])('canonicalEuler(%j) = %j', (input, expected) => {
    expectClose(`canonicalEuler(${input})`, deg(core.canonicalEuler(...rad(input))), expected, 1e-10);
  });

  it('canonicalPolar(−5, −720°) = (5, 180°)', () => {
    const [r, t] = core.canonicalPolar(-5, -720 * DEG);
    expectClose('r', r, 5, 0);
    expectClose('θ', t / DEG, 180, 1e-10);
  });

  it('wrapPi(π) = wrapPi(−π) = π; atan2(0, 0) = 0; atan2(−0, −1) = +π', () => {
    expectClose('wrapPi(π)', core.wrapPi(Math.PI), Math.PI, 0);
    expectClose('wrapPi(−π)', core.wrapPi(-Math.PI), Math.PI, 0);
    expectClose('atan2(0, 0)', core.atan2(0, 0), 0, 0);
    expectClose('atan2(−0, −1)', core.atan2(-0, -1), Math.PI, 0);
  });
});

describe('interpolation and logarithm', () => {
  const ry = (d: number) => new Float64Array([Math.cos((d * DEG) / 2), 0, Math.sin((d * DEG) / 2), 0]);
  it('slerp(I, R_y 90°, ½) = [.9238795, 0, .3826834, 0]', () => {
    expectClose('slerp', core.slerp(new Float64Array([1, 0, 0, 0]), ry(90), 0.5), [0.9238795, 0, 0.3826834, 0], 5e-8);
  });
  it('slerp(R_y 170°, R_y −170°, ½) = R_y 180° (the short way)', () => {
    expectQuatClose('slerp', core.slerp(ry(170), ry(-170), 0.5), ry(180), 1e-15);
  });
  it('slerp(q, −q, t) = ±q, never NaN', () => {
    const q = ry(40);
    expectQuatClose('slerp(q, −q, 0.3)', core.slerp(q, core.quatNegate(q), 0.3), q, 1e-15);
  });
  it('log(R_y 90°) = [0, 0, π/4, 0] and exp(log q) = q', () => {
    const l = core.quatLog(ry(90));
    expectClose('log', l, [0, 0, Math.PI / 4, 0], 1e-15);
    expectClose('exp(log q)', core.quatExp(l), ry(90), 1e-15);
    expectClose('exp(0)', core.quatExp(new Float64Array([0, 0, 0])), [1, 0, 0, 0], 0);
  });
  it('the inverse is q*/‖q‖² (not /‖q‖)', () => {
    const q = new Float64Array([1, 2, 3, 4]);
    expectClose('q·q⁻¹', core.quatMultiply(q, core.quatInverse(q)), [1, 0, 0, 0], 1e-15);
  });
  it('quatRotateVector(q, v) = v · M', () => {
    const q = core.eulerToQuaternion(0.3, -1.1, 2.0);
    const m = core.eulerToMatrix(0.3, -1.1, 2.0);
    const v = new Float64Array([0.5, -2, 1.5]);
    expectClose('q v q⁻¹ vs v·M', core.quatRotateVector(q, v), core.matrixApply(m, v), 1e-14);
  });
});
