// The drift experiment off the main thread: a worker that loads the same wasm core and runs
// driftExperiment for derive-matrices (10⁶ products take 50–80 ms in Chromium on the course's
// machine, more than a frame budget allows). One message in, one message out.
// The wasm file's URL comes with each job, from the page: the worker then loads the very file
// the page loaded (and the service worker cached), not a copy bundled with the worker.
import init, * as bindings from '../../crates/maths3d-wasm/pkg/maths3d_wasm.js';

export interface DriftJob {
  id: number;
  /** The URL of the core's .wasm file. */
  wasm: string;
  steps: number;
  samples: number;
  angle: number;
  axis: number[];
  /** One run per value: re-orthonormalize every k steps (0: never). */
  ks: number[];
}

export type DriftReply = { id: number; runs: Float64Array[]; ms: number } | { id: number; error: string };

/** The worker's postMessage (the DOM typings know only the window's). */
const send = postMessage as unknown as (message: DriftReply, transfer?: Transferable[]) => void;

/** The core, instantiated on the first job. */
let ready: ReturnType<typeof init> | null = null;

self.onmessage = async (e: MessageEvent<DriftJob>) => {
  const { id, wasm, steps, samples, angle, axis, ks } = e.data;
  try {
    ready ??= init({ module_or_path: wasm });
    await ready;
    const core = bindings;
    const t = performance.now();
    const runs = ks.map((k) => core.driftExperiment(steps, samples, angle, new Float64Array(axis), k));
    const reply: DriftReply = { id, runs, ms: performance.now() - t };
    send(
      reply,
      runs.map((r) => r.buffer as ArrayBuffer),
    );
  } catch (err) {
    send({ id, error: String((err as Error)?.message ?? err) } satisfies DriftReply);
  }
};
