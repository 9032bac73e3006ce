// The core's batch forms against the same loops written with three.js math, in one Node
// process, alternating the two, median of the runs. Same input (Float64Array), same output
// (Float64Array) on both sides. Prints the ratio wasm / three.js for each (target ≤ 0.7).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import * as THREE from 'three';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const pkg = path.join(root, 'crates/maths3d-wasm/pkg');
const core = await import(path.join(pkg, 'maths3d_wasm.js'));
const { memory } = core.initSync({ module: fs.readFileSync(path.join(pkg, 'maths3d_wasm_bg.wasm')) });

const N = 100_000;
const RUNS = Number(process.env.BENCH_RUNS ?? 11);

// deterministic inputs
let seed = 42;
const rand = () => (seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31;
function unitQuats(n) {
  const a = new Float64Array(4 * n);
  for (let i = 0; i < n; i++) {
    const q = [rand() - 0.5, rand() - 0.5, rand() - 0.5, rand() - 0.5];
    const l = Math.hypot(...q);
    for (let k = 0; k < 4; k++) a[4 * i + k] = q[k] / l;
  }
  return a;
}
const A = unitQuats(N);
const B = unitQuats(N);
const E = new Float64Array(3 * N).map(() => (rand() - 0.5) * 2 * Math.PI);
const q0 = A.slice(0, 4);
const q1 = B.slice(0, 4);

// The zero-copy side: inputs and outputs live in wasm memory (as a widget keeps them), filled
// once through views.
const buffer = (n) => new core.Float64Buffer(n);
const view = (b) => new Float64Array(memory.buffer, b.ptr, b.length);
const bufA = buffer(4 * N),
  bufB = buffer(4 * N),
  bufE = buffer(3 * N),
  bufOut = buffer(4 * N);
view(bufA).set(A);
view(bufB).set(B);
view(bufE).set(E);

const cases = {
  'quaternion products': {
    wasm: () => (core.quatMultiplyInto(bufA, bufB, bufOut), view(bufOut)),
    three: () => {
      const out = new Float64Array(4 * N);
      const qa = new THREE.Quaternion(),
        qb = new THREE.Quaternion(),
        r = new THREE.Quaternion();
      for (let i = 0; i < N; i++) {
        qa.fromArray(A, 4 * i);
        qb.fromArray(B, 4 * i);
        r.multiplyQuaternions(qa, qb).toArray(out, 4 * i);
      }
      return out;
    },
  },
  'slerp samples along one arc': {
    wasm: () => (core.slerpSamplesInto(q0, q1, false, false, bufOut), view(bufOut)),
    three: () => {
      const out = new Float64Array(4 * N);
      const qa = new THREE.Quaternion().fromArray(q0),
        qb = new THREE.Quaternion().fromArray(q1);
      const r = new THREE.Quaternion();
      for (let i = 0; i < N; i++) r.slerpQuaternions(qa, qb, i / (N - 1)).toArray(out, 4 * i);
      return out;
    },
  },
  'Euler → quaternion': {
    wasm: () => (core.eulerToQuaternionInto(bufE, bufOut), view(bufOut)),
    three: () => {
      const out = new Float64Array(4 * N);
      const e = new THREE.Euler(),
        q = new THREE.Quaternion();
      for (let i = 0; i < N; i++) {
        e.set(E[3 * i + 1], E[3 * i], E[3 * i + 2], 'YXZ');
        q.setFromEuler(e).toArray(out, 4 * i);
      }
      return out;
    },
  },
};

const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
function time(fn) {
  const t = process.hrtime.bigint();
  const out = fn();
  const ms = Number(process.hrtime.bigint() - t) / 1e6;
  if (out.length === 0) throw new Error('empty result');
  return ms;
}

export function runCoreBench() {
  const results = [];
  for (const [name, { wasm, three }] of Object.entries(cases)) {
    for (let i = 0; i < 3; i++) {
      wasm();
      three();
    } // warm up both JITs
    const tw = [],
      tt = [];
    for (let r = 0; r < RUNS; r++) {
      if (r % 2) {
        tw.push(time(wasm));
        tt.push(time(three));
      } else {
        tt.push(time(three));
        tw.push(time(wasm));
      }
    }
    const w = median(tw),
      t = median(tt);
    results.push({ name, wasmMs: w, threeMs: t, ratio: w / t });
  }
  return results;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  for (const r of runCoreBench()) {
    console.log(
      `${r.name.padEnd(28)} wasm ${r.wasmMs.toFixed(2)} ms  three.js ${r.threeMs.toFixed(2)} ms  ` +
        `ratio ${r.ratio.toFixed(2)} ${r.ratio <= 0.7 ? '✓' : '✗ (> 0.7)'}`,
    );
  }
}
