// Loads the built wasm package once, in Node, for the tests.
import fs from 'node:fs';
import * as core from '../../crates/maths3d-wasm/pkg/maths3d_wasm.js';

const bytes = fs.readFileSync(new URL('../../crates/maths3d-wasm/pkg/maths3d_wasm_bg.wasm', import.meta.url));
export const exports = core.initSync({ module: bytes });
export { core };
