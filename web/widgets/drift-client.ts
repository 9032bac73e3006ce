// The main thread's side of drift-worker.ts: one worker, started on the first long run, and a
// promise per job. A worker that cannot start or fails rejects: the caller then runs the
// experiment on the main thread, so the figure always gets its numbers.
import wasm from '../../crates/maths3d-wasm/pkg/maths3d_wasm_bg.wasm?url';
import type { DriftJob, DriftReply } from './drift-worker';

let worker: Worker | null = null;
let next = 1;
const waiting = new Map<number, { resolve(runs: Float64Array[]): void; reject(e: Error): void }>();

function start(): Worker {
  const w = new Worker(new URL('./drift-worker.ts', import.meta.url), { type: 'module' });
  w.onmessage = (e: MessageEvent<DriftReply>) => {
    const job = waiting.get(e.data.id);
    waiting.delete(e.data.id);
    if (!job) return;
    if ('error' in e.data) job.reject(new Error(e.data.error));
    else job.resolve(e.data.runs);
  };
  w.onerror = (e) => {
    for (const job of waiting.values()) job.reject(new Error(e.message || 'le calcul en arrière-plan a échoué'));
    waiting.clear();
    worker = null;
  };
  return w;
}

/** Runs driftExperiment once per k of `ks` in the worker; the curves, in the order of `ks`. */
export function runDrift(job: Omit<DriftJob, 'id' | 'wasm'>): Promise<Float64Array[]> {
  worker ??= start();
  const id = next++;
  return new Promise((resolve, reject) => {
    waiting.set(id, { resolve, reject });
    worker!.postMessage({ ...job, id, wasm } satisfies DriftJob);
  });
}
