// cargo (wasm32) → wasm-bindgen --target web → wasm-opt, into crates/maths3d-wasm/pkg/.
// Idempotent: when cargo's output has not changed, the package is left as it is.
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { root, run, step } from './lib.mjs';
import { WASM_BINDGEN_VERSION } from './setup.mjs';

const raw = path.join(root, 'target/wasm32-unknown-unknown/release/maths3d_wasm.wasm');
export const pkg = path.join(root, 'crates/maths3d-wasm/pkg');
const stamp = path.join(pkg, '.build-stamp');
// --converge repeats -O3 until the module stops shrinking; the two strips drop custom sections
// (tool names, target features) that no engine reads: same code, about 400 bytes less gzipped.
const OPT_FLAGS = [
  '-O3',
  '--converge',
  '--strip-producers',
  '--strip-target-features',
  '--enable-bulk-memory',
  '--enable-nontrapping-float-to-int',
  '--enable-sign-ext',
  '--enable-mutable-globals',
  '--enable-reference-types',
  '--enable-multivalue',
];

export function buildWasm() {
  step('cargo build (wasm32, release)', () =>
    run('cargo', ['build', '--release', '--target', 'wasm32-unknown-unknown', '-p', 'maths3d-wasm', '--quiet']),
  );
  const snippets = path.join(root, 'crates/maths3d-wasm/js');
  const hash = crypto.createHash('sha256').update(fs.readFileSync(raw));
  for (const f of fs.readdirSync(snippets).sort()) hash.update(fs.readFileSync(path.join(snippets, f)));
  hash.update(WASM_BINDGEN_VERSION + OPT_FLAGS.join(' '));
  const digest = hash.digest('hex');
  const outputs = ['maths3d_wasm.js', 'maths3d_wasm_bg.wasm', 'maths3d_wasm.d.ts'].map((f) => path.join(pkg, f));
  if (fs.existsSync(stamp) && fs.readFileSync(stamp, 'utf8') === digest && outputs.every((f) => fs.existsSync(f))) {
    console.log('✓ wasm package up to date');
    return;
  }
  fs.rmSync(path.join(pkg, 'snippets'), { recursive: true, force: true }); // stale hashes
  step('wasm-bindgen --target web', () => run('wasm-bindgen', [raw, '--out-dir', pkg, '--target', 'web']));
  const wasm = path.join(pkg, 'maths3d_wasm_bg.wasm');
  step('wasm-opt', () => run(path.join(root, 'node_modules/.bin/wasm-opt'), [wasm, ...OPT_FLAGS, '-o', wasm]));
  fs.writeFileSync(stamp, digest);
  console.log(`  ${path.relative(root, wasm)}: ${fs.statSync(wasm).size} octets`);
}

if (import.meta.url === `file://${process.argv[1]}`) buildWasm();
