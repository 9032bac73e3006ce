import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { builtPages, pageUrl } from '../helpers/lessons';
import { newPage, openSite, scrollThrough, stagePixels, waitLive, type Site, axeViolations } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

// the slide pages show one slide, and one widget, at a time: tests/e2e/slides.test.ts covers them
const pages = builtPages()
  .filter((p) => p !== '404.html' && !p.includes('/diapos/'))
  .map(pageUrl);

describe('every page', () => {
  it.each(pages)('%s loads, runs its widgets, logs no error, asks no other origin', async (url) => {
    const { context, page, w } = await newPage(site);
    await page.goto(site.url + url, { waitUntil: 'networkidle' });
    await scrollThrough(page);
    // the lesson's figures (an exercise's answer and comparison figures are tested in exercises.test.ts)
    const ids = await page.$$eval('figure.widget[data-widget]:not([data-hash="off"])', (fs) =>
      fs.map((f) => (f as HTMLElement).dataset.instance!),
    );
    for (const id of ids) await waitLive(page, id);
    await page.waitForTimeout(300);
    expect(w.errors, `erreurs de console sur ${url}`).toEqual([]);
    expect(w.external, `requêtes vers d’autres origines sur ${url}`).toEqual([]);
    await context.close();
  });

  it.each(pages)('%s has no axe-core violation, light and dark', async (url) => {
    for (const scheme of ['light', 'dark'] as const) {
      const { context, page } = await newPage(site, { bypassCSP: true, colorScheme: scheme });
      await page.goto(site.url + url, { waitUntil: 'networkidle' });
      await scrollThrough(page);
      const violations = await axeViolations(page);
      expect(violations, `axe (${scheme}) sur ${url}`).toEqual([]);
      await context.close();
    }
  });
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
      for (let i = 0; i < n; i++) {
        await page
          .locator('.lesson .katex-display')
          .nth(i)
          .evaluate((el) => el.scrollIntoView({ block: 'center' }));
        await page.waitForTimeout(80);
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
