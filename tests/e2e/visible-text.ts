// What a student reads, in Chromium: the visible text (innerText) of a page shows no build syntax
// (`[[=`), no broken value (NaN, undefined, Infinity, [object Object]) and no raw TeX (`\frac`,
// `\mathbf`, `\begin`, `$$`…), once the widgets have come alive. KaTeX's TeX annotation is hidden
// (not visible text), so a formula that rendered does not count; one that did not render does
// (tests/e2e/text.test.ts checks that premise). Used by pages.test.ts on every page.
import type { Page } from 'playwright-core';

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

/** A text's build syntax left and broken values, one line each (empty: none). */
export function textLeaks(text: string): string[] {
  return LEAKS.flatMap(([what, re]) => find(text, re).map((hit) => `${what}: « ${hit} »`));
}

/** A text's raw TeX (a formula that did not render), one line each (empty: none). */
export function rawTex(text: string): string[] {
  return RAW_TEX.flatMap(([what, re]) => find(text, re).map((hit) => `raw TeX ${what}: « ${hit} »`));
}

/** What is wrong in the page's visible text, one line each (empty: nothing). */
export async function visibleTextProblems(page: Page): Promise<string[]> {
  const text = await page.evaluate(() => document.body.innerText);
  const problems: string[] = [];
  if (text.length <= 100) problems.push(`la page ne montre presque pas de texte (${text.length} caractères)`);
  problems.push(...textLeaks(text));
  // code may show TeX on purpose: the TeX check reads the text without code
  const prose = await page.evaluate(() => {
    const hidden = [...document.querySelectorAll<HTMLElement>('code, pre, kbd, samp')];
    for (const el of hidden) el.style.display = 'none';
    const text = document.body.innerText;
    for (const el of hidden) el.style.display = '';
    return text;
  });
  problems.push(...rawTex(prose));
  return problems;
}
