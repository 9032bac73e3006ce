// What a student reads, in Chromium: the visible text (innerText) of every lesson's page, of
// every widget's figure page, of the home page and of the 404 page shows no build syntax (`[[=`), no broken value (NaN,
// undefined, Infinity, [object Object]) and no raw TeX (`\frac`, `\mathbf`, `\begin`, `$$`…),
// once the widgets have come alive. KaTeX's TeX annotation is hidden (not visible text), so a
// formula that rendered does not count; one that did not render does.
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { lessonFiles, root } from '../helpers/lessons';
import { REGISTRY } from '../../web/widgets/registry.mjs';
import { newPage, openSite, scrollThrough, type Site } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

/** `content/chapitre-2/05-angles-euler.md` → `/chapitre-2/angles-euler/`, as the site names it. */
const lessonUrl = (file: string) =>
  `/${path
    .relative(path.join(root, 'content'), file)
    .replace(/\.md$/, '')
    .split(path.sep)
    .map((p) => p.replace(/^\d+-/, ''))
    .join('/')}/`;

const PAGES: [string, string, number][] = [
  ...lessonFiles().map((f) => [path.relative(root, f), lessonUrl(f), 200] as [string, string, number]),
  ...REGISTRY.map((e) => [`the figure page of ${e.id}`, `/figure/${e.id}/`, 200] as [string, string, number]),
  ['the home page', '/', 200],
  ['the 404 page', '/cette-page-nexiste-pas/', 404],
];

const LEAKS: [string, RegExp][] = [
  ['a computed value left as written', /\[\[=/g],
  ['NaN', /\bNaN\b/g],
  ['undefined', /\bundefined\b/g],
  ['Infinity', /\bInfinity\b/g],
  ['[object Object]', /\[object Object\]/g],
];
const RAW_TEX: [string, RegExp][] = [
  ['\\frac', /\\frac\b/g],
  ['\\mathbf', /\\mathbf\b/g],
  ['\\begin', /\\begin\b/g],
  ['\\end{', /\\end\{/g],
  ['a TeX command with an argument', /\\[a-zA-Z]+\{/g],
  ['$$', /\$\$/g],
  ['inline $…$', /\$[^$\s][^$\n]{0,80}\$/g],
];

/** Every match of `re` in `text`, with 30 characters each side. */
function find(text: string, re: RegExp): string[] {
  return [...text.matchAll(re)].map((m) => text.slice(Math.max(0, m.index! - 30), m.index! + m[0].length + 30).replace(/\s+/g, ' '));
}

describe('the visible text of every page', () => {
  it.each(PAGES)('%s (%s): no [[=, NaN, undefined, Infinity, [object Object] or raw TeX', async (label, url, status) => {
    const { context, page } = await newPage(site);
    const response = await page.goto(site.url + url, { waitUntil: 'networkidle' });
    expect(response?.status(), `HTTP status of ${url}`).toBe(status);
    // the widgets write their readouts once they come alive: read the page after that
    await scrollThrough(page);
    await page.waitForTimeout(500);
    const text = await page.evaluate(() => document.body.innerText);
    expect(text.length, `${url} shows some text`).toBeGreaterThan(100);
    const problems: string[] = [];
    for (const [what, re] of LEAKS) for (const hit of find(text, re)) problems.push(`${what}: « ${hit} »`);
    // code may show TeX on purpose: the TeX check reads the text without code
    const prose = await page.evaluate(() => {
      for (const el of document.querySelectorAll<HTMLElement>('code, pre, kbd, samp')) el.style.display = 'none';
      return document.body.innerText;
    });
    for (const [what, re] of RAW_TEX) for (const hit of find(prose, re)) problems.push(`raw TeX ${what}: « ${hit} »`);
    expect(problems, `${label}, ${url}: what a student reads`).toEqual([]);
    await context.close();
  });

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
