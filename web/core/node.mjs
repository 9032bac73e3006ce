// The core for build-time work in Node (numbers in the lessons, widget posters): the same wasm
// package the browser loads.
import fs from 'node:fs';
import * as bindings from '../../crates/maths3d-wasm/pkg/maths3d_wasm.js';

const url = new URL('../../crates/maths3d-wasm/pkg/maths3d_wasm_bg.wasm', import.meta.url);
if (!fs.existsSync(url)) {
  throw new Error('Le cœur wasm n’est pas construit : lancez d’abord « npm run build:wasm ».');
}
const { memory } = bindings.initSync({ module: fs.readFileSync(url) });

/** The core's functions, and its memory (for views of Float64Buffers). */
export const core = { ...bindings, memory };
