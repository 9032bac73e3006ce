// The whole course as one PDF (dist/maths3d-cours.pdf, written by `npm run build`), read back as
// a reader's PDF viewer would show it: pdfinfo for its pages, pdftotext (poppler-utils, which
// `npm test` installs) for its text. Every lesson starts on the page its table of contents
// gives, in order, under its title; every page says « page n sur N »; the formulas are drawn,
// not left as TeX; the widgets are printed with the readouts the build computed; the home page
// links to it with its real length and weight; the offline cache leaves it out.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { rawTex, textLeaks } from '../e2e/visible-text';
import { builtPages, dist, lessonsInOrder } from '../helpers/lessons';

const pdf = path.join(dist, 'maths3d-cours.pdf');

function poppler(cmd: string, args: string[]): string {
  const r = spawnSync(
    cmd,
    [...args, pdf, '-'].filter((a) => !(cmd === 'pdfinfo' && a === '-')),
    { encoding: 'utf8', maxBuffer: 64 << 20 },
  );
  expect(r.error, `${cmd} is installed (npm test installs poppler-utils)`).toBeUndefined();
  expect(r.status, `${cmd} reads ${pdf}: ${r.stderr}`).toBe(0);
  return r.stdout;
}

/** Spaces (no-break ones too) and line ends as one space. */
const norm = (s: string) => s.replace(/\s+/g, ' ').trim();
const escapeRe = (s: string) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

const lessons = lessonsInOrder();
/** The lesson pages of the built site (not their slides, not the self-tests). */
const lessonPages = builtPages().filter((p) => /^chapitre-\d+\/[^/]+\/index\.html$/.test(p) && !p.includes('auto-evaluation'));

/** A readout of a widget as the built lesson page writes it (the state it starts in). */
function builtReadout(page: string, instance: string, key: string): string {
  const html = fs.readFileSync(path.join(dist, page), 'utf8');
  const figure = html.slice(html.indexOf(`data-instance="${instance}"`));
  const value = figure.match(new RegExp(`<dd data-key="${key}"[^>]*>([^<]+)</dd>`))?.[1];
  expect(value, `${page}: the readout ${key} of ${instance}`).toBeTruthy();
  return value!.replace(/&#x27;/g, '’');
}

let pages: string[];
let count: number;
/** Page (from 1) on which lesson i (from 0) starts, found in the PDF's text. */
let starts: number[];

beforeAll(() => {
  expect(fs.existsSync(pdf), `${pdf} (npm run build writes it)`).toBe(true);
  count = Number(poppler('pdfinfo', []).match(/^Pages:\s+(\d+)/m)?.[1]);
  pages = poppler('pdftotext', []).split('\f').slice(0, count);
  starts = [];
  let from = 0;
  for (const [i, l] of lessons.entries()) {
    const head = norm(`LEÇON ${i + 1} ${l.title}`);
    const at = pages.findIndex((p, k) => k >= from && norm(p).includes(head));
    starts.push(at + 1);
    from = Math.max(from, at + 1);
  }
});

describe('the course as one PDF', () => {
  it('has A4 pages, at least one a lesson of the built site', () => {
    const info = poppler('pdfinfo', []);
    expect(info, 'pdfinfo: A4').toMatch(/^Page size:\s+595\.\d+ x 842\.\d+ pts \(A4\)/m);
    expect(lessonPages.length, 'lesson pages in dist/ against lessons in content/').toBe(lessons.length);
    expect(count, `pages of the PDF for ${lessonPages.length} lessons`).toBeGreaterThanOrEqual(lessonPages.length);
    console.log(`${path.basename(pdf)} : ${count} pages, ${(fs.statSync(pdf).size / 1e6).toFixed(2)} Mo, ${lessons.length} leçons`);
  });

  it('starts every lesson, in order, on a page of its own under « Leçon n » and its title', () => {
    const where = lessons.map((l, i) => `${i + 1}. ${l.title} → page ${starts[i] || 'introuvable'}`);
    expect(
      starts.every((p) => p > 0),
      where.join('\n'),
    ).toBe(true);
    expect(
      starts.every((p, i) => i === 0 || p > starts[i - 1]),
      `in order:\n${where.join('\n')}`,
    ).toBe(true);
  });

  it('opens with a table of contents that gives each lesson the page it starts on', () => {
    const layout = poppler('pdftotext', ['-layout', '-l', String(Math.max(1, starts[0] - 1))]);
    expect(layout, 'the table of contents').toContain('Sommaire');
    // a title that wraps goes on on the next line, after its page number
    const toc = norm(layout);
    const entry = (title: string, n: number) =>
      new RegExp(`(?:^| )${n}\\. ${norm(title).split(' ').map(escapeRe).join(' (?:(\\d+) )?')}(?: (\\d+))?(?: |$)`);
    const listed = lessons.map((l, i) =>
      Number(
        toc
          .match(entry(l.title, i + 1))
          ?.slice(1)
          .find(Boolean),
      ),
    );
    expect(listed, 'pages the table of contents gives, lesson by lesson').toEqual(starts);
    for (const c of ['Chapitre 1 : Coordonnées polaires', 'Chapitre 2 : Rotations et orientation en 3D']) expect(toc).toContain(c);
  });

  it('links each entry of its table to where it leads, and nothing to the build’s localhost', () => {
    const raw = fs.readFileSync(pdf).toString('latin1');
    const inside = [...raw.matchAll(/\/Subtype \/Link[^>]*?\/Dest \/([^\s>]+)/g)].map((m) => m[1]);
    const outside = [...raw.matchAll(/\/URI \(([^)]*)\)/g)].map((m) => m[1]);
    for (const [i, slug] of lessons.map((l) => l.slug).entries()) {
      expect(inside, `a link to lesson ${i + 1} (${slug})`).toContain(slug.replace('/', '-'));
    }
    expect(outside, 'links out of the PDF').toEqual([]);
  });

  it('numbers every page « page n sur N » in its footer', () => {
    const wrong = pages.map((p, i) =>
      norm(p).includes(`page ${i + 1} sur ${count}`) ? null : `page ${i + 1}: « …${norm(p).slice(-60)} »`,
    );
    expect(wrong.filter(Boolean), `footers without « page n sur ${count} »`).toEqual([]);
  });

  it('shows no raw TeX, no [[= and no broken value', () => {
    const text = pages.join('\n');
    expect([...rawTex(text), ...textLeaks(text)]).toEqual([]);
    expect(text.includes('$'), 'a $ in the text (a formula left as TeX)').toBe(false);
  });

  it.each([
    ['chapitre-1/polaires-plan/index.html', 'polaire-2d', 'x'],
    ['chapitre-2/slerp/index.html', 'slerp', 'q'],
  ])('prints the widget of %s (%s) with its readout %s, as the build computed it', (page, instance, key) => {
    const value = builtReadout(page, instance, key);
    const slug = page.replace(/\/index\.html$/, '');
    const i = lessons.findIndex((l) => l.slug === slug);
    expect(i, `the lesson ${slug}`).toBeGreaterThanOrEqual(0);
    const own = pages
      .slice(starts[i] - 1, (starts[i + 1] ?? count + 1) - 1)
      .map(norm)
      .join(' ');
    expect(own, `the pages of ${slug} hold the readout « ${value} »`).toContain(norm(value));
  });

  it('is linked from the home page with its real pages and size, and not precached', () => {
    const home = fs.readFileSync(path.join(dist, 'index.html'), 'utf8');
    // megabytes (10⁶ bytes) with at most one decimal, a decimal comma: « 1,9 Mo », « 2 Mo »
    const size = `${String(Number((fs.statSync(pdf).size / 1e6).toFixed(1))).replace('.', ',')}\u00a0Mo`;
    expect(home, 'the home page links to the PDF').toMatch(/href="\/maths3d-cours\.pdf"/);
    expect(home, 'the link says the PDF’s length and weight').toContain(
      `Télécharger le cours complet (PDF<span data-pdf-facts>, ${count}\u00a0pages, ${size}</span>)`,
    );
    expect(home, 'and the one-page version').toMatch(/href="\/cours-complet\/"/);
    expect(fs.readFileSync(path.join(dist, 'sw.js'), 'utf8'), 'the service worker leaves the PDF out').not.toContain('maths3d-cours.pdf');
  });
});
