// @ts-check
// derive-matrices: N = 10³ … 10⁶ products of the same small rotation, accumulated as f32 and
// f64 matrices and quaternions by the core's driftExperiment (one call per curve set), the
// errors plotted on a log scale, with and without re-orthonormalization every k steps, and the
// f32 and f64 frames whose right angle closes by the matrices' error (magnified, as the legend
// says). Every number from the core.
import { fr, frSci } from '../format.mjs';
import { BOX, MAGNIFY, PLOT, SERIES, WIDE, curve, skewedFrame, spread, ticks } from './drift-plot.mjs';
import { line, polygon, polyline, svgDocument, text } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ n: number, angle: number, k: '0' | '10' | '100' | '1000', mesure: 'forme' | 'angle' }} S */

/** Samples along each curve. */
export const SAMPLES = 60;
/** The axis of the small rotation (the core normalizes it). */
export const AXIS = [1, 2, 3];

/** The last results, by their parameters: readouts, poster and view share one experiment. */
const cache = new Map();
/** The runs computing in the worker, by their parameters. */
const jobs = new Map();
/** From this many products on, the browser runs the experiment in a worker (> 50 ms here). */
export const OFF_THREAD_STEPS = 1_000_000;
/** Whether a worker can take the long runs: in a browser, never at build time. */
const canOffload = () => typeof window !== 'undefined' && typeof Worker !== 'undefined';

/** @typedef {{ steps: number, plain: Float64Array, fixed: Float64Array | null }} Experiment */

/** The parameters of a state's runs, and their cache key. */
function params(/** @type {S} */ state) {
  const steps = 10 ** state.n;
  const ks = state.k === '0' ? [0] : [0, Number(state.k)];
  return { steps, ks, key: `${steps}|${state.angle}|${state.k}` };
}

/**
 * Stores the runs of a state: `plain` without correction, `fixed` with a re-orthonormalization
 * every k steps when k > 0.
 * @param {string} key
 * @param {number} steps
 * @param {Float64Array[]} runs
 * @returns {Experiment}
 */
function store(key, steps, runs) {
  if (cache.size > 16) cache.clear();
  const hit = { steps, plain: runs[0], fixed: runs[1] ?? null };
  cache.set(key, hit);
  return hit;
}

/**
 * The experiment's curves without correction (`plain`) and, when k > 0, with a
 * re-orthonormalization every k steps (`fixed`): groups of 9 numbers (see driftExperiment).
 * In the browser, 10⁶ products run in a worker: null until they are done (see `pending`).
 * @param {S} state
 * @param {Core} core
 * @returns {Experiment | null}
 */
export function experiment(state, core) {
  const { steps, ks, key } = params(state);
  const hit = cache.get(key);
  if (hit) return hit;
  if (steps >= OFF_THREAD_STEPS && canOffload()) {
    if (!jobs.has(key)) jobs.set(key, offload(state, core));
    return null;
  }
  const angle = core.radians(state.angle);
  return store(
    key,
    steps,
    ks.map((k) => core.driftExperiment(steps, SAMPLES, angle, new Float64Array(AXIS), k)),
  );
}

/**
 * Runs a state's experiment in the worker (drift-client.ts); if the worker cannot, on the main
 * thread. Resolves once the cache holds it.
 * @param {S} state
 * @param {Core} core
 */
async function offload(state, core) {
  const { steps, ks, key } = params(state);
  const angle = core.radians(state.angle);
  try {
    const { runDrift } = await import('./drift-client');
    store(key, steps, await runDrift({ steps, samples: SAMPLES, angle, axis: AXIS, ks }));
  } catch {
    store(
      key,
      steps,
      ks.map((k) => core.driftExperiment(steps, SAMPLES, angle, new Float64Array(AXIS), k)),
    );
  } finally {
    jobs.delete(key);
  }
}

/** The run still computing for this state, if any: the host redraws when it is done. */
export function pending(/** @type {S} */ state) {
  return jobs.get(params(state).key) ?? null;
}

/** The last group of 9 of a driftExperiment result. */
export const last = (/** @type {Float64Array} */ data) => data.subarray(data.length - 9);

/** The curves shown now: the corrected ones when there is a correction. */
const current = (/** @type {Experiment} */ e) => e.fixed ?? e.plain;

const sci = (/** @type {number} */ x) => frSci(x, 1);
/** The shown measure of series `s` at the last step (angles in degrees), or a dash without data. */
const cell = (
  /** @type {Float64Array | null} */ data,
  /** @type {typeof SERIES[number]} */ s,
  /** @type {S} */ state,
  /** @type {Core} */ core,
) => (data ? sci(state.mesure === 'angle' ? core.degrees(last(data)[s.angle]) : last(data)[s.forme]) : '—');

const K_LABELS = /** @type {Record<string, string>} */ ({
  0: 'jamais',
  10: 'tous les 10 pas',
  100: 'tous les 100 pas',
  1000: 'tous les 1 000 pas',
});

/** @type {import('./types').Model<S, Record<string, number>>} */
const model = {
  id: 'derive-matrices',
  title: 'La dérive de mille petites rotations',
  fields: {
    n: { kind: 'range', label: 'n, pour N = 10ⁿ produits', min: 3, max: 6, step: 1, default: 5, unit: '', integer: true },
    angle: { kind: 'range', label: 'Angle de chaque petite rotation', min: 0.1, max: 10, step: 0.1, default: 1, unit: 'deg' },
    k: {
      kind: 'choice',
      label: 'Réorthonormaliser les matrices et renormaliser les quaternions',
      values: ['0', '10', '100', '1000'],
      labels: K_LABELS,
      default: '0',
    },
    mesure: {
      kind: 'choice',
      label: 'Courbes',
      values: ['forme', 'angle'],
      labels: { forme: 'défaut de forme', angle: 'écart angulaire' },
      default: 'forme',
    },
  },
  actions: [
    { id: 'corriger', label: 'Réorthonormaliser et renormaliser tous les 100 pas', patch: () => ({ k: '100' }) },
    { id: 'sans-correction', label: 'Sans correction', patch: () => ({ k: '0' }) },
    {
      id: 'croissance',
      label: 'Faire croître N de 10³ à 10⁶',
      timeline: [{ ms: 3000, state: { n: [3, 6] }, steps: [0, 1 / 3, 2 / 3, 1] }],
    },
  ],
  layout: 'wide',
  pending,

  compute(state, core) {
    const e = experiment(state, core);
    /** @type {Record<string, number>} */
    const out = { steps: 10 ** state.n };
    if (!e) return out;
    for (const [name, data] of /** @type {const} */ ([
      ['', e.plain],
      ['corrige-', e.fixed],
    ])) {
      if (!data) continue;
      for (const s of SERIES) {
        out[`${name}${s.key}`] = last(data)[s.forme];
        out[`${name}angle-${s.key}`] = last(data)[s.angle];
      }
    }
    return out;
  },

  readouts(state, core) {
    const e = experiment(state, core);
    const busy = e ? '' : '\u00a0: calcul en cours, en arrière-plan…';
    return [
      {
        key: 'N',
        label: 'N',
        kind: 'value',
        text: `${fr(10 ** state.n, 0)} produits de ${fr(state.angle, 1)}° autour de (1\u00a0; 2\u00a0; 3)${busy}`,
      },
      {
        key: 'erreurs',
        label:
          state.mesure === 'forme'
            ? 'Défaut de forme après N produits\u00a0: |MᵀM − I| des matrices, ‖q‖ − 1 des quaternions'
            : 'Écart angulaire à la rotation exacte après N produits, en degrés',
        kind: 'table',
        head: ['série', 'sans correction', 'avec correction'],
        rows: SERIES.map((s) => [s.name, e ? cell(e.plain, s, state, core) : '…', e ? cell(e.fixed, s, state, core) : '…']),
        // the f32 matrix, whose frame the figure shows closing
        active: 0,
      },
    ];
  },

  describe(state, core) {
    const e = experiment(state, core);
    if (!e)
      return `Calcul en cours, en arrière-plan, de ${fr(10 ** state.n, 0)} produits d’une petite rotation accumulés en matrices et en quaternions\u00a0: les courbes d’erreur suivent.`;
    const m = last(current(e));
    return `Courbes d’erreur, en échelle logarithmique, de ${fr(e.steps, 0)} produits d’une petite rotation accumulés en matrices et en quaternions, en simple (f32) et double (f64) précision${e.fixed ? `, corrigés ${K_LABELS[state.k]}` : ', sans correction'}\u00a0: le défaut d’orthonormalité de la matrice f32 atteint ${sci(m[1])}, celui de la matrice f64 ${sci(m[2])}\u00a0; à gauche, les repères x′, y′ des deux matrices, leur angle droit refermé de l’erreur grossie ${MAGNIFY} fois.`;
  },

  poster(state, core) {
    const u = 30;
    const P = (/** @type {ArrayLike<number>} */ p) => [p[0] * u, (BOX.h - p[1]) * u];
    const fig = figure(state, core);
    let body = polygon(
      [
        [PLOT.x0, PLOT.y0],
        [PLOT.x1, PLOT.y0],
        [PLOT.x1, PLOT.y1],
        [PLOT.x0, PLOT.y1],
      ].map(P),
      'plot-frame',
    );
    for (const t of fig.ticks.y)
      body += line(P([PLOT.x0 - 0.15, t.at]), P([PLOT.x0, t.at]), 'plot-frame') + text(P([PLOT.x0 - 1.3, t.at - 0.15]), t.text);
    for (const t of fig.ticks.x)
      body += line(P([t.at, PLOT.y0]), P([t.at, PLOT.y0 - 0.15]), 'plot-frame') + text(P([t.at - 0.5, PLOT.y0 - 0.65]), t.text);
    body += text(P([PLOT.x0, PLOT.y0 - 1.25]), 'produits effectués (échelle linéaire)');
    body += text(P([PLOT.x0, PLOT.y1 + 0.3]), fig.yTitle);
    for (const c of fig.curves) body += polyline(c.points.map(P), `curve ${c.cls}`);
    for (const c of fig.tags) body += text(P(c.at), c.text);
    for (const f of fig.frames) {
      body += polygon([f.o, f.x, f.xy, f.y].map(P), 'skew-frame');
      body += line(P(f.o), P(f.x), 'axis axis-x') + line(P(f.o), P(f.y), 'axis axis-y');
      body += text(P([f.x[0] + 0.1, f.x[1] - 0.1]), 'x′') + text(P([f.y[0] - 0.2, f.y[1] + 0.2]), 'y′');
      body += text(P([f.o[0], f.o[1] - 0.6]), f.name);
    }
    for (const [i, l] of fig.legend.entries()) body += text(P([0.3, BOX.h - 0.5 - 0.5 * i]), l);
    return svgDocument(BOX.w * u, BOX.h * u, `Courbes d’erreur de ${fr(10 ** state.n, 0)} produits, en échelle logarithmique`, body);
  },
};

/**
 * Everything the figure draws, in its box's units: curves (current ones, and the uncorrected
 * ones faded when there is a correction), their end labels, ticks, the two skewed frames and
 * the legend, placed by `layout` (WIDE or NARROW of drift-plot.mjs).
 * @param {S} state
 * @param {Core} core
 * @param {import('./drift-plot.mjs').Layout} [layout]
 */
export function figure(state, core, layout = WIDE) {
  const { plot } = layout;
  const e = experiment(state, core);
  const col = state.mesure === 'forme' ? 'forme' : 'angle';
  const steps = 10 ** state.n;
  const yTitle = col === 'forme' ? '|MᵀM − I| et |‖q‖ − 1|' : 'écart angulaire (rad)';
  if (!e) {
    return {
      curves: [],
      tags: [],
      frames: [],
      ticks: ticks(steps, plot),
      yTitle,
      legend: [`Calcul de ${fr(steps, 0)} produits`, 'en arrière-plan…'],
    };
  }
  const curves = [];
  if (e.fixed)
    for (const s of SERIES)
      curves.push({ key: `old-${s.key}`, points: curve(e.plain, s[col], e.steps, plot), cls: `curve-old curve-${s.precision}` });
  const now = current(e);
  for (const s of SERIES)
    curves.push({ key: s.key, points: curve(now, s[col], e.steps, plot), cls: `curve-${s.kind} curve-${s.precision}` });
  const ends = curves.slice(-4).map((c) => c.points[c.points.length - 1][1]);
  const tags = spread(ends, layout.gap, plot.y0 + 0.15).map((y, i) => ({
    key: SERIES[i].key,
    text: SERIES[i].name,
    at: [plot.x1 + 0.15, y - 0.15],
  }));
  const m = last(now);
  const frames = [
    { name: 'matrice f32', ...skewedFrame(core, m[1], layout.frames[0]) },
    { name: 'matrice f64', ...skewedFrame(core, m[2], layout.frames[1]) },
  ];
  return {
    curves,
    tags,
    frames,
    ticks: ticks(e.steps, plot),
    yTitle,
    legend: [
      `Repères x′, y′ après N produits,`,
      `écart à l’angle droit grossi ${MAGNIFY} fois`,
      ...(e.fixed ? ['En gris\u00a0: sans correction'] : []),
    ],
  };
}

export default model;
