import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { builtPages, pageUrl } from '../helpers/lessons';
import { visibleTextProblems } from './visible-text';
import { newPage, openSite, scrollThrough, stagePixels, waitLive, type Site, axeViolations, COLOUR_RULES } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

// the slide pages show one slide, and one widget, at a time: tests/e2e/slides.test.ts covers them
// (the 404 page at an address that does not exist, with its status; each figure page, made for
// another site's frame, is visited once by embeds.test.ts, with the same checks and its own)
// (the whole course on one page, 240 000 px of every lesson again, has its own, lighter visit:
// tests/e2e/course-print.test.ts)
const pages = builtPages()
  .filter((p) => !p.includes('/diapos/') && !p.startsWith('figure/') && !p.startsWith('cours-complet/'))
  .map((p) => (p === '404.html' ? '/cette-page-nexiste-pas/' : pageUrl(p)));

/**
 * Each section laid out only near the screen (global.css: content-visibility) against the height
 * it is given until then (`--cv-h`, sections.mjs): the real height must not exceed it, or a tool
 * that measures the page whole (axe, Lighthouse) finds it lying over the next one.
 */
async function overgrownSections(page: import('playwright-core').Page): Promise<string[]> {
  return page.evaluate(() => {
    const out: string[] = [];
    for (const el of document.querySelectorAll<HTMLElement>('.lesson-section, .lesson > .quiz')) {
      const style = getComputedStyle(el);
      if (style.contentVisibility !== 'auto') continue;
      // the placeholder height the stylesheet derives from --cv-h at this width (« auto 5100px »)
      const estimate = Number.parseFloat(style.containIntrinsicHeight.replace('auto', ''));
      el.style.contentVisibility = 'visible';
      const real = el.getBoundingClientRect().height;
      el.style.contentVisibility = '';
      // a section's heading, or the first words of a chunk that continues one
      const title = (el.querySelector('h2, h3')?.textContent ?? el.textContent ?? '').trim().slice(0, 40);
      if (!(real <= estimate))
        out.push(`« ${title} » : ${Math.round(real)} px pour ${Math.round(estimate)} px prévus (${innerWidth} px de large)`);
    }
    return out;
  });
}

describe('every page', () => {
  // one visit a page: its widgets, its console, its requests, its text, its sections, then axe in both themes
  it.each(pages)(
    '%s loads, runs its widgets, logs no error, asks no other origin, shows no raw value; no axe violation, light and dark',
    async (url) => {
      const { context, page, w } = await newPage(site);
      const response = await page.goto(site.url + url, { waitUntil: 'networkidle' });
      expect(response?.status(), `HTTP status of ${url}`).toBe(url.includes('nexiste-pas') ? 404 : 200);
      await scrollThrough(page);
      // the lesson's figures (an exercise's answer and comparison figures are tested in exercises.test.ts);
      // the whole course (/cours-complet/) shows them as posters: no widget code, no WebGL context
      const postersOnly = (await page.locator('[data-posters-only]').count()) > 0;
      const ids = await page.$$eval('figure.widget[data-widget]:not([data-hash="off"])', (fs) =>
        fs.map((f) => (f as HTMLElement).dataset.instance!),
      );
      if (postersOnly) {
        const live = await page.evaluate(() => ({
          canvases: document.querySelectorAll('canvas').length,
          live: document.querySelectorAll('figure.widget.is-live').length,
          posters: document.querySelectorAll('figure.widget .widget-poster svg').length,
          wasm: performance.getEntriesByType('resource').filter((r) => r.name.endsWith('.wasm')).length,
        }));
        expect(live, `${url}: ${ids.length} figures as posters, none live, no canvas, no core loaded`).toEqual({
          canvases: 0,
          live: 0,
          posters: ids.length,
          wasm: 0,
        });
      } else for (const id of ids) await waitLive(page, id);
      await page.waitForTimeout(300);
      // (the 404 page's own status is logged as a failed load: that one is expected)
      const missing = url.includes('nexiste-pas');
      const errors = w.errors.filter((e) => !(missing && e.includes('status of 404')));
      expect(errors, `erreurs de console sur ${url}`).toEqual([]);
      expect(w.external, `requêtes vers d’autres origines sur ${url}`).toEqual([]);
      expect(await visibleTextProblems(page), `${url} : ce que lit l’étudiant`).toEqual([]);
      expect(await overgrownSections(page), `sections plus hautes que prévu sur ${url}`).toEqual([]);
      for (const width of [360, 412]) {
        await page.setViewportSize({ width, height: 800 });
        expect(await overgrownSections(page), `sections plus hautes que prévu sur ${url}`).toEqual([]);
        // nothing wider than a phone: a sideways scroll also pushes a pinned figure off the screen
        const wide = await page.evaluate(() => ({ page: document.documentElement.scrollWidth, screen: innerWidth }));
        expect(wide.page, `${url} défile de côté à ${width} px`).toBeLessThanOrEqual(wide.screen);
      }
      await page.setViewportSize({ width: 1280, height: 900 });
      // axe is injected by evaluate once the page's CSP refuses its script tag (an error, logged after the checks above);
      // every rule in the light theme, then again in the dark one the rules that read colours
      for (const scheme of ['light', 'dark'] as const) {
        await page.emulateMedia({ colorScheme: scheme });
        await page.waitForTimeout(150);
        expect(await axeViolations(page, [], scheme === 'dark' ? COLOUR_RULES : undefined), `axe (${scheme}) sur ${url}`).toEqual([]);
      }
      await context.close();
    },
  );
});

describe('every widget draws', () => {
  const widgets = [
    ['polaire-2d', '/chapitre-1/polaires-plan/'],
    ['euler-conventions', '/chapitre-2/angles-euler/'],
    ['slerp', '/chapitre-2/slerp/'],
  ];
  it.each(widgets)('%s: its canvas shows a drawing, not a blank or black square', async (id, url) => {
    const { context, page } = await newPage(site);
    await page.goto(site.url + url, { waitUntil: 'networkidle' });
    await waitLive(page, id);
    // the poster is hidden once live: these pixels are WebGL's
    expect(await page.locator(`figure[data-instance="${id}"] .widget-poster`).isVisible()).toBe(false);
    const { ink, colors } = await stagePixels(page, id);
    expect(ink, `${id}: share of drawn pixels`).toBeGreaterThan(0.01);
    expect(ink, `${id}: share of drawn pixels (a black or uniform canvas fails)`).toBeLessThan(0.9);
    expect(colors, `${id}: distinct colours`).toBeGreaterThan(12);
    await page.locator(`figure[data-instance="${id}"]`).screenshot({ path: `tests/.artifacts/${id}.png` });
    await context.close();
  });
});

describe('self-checks (« Vérifiez-vous »)', () => {
  it('hide their answer on screen until asked, with the keyboard too, and print it unfolded', async () => {
    const { context, page } = await newPage(site);
    await page.goto(`${site.url}/chapitre-1/polaires-plan/`, { waitUntil: 'networkidle' });
    const answer = page.locator('.verifiez-reponse').first();
    const body = answer.locator('summary + *');
    expect(await answer.locator('summary').isVisible(), 'the « Voir la réponse » button is shown').toBe(true);
    expect(await body.isVisible(), 'the answer is folded on screen').toBe(false);
    await answer.locator('summary').focus();
    await page.keyboard.press('Enter');
    expect(await body.isVisible(), 'Enter on the summary unfolds the answer').toBe(true);

    const printed = await context.newPage();
    await printed.goto(`${site.url}/chapitre-1/polaires-plan/`, { waitUntil: 'networkidle' });
    await printed.emulateMedia({ media: 'print' });
    const all = printed.locator('.verifiez-reponse summary + *');
    const n = await all.count();
    expect(n, 'the page has self-checks').toBeGreaterThan(0);
    for (let i = 0; i < n; i++) expect(await all.nth(i).isVisible(), `printed answer ${i + 1} of ${n} is shown, unfolded`).toBe(true);
    await context.close();
  });
});

describe('formulas wider than a phone', () => {
  it('are keyboard-reachable (a tab stop, named) once shown, and only those; a wider window takes the stop back', async () => {
    const { context, page, w } = await newPage(site, { viewport: { width: 320, height: 640 } });
    await page.goto(`${site.url}/chapitre-2/angles-euler/`, { waitUntil: 'networkidle' });
    // a formula is measured when the reader gets near it (the sections far down are not even laid out)
    const visit = async () => {
      const n = await page.locator('.lesson .katex-display').count();
      // a section laid out as it comes near changes its height: scroll again until the formula is in view
      for (let i = 0; i < n; i++) {
        const formula = page.locator('.lesson .katex-display').nth(i);
        for (let k = 0; k < 10; k++) {
          await formula.evaluate((el) => el.scrollIntoView({ block: 'center' }));
          await page.waitForTimeout(80);
          if (await formula.evaluate((el) => Math.abs(el.getBoundingClientRect().top - innerHeight / 2) < innerHeight / 2)) break;
        }
      }
      await page.waitForTimeout(400);
    };
    await visit();
    const read = () =>
      page.evaluate(() =>
        [...document.querySelectorAll<HTMLElement>('.lesson .katex-display')]
          .filter((el) => el.getClientRects().length > 0)
          .map((el) => ({
            wide: el.scrollWidth > el.clientWidth + 1,
            stop: el.tabIndex === 0 && el.getAttribute('role') === 'group' && !!el.getAttribute('aria-label'),
          })),
      );
    const narrow = await read();
    expect(narrow.filter((f) => f.wide).length, 'some formulas overflow at 320 px').toBeGreaterThan(0);
    expect(narrow.filter((f) => f.wide !== f.stop)).toEqual([]);
    await page.setViewportSize({ width: 1600, height: 900 });
    await visit();
    const wide = await read();
    expect(wide.filter((f) => f.wide !== f.stop)).toEqual([]);
    expect(wide.filter((f) => f.stop).length).toBeLessThan(narrow.filter((f) => f.stop).length);
    expect(w.errors).toEqual([]);
    await context.close();
  });
});
