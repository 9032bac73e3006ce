// The drift experiment off the main thread: a worker that loads the same wasm core and runs
// driftExperiment for derive-matrices (10⁶ products take 50–80 ms in Chromium on the course's
// machine, more than a frame budget allows). One message in, one message out.
import { loadCore } from '../core/index';

export interface DriftJob {
  id: number;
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

self.onmessage = async (e: MessageEvent<DriftJob>) => {
  const { id, steps, samples, angle, axis, ks } = e.data;
  try {
    const core = await loadCore();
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
