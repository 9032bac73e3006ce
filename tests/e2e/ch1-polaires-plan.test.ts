// The unites-angles widget of the lesson « Coordonnées polaires dans le plan »: it draws with
// WebGL, answers the keyboard (APG slider keys, French text entries) with readouts equal to the
// core's values for the same state, snaps to the common angles, winds the radius onto the
// circle, restores its state from the URL hash (axe: pages.test.ts). One browser, one
// page for the checks that share a state. (polaire-2d is tested in widgets.test.ts.)
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { core } from '../helpers/core';
import { fr } from '../../web/format.mjs';
import { recordStatus, stagePixels, waitLive, type Site, type Watch } from './browser';
import { touchRule, useLessonPage } from './lesson';

const ID = 'unites-angles';
const URL_PATH = '/chapitre-1/polaires-plan/';

let site: Site;
let page: Page;
let w: Watch;
useLessonPage(URL_PATH, [ID], (l) => {
  ({ site, page, w } = l);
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
      await expect.poll(readouts, { message: `after « ${text} »` }).toEqual(expected(deg, 2, exact, turn));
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
    await touchRule(site, URL_PATH, ID, 'theta=0&r=2&aimant=0');
  }, 60_000);

  it('« Enrouler le rayon sur le cercle » says each stage, then clears its status; the state is unchanged', async () => {
    await at('#unites-angles?r=2.5&theta=150');
    const status = await recordStatus(page, ID);
    await page.getByRole('button', { name: 'Enrouler le rayon sur le cercle' }).click();
    await expect.poll(async () => (await status.read()).at(-1), { timeout: 15_000 }).toBe('');
    const said = await status.read();
    const stage = (text: string) => said.findIndex((s) => s.includes(text));
    expect(stage('s’enroule sur le cercle'), `the stages said: ${JSON.stringify(said)}`).toBeGreaterThanOrEqual(0);
    expect(stage('aussi long que le rayon'), `in order: ${JSON.stringify(said)}`).toBeGreaterThan(stage('s’enroule sur le cercle'));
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
});
