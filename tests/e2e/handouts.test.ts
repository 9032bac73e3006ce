// The handout of every lesson (`<lesson>/diapos/polycopie/`), printed by Chromium: as many
// PDF pages as the layout rule of web/slides/handout.ts gives for its slides (a third of a
// page each, a half or a whole page when the notes need it, more pages for longer notes; pages filled in order up to six
// sixths), each slide and its notes within one page, and the widgets printed in the state of
// the URL hash.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { builtPages, pageUrl } from '../helpers/lessons';
import { newPage, openSite, pdfPages, type Site } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

const handouts = builtPages()
  .filter((p) => p.endsWith('/diapos/polycopie/index.html'))
  .map(pageUrl);
// the lessons (a chapter's self-test page has no slides)
const lessons = builtPages()
  .filter((p) => /^chapitre-\d+\/[^/]+\/index\.html$/.test(p) && !p.includes('/auto-evaluation/'))
  .map(pageUrl);

/** The rule, written again here: sixths of a page by row kind, pages filled in order. */
const UNITS: Record<string, number> = { tiers: 2, moitie: 3, page: 6, suite: 6 };
function expectedPages(rows: string[]): number {
  let pages = 0;
  let used = 6;
  for (const r of rows) {
    const u = UNITS[r];
    if (u === undefined) throw new Error(`type de rangée inconnu : ${r}`);
    if (used + u > 6) {
      pages++;
      used = 0;
    }
    used += u;
  }
  return pages;
}

/** A4 less the @page margins (14 mm top, 16 mm bottom), in CSS pixels. */
const PAGE_HEIGHT_PX = ((297 - 30) * 96) / 25.4;

async function open(page: Page, url: string): Promise<void> {
  await page.goto(site.url + url);
  await page.locator('[data-handout][data-ready]').waitFor({ timeout: 30_000 });
}

/**
 * The handout as laid out and as printed: the page count the rule gives for its rows, on
 * screen and in Chromium's PDF; every page within A4, every slide within its page, no notes and
 * no slide cut.
 */
async function checkPrint(page: Page, url: string): Promise<void> {
  const layout = await page.evaluate(() => ({
    total: Number(document.querySelector<HTMLElement>('[data-handout]')!.dataset.total),
    rows: [...document.querySelectorAll<HTMLElement>('.handout-slide')].map((s) => s.dataset.row ?? ''),
    slides: document.querySelectorAll('.handout-slide:not(.handout-suite)').length,
    sheets: document.querySelectorAll('.handout-sheet').length,
  }));
  expect(layout.slides, 'every slide is on the handout').toBe(layout.total);
  const expected = expectedPages(layout.rows);
  expect(layout.sheets, `pages laid out for rows ${layout.rows.join(',')}`).toBe(expected);

  await page.emulateMedia({ media: 'print' });
  const problems = await page.evaluate((pageHeight) => {
    const out: string[] = [];
    for (const [i, sheet] of [...document.querySelectorAll<HTMLElement>('.handout-sheet')].entries()) {
      const r = sheet.getBoundingClientRect();
      if (r.height > pageHeight) out.push(`page ${i + 1} : ${r.height.toFixed(1)} px > ${pageHeight.toFixed(1)} px`);
      for (const slide of sheet.querySelectorAll<HTMLElement>('.handout-slide')) {
        const s = slide.getBoundingClientRect();
        const n = slide.dataset.n;
        if (s.top < r.top - 0.5 || s.bottom > r.bottom + 0.5) out.push(`diapositive ${n} déborde de la page ${i + 1}`);
        const notes = slide.querySelector<HTMLElement>('.handout-notes')!;
        if (notes.scrollHeight > notes.clientHeight + 1) out.push(`notes de la diapositive ${n} coupées`);
        const inner = slide.querySelector<HTMLElement>('.handout-stage-inner');
        if (!inner) continue; // a page of notes going on
        const scale = new DOMMatrix(getComputedStyle(inner).transform).a;
        if (inner.scrollHeight * scale > 720.5) out.push(`diapositive ${n} coupée dans son cadre`);
      }
    }
    return out;
  }, PAGE_HEIGHT_PX);
  expect(problems).toEqual([]);

  const pdf = await page.pdf({ preferCSSPageSize: true, printBackground: true });
  expect(pdfPages(pdf), `pages du PDF de ${url} (${layout.total} diapositives, rangées ${layout.rows.join(',')})`).toBe(expected);
  await page.emulateMedia({ media: 'screen' });
}

describe('handouts', () => {
  it('exist for every lesson', () => {
    expect(handouts.length, `polycopiés ${handouts.join(', ')} pour les leçons ${lessons.join(', ')}`).toBe(lessons.length);
    for (const l of lessons) expect(handouts).toContain(`${l}diapos/polycopie/`);
  });

  it.each(handouts)('%s prints as many pages as its slides and the rule give, none cut', async (url) => {
    const { context, page, w } = await newPage(site);
    await open(page, url);
    await checkPrint(page, url);
    expect(w.errors).toEqual([]);
    expect(w.external).toEqual([]);
    await context.close();
  });

  it('gives long notes half a page or a whole one, then further pages between paragraphs, and still cuts nothing', async () => {
    const url = '/chapitre-2/slerp/diapos/polycopie/';
    const { context, page, w } = await newPage(site);
    // speaker notes of three lengths, put into the built page before it loads
    const sentence = 'Faire varier t devant la salle, puis demander ce que devient l’angle ω quand q₁ change de signe. ';
    // n paragraphs of one sentence: a third of a page holds 5, half a page 8, a full page 25
    const notes = (n: number) => `<aside class="notes-orateur">${`<p>${sentence}</p>`.repeat(n)}</aside>`;
    const lengths: Record<number, number> = { 2: 7, 4: 15, 6: 60 };
    await page.route(`${site.url}${url}`, async (route) => {
      const res = await route.fetch();
      let html = await res.text();
      // the notes of slides 2, 4 and 6 (written or not in the lesson) replaced by ours
      for (const [n, count] of Object.entries(lengths)) {
        html = html.replace(
          new RegExp(`(<article class="handout-slide" data-n="${n}"[\\s\\S]*?<div class="handout-notes">)[\\s\\S]*?(</div>\\s*</article>)`),
          (_m, open: string, close: string) => `${open}${notes(count)}${close}`,
        );
      }
      await route.fulfill({ response: res, body: html });
    });
    await open(page, url);
    const rows = await page.$$eval('.handout-slide', (s) =>
      s.map((e) => `${(e as HTMLElement).dataset.n}:${(e as HTMLElement).dataset.row}`),
    );
    const ours = rows.filter((r) => ['2', '4', '6'].includes(r.split(':')[0]));
    expect(ours.slice(0, 3), 'rows of the slides given notes').toEqual(['2:moitie', '4:page', '6:page']);
    const more = ours.slice(3);
    expect(more.length, 'the longest notes go on over more pages').toBeGreaterThan(0);
    expect(
      more.every((r) => r === '6:suite'),
      `pages of notes going on: ${more}`,
    ).toBe(true);
    const shrunk = await page.$eval('.handout-slide[data-n="6"] .handout-notes', (n) => (n as HTMLElement).style.fontSize);
    expect(shrunk, 'the longest notes are set smaller before going on over a page').toBe('80%');
    await checkPrint(page, url);
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('prints a widget in the state of the URL hash (multi-widget form), and says so when a part is bad', async () => {
    const { context, page, w } = await newPage(site);
    await open(page, '/chapitre-2/slerp/diapos/polycopie/#slerp.t=0.8&slerp.way=long');
    await page.emulateMedia({ media: 'print' });
    const fig = page.locator('figure[data-handout-widget="slerp"]');
    expect(await fig.locator('[data-key="t"]').textContent(), 'the readout of t').toBe('0,80');
    expect(await fig.locator('.widget-poster svg').getAttribute('aria-label'), 'the poster drawn for t = 0,8').toContain('t = 0,8 ');
    expect(await fig.locator('.widget-poster').isVisible(), 'the poster prints').toBe(true);
    expect(await fig.locator('.widget-controls').isVisible(), 'the controls do not').toBe(false);
    expect(await page.locator('.handout-head').isVisible(), 'the screen chrome does not print').toBe(false);

    await page.emulateMedia({ media: 'screen' });
    await page.goto('about:blank');
    await open(page, '/chapitre-2/slerp/diapos/polycopie/#slerp.t=7&inconnue.x=1');
    const notice = page.locator('.handout-notice');
    expect(await notice.isVisible()).toBe(true);
    expect(await notice.textContent()).toMatch(/«\u00a0slerp\u00a0».*«\u00a0inconnue\u00a0»/);
    expect(await page.locator('figure[data-handout-widget="slerp"] [data-key="t"]').textContent(), 'the starting state').toBe('0,35');
    expect(w.errors).toEqual([]);
    await context.close();
  });
});
