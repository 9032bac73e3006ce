// `npm run build`: the wasm core, then the site (Astro) into dist/, then the whole course as one
// PDF (dist/maths3d-cours.pdf), then the search index, then the service worker that precaches the
// site (the search index included, not the PDF), then dist-zip/maths3d-cours.zip for a lecture-hall machine.
// BASE_PATH=/cours/ serves the site under a sub-path.
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { CHROMIUM } from './chromium.mjs';
import { linkCoursePdf, PDF_NAME, pdfFacts, writeCoursePdf } from './course-pdf.mjs';
import { files, root, run, step } from './lib.mjs';
import { writeSearchIndex } from './search-index.mjs';

// MATHS3D_OUT builds elsewhere (the sub-path test builds a second site beside dist/)
const dist = process.env.MATHS3D_OUT ? path.resolve(process.env.MATHS3D_OUT) : path.join(root, 'dist');

/**
 * Writes dist/sw.js: precache every page and asset (woff2 only among the fonts; not the course's
 * PDF, several megabytes that a reader fetches only to print: the home page says it needs the network). The files that
 * Vite writes to assets/ have content-hashed names (`name.<8 characters>.ext`): the worker may
 * take them from the HTTP cache or an older cache; the others (pages, theme.js, favicon.svg, the manifest) keep their names from build to build, so it
 * refetches them. The version hashes every precached file and the worker's template: any change
 * in either gives a new worker and a new cache.
 */
export function writeServiceWorker(base) {
  const all = files(dist)
    .filter((f) => f !== 'sw.js' && f !== PDF_NAME && !/\.(ttf|woff)$/.test(f))
    .sort();
  const template = fs.readFileSync(path.join(root, 'web/offline/sw.template.js'), 'utf8');
  const hash = crypto.createHash('sha256').update(template);
  for (const f of all) hash.update(f).update(fs.readFileSync(path.join(dist, f)));
  const version = `maths3d-${hash.digest('hex').slice(0, 12)}`;
  const url = (f) => (f === 'index.html' ? '' : f.endsWith('/index.html') ? f.slice(0, -'index.html'.length) : f);
  const isHashed = (f) => /^assets\/[^/]+\.[\w-]{8}\.\w+$/.test(f);
  const hashed = all.filter(isHashed);
  const named = all.filter((f) => !isHashed(f)).map(url);
  const sw = template
    .replace('__VERSION__', JSON.stringify(version))
    .replace('__BASE__', JSON.stringify(base))
    .replace('__FILES__', JSON.stringify(named))
    .replace('__HASHED__', JSON.stringify(hashed));
  fs.writeFileSync(path.join(dist, 'sw.js'), sw);
  return { version, count: all.length };
}

/** dist-zip/maths3d-cours.zip: the site, its server, and how to start it. */
export async function writeZip() {
  const { zipSync } = await import('fflate');
  const entries = {};
  for (const f of files(dist)) entries[`maths3d-cours/site/${f}`] = fs.readFileSync(path.join(dist, f));
  entries['maths3d-cours/serveur.mjs'] = fs.readFileSync(path.join(root, 'scripts/serve.mjs'));
  entries['maths3d-cours/LISEZMOI.txt'] = Buffer.from(
    [
      'Maths 3D — le cours, pour une salle sans réseau',
      '',
      'Avec Node.js (version 18 ou plus) :',
      '    node serveur.mjs',
      'puis ouvrez l’adresse affichée (http://127.0.0.1:4321/).',
      '',
      'Autre port :  node serveur.mjs --port 8080',
      'Sans Node.js, avec Python 3 :  cd site && python3 -m http.server 4321',
      '',
      'Le site fonctionne ensuite hors ligne : il ne contacte aucun autre serveur.',
      '',
    ].join('\n'),
  );
  fs.mkdirSync(path.join(root, 'dist-zip'), { recursive: true });
  const out = path.join(root, 'dist-zip/maths3d-cours.zip');
  fs.writeFileSync(out, zipSync(entries, { level: 9 }));
  return out;
}

/**
 * dist/maths3d-cours.pdf (course-pdf.mjs) and the home page's link that says its size. Skipped,
 * and the links to it taken out, for a test build elsewhere (MATHS3D_OUT: the sub-path and
 * content tests check the site, not the PDF, and their build time is budgeted) or without Chromium.
 */
export async function buildCoursePdf(base) {
  const why = process.env.MATHS3D_OUT ? 'construction de test (MATHS3D_OUT)' : fs.existsSync(CHROMIUM) ? null : `${CHROMIUM} absent`;
  if (why) {
    console.log(`\n▶ PDF du cours non écrit : ${why} ; les liens vers lui sont retirés`);
    linkCoursePdf(dist, null);
    return null;
  }
  console.log('\n▶ PDF du cours (Chromium)');
  const pdf = await writeCoursePdf(dist, base);
  linkCoursePdf(dist, pdf);
  console.log(`✓ ${PDF_NAME} : ${pdfFacts(pdf.pages, pdf.bytes)}, ${pdf.entries} entrées au sommaire (${(pdf.ms / 1000).toFixed(1)} s)`);
  return pdf;
}

export async function buildSite() {
  const base = process.env.BASE_PATH ?? '/';
  // Astro caches rendered lessons; the widgets' static HTML and the computed values depend on
  // code it does not track (models, the core), so every build renders from scratch.
  fs.rmSync(path.join(root, '.cache/astro'), { recursive: true, force: true });
  step(`astro build (base ${base})`, () => run('npx', ['astro', 'build', '--silent']));
  // built outside the project, Astro leaves its content-layer files in the output: not site files
  if (process.env.MATHS3D_OUT) {
    for (const f of ['collections', 'content-assets.mjs', 'content-modules.mjs'])
      fs.rmSync(path.join(dist, f), { recursive: true, force: true });
  }
  await buildCoursePdf(base.endsWith('/') ? base : `${base}/`);
  // the search index, before the worker: precached, and part of its version
  const search = await writeSearchIndex(dist);
  console.log(
    `  index de recherche : ${search.pages} pages, ${search.files} fichiers, ${(search.bytes / 1024).toFixed(0)} Kio (${(search.gzipped / 1024).toFixed(0)} Kio gzip)`,
  );
  const sw = writeServiceWorker(base.endsWith('/') ? base : `${base}/`);
  console.log(`  service worker ${sw.version}: ${sw.count} fichiers précachés`);
  if (process.env.MATHS3D_OUT) return;
  const zip = await writeZip();
  console.log(`  ${path.relative(root, zip)}: ${(fs.statSync(zip).size / 1024).toFixed(0)} Kio`);
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const { setup } = await import('./setup.mjs');
  const { buildWasm } = await import('./build-wasm.mjs');
  setup();
  buildWasm();
  await buildSite();
}
