// Lesson 12 of chapter 2 (log-exp-puissance) and its widget, on one page of the built site: the
// view draws in WebGL; a key on the exponent, the three presets (a third, twice, the reverse), a
// typed French value and θ = 0 (the identity) give the core's log q, exp(t log q) and qᵗ,
// computed here through the bindings and formatted with web/format.mjs; −q gives another qᵗ
// and slerp follows the short way's sign; the URL hash restores a state; no axe violation in
// the figures, after the interactions, in the light and dark themes (the whole page: pages.test.ts).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { fr, frQuat, frTuple } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { newPage, openSite, stagePixels, waitLive, type Site, type Watch } from './browser';
import { expectFiguresAccessible } from './lesson';

const URL_ = '/chapitre-2/log-exp-puissance/';
const id = 'quaternion-log-exp-puissance';
const BASE = 'axe=y&theta=120&signe=plus&t=0.5';

let site: Site;
let context: BrowserContext;
let page: Page;
let w: Watch;

beforeAll(async () => {
  site = await openSite();
  ({ context, page, w } = await newPage(site));
  await page.goto(site.url + URL_, { waitUntil: 'networkidle' });
  await waitLive(page, id);
}, 120_000);
afterAll(async () => {
  await context?.close();
  await site?.close();
});

const quat = (v: ArrayLike<number>) => frQuat(v, 4, { fixed: true });
const tuple = (v: ArrayLike<number>) => frTuple(v, 4, { fixed: true });
const deg2 = (r: number) => `${fr(core.degrees(r), 2, { fixed: true })}°`;
/** The rotation of `deg` degrees about `n` (the core's). */
const rot = (n: number[], deg: number) => core.quatFromAxisAngle(new Float64Array(n), core.radians(deg));
const fig = () => page.locator(`figure[data-instance="${id}"]`);
const readout = (key: string) => fig().locator(`[data-key="${key}"]`);
const slider = (key: string) => fig().locator(`input[type="range"][data-field="${key}"]`);
const entry = (key: string) => fig().locator(`input[type="text"][data-field="${key}"]`);
const press = (action: string) => fig().locator(`button[data-action="${action}"]`).click();

/** Sets the widget's state through the URL hash, as a shared link does, until `key` shows `want`. */
async function link(params: string, key: string, want: string) {
  const go = () =>
    page.evaluate((h) => {
      location.hash = h;
    }, `#${id}?${params}`);
  await go();
  await expect
    .poll(async () => {
      const now = await readout(key).textContent();
      if (now !== want) await go();
      return now;
    })
    .toBe(want);
}

/** The readouts of qᵗ the widget shows for q and t, from the core. */
async function expectPower(q: Float64Array, t: number) {
  const log = core.quatLog(q);
  const qt = core.quatPow(q, t);
  await expect.poll(() => readout('qt').textContent()).toBe(quat(qt));
  expect(await readout('log').textContent()).toMatch(new RegExp(`^${escaped(quat(log))}`));
  const tlog = core.quatMultiply(new Float64Array([t, 0, 0, 0]), log);
  expect(await readout('tlog').textContent()).toBe(quat(tlog));
  expect(await readout('exp').textContent()).toBe(`${quat(core.quatExp(tlog))}\u00a0: égal à qᵗ`);
  expect(await readout('nez').textContent()).toBe(tuple(core.quatRotateVector(qt, new Float64Array([0, 0, 1]))));
}
const escaped = (s: string) => s.replace(/[[\]()]/g, '\\$&');

describe('the view draws', () => {
  it('its canvas shows a drawing, not a blank or black square', async () => {
    await fig().scrollIntoViewIfNeeded();
    expect(await fig().locator('.widget-poster').isVisible(), 'the poster is hidden once live').toBe(false);
    const { ink, colors } = await stagePixels(page, id);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink, 'share of drawn pixels (a black or uniform canvas fails)').toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });
});

describe('quaternion-log-exp-puissance', () => {
  const q = rot([0, 1, 0], 120);

  it('ArrowRight on t gives the core’s log q, t log q, exp(t log q) = qᵗ, and the URL follows', async () => {
    await link(BASE, 'qt', quat(core.quatPow(q, 0.5)));
    expect(await readout('alpha').textContent()).toBe(`${fr(core.quatNorm(core.quatLog(q)), 4, { fixed: true })}\u00a0rad (60,00°)`);
    await slider('t').focus();
    await page.keyboard.press('ArrowRight');
    await expectPower(q, 0.51);
    await expect.poll(() => new URL(page.url()).hash).toContain('t=0.51');
  });

  it('the presets: a third turns 40°, twice is q·q, the reverse is the conjugate', async () => {
    await link(BASE, 'qt', quat(core.quatPow(q, 0.5)));
    await press('tiers');
    await expectPower(q, 1 / 3);
    const [nx, ny, nz, third] = core.quatToAxisAngle(core.quatPow(q, 1 / 3));
    expect(await readout('rotation').textContent()).toBe(`${deg2(third)} autour de ${tuple([nx, ny, nz])}`);
    expect(await readout('rotation').textContent()).toMatch(/^40,00° autour de \(0,0000\u00a0; 1,0000\u00a0; 0,0000\)$/);
    await press('double');
    await expectPower(q, 2);
    expect(await readout('qt').textContent()).toBe(quat(core.quatMultiply(q, q)));
    await press('inverse');
    await expectPower(q, -1);
    expect(await readout('qt').textContent()).toBe(quat(core.quatConjugate(q)));
  });

  it('typed French values « 0,25 » for t and « 45,5 » for θ give the core’s qᵗ', async () => {
    await link(BASE, 'qt', quat(core.quatPow(q, 0.5)));
    await entry('t').fill('0,25');
    await entry('t').press('Enter');
    await expectPower(q, 0.25);
    await entry('theta').fill('45,5');
    await entry('theta').press('Enter');
    await expectPower(rot([0, 1, 0], 45.5), 0.25);
  });

  it('Home on θ: the log of the identity is zero, and qᵗ stays [1 (0 0 0)]', async () => {
    await link(BASE, 'qt', quat(core.quatPow(q, 0.5)));
    await slider('theta').focus();
    await page.keyboard.press('Home');
    await expect.poll(() => readout('log').textContent()).toContain('le logarithme de l’identité est nul');
    expect(await readout('qt').textContent()).toBe(quat([1, 0, 0, 0]));
    expect(await readout('rotation').textContent()).toBe('0,00°\u00a0: l’orientation de référence');
    expect(await slider('theta').getAttribute('aria-valuetext')).toBe('0 degré');
  });

  it('the hash restores −q: another qᵗ, 120° from the power of +q, and slerp takes the other sign', async () => {
    const d = rot([1, 1, 1], 120);
    const minus = core.quatNegate(d);
    const t = 0.333333;
    await link('axe=d&theta=120&signe=moins&t=0.333333', 'qt', quat(core.quatPow(minus, t)));
    expect(await readout('q').textContent()).toBe(quat(minus));
    expect(await readout('autre').textContent()).toBe(quat(core.quatPow(d, t)));
    const gap = core.quatAngle(core.quatPow(minus, t), core.quatPow(d, t));
    expect(await readout('ecart').textContent()).toBe(`${deg2(gap)}\u00a0: deux orientations différentes`);
    expect(deg2(gap)).toBe('120,00°');
    expect(await readout('slerp').textContent()).toBe(
      `${quat(core.slerp(new Float64Array([1, 0, 0, 0]), minus, t))}\u00a0: l’orientation de la puissance de l’autre signe`,
    );
    expect(await fig().locator('input[type="radio"][value="moins"]').isChecked()).toBe(true);
  });
});

describe('the page', () => {
  it('has no console error, and no axe violation in its figures, in the light and dark themes', async () => {
    expect(w.errors).toEqual([]);
    await expectFiguresAccessible(page);
  });
});
