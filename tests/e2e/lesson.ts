// What the lesson e2e files share: one site and one page of the lesson for a file, opened once
// with its figures live, and the touch rule of the draggable 2D figures checked on a phone.
import type { BrowserContext, Page } from 'playwright-core';
import { afterAll, beforeAll, expect } from 'vitest';
import { axeViolations, COLOUR_RULES, newPage, openSite, stagePixels, waitLive, type Site, type Watch } from './browser';

export interface LessonPage {
  site: Site;
  context: BrowserContext;
  page: Page;
  w: Watch;
}

/**
 * Opens the built site and one page of `url` before the file's tests (its figures `live` drawing
 * with WebGL), hands them to `use`, and closes both after.
 */
export function useLessonPage(url: string, live: string[], use: (l: LessonPage) => void): void {
  let opened: LessonPage | undefined;
  beforeAll(async () => {
    const site = await openSite();
    const { context, page, w } = await newPage(site);
    opened = { site, context, page, w };
    use(opened);
    await page.goto(site.url + url, { waitUntil: 'networkidle' });
    for (const id of live) await waitLive(page, id);
  }, 120_000);
  afterAll(async () => {
    await opened?.context.close();
    await opened?.site.close();
  });
}

/**
 * A figure drawn by WebGL once live: its poster hidden, its canvas neither blank nor uniform
 * (1 % to 90 % of its pixels inked) and in more than 12 colours.
 */
export async function expectDrawn(page: Page, id: string): Promise<void> {
  await waitLive(page, id);
  expect(await page.locator(`figure[data-instance="${id}"] .widget-poster`).isVisible(), 'the poster is hidden once live').toBe(false);
  const { ink, colors } = await stagePixels(page, id);
  expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
  expect(ink, 'share of drawn pixels (a black or uniform canvas fails)').toBeLessThan(0.9);
  expect(colors, 'distinct colours').toBeGreaterThan(12);
}

/**
 * Touch rule of the draggable 2D figures: on a phone a finger that lands on the point's touch
 * handle drags it in any direction (straight up included) and the page stays put; a vertical
 * swipe elsewhere on the figure scrolls the page and leaves the state alone.
 */
export async function touchRule(site: Site, url: string, id: string, hash: string): Promise<void> {
  const { context, page: phone } = await newPage(site, { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  await phone.goto(`${site.url}${url}#${id}?${hash}`, { waitUntil: 'networkidle' });
  await waitLive(phone, id);
  const figure = phone.locator(`figure[data-instance="${id}"]`);
  await figure.locator('.widget-controls').scrollIntoViewIfNeeded();
  const cdp = await context.newCDPSession(phone);
  const swipe = async (x: number, y: number, dy: number) => {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
    for (let k = 1; k <= 8; k++)
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y: y + (dy * k) / 8 }] });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await phone.waitForTimeout(300);
  };
  const readouts = () => figure.locator('.widget-readouts').textContent();
  const scrollY = () => phone.evaluate(() => window.scrollY);
  const before = { text: await readouts(), y: await scrollY() };
  const h = (await figure.locator('.touch-handle').boundingBox())!;
  await swipe(h.x + h.width / 2, h.y + h.height / 2, -60);
  const dragged = { text: await readouts(), y: await scrollY() };
  expect(dragged.text, 'a finger on the point drags it straight up').not.toBe(before.text);
  expect(dragged.y, `the page does not scroll under the drag (scrollY ${before.y} → ${dragged.y})`).toBe(before.y);
  const s = (await figure.locator('.widget-stage').boundingBox())!;
  await swipe(s.x + 25, s.y + s.height - 25, -120);
  const swiped = { text: await readouts(), y: await scrollY() };
  expect(swiped.text, 'a swipe away from the point leaves the state').toBe(dragged.text);
  expect(swiped.y, `a swipe away from the point scrolls the page (scrollY ${dragged.y} → ${swiped.y})`).toBeGreaterThan(dragged.y);
  await context.close();
}

/**
 * No axe violation inside the page's figures in the state the file's tests left them (their
 * messages, panels and readouts after the interactions): every rule in the light theme, the
 * colour rules in the dark one. The whole page, in its first state, is pages.test.ts's.
 */
export async function expectFiguresAccessible(page: Page): Promise<void> {
  for (const scheme of ['light', 'dark'] as const) {
    await page.emulateMedia({ colorScheme: scheme });
    await page.waitForTimeout(150);
    const rules = scheme === 'dark' ? COLOUR_RULES : undefined;
    expect(await axeViolations(page, [], rules, { include: ['figure.widget'] }), `axe (${scheme}) in the figures`).toEqual([]);
  }
  await page.emulateMedia({ colorScheme: 'light' });
}
