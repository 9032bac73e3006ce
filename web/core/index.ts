// The core in the browser: the wasm package, loaded once, on demand (when the first widget
// nears the viewport). If WebAssembly is missing or the file cannot be fetched, the promise
// rejects with a French message and the next call tries again.
import init, * as bindings from '../../crates/maths3d-wasm/pkg/maths3d_wasm.js';
import wasmUrl from '../../crates/maths3d-wasm/pkg/maths3d_wasm_bg.wasm?url';

export type Core = typeof bindings & { memory: WebAssembly.Memory };

let loading: Promise<Core> | null = null;

export class CoreUnavailable extends Error {}

export function loadCore(): Promise<Core> {
  if (!loading) {
    loading = (async () => {
      if (typeof WebAssembly !== 'object' || typeof WebAssembly.instantiate !== 'function') {
        throw new CoreUnavailable('ce navigateur ne sait pas exécuter WebAssembly');
      }
      try {
        const exports = await init({ module_or_path: wasmUrl });
        return { ...bindings, memory: exports.memory } as Core;
      } catch (e) {
        throw new CoreUnavailable(`le fichier du moteur de calcul n’a pas pu être chargé (${(e as Error).message})`);
      }
    })();
    loading.catch(() => {
      loading = null;
    });
  }
  return loading;
}

/** A Float64Array view of a buffer in the wasm memory (valid until the memory grows). */
export function view(core: Core, buffer: { ptr: number; length: number }): Float64Array {
  return new Float64Array(core.memory.buffer, buffer.ptr, buffer.length);
}
