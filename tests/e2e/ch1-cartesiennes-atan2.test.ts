// The lesson « Des polaires aux cartésiennes, et retour : la fonction atan2 » and its two
// widgets: each draws in WebGL, answers the keyboard (APG slider keys, French text entry) and
// a drag with readouts equal to the core's values for the same state, restores a state from
// the URL hash (axe in both themes: pages.test.ts). One browser, one page.
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { core } from '../helpers/core';
import { fr } from '../../web/format.mjs';
import { stagePixels, waitLive, type Site, type Watch } from './browser';
import { touchRule, useLessonPage } from './lesson';

const URL_PATH = '/chapitre-1/cartesiennes-atan2/';
const PVC = 'polaire-vers-cartesien';
const A2 = 'atan2';

let site: Site;
let page: Page;
let w: Watch;
useLessonPage(URL_PATH, [PVC], (l) => {
  ({ site, page, w } = l);
});

const readout = (id: string, key: string) => page.locator(`figure[data-instance="${id}"] [data-key="${key}"]`);
const slider = (id: string, field: string) => page.locator(`figure[data-instance="${id}"] input[type="range"][data-field="${field}"]`);
const textField = (id: string, field: string) => page.locator(`figure[data-instance="${id}"] input[type="text"][data-field="${field}"]`);
const rows = (id: string) => page.locator(`figure[data-instance="${id}"] table.readout-cases tbody tr`);
/** The index of the row marked aria-current, and its first cell's text. */
const activeRow = (id: string) =>
  rows(id).evaluateAll((trs) => {
    const i = trs.findIndex((tr) => tr.getAttribute('aria-current') === 'true');
    return { i, text: i >= 0 ? (trs[i].querySelector('td')?.textContent ?? '') : '' };
  });
async function type(id: string, field: string, value: string) {
  const f = textField(id, field);
  await f.fill(value);
  await f.press('Enter');
}
const deg = (rad: number) => core.degrees(rad);
/** atan2's readout as the widget writes it: degrees and radians, fixed decimals. */
const atan2Text = (y: number, x: number) => {
  const a = core.atan2(y, x);
  return `${fr(deg(a), 2, { fixed: true })}° (${fr(a, 4, { fixed: true })}\u00a0rad)`;
};

describe('polaire-vers-cartesien', () => {
  it('draws in WebGL: ink and several colours, the poster hidden', async () => {
    await waitLive(page, PVC);
    expect(await page.locator(`figure[data-instance="${PVC}"] .widget-poster`).isVisible()).toBe(false);
    const { ink, colors } = await stagePixels(page, PVC);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink, 'share of drawn pixels (a black or uniform canvas fails)').toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('ArrowRight on r moves it by 0,1: x = r cos θ and y = r sin θ are the core’s', async () => {
    await slider(PVC, 'r').focus();
    await page.keyboard.press('ArrowRight');
    const [x, y] = core.polarToCartesian(3.1, core.radians(50));
    await expect.poll(() => readout(PVC, 'x').textContent()).toBe(`r cos θ = ${fr(x, 3, { fixed: true })}`);
    expect(await readout(PVC, 'y').textContent()).toBe(`r sin θ = ${fr(y, 3, { fixed: true })}`);
    expect(await readout(PVC, 'r').textContent()).toBe('3,1 (donné)');
    expect(await slider(PVC, 'theta').getAttribute('aria-valuetext')).toBe('50 degrés');
  });

  it('« Même point, sens inverse » keeps the point and computes r and θ back (cartesianToPolar)', async () => {
    await page.locator(`figure[data-instance="${PVC}"] button[data-action="inverser"]`).click();
    const [x, y] = core.polarToCartesian(3.1, core.radians(50)).map((v) => Math.round(v * 100) / 100);
    await expect.poll(() => readout(PVC, 'x').textContent()).toBe(`${fr(x, 2)} (donné)`);
    const [r, theta] = core.cartesianToPolar(x, y);
    expect(await readout(PVC, 'r').textContent()).toBe(`√(x² + y²) = ${fr(r, 3, { fixed: true })}`);
    expect(await readout(PVC, 'theta').textContent()).toBe(`atan2(y, x) = ${fr(deg(theta), 1, { fixed: true })}°`);
    // only the chosen way's inputs show
    expect(await slider(PVC, 'x').isVisible()).toBe(true);
    expect(await slider(PVC, 'r').isVisible()).toBe(false);
  });

  it('the x and y fields read French syntax: (−4 ; 0) gives θ = 180°, the pole gives (0 ; 0°)', async () => {
    await type(PVC, 'x', '−4');
    await type(PVC, 'y', '0');
    await expect
      .poll(() => readout(PVC, 'theta').textContent())
      .toBe(`atan2(y, x) = ${fr(deg(core.cartesianToPolar(-4, 0)[1]), 1, { fixed: true })}°`);
    expect(await readout(PVC, 'r').textContent()).toBe('√(x² + y²) = 4,000');
    await type(PVC, 'x', '0');
    await expect.poll(() => readout(PVC, 'theta').textContent()).toBe('atan2(y, x) = 0,0°');
    expect(await readout(PVC, 'r').textContent()).toBe('√(x² + y²) = 0,000');
    await type(PVC, 'y', '2,5 tours');
    await expect.poll(() => page.locator(`figure[data-instance="${PVC}"] [data-error="y"]`).textContent()).not.toBe('');
    expect(await readout(PVC, 'y').textContent(), 'unchanged').toBe('0 (donné)');
  });

  it('dragging P sets x and y (rounded to 0,1); r and θ follow from the core', async () => {
    const box = (await page.locator(`figure[data-instance="${PVC}"] canvas`).boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.75, box.y + box.height * 0.25, { steps: 4 });
    await page.mouse.up();
    await expect.poll(() => readout(PVC, 'x').textContent()).not.toBe('0 (donné)');
    const x = Number(await slider(PVC, 'x').inputValue());
    const y = Number(await slider(PVC, 'y').inputValue());
    expect(x).toBeGreaterThan(0);
    expect(y).toBeGreaterThan(0);
    const [r] = core.cartesianToPolar(x, y);
    expect(await readout(PVC, 'r').textContent()).toBe(`√(x² + y²) = ${fr(r, 3, { fixed: true })}`);
  });

  it('under a finger: a touch on P drags it straight up without scrolling; a swipe elsewhere scrolls', async () => {
    await touchRule(site, URL_PATH, 'polaire-vers-cartesien', 'sens=polaire&r=2&theta=0');
  }, 60_000);

  it('the URL hash restores a state: polaires, r = 2, θ = −120°', async () => {
    await page.evaluate(() => (location.hash = '#polaire-vers-cartesien?sens=polaire&r=2&theta=-120&x=0&y=0'));
    const [x, y] = core.polarToCartesian(2, core.radians(-120));
    await expect.poll(() => readout(PVC, 'x').textContent()).toBe(`r cos θ = ${fr(x, 3, { fixed: true })}`);
    expect(await readout(PVC, 'y').textContent()).toBe(`r sin θ = ${fr(y, 3, { fixed: true })}`);
    expect(await page.locator(`figure[data-instance="${PVC}"] input[data-field="sens"][value="polaire"]`).isChecked()).toBe(true);
  });
});

describe('atan2', () => {
  it('draws in WebGL: ink and several colours', async () => {
    await waitLive(page, A2);
    const { ink, colors } = await stagePixels(page, A2);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink, 'share of drawn pixels (a black or uniform canvas fails)').toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('starts in quadrant II: arctan(y/x) flagged « faux » in red, atan2 the core’s, row « x < 0 et y ≥ 0 » active', async () => {
    const arctan = readout(A2, 'arctan');
    expect(await arctan.textContent()).toBe(`faux\u00a0: ${fr(deg(core.atan2(2 / -3, 1)), 2, { fixed: true })}°, la direction opposée à P`);
    expect(await arctan.getAttribute('data-flag')).toBe('faux');
    const [bad, plain] = await Promise.all([
      arctan.evaluate((e) => getComputedStyle(e).color),
      readout(A2, 'atan2').evaluate((e) => getComputedStyle(e).color),
    ]);
    expect(bad, 'the wrong value has its own colour').not.toBe(plain);
    expect(await readout(A2, 'atan2').textContent()).toBe(atan2Text(2, -3));
    expect(await activeRow(A2)).toEqual({ i: 4, text: '▶ x < 0 et y ≥ 0' });
  });

  it('End on x (x = 4): both agree, no flag, row « x > 0 »', async () => {
    await slider(A2, 'x').focus();
    await page.keyboard.press('End');
    await expect.poll(() => readout(A2, 'arctan').textContent()).toBe(`${fr(deg(core.atan2(2 / 4, 1)), 2, { fixed: true })}°`);
    expect(await readout(A2, 'arctan').getAttribute('data-flag')).toBeNull();
    expect(await readout(A2, 'atan2').textContent()).toBe(atan2Text(2, 4));
    expect(await activeRow(A2)).toEqual({ i: 3, text: '▶ x > 0' });
    expect(await slider(A2, 'x').getAttribute('aria-valuetext')).toBe('4');
  });

  it('x typed 0: arctan undefined (division by zero), atan2 = 90°; then y = 0: the origin, 0 by convention', async () => {
    await type(A2, 'x', '0');
    await expect.poll(() => readout(A2, 'arctan').textContent()).toBe('faux\u00a0: indéfini (x = 0, division par zéro)');
    expect(await readout(A2, 'atan2').textContent()).toBe(atan2Text(2, 0));
    expect((await activeRow(A2)).i).toBe(1);
    await type(A2, 'y', '0');
    await expect.poll(() => readout(A2, 'atan2').textContent()).toBe('0° (convention du cours à l’origine)');
    expect(core.atan2(0, 0), 'the core agrees').toBe(0);
    expect(await readout(A2, 'verdict').textContent()).toContain('atan2(0, 0) = 0');
    expect(await activeRow(A2)).toEqual({ i: 0, text: '▶ x = 0 et y = 0' });
  });

  it('Home on y (y = −4) on the axis: row « x = 0 et y < 0 », atan2 = −90°', async () => {
    await slider(A2, 'y').focus();
    await page.keyboard.press('Home');
    await expect.poll(() => readout(A2, 'atan2').textContent()).toBe(atan2Text(-4, 0));
    expect((await activeRow(A2)).i).toBe(2);
  });

  it('a drag near the negative x axis snaps onto it: y = 0, atan2 = 180° (never −180°)', async () => {
    const box = (await page.locator(`figure[data-instance="${A2}"] canvas`).boundingBox())!;
    const cy = box.y + box.height / 2;
    await page.mouse.move(box.x + box.width / 2, cy + box.height * 0.43);
    await page.mouse.down();
    // a few pixels below the axis, far to the left
    await page.mouse.move(box.x + box.width * 0.2, cy + 3, { steps: 5 });
    await page.mouse.up();
    await expect.poll(() => slider(A2, 'y').inputValue()).toBe('0');
    const x = Number(await slider(A2, 'x').inputValue());
    expect(x).toBeLessThan(0);
    expect(await readout(A2, 'atan2').textContent()).toBe(atan2Text(0, x));
    expect(deg(core.atan2(-0, x)), 'the core: −0 counts as y ≥ 0').toBe(180);
    expect(await activeRow(A2)).toEqual({ i: 4, text: '▶ x < 0 et y ≥ 0' });
  });

  it('under a finger: a touch on P drags it straight up without scrolling; a swipe elsewhere scrolls', async () => {
    await touchRule(site, URL_PATH, 'atan2', 'x=2&y=0');
  }, 60_000);

  it('the URL hash restores a state: (−2 ; −2) in quadrant III', async () => {
    await page.evaluate(() => (location.hash = '#atan2?x=-2&y=-2'));
    await expect.poll(() => readout(A2, 'atan2').textContent()).toBe(atan2Text(-2, -2));
    expect(await readout(A2, 'arctan').textContent()).toBe(
      `faux\u00a0: ${fr(deg(core.atan2(1, 1)), 2, { fixed: true })}°, la direction opposée à P`,
    );
    expect(await activeRow(A2)).toEqual({ i: 5, text: '▶ x < 0 et y < 0' });
  });
});

describe('the lesson page', () => {
  it('logged no console error and made no request to another origin', () => {
    expect(w.errors).toEqual([]);
    expect(w.external).toEqual([]);
  });
});
