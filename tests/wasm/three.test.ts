// three.js draws what the course means: with toThreeQuaternion (or its matrix twin), heading
// +90° turns three.js's forward (0, 0, −1) to +x, and pitch +90° turns it to −y.
import * as THREE from 'three';
import { describe, it } from 'vitest';
import { core } from '../helpers/core';
import { DEG, expectClose } from '../helpers/close';

const forward = () => new THREE.Vector3(0, 0, -1); // the course's +z, drawn at three.js's −z

function drawnForward(h: number, p: number, b: number) {
  const [x, y, z, w] = core.toThreeQuaternion(core.eulerToQuaternion(h * DEG, p * DEG, b * DEG));
  return forward()
    .applyQuaternion(new THREE.Quaternion(x, y, z, w))
    .toArray();
}

function drawnForwardByMatrix(h: number, p: number, b: number) {
  const m = new THREE.Matrix4().fromArray(core.toThreeMatrix(core.eulerToMatrix(h * DEG, p * DEG, b * DEG)));
  return forward().applyMatrix4(m).toArray();
}

describe('the course drawn by three.js', () => {
  it('heading +90° turns the nose right (+x)', () => {
    expectClose('quaternion', drawnForward(90, 0, 0), [1, 0, 0], 1e-15);
    expectClose('matrix', drawnForwardByMatrix(90, 0, 0), [1, 0, 0], 1e-15);
  });
  it('pitch +90° points the nose down (−y)', () => {
    expectClose('quaternion', drawnForward(0, 90, 0), [0, -1, 0], 1e-15);
    expectClose('matrix', drawnForwardByMatrix(0, 90, 0), [0, -1, 0], 1e-15);
  });
  it('bank +90° turns the right wing (+x) up (+y) and keeps the nose', () => {
    const [x, y, z, w] = core.toThreeQuaternion(core.eulerToQuaternion(0, 0, 90 * DEG));
    const right = new THREE.Vector3(1, 0, 0).applyQuaternion(new THREE.Quaternion(x, y, z, w));
    expectClose('right wing', right.toArray(), [0, 1, 0], 1e-15);
    expectClose('nose', drawnForward(0, 0, 90), [0, 0, -1], 1e-15);
  });
  it('every course point v·M is drawn where three.js puts the rotated point', () => {
    for (const [h, p, b] of [
      [30, 45, 60],
      [-120, 10, 170],
      [5, -89, 33],
    ]) {
      const q = core.eulerToQuaternion(h * DEG, p * DEG, b * DEG);
      const v = new Float64Array([0.3, -0.7, 1.2]);
      const [cx, cy, cz] = core.quatRotateVector(q, v); // course frame
      const [x, y, z, w] = core.toThreeQuaternion(q);
      const drawn = new THREE.Vector3(v[0], v[1], -v[2]).applyQuaternion(new THREE.Quaternion(x, y, z, w));
      expectClose(`(${h}, ${p}, ${b})`, drawn.toArray(), [cx, cy, -cz], 1e-14);
    }
  });
});
