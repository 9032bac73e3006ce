// Every export of the wasm package with its parameters, read from the package's own .d.ts, and
// the arguments a call needs to succeed. The tests of the error path use it to call every
// export, whatever is added later. MATHS3D_PKG=<dir> points them at another built package (to
// check that a test fails on an older build).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const pkg = process.env.MATHS3D_PKG
  ? path.resolve(process.env.MATHS3D_PKG)
  : path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../crates/maths3d-wasm/pkg');

export type Kind = 'number' | 'array' | 'boolean' | 'string' | 'buffer';
export type Param = { name: string; kind: Kind };
export type Signature = { name: string; params: Param[]; returns: 'number' | 'array' | 'void' };
type Fn = (...args: unknown[]) => unknown;

/** A fresh instance of the package (its own memory), and its functions by name. */
export async function loadCore() {
  const mod = await import(path.join(pkg, 'maths3d_wasm.js'));
  const { memory } = mod.initSync({ module: fs.readFileSync(path.join(pkg, 'maths3d_wasm_bg.wasm')) });
  const fn = (name: string): Fn => mod[name];
  const mem = memory as WebAssembly.Memory;
  /** A Float64Buffer of this instance holding `values`. */
  const buffer = (values: number[]) => {
    const b = new mod.Float64Buffer(values.length);
    new Float64Array(mem.buffer, b.ptr, b.length).set(values);
    return b;
  };
  return { mod, memory: mem, fn, buffer };
}

const KINDS: Record<string, Kind> = {
  number: 'number',
  'Float64Array | number[]': 'array',
  boolean: 'boolean',
  string: 'string',
  Float64Buffer: 'buffer',
};

/** The exported functions, from the .d.ts (initSync and the default export left out). */
export function signatures(): Signature[] {
  const dts = fs.readFileSync(path.join(pkg, 'maths3d_wasm.d.ts'), 'utf8');
  const out: Signature[] = [];
  for (const m of dts.matchAll(/^export function (\w+)\(([^)]*)\): ([^;]+);$/gm)) {
    const [, name, list, ret] = m;
    if (name === 'initSync') continue;
    const params = list
      .split(', ')
      .filter(Boolean)
      .map((p) => {
        const [n, t] = p.split(': ');
        const kind = KINDS[t];
        if (!kind) throw new Error(`${name}: unknown parameter type ${t}`);
        return { name: n, kind };
      });
    out.push({ name, params, returns: ret === 'number' ? 'number' : ret === 'void' ? 'void' : 'array' });
  }
  return out;
}

/** How many numbers an array parameter holds. */
export function arrayLength(func: string, param: string): number {
  if (param === 'm' || (func.startsWith('matrix') && (param === 'a' || param === 'b'))) return 9;
  if (['q', 'q0', 'q1'].includes(param) || (func.startsWith('quat') && (param === 'a' || param === 'b'))) return 4;
  return 3;
}

/** The name the messages give an argument (the Rust side writes Greek letters, camelCase). */
export function shownName(func: string, param: string): string {
  const greek: Record<string, string> = { theta: 'θ', phi: 'φ', omega: 'ω', a0: 'θ0', a1: 'θ1' };
  if (func.startsWith('matrix') && (param === 'a' || param === 'b')) return param.toUpperCase();
  if (param === 'm') return 'M';
  return greek[param] ?? param.replace(/_(\w)/g, (_, c: string) => c.toUpperCase());
}

const Q = [Math.SQRT1_2, 0, Math.SQRT1_2, 0];
const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/** Arguments that make the call succeed (buffers are made by `buffer(length, fill)`). */
export function goodArgs(sig: Signature, buffer: (values: number[]) => unknown): unknown[] {
  // parseValues: kind 2 reads a quaternion, `angles` is a bit mask; matrixToEulerOrder: order 2 (YXZ), frame 2
  const counts = ['steps', 'samples', 'frames', 'k', 'renormalize_every', 'kind', 'angles', 'order', 'frame'];
  const into: Record<string, Record<string, number[]>> = {
    quatMultiplyInto: { a: [...Q, ...Q], b: [1, 0, 0, 0, ...Q], out: new Array(8).fill(0) },
    eulerToQuaternionInto: { eulers: [0.1, 0.2, 0.3, 1, 0, -1], out: new Array(8).fill(0) },
    slerpSamplesInto: { out: new Array(12).fill(0) },
    rotateVectorInto: { quats: [...Q, 1, 0, 0, 0], out: new Array(6).fill(0) },
  };
  return sig.params.map((p) => {
    switch (p.kind) {
      case 'number':
        return counts.includes(p.name) ? 2 : 0.5;
      case 'boolean':
        return true;
      case 'string':
        return sig.name === 'parseValues' ? '[√2/2 (0 √2/2 0)]' : '√2/2';
      case 'buffer':
        return buffer(into[sig.name][p.name]);
      case 'array': {
        const n = arrayLength(sig.name, p.name);
        if (n === 9) return [...IDENTITY];
        // two different ends: slerpLong(q, q, t) has no arc to follow (reported to the core)
        return n === 4 ? (p.name === 'q1' ? [1, 0, 0, 0] : [...Q]) : [0, 1, 0];
      }
    }
  });
}
