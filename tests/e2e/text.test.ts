// KaTeX's TeX annotation is in the page but hidden, which the visible-text check of every page
// (visible-text.ts, run by pages.test.ts) relies on.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { newPage, openSite, type Site } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

describe('the visible text', () => {
  it('KaTeX’s TeX annotation is in the page but not in its visible text (what the check relies on)', async () => {
    const { context, page } = await newPage(site);
    await page.goto(`${site.url}/chapitre-2/angles-euler/`, { waitUntil: 'networkidle' });
    const { katex, annotated, visible } = await page.evaluate(() => ({
      katex: document.querySelectorAll('.katex-html').length,
      annotated: document.body.textContent?.includes('\\begin{bmatrix}') ?? false,
      visible: document.body.innerText.includes('\\begin{bmatrix}'),
    }));
    expect(katex, 'KaTeX output on the Euler page').toBeGreaterThan(0);
    expect(annotated, 'a matrix’s TeX (\\begin{bmatrix}) is in the annotations').toBe(true);
    expect(visible, 'the annotation’s TeX is not visible text').toBe(false);
    await context.close();
  });
});
