// The convention switcher's numbers, fed to the libraries' own rules: three.js's Euler and
// Quaternion (three runs in Node), Unity's documented Z-X-Y about the fixed axes, Blender's
// documented 'XYZ' (X then Y then Z about the fixed axes, z up); each must give back the
// orientation the course's core draws, over random orientations and each order's poles.
import { Euler, Quaternion } from 'three';
import { describe, expect, it } from 'vitest';
import { core as coreModule } from '../../web/core/node.mjs';
import { codeLine, ORDERS, SYSTEMS, systemAngles, systemOf } from '../../web/widgets/euler-systems.mjs';
import type { Core } from '../../web/widgets/types';

const core = coreModule as unknown as Core;
const DEG = Math.PI / 180;

/** mulberry32: the same cases on every run. */
function random(seed: number) {
  let a = seed;
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** (h, p, b) in degrees: random, and near and at the course's poles. */
function orientations(n: number): [number, number, number][] {
  const r = random(12);
  const out: [number, number, number][] = [];
  for (let i = 0; i < n; i++) {
    const near = [90, -90, 90 - 1e-7, -90 + 1e-9, 89.99][i % 5];
    const p = i % 3 === 0 ? near : r() * 180 - 90;
    out.push([r() * 360 - 180, p, r() * 360 - 180]);
  }
  // the three.js orders' own poles: a middle angle of ±90° about x, y or z
  out.push([90, 0, 0], [-90, 0, 0], [0, 0, 90], [0, 0, -90], [90, 0, 90 - 1e-8], [30, 0, 90]);
  return out;
}

/** max |a − b| and max |a + b|, the smaller: quaternions are equal up to sign. */
function upToSign(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let plus = 0;
  let minus = 0;
  for (let i = 0; i < 4; i++) {
    plus = Math.max(plus, Math.abs(a[i] - b[i]));
    minus = Math.max(minus, Math.abs(a[i] + b[i]));
  }
  return Math.min(plus, minus);
}

const CASES = orientations(400);
const course = (h: number, p: number, b: number) => {
  const [hr, pr, br] = [h, p, b].map((x) => x * DEG);
  return { q: core.eulerToQuaternion(hr, pr, br), M: core.eulerToMatrix(hr, pr, br) };
};
const quatAbout = (axis: number[], degrees: number) => core.quatFromAxisAngle(new Float64Array(axis), degrees * DEG);

describe('three.js: the switcher’s numbers in three.js’s own Euler give back the orientation drawn', () => {
  it.each(ORDERS)("order '%s', %# over random orientations and the poles", (order) => {
    let worst = 0;
    for (const [h, p, b] of CASES) {
      const { q, M } = course(h, p, b);
      const [x, y, z] = systemAngles(core, M, systemOf('threejs'), order).values;
      const t = new Quaternion().setFromEuler(new Euler(x, y, z, order as 'XYZ'));
      const drawn = core.toThreeQuaternion(q);
      const gap = upToSign([t.x, t.y, t.z, t.w], drawn);
      if (gap > worst) worst = gap;
      expect(
        gap,
        `(${h}; ${p}; ${b}) → Euler(${x}, ${y}, ${z}, '${order}') = ${[t.x, t.y, t.z, t.w]}, expected ±${Array.from(drawn)}`,
      ).toBeLessThan(1e-9);
    }
    expect(worst).toBeLessThan(1e-9);
  });
});

describe('glam: the same frame as three.js, the numbers in the order of the letters', () => {
  it.each(ORDERS)("EulerRot::%s lists three.js's numbers in its letters' order", (order) => {
    for (const [h, p, b] of CASES.slice(0, 50)) {
      const { M } = course(h, p, b);
      const three = systemAngles(core, M, systemOf('threejs'), order).values;
      const glam = systemAngles(core, M, systemOf('glam'), order).values;
      const byLetter = [...order].map((l) => three['XYZ'.indexOf(l)]);
      expect(glam.map((v, i) => Math.abs(v - byLetter[i]) < 1e-12 || Math.abs(Math.abs(v - byLetter[i]) - 2 * Math.PI) < 1e-12)).toEqual([
        true,
        true,
        true,
      ]);
    }
  });
});

describe('Unity: Quaternion.Euler(x, y, z) turns z about z, then x about x, then y about y, fixed axes', () => {
  // docs.unity3d.com/ScriptReference/Quaternion.Euler.html; Unity's frame is the course's
  it('gives back the course’s orientation', () => {
    for (const [h, p, b] of CASES) {
      const { q, M } = course(h, p, b);
      const [x, y, z] = systemAngles(core, M, systemOf('unity'), 'XYZ').values;
      // fixed axes: the last turn is on the left
      const u = core.quatMultiply(quatAbout([0, 1, 0], y), core.quatMultiply(quatAbout([1, 0, 0], x), quatAbout([0, 0, 1], z)));
      expect(upToSign(u, q), `(${h}; ${p}; ${b}) → Quaternion.Euler(${x}, ${y}, ${z})`).toBeLessThan(1e-9);
    }
  });
});

describe("Blender: rotation_mode 'XYZ' turns X, then Y, then Z about the fixed axes, z up, y forward", () => {
  // docs.blender.org/api/current/mathutils.html#mathutils.Euler: the matrix of 'XYZ' is Rz·Ry·Rx
  it.each(ORDERS)("mode '%s' gives back the course's orientation", (order) => {
    for (const [h, p, b] of CASES) {
      const { q, M } = course(h, p, b);
      const [x, y, z] = systemAngles(core, M, systemOf('blender'), order).values;
      // about the fixed axes in Blender's order = three.js's intrinsic order reversed (a math object here)
      const reversed = [...order].reverse().join('') as 'XYZ';
      const t = new Quaternion().setFromEuler(new Euler(x, y, z, reversed));
      // Blender's (x, y, z) is the course's (x, z, y), a reflection: the axis of a turn is
      // mapped and its sense reversed, so the quaternion's vector part becomes −(x, z, y)
      const back = [t.w, -t.x, -t.z, -t.y];
      expect(upToSign(back, q), `(${h}; ${p}; ${b}) → Blender ${order} (${x}, ${y}, ${z})`).toBeLessThan(1e-9);
    }
  });
});

describe('the lines of code', () => {
  const { M } = course(30, 45, 60);
  it.each(SYSTEMS.map((s) => [s.id]))('%s: one line, numbers with a point, the numbers of the table', (id) => {
    const line = codeLine({ systeme: id, ordre: 'XYZ' }, core, M);
    const numbers = [...line.matchAll(/-?\d+\.\d+/g)].map((m) => Number(m[0]));
    const a = systemAngles(core, M, systemOf(id), 'XYZ');
    // the course's own line calls the core, which takes radians
    const values = id === 'cours' ? a.radians : a.values;
    expect(numbers.length, line).toBe(3);
    numbers.forEach((n, i) => expect(Math.abs(n - values[i]), `${line}: number ${i}`).toBeLessThan(1e-4));
  });
  it('three.js: new THREE.Euler(x, y, z, order) with the chosen order', () => {
    expect(codeLine({ systeme: 'threejs', ordre: 'YXZ' }, core, M)).toBe("new THREE.Euler(-0.785398, -0.523599, 1.047198, 'YXZ');");
  });
  it('an unknown system from a link reads as the course’s, never a crash', () => {
    expect(codeLine({ systeme: 'inconnu', ordre: 'ABC' }, core, M)).toMatch(/^eulerToQuaternion\(0\.523599, 0\.785398, 1\.047198\)/);
  });
});
