// The lesson « Interpoler des positions et des angles d’Euler » and its two widgets: each draws
// in WebGL, answers the keyboard (APG slider keys, French text entry) and its buttons with
// readouts equal to the core's values for the same state, computed here through the core,
// restores a state from the URL hash, and axe in either theme is pages.test.ts’s. One
// browser, one page.
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { core } from '../helpers/core';
import { fr } from '../../web/format.mjs';
import { stagePixels, waitLive, type Watch } from './browser';
import { useLessonPage } from './lesson';

const URL_PATH = '/chapitre-2/interpolation-euler/';
const LERP = 'lerp';
const IE = 'interpolation-euler';

let page: Page;
let w: Watch;
useLessonPage(URL_PATH, [LERP], (l) => {
  ({ page, w } = l);
});

const readout = (id: string, key: string) => page.locator(`figure[data-instance="${id}"] [data-key="${key}"]`);
const slider = (id: string, field: string) => page.locator(`figure[data-instance="${id}"] input[type="range"][data-field="${field}"]`);
const textField = (id: string, field: string) => page.locator(`figure[data-instance="${id}"] input[type="text"][data-field="${field}"]`);
const button = (id: string, action: string) => page.locator(`figure[data-instance="${id}"] button[data-action="${action}"]`);
/** The cells of the table of the three ways, row by row. */
const tableRows = () =>
  page
    .locator(`figure[data-instance="${IE}"] [data-key="ways"] tbody tr`)
    .evaluateAll((trs) => trs.map((tr) => Array.from(tr.querySelectorAll('td'), (td) => td.textContent ?? '')));
async function type(id: string, field: string, value: string) {
  const f = textField(id, field);
  await f.fill(value);
  await f.press('Enter');
}
const r = (deg: number) => core.radians(deg);
/** A point of the plane as the lerp widget writes it: (x ; y), 3 decimals. */
const pair = (p: ArrayLike<number>) => `(${fr(p[0], 3, { fixed: true })}\u00a0; ${fr(p[1], 3, { fixed: true })})`;
/** An angle in radians as the interpolation widget writes it: degrees, 1 decimal. */
const deg1 = (x: number) => `${fr(core.degrees(x), 1, { fixed: true })}°`;
/** Euler angles (radians) as the interpolation widget writes them. */
const triple = (e: ArrayLike<number>) => `(${Array.from(e, deg1).join('\u00a0; ')})`;

type Method = 'naif' | 'wrap' | 'slerp';
/** One way's orientation at t, straight from the core (no widget code). */
function orientationAt(method: Method, e0: number[], e1: number[], t: number): Float64Array {
  const [a, b] = [e0.map(r), e1.map(r)];
  if (method === 'slerp') return core.slerp(core.eulerToQuaternion(a[0], a[1], a[2]), core.eulerToQuaternion(b[0], b[1], b[2]), t);
  const e = core.lerpEuler(a, b, t, method === 'wrap');
  return core.eulerToQuaternion(e[0], e[1], e[2]);
}
/** The total angle a way turns, summed over 120 steps of t. */
function totalTurned(method: Method, e0: number[], e1: number[]): number {
  let total = 0;
  for (let i = 1; i <= 120; i++)
    total += core.quatAngle(orientationAt(method, e0, e1, (i - 1) / 120), orientationAt(method, e0, e1, i / 120));
  return total;
}

describe('lerp', () => {
  it('draws in WebGL: ink and several colours, the poster hidden', async () => {
    expect(await page.locator(`figure[data-instance="${LERP}"] .widget-poster`).isVisible()).toBe(false);
    const { ink, colors } = await stagePixels(page, LERP);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink, 'share of drawn pixels (a black or uniform canvas fails)').toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('ArrowRight on β (0,25 → 0,26): l is the core’s lerpPoint, the nearest frame n° 16 of 60', async () => {
    await slider(LERP, 'beta').focus();
    await page.keyboard.press('ArrowRight');
    const l = core.lerpPoint([-3, -1.5, 0], [3, 2, 0], 0.26);
    await expect.poll(() => readout(LERP, 'l').textContent()).toBe(pair(l));
    expect(await readout(LERP, 'frame').textContent()).toBe(`n°\u00a016 sur 60, à ${fr(16 / 30, 3)}\u00a0s`);
    expect(await slider(LERP, 'beta').getAttribute('aria-valuetext')).toBe('0,26');
  });

  it('End on the frame rate (60 per second): 120 frames, their spacing from the core’s lerpFrames', async () => {
    await slider(LERP, 'fps').focus();
    await page.keyboard.press('End');
    await expect.poll(() => readout(LERP, 'count').textContent()).toBe('120 (2\u00a0s × 60 images par seconde)');
    const frames = core.lerpFrames([-3, -1.5, 0], [3, 2, 0], 120);
    const [step] = core.cartesianToPolar(frames[0] + 3, frames[1] + 1.5);
    expect(await readout(LERP, 'step').textContent()).toBe(fr(step, 4, { fixed: true }));
  });

  it('reads a French number typed in a field (x de a = −2,5) and refuses one that is not', async () => {
    await type(LERP, 'ax', '−2,5');
    const l = core.lerpPoint([-2.5, -1.5, 0], [3, 2, 0], 0.26);
    await expect.poll(() => readout(LERP, 'l').textContent()).toBe(pair(l));
    await type(LERP, 'ay', 'deux');
    await expect.poll(() => page.locator(`figure[data-instance="${LERP}"] [data-error="ay"]`).textContent()).not.toBe('');
    expect(await readout(LERP, 'l').textContent(), 'unchanged').toBe(pair(l));
  });

  it('the URL hash restores a state: a = (0 ; 0), b = (4 ; 0), β = 0,5 at 30 images per second', async () => {
    await page.evaluate(() => (location.hash = '#lerp?ax=0&ay=0&bx=4&by=0&beta=0.5&fps=30'));
    await expect.poll(() => readout(LERP, 'l').textContent()).toBe(pair(core.lerpPoint([0, 0, 0], [4, 0, 0], 0.5)));
    expect(await readout(LERP, 'frame').textContent()).toBe('n°\u00a030 sur 60, à 1\u00a0s');
  });
});

describe('interpolation-euler', () => {
  it('draws in WebGL: ink and several colours', async () => {
    await waitLive(page, IE);
    const { ink, colors } = await stagePixels(page, IE);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink, 'share of drawn pixels (a black or uniform canvas fails)').toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('starts on −170° → 170° at t = 0,5: the naive way turns 340°, wrapPi and slerp 20°', async () => {
    const [e0, e1] = [
      [-170, 0, 0],
      [170, 0, 0],
    ];
    expect(await readout(IE, 'angles-naif').textContent()).toBe(triple(core.lerpEuler([r(-170), 0, 0], [r(170), 0, 0], 0.5, false)));
    expect(await readout(IE, 'angles-wrap').textContent()).toBe(triple(core.lerpEuler([r(-170), 0, 0], [r(170), 0, 0], 0.5, true)));
    const rows = await tableRows();
    expect(rows.map((row) => row[2])).toEqual((['naif', 'wrap', 'slerp'] as const).map((m) => deg1(totalTurned(m, e0, e1))));
    expect(rows[0][2]).toBe('340,0°');
    expect(rows[1][2]).toBe('20,0°');
  });

  it('ArrowRight on t (0,50 → 0,51): each way’s angles and gap to slerp are the core’s', async () => {
    await slider(IE, 't').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => readout(IE, 't').textContent()).toBe('0,51');
    const [e0, e1] = [
      [-170, 0, 0],
      [170, 0, 0],
    ];
    const ref = orientationAt('slerp', e0, e1, 0.51);
    expect(await readout(IE, 'angles-naif').textContent()).toBe(triple(core.lerpEuler(e0.map(r), e1.map(r), 0.51, false)));
    expect(await readout(IE, 'angles-slerp').textContent()).toBe(triple(core.quaternionToEuler(ref)));
    const gaps = (await tableRows()).map((row) => row[1]);
    expect(gaps).toEqual((['naif', 'wrap', 'slerp'] as const).map((m) => deg1(core.quatAngle(orientationAt(m, e0, e1, 0.51), ref))));
  });

  it('« 720° → 45° »: the naive way turns 675° the wrong way; Home on t gives the start, all gaps 0', async () => {
    await button(IE, 'cas-720').click();
    await expect.poll(async () => (await tableRows())[0]?.[2]).toBe(deg1(totalTurned('naif', [720, 0, 0], [45, 0, 0])));
    expect((await tableRows())[0][2]).toBe('675,0°');
    expect((await tableRows())[1][2]).toBe('45,0°');
    await slider(IE, 't').focus();
    await page.keyboard.press('Home');
    await expect.poll(() => readout(IE, 'angles-naif').textContent()).toBe('(720,0°\u00a0; 0,0°\u00a0; 0,0°)');
    expect((await tableRows()).map((row) => row[1])).toEqual(['0,0°', '0,0°', '0,0°']);
  });

  it('a typed French angle (h₁ = −45°) moves the end; the shortest rotation is the core’s', async () => {
    await type(IE, 'h1', '−45');
    const q0 = core.eulerToQuaternion(r(720), 0, 0);
    const q1 = core.eulerToQuaternion(r(-45), 0, 0);
    await expect.poll(() => readout(IE, 'apart').textContent()).toBe(deg1(core.quatAngle(q0, q1)));
    expect((await tableRows())[0][2]).toBe(deg1(totalTurned('naif', [720, 0, 0], [-45, 0, 0])));
  });

  it('the URL hash restores the pole case: wrapped Euler 20° off slerp at mid-course, slerp through the pole', async () => {
    await page.evaluate(() => (location.hash = '#interpolation-euler?h0=0&p0=70&b0=0&h1=180&p1=70&b1=180&t=0.5'));
    const [e0, e1] = [
      [0, 70, 0],
      [180, 70, 180],
    ];
    const ref = orientationAt('slerp', e0, e1, 0.5);
    await expect.poll(() => readout(IE, 'angles-slerp').textContent()).toBe(triple(core.quaternionToEuler(ref)));
    const rows = await tableRows();
    expect(rows[1][1]).toBe(deg1(core.quatAngle(orientationAt('wrap', e0, e1, 0.5), ref)));
    expect(rows[1][1]).toBe('20,0°');
    expect(rows.map((row) => row[2])).toEqual((['naif', 'wrap', 'slerp'] as const).map((m) => deg1(totalTurned(m, e0, e1))));
    expect(await readout(IE, 'apart').textContent()).toBe('40,0°');
  });
});

describe('the lesson page', () => {
  it('logged no console error and made no request to another origin', () => {
    expect(w.errors).toEqual([]);
    expect(w.external).toEqual([]);
  });
});
