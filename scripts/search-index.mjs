// The site's search index: Pagefind, run on the built site (after `astro build`, before the
// service worker, which then precaches the index and hashes it into its version), through its
// Node API: errors come back as values (the build fails with them), no shell or CLI flags to
// quote, and custom records (a glossary, later) can be added in the same call.
// Only the lessons are indexed (`data-pagefind-body` on their article): not the home page, not
// the slides, not the figure pages, not the 404, not the self-test pages (exercises drawn from a
// seed, whose statements repeat the lessons' words and would rank above the sections that teach).
// The lessons' pages are `lang="fr"`: Pagefind stems them in French.
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { files } from './lib.mjs';

/**
 * What is noise to a search, inside a lesson (Pagefind's `excludeSelectors`, the same as
 * `data-pagefind-ignore` on each of these elements, without the bytes in every page): KaTeX's
 * output (its MathML and its TeX annotations), a widget's stage, controls and readouts (its
 * caption stays), the quiz's exercise cards, the speaker notes, and the page's own links.
 */
export const NOT_INDEXED = [
  '.katex',
  '.widget-body',
  '.widget-status',
  '.widget-note',
  '.quiz',
  '.notes-orateur',
  '.lesson-slides',
  '.prev-next',
];

/** Pagefind's files that the site does not use (its ready-made UIs): not written out. */
const UNUSED = /^pagefind-(ui|modular-ui|component-ui|highlight)\b/;

/**
 * Indexes the built site in `dist` into `dist/pagefind/`; returns the pages indexed and the
 * index's size (files, bytes, bytes gzipped). Throws, with Pagefind's messages, if it fails.
 * @param {string} dist
 */
export async function writeSearchIndex(dist) {
  const pagefind = await import('pagefind');
  const out = path.join(dist, 'pagefind');
  fs.rmSync(out, { recursive: true, force: true });
  try {
    const { index, errors } = await pagefind.createIndex({ excludeSelectors: NOT_INDEXED });
    if (!index) throw new Error(`Pagefind : ${errors.join(' ; ')}`);
    const added = await index.addDirectory({ path: dist });
    if (added.errors.length) throw new Error(`Pagefind : ${added.errors.join(' ; ')}`);
    const written = await index.writeFiles({ outputPath: out });
    if (written.errors.length) throw new Error(`Pagefind : ${written.errors.join(' ; ')}`);
    // and the wasm of the languages the site does not have (Pagefind writes `unknown` too)
    const entry = JSON.parse(fs.readFileSync(path.join(out, 'pagefind-entry.json'), 'utf8'));
    const wasm = new Set(Object.values(entry.languages).map((l) => `wasm.${l.wasm}.pagefind`));
    for (const f of fs.readdirSync(out)) {
      if (UNUSED.test(f) || (/^wasm\..+\.pagefind$/.test(f) && !wasm.has(f))) fs.rmSync(path.join(out, f), { recursive: true });
    }
    const all = files(out).map((f) => fs.readFileSync(path.join(out, f)));
    return {
      pages: added.page_count,
      files: all.length,
      bytes: all.reduce((s, b) => s + b.length, 0),
      gzipped: all.reduce((s, b) => s + zlib.gzipSync(b, { level: 9 }).length, 0),
    };
  } finally {
    await pagefind.close();
  }
}
