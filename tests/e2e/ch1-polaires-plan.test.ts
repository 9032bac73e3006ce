// The unites-angles widget of the lesson « Coordonnées polaires dans le plan »: it draws with
// WebGL, answers the keyboard (APG slider keys, French text entries) with readouts equal to the
// core's values for the same state, snaps to the common angles, winds the radius onto the
// circle, restores its state from the URL hash, and passes axe in both themes. One browser, one
// page for the checks that share a state. (polaire-2d is tested in widgets.test.ts.)
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { core } from '../helpers/core';
import { fr } from '../../web/format.mjs';
import { axeViolations, newPage, openSite, stagePixels, waitLive, type Site, type Watch } from './browser';

const ID = 'unites-angles';
const URL_PATH = '/chapitre-1/polaires-plan/';

let site: Site;
let context: BrowserContext;
let page: Page;
let w: Watch;
beforeAll(async () => {
  site = await openSite();
  ({ context, page, w } = await newPage(site));
  await page.goto(site.url + URL_PATH, { waitUntil: 'networkidle' });
  await waitLive(page, ID);
}, 60_000);
afterAll(async () => {
  await context?.close();
  await site?.close();
});

const fig = () => page.locator(`figure[data-instance="${ID}"]`);
const readout = (key: string) => fig().locator(`[data-key="${key}"]`).textContent();
const slider = (n: number) => fig().locator('input[type="range"]').nth(n);
const textField = (n: number) => fig().locator('.control input[type="text"]').nth(n);

/** The readouts the widget must show for (θ in degrees, r), computed here with the core. */
function expected(deg: number, r: number, exact = '', turnExact = '') {
  const rad = core.radians(deg);
  return {
    deg: `${fr(deg, 2)}°`,
    rad: `${fr(rad, 4, { fixed: true })}\u00a0rad${exact ? ` = ${exact}\u00a0rad` : ''}`,
    tour: `${fr(core.lerp(0, deg, 1 / 360), 4, { fixed: true })}${turnExact ? ` = ${turnExact}` : ''}`,
    r: fr(r, 2),
    s: fr(core.lerp(0, rad, r), 3, { fixed: true }),
  };
}

async function readouts() {
  return {
    deg: await readout('deg'),
    rad: await readout('rad'),
    tour: await readout('tour'),
    r: await readout('r'),
    s: await readout('s'),
  };
}

/** Reloads the lesson at a hash (the same page object), and waits for the widget. */
async function at(hash: string) {
  await page.goto(`${site.url}${URL_PATH}${hash}`, { waitUntil: 'networkidle' });
  await waitLive(page, ID);
}

describe('unites-angles', () => {
  it('draws with WebGL: ink and many colours, the poster hidden', async () => {
    expect(await fig().locator('.widget-poster').isVisible()).toBe(false);
    const { ink, colors } = await stagePixels(page, ID);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink, 'share of drawn pixels (a black or uniform canvas fails)').toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('starts at θ = 60°, r = 2 with the core’s readouts: π/3 rad, 1/6 of a turn, s = r·θ', async () => {
    expect(await readouts()).toEqual(expected(60, 2, 'π/3', '1/6'));
  });

  it('ArrowRight, Home and End on θ give the core’s readouts; ArrowRight on r changes s only', async () => {
    await slider(0).focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(readouts).toEqual(expected(61, 2));
    expect(await slider(0).getAttribute('aria-valuetext')).toBe('61 degrés');
    await page.keyboard.press('End');
    await expect.poll(readouts).toEqual(expected(360, 2, '2π', '1'));
    await page.keyboard.press('Home');
    await expect.poll(readouts).toEqual(expected(0, 2, '0', '0'));
    await page.keyboard.press('PageUp');
    const up = Number(await slider(0).inputValue());
    expect(up, 'PageUp moves by a large step').toBeGreaterThan(1);
    await slider(1).focus();
    await page.keyboard.press('ArrowRight');
    expect(up % 15, `PageUp lands on ${up}°, off the common angles`).not.toBe(0);
    await expect.poll(readouts).toEqual(expected(up, 2.1));
  });

  it('the θ field reads French syntax: « π/3 », « 1 rad », « 1,2 rad », « 45° »; a bad entry explains and changes nothing', async () => {
    await at('#unites-angles?r=2&theta=10');
    const theta = textField(0);
    for (const [text, deg, exact, turn] of [
      ['π/3', 60, 'π/3', '1/6'],
      ['45°', 45, 'π/4', '1/8'],
      ['1 rad', core.degrees(1), '1', ''],
      ['1,2 rad', core.degrees(1.2), '', ''],
    ] as const) {
      await theta.fill(text);
      await theta.press('Enter');
      await expect.poll(readouts, `after « ${text} »`).toEqual(expected(deg, 2, exact, turn));
    }
    await theta.fill('deux tours');
    await theta.press('Enter');
    const error = fig().locator('.control-error').first();
    await expect.poll(() => error.textContent()).toContain('ne se lit pas comme un nombre');
    expect(await theta.getAttribute('aria-invalid')).toBe('true');
    expect(await readouts(), 'unchanged').toEqual(expected(core.degrees(1.2), 2));
  });

  it('« Angle remarquable suivant » steps through the common angles', async () => {
    await at('#unites-angles?r=1.5&theta=50');
    const button = page.getByRole('button', { name: 'Angle remarquable suivant' });
    await button.click();
    await expect.poll(readouts).toEqual(expected(60, 1.5, 'π/3', '1/6'));
    await button.click();
    await expect.poll(readouts).toEqual(expected(90, 1.5, 'π/2', '1/4'));
  });

  it('dragging the end of the arc sets θ, snapped to a common angle near it', async () => {
    await at('#unites-angles?r=2&theta=10');
    const box = (await fig().locator('canvas').boundingBox())!;
    const [cx, cy] = [box.x + box.width / 2, box.y + box.height / 2];
    await page.mouse.move(cx + box.width * 0.25, cy - 10);
    await page.mouse.down();
    // a point 88° or so from the polar axis: snapped to 90°
    await page.mouse.move(cx + 6, cy - box.height * 0.3, { steps: 5 });
    await page.mouse.up();
    await expect.poll(readouts).toEqual(expected(90, 2, 'π/2', '1/4'));
  });

  it('under a finger: a touch on the end of the arc drags it straight up without scrolling; a swipe elsewhere scrolls', async () => {
    await touchRule(ID, 'theta=0&r=2&aimant=0');
  }, 60_000);

  it('« Enrouler le rayon sur le cercle » says each stage, then clears its status; the state is unchanged', async () => {
    await at('#unites-angles?r=2.5&theta=150');
    await page.getByRole('button', { name: 'Enrouler le rayon sur le cercle' }).click();
    const status = fig().locator('.widget-status');
    await expect.poll(() => status.textContent()).toContain('s’enroule sur le cercle');
    await expect.poll(() => status.textContent(), { timeout: 10_000 }).toContain('aussi long que le rayon');
    await expect.poll(() => status.textContent(), { timeout: 10_000 }).toBe('');
    expect(await readouts()).toEqual(expected(150, 2.5, '5π/6', '5/12'));
  });

  it('restores its state from the URL hash, and writes a change into it', async () => {
    await at('#unites-angles?r=3&theta=135&unit=rad');
    expect(await readouts()).toEqual(expected(135, 3, '3π/4', '3/8'));
    expect(await textField(0).inputValue(), 'the field shows radians').toBe(`${fr(core.radians(135), 4)}\u00a0rad`);
    await slider(1).focus();
    await page.keyboard.press('ArrowLeft');
    await expect.poll(() => new URL(page.url()).hash).toBe('#unites-angles?theta=135&r=2.9&unit=rad&aimant=1');
    expect(w.errors).toEqual([]);
    expect(w.external).toEqual([]);
  });

  it('has no axe violation, light and dark', async () => {
    for (const scheme of ['light', 'dark'] as const) {
      const themed = await newPage(site, { bypassCSP: true, colorScheme: scheme });
      await themed.page.goto(site.url + URL_PATH, { waitUntil: 'networkidle' });
      await waitLive(themed.page, ID);
      expect(await axeViolations(themed.page), `axe (${scheme})`).toEqual([]);
      await themed.context.close();
    }
  }, 60_000);
});

/**
 * Touch rule of the draggable 2D figures: on a phone a finger that lands on the point's touch
 * handle drags it in any direction (straight up included) and the page stays put; a vertical
 * swipe elsewhere on the figure scrolls the page and leaves the state alone.
 */
async function touchRule(id: string, hash: string) {
  const { context, page: phone } = await newPage(site, { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  await phone.goto(`${site.url}${URL_PATH}#${id}?${hash}`, { waitUntil: 'networkidle' });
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
