// `npm run bench` (not pass/fail): the core's batch forms against the same loops in three.js
// math, the sizes of the .wasm, and Lighthouse (mobile preset) on the home page, every lesson
// and every chapter's self-test, against the built site.
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { root } from './lib.mjs';
import { CHROMIUM_FLAGS } from './chromium.mjs';
import { serve } from './serve.mjs';

const { runCoreBench } = await import('../tests/bench/core-vs-three.mjs');

console.log('\n— Cœur (wasm, zéro copie) contre three.js, 10⁵ éléments, médiane —');
for (const r of runCoreBench()) {
  console.log(
    `${r.name.padEnd(28)} wasm ${r.wasmMs.toFixed(2)} ms · three.js ${r.threeMs.toFixed(2)} ms · rapport ${r.ratio.toFixed(2)} ${r.ratio <= 0.7 ? '✓' : '✗ (cible ≤ 0,7)'}`,
  );
}

// What a widget computes per frame, with the same models as the browser (readouts included).
{
  const { core } = await import('../web/core/node.mjs');
  const { MODELS } = await import('../web/widgets/models.mjs');
  const { PLANE } = await import('../web/widgets/plane.mjs');
  const { parseState } = await import('../web/widgets/state.mjs');
  const slerpParts = await import('../web/widgets/slerp.model.mjs');
  const eulerParts = await import('../web/widgets/euler-conventions.model.mjs');
  const N = 5000;
  const slerp = MODELS.slerp;
  const state = parseState(slerp.fields, {}).state;
  const samples = new core.Float64Buffer(4 * 96),
    points = new core.Float64Buffer(3 * 96);
  const nose = new Float64Array(PLANE.nose);
  let t0 = performance.now();
  for (let i = 0; i < N; i++) {
    state.t = i / N;
    slerp.readouts(state, core);
    const [q0, q1] = slerpParts.ends(state, core);
    slerpParts.at(state, core);
    core.slerpSamplesInto(q0, q1, false, false, samples);
    core.rotateVectorInto(samples, nose, points);
  }
  const perSlerp = ((performance.now() - t0) / N) * 1000;
  const euler = MODELS['euler-conventions'];
  const es = parseState(euler.fields, {}).state;
  t0 = performance.now();
  for (let i = 0; i < N; i++) {
    euler.readouts(es, core);
    for (let k = 0; k <= 24; k++) core.quatRotateVector(eulerParts.partial(es, core, 1, k / 24), nose);
  }
  const perEuler = ((performance.now() - t0) / N) * 1000;
  console.log(
    `\n— Calcul par image d’animation (cible ≤ 1 ms) —\nslerp (valeurs affichées, pose, chemin de 96 points) : ${perSlerp.toFixed(0)} µs\neuler-conventions (valeurs affichées, arc de 25 points) : ${perEuler.toFixed(0)} µs`,
  );
}

const wasm = path.join(root, 'crates/maths3d-wasm/pkg/maths3d_wasm_bg.wasm');
const raw = fs.readFileSync(wasm);
const gz = zlib.gzipSync(raw, { level: 9 }).length;
console.log(`\n— Taille —\n.wasm : ${raw.length} octets, ${gz} octets gzip (${(gz / 1024).toFixed(1)} Kio, cible ≤ 32 Kio)`);

if (!fs.existsSync(path.join(root, 'dist/index.html'))) {
  console.log('\n(dist/ absent : lancez npm run build pour mesurer Lighthouse)');
  process.exit(0);
}

const { default: lighthouse } = await import('lighthouse');
const chromeLauncher = await import('chrome-launcher');
const { server, url } = await serve({ port: 0 });
const chrome = await chromeLauncher.launch({
  chromePath: '/usr/bin/chromium',
  chromeFlags: CHROMIUM_FLAGS,
});
console.log('\n— Lighthouse (préréglage mobile) —');
// the home page, then every lesson and self-test (`chapitre-N/<slug>/`; their slides left out)
const pages = [
  '',
  ...fs
    .readdirSync(path.join(root, 'dist'))
    .filter((d) => /^chapitre-\d+$/.test(d))
    .sort()
    .flatMap((d) =>
      fs
        .readdirSync(path.join(root, 'dist', d))
        .filter((s) => fs.existsSync(path.join(root, 'dist', d, s, 'index.html')))
        .sort()
        .map((s) => `${d}/${s}/`),
    ),
];
// Lighthouse varies from run to run on a shared CPU: each page runs BENCH_RUNS times (3 by
// default) and the median is printed, with the range of the performance score.
const runs = Math.max(1, Number(process.env.BENCH_RUNS) || 3);
// BENCH_PAGES=chapitre-1 measures only the pages whose path holds that text
const only = process.env.BENCH_PAGES ?? '';
const details = process.env.BENCH_DETAILS === '1';
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
for (const p of pages.filter((x) => x.includes(only))) {
  const scores = { performance: [], accessibility: [], 'best-practices': [] };
  const failed = new Set();
  for (let i = 0; i < runs; i++) {
    const result = await lighthouse(url + p, {
      port: chrome.port,
      output: 'json',
      logLevel: 'error',
      onlyCategories: ['performance', 'accessibility', 'best-practices'],
    });
    const c = result.lhr.categories;
    // BENCH_DETAILS=1 also prints each run's metrics, to see which one moves the score
    if (details) {
      const m = (id) => result.lhr.audits[id];
      const ms = (id) => `${Math.round(m(id).numericValue)} ms (${Math.round(m(id).score * 100)})`;
      console.log(
        `  essai ${i + 1} : FCP ${ms('first-contentful-paint')} · LCP ${ms('largest-contentful-paint')} · TBT ${ms('total-blocking-time')} · SI ${ms('speed-index')} · CLS ${m('cumulative-layout-shift').numericValue.toFixed(3)}`,
      );
      // and its longest main-thread tasks (Lighthouse's long-tasks audit: start, duration, script)
      const tasks = (m('long-tasks')?.details?.items ?? []).slice(0, 6);
      console.log(
        tasks
          .map((t) => `    tâche à ${Math.round(t.startTime)} ms : ${Math.round(t.duration)} ms ${String(t.url).replace(url, '/')}`)
          .join('\n'),
      );
    }
    for (const k of Object.keys(scores)) scores[k].push(Math.round((c[k]?.score ?? 0) * 100));
    for (const a of Object.values(result.lhr.audits))
      if (a.score !== null && a.score < 1 && a.scoreDisplayMode === 'binary') {
        failed.add(a.id);
        // BENCH_DETAILS=1 prints each failing element (selector, snippet, Lighthouse's reason) once
        if (details && i === 0)
          for (const item of a.details?.items ?? [])
            console.log(`  ${a.id}: ${item.node?.selector ?? ''} ${item.node?.snippet ?? ''}\n    ${item.node?.explanation ?? ''}`);
      }
  }
  const perf = scores.performance;
  const range = runs > 1 ? ` (${Math.min(...perf)}–${Math.max(...perf)} sur ${runs})` : '';
  console.log(
    `/${p.padEnd(28)} performance ${median(perf)}${range} · accessibilité ${median(scores.accessibility)} · bonnes pratiques ${median(scores['best-practices'])}` +
      (failed.size ? `  (audits à revoir : ${[...failed].join(', ')})` : ''),
  );
}
await chrome.kill();
server.close();
