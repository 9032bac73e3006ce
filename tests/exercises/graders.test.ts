// The graders of web/exercises/answers.mjs: every correct form accepted (aliases, q and −q,
// Euler aliases), an answer perturbed beyond the tolerance refused, each typical mistake named
// by its reason, a malformed answer a 'syntaxe' verdict pointing at the character, never a throw.
import { describe, expect, it } from 'vitest';
import {
  echoTeX,
  gradeAngle,
  gradeNumber,
  gradeOrientation,
  gradePolar,
  gradeSpherical,
  gradeVector,
  parseAnswer,
  REASONS,
} from '../../web/exercises/answers.mjs';
import { fr } from '../../web/format.mjs';
import { core } from '../helpers/core';

type Core = Parameters<typeof parseAnswer>[2];
const c = core as unknown as Core;
const deg = (x: number) => core.radians(x);

/** The verdict's reason, with the whole verdict in the failure message. */
function expectReason(v: { reason: string; correct: boolean; message: string }, reason: string, what: string) {
  expect(v.reason, `${what}: expected '${reason}', got ${JSON.stringify(v)}`).toBe(reason);
  expect(v.correct, what).toBe(reason === 'juste');
  expect(v.message.length, `${what}: empty message`).toBeGreaterThan(0);
  expect(Object.keys(REASONS), `${what}: undocumented reason`).toContain(v.reason);
}

/** Numbers as a student types them: 4 decimals, decimal comma, true minus. */
const t = (x: number, digits = 4) => fr(x, digits).replace(/\u202f/g, '');
const tuple = (v: ArrayLike<number>, digits = 4) => `(${Array.from(v, (x) => t(x, digits)).join(' ; ')})`;
const quat = (q: ArrayLike<number>) => `[${t(q[0])} (${t(q[1])} ${t(q[2])} ${t(q[3])})]`;
const matrix = (m: ArrayLike<number>) => [0, 1, 2].map((i) => [0, 1, 2].map((j) => t(m[3 * i + j])).join(' ')).join('\n');

describe('gradeNumber', () => {
  it.each([
    ['√2/2', 'juste'],
    ['0,7071', 'juste'],
    ['0,707', 'juste'],
    ['0,705', 'tolerance'],
    ['0,69', 'faux'],
    ['−0,7071', 'signe'],
    ['0,70,71', 'syntaxe'],
  ])('√2/2 against %j: %s', (text, reason) => {
    expectReason(gradeNumber(Math.SQRT1_2, text, {}, c), reason, text);
  });
  it('uses the tolerance it is given, and states it', () => {
    const v = gradeNumber(2, '2,04', { tol: 0.05 }, c);
    expectReason(v, 'juste', '2,04 ± 0,05');
    expect(v.tolerance).toBe('±0,05');
    expect(v.message).toContain('±0,05');
    expectReason(gradeNumber(2, '2,06', { tol: 0.05 }, c), 'tolerance', '2,06 ± 0,05');
  });
});

describe('gradeAngle', () => {
  it.each([
    ['45°', {}, 'juste'],
    ['45', {}, 'juste'],
    ['π/4', {}, 'juste'],
    ['45 deg', {}, 'juste'],
    ['0,7854 rad', {}, 'juste'],
    ['0,7854', { unit: 'rad' }, 'juste'],
    ['405°', { modulo: true }, 'juste'],
    ['−315°', { modulo: true }, 'juste'],
    ['405°', {}, 'tour'],
    ['0,7854', {}, 'unite'], // radians read as degrees
    ['45', { unit: 'rad' }, 'unite'], // degrees read as radians
    ['0,7854°', {}, 'unite'],
    ['45 rad', {}, 'unite'],
    ['−45°', {}, 'signe'],
    ['45,5°', {}, 'tolerance'],
    ['47°', {}, 'faux'],
    ['45 tours', {}, 'syntaxe'],
  ] as const)('π/4 against %j %j: %s', (text, options, reason) => {
    expectReason(gradeAngle(Math.PI / 4, text, options, c), reason, `${text} ${JSON.stringify(options)}`);
  });
  it('states its tolerance in degrees', () => {
    const v = gradeAngle(Math.PI / 4, '45,3°', { tolRad: deg(0.5) }, c);
    expectReason(v, 'juste', '45,3° ± 0,5°');
    expect(v.tolerance).toBe('±0,5°');
  });
});

describe('gradePolar', () => {
  const expected = [2, deg(30)];
  it.each([
    ['(2 ; 30°)', {}, 'juste'],
    ['(2 ; 30)', {}, 'juste'],
    ['(2 ; π/6)', {}, 'juste'],
    ['(−2 ; 210°)', {}, 'juste'],
    ['(2 ; 390°)', {}, 'juste'],
    ['(2 ; −330°)', {}, 'juste'],
    ['(2 ; 30°)', { canonical: true }, 'juste'],
    ['(−2 ; 210°)', { canonical: true }, 'non-canonique'],
    ['(2 ; 390°)', { canonical: true }, 'non-canonique'],
    ['(2 ; 0,5236)', {}, 'unite'],
    ['(2 ; −30°)', {}, 'signe'],
    ['(2 ; 30,5°)', {}, 'tolerance'],
    ['(3 ; 30°)', {}, 'faux'],
    ['(2 ; 30° ; 1)', {}, 'forme'],
    ['(2, 30)', {}, 'syntaxe'],
  ] as const)('(2 ; 30°) against %j %j: %s', (text, options, reason) => {
    expectReason(gradePolar(expected, text, options, c), reason, `${text} ${JSON.stringify(options)}`);
  });
  it('the origin: any angle, unless canonical (θ = 0 when r = 0)', () => {
    expectReason(gradePolar([0, 0], '(0 ; 73°)', {}, c), 'juste', '(0 ; 73°)');
    expectReason(gradePolar([0, 0], '(0 ; 73°)', { canonical: true }, c), 'non-canonique', '(0 ; 73°) canonical');
    expectReason(gradePolar([0, 0], '(0 ; 0)', { canonical: true }, c), 'juste', '(0 ; 0) canonical');
  });
  it('the canonical form of due west is θ = 180°, not −180°', () => {
    expectReason(gradePolar([1, Math.PI], '(1 ; 180°)', { canonical: true }, c), 'juste', '(1 ; 180°)');
    expectReason(gradePolar([1, Math.PI], '(1 ; −180°)', { canonical: true }, c), 'non-canonique', '(1 ; −180°)');
  });
  it('a right answer rounded past a bound is still canonical (π typed as 3,1416 rad, 180,05° within 0,1°)', () => {
    expectReason(gradePolar([1, Math.PI], '(1 ; 3,1416 rad)', { canonical: true }, c), 'juste', '(1 ; 3,1416 rad)');
    expectReason(gradePolar([1, Math.PI], '(1 ; 180,05°)', { canonical: true }, c), 'juste', '(1 ; 180,05°)');
    expectReason(gradePolar([1, Math.PI], '(1 ; 180,5°)', { canonical: true }, c), 'tolerance', '(1 ; 180,5°)');
  });
  it('a malformed answer points at the character', () => {
    const v = gradePolar(expected, '(2 ; 3x)', {}, c);
    expectReason(v, 'syntaxe', '(2 ; 3x)');
    expect(v.position).toBe(6);
    expect(v.message).toContain('«\u00a0x\u00a0» n’a pas de sens ici (caractère 7)');
  });
});

describe('gradeSpherical', () => {
  const expected = [2, deg(30), deg(20)];
  const point = core.sphericalHpToCartesian(2, deg(30), deg(20));
  const [, theta, phi] = core.cartesianToSpherical(point[0], point[1], point[2]);
  it.each([
    ['(2 ; 30° ; 20°)', {}, 'juste'],
    ['(2 ; 30 ; 20)', {}, 'juste'],
    ['(2 ; 210° ; 160°)', {}, 'juste'], // the alias (h + 180°, 180° − p)
    ['(−2 ; 210° ; −20°)', {}, 'juste'],
    ['(2 ; 210° ; 160°)', { canonical: true }, 'non-canonique'],
    ['(2 ; 30° ; 20°)', { canonical: true }, 'juste'],
    [`(2 ; ${t(core.degrees(theta))}° ; ${t(core.degrees(phi))}°)`, {}, 'convention'],
    ['(2 ; 0,5236 ; 0,3491)', {}, 'unite'],
    ['(2 ; 30,5° ; 20°)', {}, 'tolerance'],
    ['(2 ; 60° ; 20°)', {}, 'faux'],
    ['(2 ; 30°)', {}, 'forme'],
  ] as const)('(2 ; 30° ; 20°) against %j %j: %s', (text, options, reason) => {
    expectReason(gradeSpherical(expected, text, options, c), reason, `${text} ${JSON.stringify(options)}`);
  });
  it('at a pole the heading is free, unless canonical (h = 0)', () => {
    const pole = [1, 0, deg(90)];
    expectReason(gradeSpherical(pole, '(1 ; 73° ; 90°)', {}, c), 'juste', 'pole, any h');
    expectReason(gradeSpherical(pole, '(1 ; 73° ; 90°)', { canonical: true }, c), 'non-canonique', 'pole, h ≠ 0');
    expectReason(gradeSpherical(pole, '(1 ; 0 ; 90)', { canonical: true }, c), 'juste', 'pole, h = 0');
  });
});

describe('gradeVector', () => {
  const v = [0.3536, -0.7071, 0.6124];
  it.each([
    ['(0,3536 ; −0,7071 ; 0,6124)', 'juste'],
    ['[0,354 ; −0,707 ; 0,612]', 'juste'],
    ['0,3536 ; −0,7071 ; 0,6124', 'juste'],
    ['(−0,3536 ; 0,7071 ; −0,6124)', 'signe'],
    ['(0,36 ; −0,7071 ; 0,6124)', 'tolerance'],
    ['(0,6124 ; −0,7071 ; 0,3536)', 'faux'],
    ['(0,3536 ; −0,7071)', 'forme'],
    ['(0,3536, −0,7071, 0,6124)', 'syntaxe'],
  ])('%j: %s', (text, reason) => {
    expectReason(gradeVector(v, text, {}, c), reason, text);
  });
});

describe('gradeOrientation', () => {
  const e = [deg(30), deg(45), deg(60)];
  const q = core.eulerToQuaternion(e[0], e[1], e[2]);
  const wrongOrder = core.quatMultiply(
    core.quatMultiply(core.eulerToQuaternion(0, 0, e[2]), core.eulerToQuaternion(0, e[1], 0)),
    core.eulerToQuaternion(e[0], 0, 0),
  );
  it('a quaternion: q and −q, in the three forms, are right', () => {
    for (const text of [
      quat(q),
      quat(core.quatNegate(q)),
      `[${Array.from(q, (x) => t(x)).join(' ; ')}]`,
      `${t(q[0])} + ${t(q[1])}i + ${t(q[2])}j + ${t(q[3])}k`,
      '[0,8224 (0,4397 0,0223 0,3604)]',
    ]) {
      expectReason(gradeOrientation(q, text, {}, c), 'juste', text);
    }
    expect(gradeOrientation(q, quat(core.quatNegate(q)), {}, c).message).toContain('−q');
  });
  it('a quaternion: the typical mistakes get their reasons', () => {
    expectReason(gradeOrientation(q, quat(core.quatConjugate(q)), {}, c), 'conjugue', 'conjugate');
    expectReason(gradeOrientation(q, quat(wrongOrder), {}, c), 'ordre', 'b·p·h');
    expectReason(gradeOrientation(q, quat(q.map((x) => 2 * x)), {}, c), 'norme', '2q');
    const off = core.quatMultiply(core.quatFromAxisAngle([0, 1, 0], deg(2)), q);
    expectReason(gradeOrientation(q, quat(off), {}, c), 'tolerance', '2° away');
    const far = core.quatMultiply(core.quatFromAxisAngle([0, 1, 0], deg(40)), q);
    expectReason(gradeOrientation(q, quat(far), {}, c), 'faux', '40° away');
    expectReason(gradeOrientation(q, '[0 (0 0 0)]', {}, c), 'faux', 'zero');
    expectReason(gradeOrientation(q, '[0,8224 (0,4397 0,0223)]', {}, c), 'syntaxe', '3 components');
  });
  it('Euler angles: every alias of the orientation is right, unless canonical', () => {
    const aliases = ['(30 ; 45 ; 60)', '(30° ; 45° ; 60°)', '(390 ; 45 ; −300)', '(−150 ; 135 ; −120)', '(π/6 ; π/4 ; π/3)'];
    for (const text of aliases) expectReason(gradeOrientation(q, text, { form: 'euler' }, c), 'juste', text);
    expectReason(gradeOrientation(q, '(−150 ; 135 ; −120)', { form: 'euler', canonical: true }, c), 'non-canonique', 'alias');
    expectReason(gradeOrientation(q, '(390 ; 45 ; −300)', { form: 'euler', canonical: true }, c), 'non-canonique', '+360°');
    expectReason(gradeOrientation(q, '(30 ; 45 ; 60)', { form: 'euler', canonical: true }, c), 'juste', 'canonical');
  });
  it('Euler angles rounded past ±90° of pitch, within the tolerance, are still canonical', () => {
    const g = core.eulerToQuaternion(deg(90), deg(90), 0);
    for (const text of ['(1,5708 rad ; 1,5708 rad ; 0 rad)', '(90 ; 90,2 ; 0)'])
      expectReason(gradeOrientation(g, text, { form: 'euler', canonical: true, tolRad: deg(1) }, c), 'juste', text);
    const n = core.eulerToQuaternion(deg(105), deg(-90), 0);
    expectReason(gradeOrientation(n, '(105 ; −90,3 ; 0)', { form: 'euler', canonical: true, tolRad: deg(1) }, c), 'juste', 'p = −90,3°');
  });
  it('Euler angles: (180°, 45°, 180°) ≡ (0°, 135°, 0°), and gimbal lock', () => {
    const a = core.eulerToQuaternion(Math.PI, deg(45), Math.PI);
    expectReason(gradeOrientation(a, '(0 ; 135 ; 0)', { form: 'euler' }, c), 'juste', '(0 ; 135 ; 0)');
    expectReason(gradeOrientation(a, '(180 ; 45 ; 180)', { form: 'euler' }, c), 'juste', '(180 ; 45 ; 180)');
    expectReason(gradeOrientation(a, '(0 ; 135 ; 0)', { form: 'euler', canonical: true }, c), 'non-canonique', 'p > 90°');
    // heading 45° then pitch 90° is pitch 90° then bank −45° (CONVENTIONS.md §6)
    const g = core.eulerToQuaternion(deg(45), deg(90), 0);
    expectReason(gradeOrientation(g, '(0 ; 90 ; −45)', { form: 'euler' }, c), 'juste', 'gimbal alias');
    expectReason(gradeOrientation(g, '(0 ; 90 ; −45)', { form: 'euler', canonical: true }, c), 'non-canonique', 'gimbal b ≠ 0');
    expectReason(gradeOrientation(g, '(45 ; 90 ; 0)', { form: 'euler', canonical: true }, c), 'juste', 'gimbal canonical');
  });
  it('Euler angles: the typical mistakes get their reasons', () => {
    expectReason(gradeOrientation(q, '(0,5236 ; 0,7854 ; 1,0472)', { form: 'euler' }, c), 'unite', 'radians as degrees');
    expectReason(gradeOrientation(q, '(30 ; −45 ; 60)', { form: 'euler' }, c), 'signe', 'pitch sign');
    expectReason(gradeOrientation(q, '(−30 ; −45 ; −60)', { form: 'euler' }, c), 'faux', 'all signs');
    const inverse = core.quaternionToEuler(core.quatConjugate(q));
    expectReason(gradeOrientation(q, tuple(inverse.map(core.degrees), 3), { form: 'euler' }, c), 'conjugue', 'inverse');
    const reversed = core.quaternionToEuler(wrongOrder);
    expectReason(gradeOrientation(q, tuple(reversed.map(core.degrees), 3), { form: 'euler' }, c), 'ordre', 'b·p·h angles');
    expectReason(gradeOrientation(q, '(31,5 ; 45 ; 60)', { form: 'euler' }, c), 'tolerance', '1,5° off');
    expectReason(gradeOrientation(q, '(30 ; 45)', { form: 'euler' }, c), 'forme', 'two angles');
  });
  it('a matrix: by its entries; the transpose and the wrong order named', () => {
    const m = core.quaternionToMatrix(q);
    expectReason(gradeOrientation(q, matrix(m), { form: 'matrix' }, c), 'juste', 'M');
    const bars = [0, 1, 2].map((i) => [0, 1, 2].map((j) => t(m[3 * i + j])).join(' ; ')).join(' | ');
    expectReason(gradeOrientation(q, `[${bars}]`, { form: 'matrix' }, c), 'juste', 'M with bars');
    expectReason(gradeOrientation(q, matrix(core.matrixTranspose(m)), { form: 'matrix' }, c), 'transposee', 'Mᵀ');
    expectReason(gradeOrientation(q, matrix(core.quaternionToMatrix(wrongOrder)), { form: 'matrix' }, c), 'ordre', 'H·P·B');
    const off = Array.from(m);
    off[4] += 0.004;
    expectReason(gradeOrientation(q, matrix(off), { form: 'matrix' }, c), 'tolerance', 'm22 + 0,004');
    off[4] += 0.1;
    expectReason(gradeOrientation(q, matrix(off), { form: 'matrix' }, c), 'faux', 'm22 + 0,104');
    const v = gradeOrientation(q, '1 0 0\n0 1 0', { form: 'matrix' }, c);
    expectReason(v, 'syntaxe', 'two rows');
    expect(v.message).toContain('trois lignes');
  });
});

describe('no grader throws on what a student types', () => {
  it('every grader returns a verdict for odd texts', () => {
    const q = [1, 0, 0, 0];
    const graders = [
      (s: string) => gradeNumber(1, s, {}, c),
      (s: string) => gradeAngle(1, s, {}, c),
      (s: string) => gradePolar([1, 1], s, {}, c),
      (s: string) => gradeSpherical([1, 1, 1], s, {}, c),
      (s: string) => gradeVector([1, 2, 3], s, {}, c),
      (s: string) => gradeOrientation(q, s, {}, c),
      (s: string) => gradeOrientation(q, s, { form: 'euler' }, c),
      (s: string) => gradeOrientation(q, s, { form: 'matrix' }, c),
    ];
    for (const s of ['', ' ', '(', ')', ';', '[]', '1e999', '9^64^64', 'x'.repeat(300), '\u200b', '(1 ; 2', '0 0 0\n0 0 0\n0 0 0']) {
      for (const g of graders) {
        const v = g(s);
        expect(typeof v.correct, JSON.stringify(s)).toBe('boolean');
        expect(Object.keys(REASONS)).toContain(v.reason);
      }
    }
  });
});

describe('echoTeX', () => {
  it('typesets the answer as read, with decimal commas', () => {
    expect(echoTeX('number', 1.5)).toBe('1{,}5');
    expect(echoTeX('angle', Math.PI / 4, c)).toBe('45^\\circ');
    expect(echoTeX('polar', parseAnswer('polar', '(2,5 ; 30°)', c) as Float64Array, c)).toBe('\\left(2{,}5\\;;\\;30^\\circ\\right)');
    expect(echoTeX('quaternion', [0.8224, 0.4397, 0.0223, -0.3604])).toBe(
      '\\left[0{,}8224\\;\\left(0{,}4397\\;\\;0{,}0223\\;\\;-0{,}3604\\right)\\right]',
    );
    expect(echoTeX('matrix', [1, 0, 0, 0, 1, 0, 0, 0, 1])).toContain('\\begin{bmatrix} 1 & 0 & 0 \\\\');
    expect(echoTeX('vector', [1234.5, 0])).toBe('\\left(1\\,234{,}5\\;;\\;0\\right)');
  });
});
