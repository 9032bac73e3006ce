// The rotation lab's pure pieces (web/widgets/rotation-lab.mjs): a convention's three angles
// turned back into the course's quaternion invert euler-systems.mjs's systemAngles in every
// system and order; the three.js and glam lines agree with three.js's own quaternion → matrix;
// Unity's Quaternion.Euler(x, y, z) line is the course's (p, h, b).
import { Matrix4, Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import { ORDERS, SYSTEMS } from '../../web/widgets/euler-systems.mjs';
import { glamCode, quatFromSystem, quatGap, systemDegrees, unityCode } from '../../web/widgets/rotation-lab.mjs';
import { core } from '../helpers/core';
import { MODELS } from '../../web/widgets/models.mjs';

/** Seeded unit quaternions, a pole and a half turn among them. */
function samples(n: number): Float64Array[] {
  let a = 7;
  const g = () => (a = (a * 16807) % 2147483647) / 2147483647 - 0.5;
  const out = [core.eulerToQuaternion(0.4, Math.PI / 2, 0), core.quatFromAxisAngle(new Float64Array([0, 1, 0]), Math.PI)];
  while (out.length < n) out.push(core.quatNormalize(new Float64Array([g(), g(), g(), g()])));
  return out;
}

describe('rotation-lab', () => {
  it('quatFromSystem inverts systemAngles in every system and order (gap < 1e-12, up to the sign of q)', () => {
    let worst = 0;
    for (const q of samples(60))
      for (const s of SYSTEMS)
        for (const order of ORDERS) {
          const M = core.quaternionToMatrix(q);
          const { degrees } = systemDegrees(core, M, s.id, order);
          const back = quatFromSystem(core, s.id, order, degrees);
          worst = Math.max(worst, quatGap(q, back));
        }
    expect(worst, 'largest gap between q and the quaternion of its angles').toBeLessThan(1e-12);
  });

  it('the glam line’s quaternion and column-major matrix are one rotation for three.js itself', () => {
    for (const q of samples(20)) {
      const line = glamCode(core, q);
      const nums = (s: string) => s.split(',').map(Number);
      const quat = nums(line.match(/from_xyzw\(([^)]*)\)/)![1]);
      const cols = nums(line.match(/&\[([^\]]*)\]/)![1]);
      const m = new Matrix4().makeRotationFromQuaternion(new Quaternion(quat[0], quat[1], quat[2], quat[3]));
      const e = m.elements;
      const three3 = [0, 1, 2, 4, 5, 6, 8, 9, 10].map((i) => e[i]);
      three3.forEach((v, i) => expect(Math.abs(v - cols[i]), `cell ${i}: ${v} against ${cols[i]}`).toBeLessThan(5e-6));
    }
  });

  it('Unity: Quaternion.Euler(x, y, z) of the line (z, then x, then y about the fixed axes) is q', () => {
    for (const q of samples(20)) {
      const [x, y, z] = unityCode(core, q)
        .match(/Euler\(([^)]*)\)/)![1]
        .split(',')
        .map((t) => Number.parseFloat(t));
      // Unity's system: letters ZXY, extrinsic, the angles in the letters' order
      const back = quatFromSystem(core, 'unity', 'YXZ', [z, x, y]);
      expect(quatGap(q, back), 'Unity’s Euler line against q').toBeLessThan(5e-6);
    }
  });
});

describe('the converter flags a hand-written link whose representations disagree with q', () => {
  const model = MODELS.convertisseur;
  const start = Object.fromEntries(Object.entries(model.fields).map(([k, f]) => [k, (f as { default: unknown }).default]));
  it('says nothing for its own state, and names the matrix of a link that sets only M', () => {
    const key = (state: Record<string, unknown>) =>
      model.readouts(state as never, core as never).find((r: { key: string }) => r.key === 'desaccord');
    expect(key(start)).toBeUndefined();
    const r = key({ ...start, M: [0, 0, 1, 0, 1, 0, -1, 0, 0] });
    expect(r?.text).toMatch(/^la matrice M du lien ne décrit pas l’orientation de q/);
  });
});
