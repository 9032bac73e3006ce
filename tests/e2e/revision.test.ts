// The revision pages: the aide-mémoire prints on exactly two A4 pages; a lesson's glossary link
// opens the glossary on its term; screenshots of both pages, phone and desktop, both themes.
// (axe, console, requests and text of both pages: tests/e2e/pages.test.ts, which visits every built page.)
import fs from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { newPage, openSite, pdfPages, type Site } from './browser';
import { AIDE_MEMOIRE_GROUPS } from '../helpers/lessons';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

describe('the aide-mémoire', () => {
  it('prints on exactly two A4 pages, every formula group on paper', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(`${site.url}/aide-memoire/`, { waitUntil: 'networkidle' });
    await page.emulateMedia({ media: 'print' });
    const groups = await page.locator('.aide-memoire h2').allTextContents();
    expect(groups, 'the formula groups').toEqual(AIDE_MEMOIRE_GROUPS);
    expect(await page.locator('.site-header').isVisible(), 'the site header is not printed').toBe(false);
    const pdf = await page.pdf({ preferCSSPageSize: true, printBackground: true });
    fs.mkdirSync('tests/.artifacts', { recursive: true });
    fs.writeFileSync('tests/.artifacts/aide-memoire.pdf', pdf);
    expect(pdfPages(pdf), 'pages A4 de l’aide-mémoire imprimé').toBe(2);
    expect(w.errors).toEqual([]);
    await context.close();
  });
});

describe('a lesson’s glossary link', () => {
  it('opens the glossary on its term, in view', async () => {
    const { context, page, w } = await newPage(site, { viewport: { width: 390, height: 844 } });
    await page.goto(`${site.url}/chapitre-2/quaternions/`, { waitUntil: 'networkidle' });
    const link = page.locator('a.lien-glossaire', { hasText: 'demi-angle' }).first();
    expect(await link.getAttribute('href')).toBe('/glossaire/#demi-angle');
    await link.scrollIntoViewIfNeeded();
    await link.click();
    await page.waitForURL('**/glossaire/#demi-angle');
    const term = page.locator('#demi-angle');
    expect(await term.locator('dt').textContent()).toBe('demi-angle');
    const box = await term.boundingBox();
    expect(box && box.y >= 0 && box.y < 844, `the term is on screen (y = ${box?.y})`).toBe(true);
    expect(w.errors).toEqual([]);
    await context.close();
  });
});

describe('screenshots', () => {
  it.each([
    ['/glossaire/', 'glossaire'],
    ['/aide-memoire/', 'aide-memoire'],
  ])('%s at 390 and 1280 px, light and dark', async (url, name) => {
    for (const width of [390, 1280])
      for (const scheme of ['light', 'dark'] as const) {
        const { context, page } = await newPage(site, { viewport: { width, height: width === 390 ? 844 : 900 }, colorScheme: scheme });
        await page.goto(site.url + url, { waitUntil: 'networkidle' });
        const wide = await page.evaluate(() => document.documentElement.scrollWidth - innerWidth);
        expect(wide, `${url} défile de côté à ${width} px`).toBeLessThanOrEqual(0);
        await page.screenshot({ path: `tests/.artifacts/${name}-${width}-${scheme}.png` });
        await context.close();
      }
  });
});
