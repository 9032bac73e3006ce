// The core for build-time work in Node (numbers in the lessons, widget posters): the same wasm
// package the browser loads.
import fs from 'node:fs';
import * as bindings from '../../crates/maths3d-wasm/pkg/maths3d_wasm.js';

/**
 * The package's .wasm, looked for from this module's folder upwards: this module runs from
 * web/core/ (tests, scripts) or bundled into Astro's prerendering chunks, whose folder depth
 * depends on the build's output folder.
 */
function wasmUrl() {
  for (let dir = new URL('.', import.meta.url); ; ) {
    const url = new URL('crates/maths3d-wasm/pkg/maths3d_wasm_bg.wasm', dir);
    if (fs.existsSync(url)) return url;
    const up = new URL('..', dir);
    if (up.href === dir.href) return null;
    dir = up;
  }
}
const url = wasmUrl();
if (!url) {
  throw new Error('Le cœur wasm n’est pas construit : lancez d’abord « npm run build:wasm ».');
}
const { memory } = bindings.initSync({ module: fs.readFileSync(url) });

/** The core's functions, and its memory (for views of Float64Buffers). */
export const core = { ...bindings, memory };
