// Lesson 04 (polaires-3d) and its three widgets: usages-polaires (orbit camera and globe),
// cylindriques, spheriques. Each draws in WebGL, answers the keyboard (APG slider keys, French
// text entries) with readouts equal to the core's values for the same state, computed here
// through the bindings; the URL hash restores a state (axe in both themes: pages.test.ts); on a phone the figure stays in sight while its last control moves it.
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { core } from '../helpers/core';
import { fr, frTuple } from '../../web/format.mjs';
import { newPage, stagePixels, type Site, type Watch } from './browser';
import { useLessonPage } from './lesson';

const URL_PATH = '/chapitre-1/polaires-3d/';
const IDS = ['usages-polaires', 'cylindriques', 'spheriques'];

let site: Site;
let page: Page;
let w: Watch;
useLessonPage(URL_PATH, [], (l) => {
  ({ site, page, w } = l);
});

const r = (deg: number) => core.radians(deg);
const fig = (id: string) => page.locator(`figure[data-instance="${id}"]`);
const readout = (id: string, key: string) => fig(id).locator(`[data-key="${key}"]`);
const slider = (id: string, n: number) => fig(id).locator('input[type="range"]').nth(n);
const entry = (id: string, n: number) => fig(id).locator('.control input[type="text"]').nth(n);
/** The readouts' formats: 3 fixed decimals, angles (radians from the core) in degrees with 1 decimal. */
const n3 = (x: number) => fr(x, 3, { fixed: true });
const deg1 = (a: number) => `${fr(core.degrees(a), 1)}°`;

/**
 * Waits until the widget draws with WebGL. The page lays out its sections only near the screen
 * (content-visibility), so a figure scrolled to may move as the sections above it grow: scroll
 * again until it is live.
 */
async function live(p: Page, id: string) {
  const f = p.locator(`figure[data-instance="${id}"]`);
  for (let i = 0; i < 40; i++) {
    await f.scrollIntoViewIfNeeded();
    if (await f.evaluate((e) => e.classList.contains('is-live'))) return;
    await p.waitForTimeout(500);
  }
  throw new Error(`${id} n’est pas passé en WebGL (classe is-live absente)`);
}

async function type(id: string, n: number, text: string) {
  await entry(id, n).fill(text);
  await entry(id, n).press('Enter');
}

describe('the three widgets of polaires-3d', () => {
  it.each(IDS)('%s draws a picture in WebGL: ink, several colours, the poster hidden', async (id) => {
    await live(page, id);
    await page.waitForTimeout(300);
    expect(await fig(id).locator('.widget-poster').isVisible(), `${id}: poster hidden once live`).toBe(false);
    const { ink, colors } = await stagePixels(page, id);
    expect(ink, `${id}: share of drawn pixels`).toBeGreaterThan(0.01);
    expect(ink, `${id}: share of drawn pixels (a black or uniform canvas fails)`).toBeLessThan(0.9);
    expect(colors, `${id}: distinct colours`).toBeGreaterThan(12);
  });

  it('usages-polaires: ArrowRight on h moves the camera to the core’s C = T − d·u(h ; p); End on the latitude puts the point at the pole', async () => {
    await live(page, 'usages-polaires');
    await slider('usages-polaires', 0).focus();
    await page.keyboard.press('ArrowRight');
    // the camera looks at T = O along (31° ; 30°): it stands at the opposite direction (h + 180° ; −p)
    const C = core.sphericalHpToCartesian(6, r(31 + 180), r(-30));
    await expect.poll(() => readout('usages-polaires', 'camera').textContent()).toBe(frTuple(C, 3, { fixed: true }));
    await slider('usages-polaires', 3).focus();
    await page.keyboard.press('End');
    const pole = core.sphericalToCartesian(6371, r(2.3), 0);
    await expect.poll(() => readout('usages-polaires', 'globe').textContent()).toBe(frTuple(pole, 0));
    expect(await slider('usages-polaires', 3).getAttribute('aria-valuetext')).toBe('90 degrés');
    // a typed French value: the longitude « −73,6 » (Montréal), the latitude « 45,5° »
    await type('usages-polaires', 4, '−73,6');
    await type('usages-polaires', 3, '45,5°');
    const g = core.sphericalToCartesian(6371, r(-73.6), r(90 - 45.5));
    await expect.poll(() => readout('usages-polaires', 'globe').textContent()).toBe(frTuple(g, 0));
  });

  it('cylindriques: PageUp on θ and a typed « 1,5 » for r give the core’s x, y, z; the way back gives r and θ', async () => {
    await live(page, 'cylindriques');
    await slider('cylindriques', 1).focus();
    await page.keyboard.press('PageUp');
    const theta = Number(await slider('cylindriques', 1).inputValue());
    expect(theta, 'PageUp raises θ by a large step').toBeGreaterThan(50);
    await type('cylindriques', 0, '1,5');
    const v = core.cylindricalToCartesian(1.5, r(theta), 1.5);
    await expect.poll(() => readout('cylindriques', 'x').textContent()).toBe(n3(v[0]));
    expect(await readout('cylindriques', 'y').textContent()).toBe(n3(v[1]));
    expect(await readout('cylindriques', 'z').textContent()).toBe(n3(v[2]));
    // the way back: x = −1, y = 1 (typed), z unchanged
    await fig('cylindriques').locator('input[type="radio"][value="retour"]').check();
    await type('cylindriques', 2, '−1');
    await type('cylindriques', 3, '1');
    const [rr, t] = core.cartesianToCylindrical(-1, 1, 1.5);
    await expect.poll(() => readout('cylindriques', 'r').textContent()).toBe(n3(rr));
    expect(await readout('cylindriques', 'theta').textContent()).toBe(deg1(t));
    // on the z axis: the canonical θ = 0
    await type('cylindriques', 2, '0');
    await type('cylindriques', 3, '0');
    await expect.poll(() => readout('cylindriques', 'theta').textContent()).toBe(deg1(core.cartesianToCylindrical(0, 0, 1.5)[1]));
    expect(await readout('cylindriques', 'r').textContent()).toBe(n3(0));
  });

  it('spheriques: Home on φ goes to the North Pole (latitude 90°); « π/4 » for θ; the way back gives θ, φ, latitude and longitude', async () => {
    await live(page, 'spheriques');
    await type('spheriques', 1, 'π/4');
    await slider('spheriques', 2).focus();
    await page.keyboard.press('Home');
    const north = core.sphericalToCartesian(2, Math.PI / 4, 0);
    await expect.poll(() => readout('spheriques', 'phi').textContent()).toBe('0°');
    expect(await readout('spheriques', 'z').textContent()).toBe(n3(north[2]));
    expect(await readout('spheriques', 'x').textContent()).toBe(n3(north[0]));
    expect(await readout('spheriques', 'latitude').textContent()).toBe('90°');
    await page.keyboard.press('ArrowRight');
    const v = core.sphericalToCartesian(2, Math.PI / 4, r(1));
    await expect.poll(() => readout('spheriques', 'x').textContent()).toBe(n3(v[0]));
    expect(await readout('spheriques', 'longitude').textContent()).toBe('45°');
    // the way back, for (1 ; −1 ; −1)
    await fig('spheriques').locator('input[type="radio"][value="retour"]').check();
    await type('spheriques', 3, '1');
    await type('spheriques', 4, '−1');
    await type('spheriques', 5, '−1');
    const [rr, t, f] = core.cartesianToSpherical(1, -1, -1);
    await expect.poll(() => readout('spheriques', 'phi').textContent()).toBe(deg1(f));
    expect(await readout('spheriques', 'r').textContent()).toBe(n3(rr));
    expect(await readout('spheriques', 'theta').textContent()).toBe(deg1(t));
    expect(await readout('spheriques', 'longitude').textContent()).toBe(deg1(t));
    // the latitude by the core: (x, y, z) read in the course's frame as (y, z, x), minus its pitch
    expect(await readout('spheriques', 'latitude').textContent()).toBe(deg1(-core.cartesianToSphericalHp(-1, -1, 1)[2]));
    expect(w.errors).toEqual([]);
  });

  it('the URL hash restores a state of each widget', async () => {
    await page.evaluate(() => (location.hash = '#cylindriques?sens=retour&x=0&y=-3&z=2'));
    await expect.poll(() => readout('cylindriques', 'theta').textContent()).toBe(deg1(core.cartesianToCylindrical(0, -3, 2)[1]));
    expect(await readout('cylindriques', 'r').textContent()).toBe(n3(3));
    await page.evaluate(() => (location.hash = '#spheriques?sens=aller&r=1&theta=-60&phi=120'));
    const v = core.sphericalToCartesian(1, r(-60), r(120));
    await expect.poll(() => readout('spheriques', 'z').textContent()).toBe(n3(v[2]));
    expect(await readout('spheriques', 'latitude').textContent()).toBe('−30°');
    await page.evaluate(() => (location.hash = '#usages-polaires?h=-90&p=45&d=4&lat=0&lon=90'));
    const C = core.sphericalHpToCartesian(4, r(90), r(-45));
    await expect.poll(() => readout('usages-polaires', 'camera').textContent()).toBe(frTuple(C, 3, { fixed: true }));
    expect(await readout('usages-polaires', 'globe').textContent()).toBe(frTuple(core.sphericalToCartesian(6371, r(90), r(90)), 0));
    expect(await slider('usages-polaires', 0).inputValue()).toBe('-90');
  });

  it('dragging the cylindriques figure turns the view, not the point', async () => {
    await live(page, 'cylindriques');
    const before = await readout('cylindriques', 'x').textContent();
    const shot = await fig('cylindriques').locator('canvas').screenshot();
    const box = (await fig('cylindriques').locator('canvas').boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.8, box.y + box.height / 2, { steps: 5 });
    await page.mouse.up();
    await expect.poll(async () => Buffer.compare(shot, await fig('cylindriques').locator('canvas').screenshot())).not.toBe(0);
    expect(await readout('cylindriques', 'x').textContent()).toBe(before);
  });
});

describe('the page of polaires-3d on a phone', () => {
  it('on a phone (390 × 844), each figure stays in sight while its last slider moves it', async () => {
    const { context: c, page: p } = await newPage(site, { viewport: { width: 390, height: 844 } });
    await p.goto(site.url + URL_PATH, { waitUntil: 'networkidle' });
    for (const id of IDS) {
      await live(p, id);
      const sliders = p.locator(`figure[data-instance="${id}"] input[type="range"]`);
      const last = sliders.nth((await sliders.count()) - 1);
      await last.scrollIntoViewIfNeeded();
      await last.focus();
      await p.keyboard.press('ArrowLeft');
      const stage = (await p.locator(`figure[data-instance="${id}"] .widget-stage`).boundingBox())!;
      const control = (await last.boundingBox())!;
      expect(stage.y, `${id}: the figure's top is on screen`).toBeGreaterThanOrEqual(0);
      expect(stage.y + stage.height, `${id}: the figure ends above its slider`).toBeLessThanOrEqual(control.y);
    }
    await c.close();
  });
});
