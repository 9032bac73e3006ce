// The whole course as one PDF (dist/maths3d-cours.pdf): the built site served on localhost
// (serve.mjs), its page /cours-complet/ printed by Debian's Chromium (playwright-core), A4, a
// header and « page n sur N » in the footer. Printed twice: the first print tells on which page
// each entry of the table of contents lands (Chromium writes every link target as a named
// destination, read back here from the PDF itself: no other tool needed), the second carries
// those numbers. Then the home page's link says how many pages and how heavy.
import fs from 'node:fs';
import path from 'node:path';
import { fr } from '../web/format.mjs';
import { CHROMIUM, CHROMIUM_FLAGS } from './chromium.mjs';
import { serve } from './serve.mjs';

export const PDF_NAME = 'maths3d-cours.pdf';
const NBSP = '\u00a0';

/** Chromium's print options: A4, margins that hold the header and footer, backgrounds. */
export const PRINT = {
  format: 'A4',
  // 16 px text at 0,85: about 10 pt on paper
  scale: 0.85,
  printBackground: true,
  displayHeaderFooter: true,
  margin: { top: '16mm', bottom: '16mm', left: '15mm', right: '15mm' },
  headerTemplate:
    '<div style="font: 7.5pt sans-serif; color: #444; width: 100%; padding: 0 15mm; text-align: right;">' +
    'Maths 3D · Coordonnées polaires, rotations et orientation en 3D</div>',
  footerTemplate:
    '<div style="font: 8pt sans-serif; color: #222; width: 100%; text-align: center;">' +
    'page <span class="pageNumber"></span> sur <span class="totalPages"></span></div>',
};

/** PDF name escapes (`#25` is `%`) undone, then the URL encoding Chromium applies to ids. */
const pdfName = (/** @type {string} */ raw) =>
  decodeURIComponent(raw.replace(/#([0-9A-Fa-f]{2})/g, (_, h) => String.fromCharCode(Number.parseInt(h, 16))));

/**
 * What a PDF written by Chromium (Skia) says of its pages: their number, and the page (from 1)
 * of every named destination, that is of every element a link of the page points to. Reads
 * the uncompressed object dictionaries (Skia writes no object streams); throws if the file is
 * not laid out so.
 * @param {Buffer} pdf
 * @returns {{ pages: number, destinations: Map<string, number> }}
 */
export function readPdfOutline(pdf) {
  const text = pdf.toString('latin1');
  /** @type {Map<number, string>} */
  const objects = new Map();
  for (const m of text.matchAll(/(?:^|\n)(\d+) 0 obj\n(<<[\s\S]*?)(?:\nstream\n|\nendobj)/g)) objects.set(Number(m[1]), m[2]);
  const catalog = [...objects.values()].find((o) => o.includes('/Type /Catalog'));
  const ref = (/** @type {string | undefined} */ o, /** @type {string} */ key) => Number(o?.match(new RegExp(`/${key} (\\d+) 0 R`))?.[1]);
  if (!catalog) throw new Error('PDF sans catalogue lisible (objets compressés ?)');
  /** @type {number[]} */
  const order = [];
  const walk = (/** @type {number} */ n) => {
    const o = objects.get(n) ?? '';
    if (!o.includes('/Type /Pages')) return void order.push(n);
    for (const k of (o.match(/\/Kids \[([^\]]*)\]/)?.[1] ?? '').matchAll(/(\d+) 0 R/g)) walk(Number(k[1]));
  };
  walk(ref(catalog, 'Pages'));
  if (order.length === 0) throw new Error('PDF sans pages lisibles');
  const index = new Map(order.map((n, i) => [n, i + 1]));
  const destinations = new Map();
  for (const m of (objects.get(ref(catalog, 'Dests')) ?? '').matchAll(/\/(\S+) \[(\d+) 0 R \/XYZ/g)) {
    destinations.set(pdfName(m[1]), index.get(Number(m[2])));
  }
  return { pages: order.length, destinations };
}

/**
 * In the page, before printing: links out of the page lose their href (in the PDF they would
 * point at this build's localhost), and the formulas their MathML (the PDF is not tagged: its
 * text is the formula as drawn, and the MathML's TeX annotation would land in it as raw TeX).
 */
function paperOnly() {
  for (const a of document.querySelectorAll('a[href]')) if (!a.getAttribute('href')?.startsWith('#')) a.removeAttribute('href');
  for (const m of document.querySelectorAll('.katex-mathml')) m.remove();
}

/** Hides the course for the first print: the same layout and destinations, less to paint (a third faster). */
const UNPAINTED = '.course-print * { visibility: hidden !important; }';

/**
 * In the page: each entry of the table gets the page its target starts on.
 * @param {Record<string, number>} pages  target id → page
 */
function fillPages(pages) {
  for (const a of document.querySelectorAll('.course-toc a[href^="#"]')) {
    const n = pages[decodeURIComponent(a.getAttribute('href')?.slice(1) ?? '')];
    const slot = a.querySelector('[data-toc-page]');
    if (slot && n) slot.textContent = String(n);
  }
}

/**
 * Prints `<base>cours-complet/` of the site in `dist` to dist/maths3d-cours.pdf. Returns the
 * number of pages, the size in bytes, the number of entries of the table, and the time (ms).
 * Throws (in French) if an entry of the table finds no page, or if the numbers moved a page.
 * @param {string} dist
 * @param {string} base  the site's base path, with its final slash
 */
export async function writeCoursePdf(dist, base) {
  const started = Date.now();
  const { chromium } = await import('playwright-core');
  const { server, url } = /** @type {{ server: import('node:http').Server, url: string }} */ (await serve({ dir: dist, port: 0, base }));
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_FLAGS });
  try {
    // the CSP bypassed for the first print's style sheet only: the page loads no script of its own
    const page = await browser.newPage({ colorScheme: 'light', bypassCSP: true });
    await page.goto(new URL('cours-complet/', url).href, { waitUntil: 'load' });
    await page.evaluate(() => document.fonts.ready.then(() => undefined));
    await page.evaluate(paperOnly);
    const hide = await page.addStyleTag({ content: UNPAINTED });
    const first = readPdfOutline(await page.pdf(PRINT));
    await hide.evaluate((el) => el.remove());
    const targets = await page.$$eval('.course-toc a[href^="#"]', (as) =>
      as.map((a) => decodeURIComponent(a.getAttribute('href')?.slice(1) ?? '')),
    );
    const missing = targets.filter((t) => !first.destinations.has(t));
    if (missing.length) throw new Error(`entrées du sommaire sans destination dans le PDF : ${missing.slice(0, 5).join(', ')}`);
    await page.evaluate(fillPages, Object.fromEntries(first.destinations));
    const pdf = await page.pdf(PRINT);
    const second = readPdfOutline(pdf);
    // the numbers take room the first print kept for them: the pages must not have moved
    const moved = targets.filter((t) => second.destinations.get(t) !== first.destinations.get(t));
    if (moved.length) throw new Error(`le sommaire du PDF a décalé les pages de : ${moved.slice(0, 5).join(', ')}`);
    fs.writeFileSync(path.join(dist, PDF_NAME), pdf);
    return { pages: second.pages, bytes: pdf.length, entries: targets.length, ms: Date.now() - started };
  } finally {
    await browser.close();
    await new Promise((r) => server.close(r));
  }
}

/** « 184 pages, 4,2 Mo » (1 Mo = 10⁶ octets, as a file manager says it). */
export const pdfFacts = (/** @type {number} */ pages, /** @type {number} */ bytes) =>
  `${pages}${NBSP}pages, ${fr(bytes / 1e6, 1)}${NBSP}Mo`;

const PDF_PARAGRAPHS = /<p\b[^>]*\bdata-course-pdf\b[^>]*>[\s\S]*?<\/p>/g;

/**
 * The built pages that link to the PDF, once it is written: the home page's link says its
 * pages and size (`<span data-pdf-facts>`); when no PDF was written, the paragraphs with a
 * link to it (`<p data-course-pdf>`) are taken out, so that no link leads nowhere.
 * @param {string} dist
 * @param {{ pages: number, bytes: number } | null} pdf
 */
export function linkCoursePdf(dist, pdf) {
  for (const file of ['index.html', 'cours-complet/index.html']) {
    const f = path.join(dist, file);
    if (!fs.existsSync(f)) continue;
    const html = fs.readFileSync(f, 'utf8');
    const out = pdf
      ? html.replace(/<span data-pdf-facts><\/span>/g, `<span data-pdf-facts>, ${pdfFacts(pdf.pages, pdf.bytes)}</span>`)
      : html.replace(PDF_PARAGRAPHS, '');
    fs.writeFileSync(f, out);
  }
}
