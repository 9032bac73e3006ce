// @ts-check
// nlerp against slerp: samples of both along the same arc (the core's zero-copy batch form
// slerpSamplesInto, in its slerp and nlerp modes), their angular speeds (quatAngle of
// successive samples, from the core), the speed plot's geometry shared by the poster and the
// three.js view, and the timing of both batches in the page. Numbers come from the core; this
// module only samples, measures time and places things.
import { fr } from '../format.mjs';
import { ends } from './orientation-pair.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {import('./orientation-pair.mjs').Pair} Pair */

/** Samples of the speed curves: t = 0, 0,01 … 1, the t slider's steps. */
export const CURVE_SAMPLES = 101;

/**
 * n samples along the arc from q0 to q1, the short way: slerp, or nlerp when `normalized`
 * (flat [w, x, y, z, …], copied out of the wasm memory), with the core's batch form.
 * @param {Pair} state
 * @param {Core} core
 * @param {boolean} normalized
 */
export function samples(state, core, normalized, n = CURVE_SAMPLES) {
  const [q0, q1] = ends(state, core);
  const buf = new core.Float64Buffer(4 * n);
  try {
    core.slerpSamplesInto(q0, q1, false, normalized, buf);
    return Float64Array.from(new Float64Array(core.memory.buffer, buf.ptr, buf.length));
  } finally {
    buf.free();
  }
}

/**
 * The angular speed between successive samples, in degrees per unit of t: the rotation from
 * sample i to sample i + 1 (the core's quatAngle) divided by the step of t.
 * @param {Float64Array} flat
 * @param {Core} core
 */
export function speedsOf(flat, core) {
  const n = flat.length / 4;
  const out = new Float64Array(n - 1);
  for (let i = 0; i + 1 < n; i++) {
    out[i] = core.degrees(core.quatAngle(flat.subarray(4 * i, 4 * i + 4), flat.subarray(4 * i + 4, 4 * i + 8))) * (n - 1);
  }
  return out;
}

/**
 * Both speed curves, degrees per unit of t, CURVE_SAMPLES − 1 values each.
 * @param {Pair} state
 * @param {Core} core
 */
export function speeds(state, core) {
  return { slerp: speedsOf(samples(state, core, false), core), nlerp: speedsOf(samples(state, core, true), core) };
}

/** The index of the step [t, t + 0,01] (the last one at t = 1). */
export const stepAt = (/** @type {number} */ t) => Math.min(CURVE_SAMPLES - 2, Math.max(0, Math.round(t * (CURVE_SAMPLES - 1))));

/** The least round number (1, 1,5, 2, 2,5, 3, 4, 5, 6, 8 × 10ᵏ) that is ≥ x (x > 0), for the plot's scale. */
function niceCeil(/** @type {number} */ x) {
  const k = 10 ** Math.floor(Math.log10(x));
  return ([1, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10].find((m) => m * k >= x * (1 - 1e-12)) ?? 10) * k;
}

/**
 * The speed plot in a unit box (x = t from 0 to 1, y = speed / top from 0 to 1): both curves,
 * the ticks and their French labels, and the current t.
 * @param {{ slerp: Float64Array, nlerp: Float64Array }} v
 * @param {number} t
 */
export function plotGeometry(v, t) {
  const max = Math.max(...v.slerp, ...v.nlerp);
  const top = max > 1e-9 ? niceCeil(max * 1.05) : 1;
  const curve = (/** @type {Float64Array} */ s) => Array.from(s, (y, i) => [(i + 0.5) / s.length, y / top]);
  return {
    top,
    curves: [
      { name: 'slerp', points: curve(v.slerp) },
      { name: 'nlerp', points: curve(v.nlerp) },
    ],
    ticks: {
      x: [0, 0.25, 0.5, 0.75, 1].map((x) => ({ at: x, text: fr(x, 2) })),
      y: [0, 0.5, 1].map((y) => ({ at: y, text: `${fr(y * top, 1)}°` })),
    },
    t,
  };
}

/** The median of some numbers. */
function median(/** @type {number[]} */ xs) {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/**
 * Times the core's batch of `count` samples, slerp and nlerp in turns (a warm-up first): each
 * measure repeats the call until it spans at least 100 000 samples, so that the clock's
 * resolution does not matter; up to 15 measures of each, while under 400 ms in all. Medians in
 * milliseconds per batch of `count`.
 * @param {Pair} state
 * @param {Core} core
 * @param {number} count
 * @param {() => number} now
 */
export function timeBoth(state, core, count, now = () => performance.now()) {
  const [q0, q1] = ends(state, core);
  const buf = new core.Float64Buffer(4 * count);
  const repeat = Math.max(1, Math.ceil(100_000 / count));
  const once = (/** @type {boolean} */ normalized) => {
    const start = now();
    for (let k = 0; k < repeat; k++) core.slerpSamplesInto(q0, q1, false, normalized, buf);
    return (now() - start) / repeat;
  };
  try {
    once(false);
    once(true);
    /** @type {number[]} */ const s = [];
    /** @type {number[]} */ const l = [];
    let spent = 0;
    while (s.length < 15 && (s.length < 5 || spent < 400)) {
      const a = once(false);
      const b = once(true);
      s.push(a);
      l.push(b);
      spent += (a + b) * repeat;
    }
    return { count, measures: s.length, repeat, slerp: median(s), nlerp: median(l) };
  } finally {
    buf.free();
  }
}

/**
 * The French sentence of a timing: the sample count, both medians, the time per sample, the ratio.
 * @param {ReturnType<typeof timeBoth>} r
 */
export function timingText(r) {
  const ms = (/** @type {number} */ x) => `${fr(x, 3, { fixed: true })}\u00a0ms`;
  const ns = (/** @type {number} */ x) => `${fr((x * 1e6) / r.count, 1, { fixed: true })}\u00a0ns`;
  const n = fr(r.count, 0);
  const ratio = r.nlerp > 0 ? r.slerp / r.nlerp : Number.NaN;
  const verdict = Number.isFinite(ratio)
    ? `slerp coûte ${fr(ratio, 2, { fixed: true })}\u00a0fois le temps de nlerp`
    : 'l’horloge de ce navigateur est trop grossière pour comparer';
  return (
    `Mesuré dans cette page, par le cœur (wasm), pour ${n}\u00a0échantillons\u00a0: slerp ${ms(r.slerp)} (${ns(r.slerp)} par échantillon), ` +
    `nlerp ${ms(r.nlerp)} (${ns(r.nlerp)} par échantillon)\u00a0; ${verdict} (médianes de ${r.measures}\u00a0mesures).`
  );
}
