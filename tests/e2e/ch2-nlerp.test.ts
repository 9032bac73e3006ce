// Lesson 15 of chapter 2 (nlerp) and its widget, on one page of the built site: the view draws
// in WebGL; keyboard changes and a typed French value give the core's numbers (slerp and nlerp
// at t, the rotation each has done, their speeds on a step of t), computed here through the
// bindings and formatted with web/format.mjs; the URL hash restores a state; the timing runs
// only on request and shows its sample count; no axe violation in the figures, after the interactions, in the light and dark themes (the whole page: pages.test.ts).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { fr, frQuat } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { newPage, openSite, stagePixels, waitLive, type Site, type Watch } from './browser';
import { expectFiguresAccessible } from './lesson';

const URL_ = '/chapitre-2/nlerp/';
const id = 'nlerp';

let site: Site;
let context: BrowserContext;
let page: Page;
let w: Watch;

beforeAll(async () => {
  site = await openSite();
  ({ context, page, w } = await newPage(site));
  await page.goto(site.url + URL_, { waitUntil: 'networkidle' });
  await reach();
  await waitLive(page, id);
}, 120_000);
afterAll(async () => {
  await context?.close();
  await site?.close();
});

const quat = (v: ArrayLike<number>) => frQuat(v, 4, { fixed: true });
const deg = (rad: number) => `${fr(core.degrees(rad), 2, { fixed: true })}°`;
const speed = (rad: number) => `${fr(core.degrees(rad), 1, { fixed: true })}° par unité de t`;
const fig = () => page.locator(`figure[data-instance="${id}"]`);
const readout = (key: string) => fig().locator(`[data-key="${key}"]`);
const slider = (key: string) => fig().locator(`input[type="range"][data-field="${key}"]`);
const entry = (key: string) => fig().locator(`input[type="text"][data-field="${key}"]`);
const heading = (h: number) => core.eulerToQuaternion(core.radians(h), 0, 0);
const I = new Float64Array([1, 0, 0, 0]);

/** What the widget must show for q0 = identity, q1 = heading h1, at t: every number from the core. */
function expected(h1: number, t: number) {
  const q1 = heading(h1);
  const qs = core.slerp(I, q1, t);
  const qn = core.nlerp(I, q1, t);
  const k = Math.min(99, Math.round(t * 100));
  const step = (f: typeof core.slerp) => core.quatAngle(f(I, q1, k / 100), f(I, q1, (k + 1) / 100)) * 100;
  return {
    rotation: deg(core.quatAngle(I, q1)),
    qs: quat(qs),
    qn: quat(qn),
    turnedS: deg(core.quatAngle(I, qs)),
    turnedN: deg(core.quatAngle(I, qn)),
    gap: deg(core.quatAngle(qs, qn)),
    speedS: speed(step(core.slerp)),
    speedN: speed(step(core.nlerp)),
  };
}

async function expectReadouts(want: Record<string, string>) {
  for (const [key, text] of Object.entries(want)) expect(await readout(key).textContent(), key).toBe(text);
}

/** Brings the figure on screen (sections far away are laid out only when near: repeated). */
async function reach() {
  for (let i = 0; i < 8; i++) {
    const top = await fig().evaluate((e) => {
      e.scrollIntoView({ block: 'start' });
      return e.getBoundingClientRect().top;
    });
    await page.waitForTimeout(120);
    const now = await fig().evaluate((e) => e.getBoundingClientRect().top);
    if (Math.abs(now - top) < 2 && Math.abs(now) < 50) return;
  }
}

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

const base = (h1: number, t: number, n = '100000') => `h0=0&p0=0&b0=0&h1=${h1}&p1=0&b1=0&t=${t}&echantillons=${n}`;

describe('nlerp', () => {
  it('its canvas shows a drawing, not a blank or black square', async () => {
    await reach();
    expect(await fig().locator('.widget-poster').isVisible(), 'the poster is hidden once live').toBe(false);
    const { ink, colors } = await stagePixels(page, id);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink, 'share of drawn pixels (a black or uniform canvas fails)').toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('the lesson’s state shows the core’s slerp and nlerp at t = 0,25, nlerp behind', async () => {
    await link(base(160, 0.25), 'qn', expected(160, 0.25).qn);
    await expectReadouts(expected(160, 0.25));
    const turned = core.quatAngle(I, core.nlerp(I, heading(160), 0.25));
    expect(turned, 'nlerp is behind slerp at t = ¼').toBeLessThan(core.quatAngle(I, core.slerp(I, heading(160), 0.25)));
  });

  it('ArrowRight, PageUp, Home and End on t give the core’s values at each t', async () => {
    await link(base(160, 0.25), 'qn', expected(160, 0.25).qn);
    const t = slider('t');
    await t.focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => readout('qn').textContent()).toBe(expected(160, 0.26).qn);
    await expectReadouts(expected(160, 0.26));
    await page.keyboard.press('Home');
    await expect.poll(() => readout('speedN').textContent()).toBe(expected(160, 0).speedN);
    await expectReadouts(expected(160, 0));
    await page.keyboard.press('End');
    await expect.poll(() => readout('qn').textContent()).toBe(expected(160, 1).qn);
    await expectReadouts(expected(160, 1));
    await page.keyboard.press('PageDown');
    await expect.poll(async () => Number(await t.inputValue())).toBeLessThan(1);
    await expect.poll(() => new URL(page.url()).hash).toMatch(/t=0\.\d/);
  });

  it('a typed French angle « 37,5 » for h₁ gives the core’s rotation and speeds', async () => {
    await link(base(160, 0.25), 'qn', expected(160, 0.25).qn);
    const h1 = entry('h1');
    await h1.fill('37,5');
    await h1.press('Enter');
    await expect.poll(() => readout('rotation').textContent()).toBe(expected(37.5, 0.25).rotation);
    await expectReadouts(expected(37.5, 0.25));
  });

  it('the hash restores a state: the half turn, whose nlerp speed doubles from the ends to the middle', async () => {
    await link(base(180, 0.5), 'qs', expected(180, 0.5).qs);
    await expectReadouts(expected(180, 0.5));
    expect(await readout('gap').textContent(), 'slerp and nlerp meet at the middle').toBe('0,00°');
    const range = await readout('range').textContent();
    expect(range, 'the ratio of the speeds, about 2').toMatch(/\(rapport 1,9\d\d\)$/);
    expect(await slider('h1').getAttribute('aria-valuetext')).toBe('180 degrés');
  });

  it('times nothing at load; the button times both batches and shows the sample count', async () => {
    const status = fig().locator('.widget-status');
    await link(base(160, 0.25, '1000'), 'qn', expected(160, 0.25).qn);
    expect(await status.textContent(), 'no timing before the reader asks').not.toMatch(/Mesuré/);
    await fig().locator('button[data-action="chronometrer"]').click();
    await expect
      .poll(() => status.textContent())
      .toMatch(
        /^Mesuré dans cette page, par le cœur \(wasm\), pour 1\u202f000\u00a0échantillons\u00a0: slerp \d+,\d{3}\u00a0ms .*nlerp \d+,\d{3}\u00a0ms/,
      );
    expect(await status.textContent()).not.toMatch(/NaN|undefined/);
  });
});

describe('the page', () => {
  it('has no console error, and no axe violation in its figures, in the light and dark themes', async () => {
    expect(w.errors).toEqual([]);
    await expectFiguresAccessible(page);
  });
});
