import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { newPage, openSite, stagePixels, waitLive, type Site, axeViolations } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

const LESSON = '/chapitre-2/angles-euler/';
const KEY = 'maths3d:projecteur';

/** Stores projector settings for the site's origin, before any page of it loads. */
async function store(page: Page, value: string): Promise<void> {
  await page.goto(`${site.url}/favicon.svg`);
  await page.evaluate(([k, v]) => localStorage.setItem(k, v), [KEY, value]);
}

async function openPanel(page: Page): Promise<void> {
  const details = page.locator('[data-projector-settings]');
  if (!(await details.evaluate((d) => (d as HTMLDetailsElement).open))) {
    await details.locator('summary').focus();
    await page.keyboard.press('Enter');
  }
  await page.locator('[data-projector-theme]:not([disabled])').waitFor();
}

// ——— contrast, WCAG 2.x relative luminance ———
type RGBA = [number, number, number, number];
const parse = (c: string): RGBA => {
  const m = c.match(/rgba?\(([^)]+)\)/);
  if (!m) throw new Error(`couleur illisible : ${c}`);
  const [r, g, b, a = '1'] = m[1].split(/[\s,/]+/).filter(Boolean);
  return [Number(r), Number(g), Number(b), Number(a)];
};
const lin = (v: number) => {
  const s = v / 255;
  return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
};
const luminance = ([r, g, b]: RGBA) => 0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b);
const over = (fg: RGBA, bg: RGBA): RGBA => [0, 1, 2].map((i) => fg[i] * fg[3] + bg[i] * (1 - fg[3])).concat(1) as RGBA;
/** The contrast ratio of a text colour over an opaque background. */
function contrast(fg: RGBA, bg: RGBA): number {
  const [a, b] = [luminance(over(fg, bg)), luminance(bg)];
  return (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);
}

/** Every visible piece of text of the page: its colour and the colours behind it, innermost first. */
async function textColours(page: Page) {
  return page.evaluate(() => {
    const out: { where: string; text: string; fg: string; bgs: string[] }[] = [];
    const seen = new Set<Element>();
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const el = n.parentElement;
      if (!el || seen.has(el) || !n.textContent?.trim()) continue;
      seen.add(el);
      if (el.closest('script, style, noscript, title, [hidden], .visually-hidden, :disabled, [aria-hidden="true"]')) continue;
      const cs = getComputedStyle(el);
      const r = el.getBoundingClientRect();
      if (cs.visibility !== 'visible' || r.width < 1 || r.height < 1 || Number(cs.opacity) === 0) continue;
      const svgText = el instanceof SVGElement;
      const bgs: string[] = [];
      for (let a: Element | null = el; a; a = a.parentElement) bgs.push(getComputedStyle(a).backgroundColor);
      out.push({
        where: `${el.tagName.toLowerCase()}.${[...el.classList].join('.')}`,
        text: n.textContent.trim().slice(0, 30),
        fg: svgText ? cs.fill : cs.color,
        bgs,
      });
    }
    return out;
  });
}

/** The opaque background behind a text: the innermost opaque colour, semi-transparent ones laid over it. */
function behind(bgs: string[]): RGBA {
  const layers = bgs.map(parse);
  let i = layers.findIndex((c) => c[3] === 1);
  let bg: RGBA = i < 0 ? [255, 255, 255, 1] : layers[i];
  for (i = (i < 0 ? layers.length : i) - 1; i >= 0; i--) bg = over(layers[i], bg);
  return bg;
}

describe('projector theme', () => {
  it('switches on from the keyboard, repaints, is remembered, and theme.js alone applies it before the first paint', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(site.url + LESSON, { waitUntil: 'load' });
    await openPanel(page);
    await page.locator('[data-projector-theme]').focus();
    await page.keyboard.press('Space');
    expect(await page.evaluate(() => document.documentElement.dataset.projector)).toBe('on');
    expect(await page.evaluate(() => getComputedStyle(document.body).color), 'text colour of the theme').toBe('rgb(0, 0, 0)');
    await page.reload({ waitUntil: 'load' });
    expect(await page.evaluate(() => document.documentElement.dataset.projector), 'after a reload').toBe('on');
    expect(await page.locator('[data-projector-theme]').isChecked(), 'the switch shows it').toBe(true);
    // with every module script blocked, only theme.js (a blocking script in <head>) can apply it
    await context.route('**/assets/*.js', (r) => r.abort());
    await page.reload();
    expect(await page.evaluate(() => document.documentElement.dataset.projector), 'without the page’s modules').toBe('on');
    expect(w.external).toEqual([]);
    await context.close();
  });

  it.each(['light', 'dark'] as const)(
    'every text is at least 7:1 against its background, and axe-core finds no violation (%s system theme)',
    async (scheme) => {
      const { context, page } = await newPage(site, { bypassCSP: true, colorScheme: scheme });
      await store(page, JSON.stringify({ on: true, brightness: 100, contrast: 100 }));
      await page.goto(site.url + LESSON, { waitUntil: 'networkidle' });
      await openPanel(page);
      const texts = await textColours(page);
      expect(texts.length, 'texts measured').toBeGreaterThan(100);
      const bad = texts
        .map((t) => ({ ...t, ratio: contrast(parse(t.fg), behind(t.bgs)) }))
        .filter((t) => t.ratio < 7)
        .map((t) => `${t.where} « ${t.text} » ${t.fg} sur ${behind(t.bgs).join(',')} : ${t.ratio.toFixed(2)}`);
      expect(bad, `textes sous 7:1 (${scheme})`).toEqual([]);
      const violations = await axeViolations(page);
      expect(violations, `axe (${scheme}, projecteur)`).toEqual([]);
      await context.close();
    },
  );

  it('draws the 3D view with thicker lines once switched on', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(site.url + LESSON, { waitUntil: 'load' });
    await waitLive(page, 'euler-conventions');
    const before = await stagePixels(page, 'euler-conventions');
    await openPanel(page);
    await page.locator('[data-projector-theme]').check();
    await page.locator('figure[data-instance="euler-conventions"]').scrollIntoViewIfNeeded();
    await page.waitForTimeout(500);
    const after = await stagePixels(page, 'euler-conventions');
    expect(after.ink, `share of drawn pixels: before ${before.ink.toFixed(4)}, after ${after.ink.toFixed(4)}`).toBeGreaterThan(
      before.ink * 1.3,
    );
    await page.locator('figure[data-instance="euler-conventions"]').screenshot({ path: 'tests/.artifacts/projector-euler.png' });
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('brightness and contrast follow the keyboard, say their value in French, are remembered, and reset', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(site.url + LESSON, { waitUntil: 'load' });
    await openPanel(page);
    const brightness = page.locator('[data-projector-brightness]');
    const contrastSlider = page.locator('[data-projector-contrast]');
    await brightness.focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await contrastSlider.focus();
    await page.keyboard.press('End');
    const state = () =>
      page.evaluate(() => ({
        b: (document.querySelector('[data-projector-brightness]') as HTMLInputElement).value,
        bText: document.querySelector('[data-projector-brightness]')!.getAttribute('aria-valuetext'),
        bOut: document.querySelector('[data-projector-brightness-value]')!.textContent,
        c: (document.querySelector('[data-projector-contrast]') as HTMLInputElement).value,
        filter: getComputedStyle(document.documentElement).filter,
      }));
    const expected = { b: '110', bText: '110\u00a0%', bOut: '110\u00a0%', c: '200', filter: 'brightness(1.1) contrast(2)' };
    expect(await state()).toEqual(expected);
    await page.reload({ waitUntil: 'load' });
    await openPanel(page);
    expect(await state(), 'after a reload').toEqual(expected);
    await contrastSlider.focus();
    await page.keyboard.press('Home');
    expect((await state()).c).toBe('50');
    await page.locator('[data-projector-reset]').focus();
    await page.keyboard.press('Enter');
    expect(await state()).toEqual({ b: '100', bText: '100\u00a0%', bOut: '100\u00a0%', c: '100', filter: 'none' });
    // Escape closes the panel and gives the focus back to its summary
    await brightness.focus();
    await page.keyboard.press('Escape');
    expect(await page.evaluate(() => document.activeElement?.tagName)).toBe('SUMMARY');
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('ignores corrupt storage without an error', async () => {
    const { context, page, w } = await newPage(site);
    await store(page, '{"on": tr');
    await page.goto(site.url + LESSON, { waitUntil: 'load' });
    await openPanel(page);
    expect(await page.evaluate(() => document.documentElement.dataset.projector)).toBeUndefined();
    expect(await page.locator('[data-projector-brightness]').inputValue()).toBe('100');
    expect(w.errors).toEqual([]);
    await context.close();
  });
});
