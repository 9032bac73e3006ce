// The two widgets of the lesson « Les matrices de rotation »: matrices (a typed matrix, its
// orthonormality error, determinant and verdict, Gram-Schmidt and the transpose) and
// derive-matrices (the core's drift experiment, plotted on a log scale). Each draws with WebGL,
// answers the keyboard with readouts equal to the core's values for the same state (computed
// here with the core, formatted with web/format.mjs), restores its state from the URL hash
// (hashchange, no reload); axe in both themes: pages.test.ts. One browser, one page.
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { core } from '../helpers/core';
import { fr, frSci } from '../../web/format.mjs';
import { stagePixels, waitLive, type Watch } from './browser';
import { useLessonPage } from './lesson';

const URL_PATH = '/chapitre-2/matrices/';
const START = [0.8, 0, -0.6, 0.36, 0.8, 0.48, 0.48, -0.6, 0.64];

let page: Page;
let w: Watch;
useLessonPage(URL_PATH, ['matrices', 'derive-matrices'], (l) => {
  ({ page, w } = l);
});

const fig = (id: string) => page.locator(`figure[data-instance="${id}"]`);
const text = (id: string, key: string) => fig(id).locator(`[data-key="${key}"]`).textContent();
const cells = (id: string, key: string) => fig(id).locator(`[data-key="${key}"] td`).allTextContents();
const f4 = (x: number) => fr(x, 4, { fixed: true });

/** Sets the URL hash (the runtime listens to hashchange: no reload). */
const hash = (h: string) => page.evaluate((v) => (location.hash = v), h);

/** What the matrices widget must show for M (row-major), Gram-Schmidt on or off, from the core. */
function matricesExpected(m: number[], gs: boolean) {
  const A = gs ? core.orthonormalize(new Float64Array(m)) : new Float64Array(m);
  const error = core.matrixOrthonormalityError(A);
  const det = core.matrixDeterminant(A);
  return {
    A: Array.from(A, f4),
    erreur: f4(error),
    det: f4(det),
    AAt: Array.from(core.matrixMultiply(A, core.matrixTranspose(A)), f4),
    rotation: error < 1e-3 && det > 0,
  };
}
async function matricesShown() {
  return {
    A: await cells('matrices', 'A'),
    erreur: await text('matrices', 'erreur'),
    det: await text('matrices', 'det'),
    AAt: await cells('matrices', 'AAt'),
    rotation: (await fig('matrices').locator('[data-key="rotation"]').getAttribute('data-flag')) !== 'faux',
  };
}

/** The table of derive-matrices for (n, angle in degrees, k, measure), from the core. */
function driftExpected(n: number, angle: number, k: number, mesure: 'forme' | 'angle') {
  const last = (kk: number) => {
    const d = core.driftExperiment(10 ** n, 60, core.radians(angle), new Float64Array([1, 2, 3]), kk);
    return d.subarray(d.length - 9);
  };
  const plain = last(0);
  const fixed = k ? last(k) : null;
  const value = (g: Float64Array | null, s: number) => (g ? frSci(mesure === 'angle' ? core.degrees(g[4 + s]) : g[s], 1) : '—');
  const names = ['M f32', 'M f64', 'q f32', 'q f64'];
  return names.flatMap((name, i) => [name, value(plain, i + 1), value(fixed, i + 1)]);
}

describe('matrices', () => {
  it('draws with WebGL: ink and many colours, the poster hidden', async () => {
    await waitLive(page, 'matrices');
    expect(await fig('matrices').locator('.widget-poster').isVisible()).toBe(false);
    const { ink, colors } = await stagePixels(page, 'matrices');
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink, 'share of drawn pixels (a black or uniform canvas fails)').toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('starts on a rotation: error 0, det 1, M·Mᵀ = I, as the core computes', async () => {
    expect(await matricesShown()).toEqual(matricesExpected(START, false));
  });

  it('a French value typed in m₂₁ breaks the rotation; Gram-Schmidt (keyboard) repairs it; the transpose applies', async () => {
    const cell = fig('matrices').locator('input[data-field="M"]').nth(3);
    await cell.fill('0,66');
    await cell.press('Enter');
    const broken = START.map((v, i) => (i === 3 ? 0.66 : v));
    await expect.poll(matricesShown).toEqual(matricesExpected(broken, false));
    expect(await text('matrices', 'rotation')).toContain('non');
    await fig('matrices').locator('input[data-field="gs"]').focus();
    await page.keyboard.press('Space');
    await expect.poll(matricesShown).toEqual(matricesExpected(broken, true));
    expect(await text('matrices', 'rotation')).toContain('oui');
    // a text that is not a number: a French message, the state kept
    await cell.fill('deux');
    await cell.press('Enter');
    await expect.poll(() => fig('matrices').locator('[data-error="M"]').textContent()).toMatch(/\S/);
    expect(await matricesShown()).toEqual(matricesExpected(broken, true));
  });

  it('restores a sheared matrix from the URL hash: det 1 but not a rotation', async () => {
    await hash('#matrices?M=1,0,0,0.5,1,0,0,0,1&gs=0&apres=transposee');
    const shear = [1, 0, 0, 0.5, 1, 0, 0, 0, 1];
    await expect.poll(matricesShown).toEqual(matricesExpected(shear, false));
    expect(await text('matrices', 'det')).toBe(f4(1));
    expect(await fig('matrices').locator('input[data-field="apres"][value="transposee"]').isChecked()).toBe(true);
  });
});

describe('derive-matrices', () => {
  it('draws with WebGL: ink and many colours', async () => {
    await waitLive(page, 'derive-matrices');
    const { ink, colors } = await stagePixels(page, 'derive-matrices');
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink).toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('Home, ArrowRight and End on n give the core’s errors for 10³, 10⁴ and 10⁶ products', async () => {
    const slider = fig('derive-matrices').locator('input[type="range"][data-field="n"]');
    await slider.focus();
    const table = () => cells('derive-matrices', 'erreurs');
    await page.keyboard.press('Home');
    await expect.poll(table).toEqual(driftExpected(3, 1, 0, 'forme'));
    await page.keyboard.press('ArrowRight');
    await expect.poll(table).toEqual(driftExpected(4, 1, 0, 'forme'));
    expect(await slider.getAttribute('aria-valuetext')).toBe('4');
    await page.keyboard.press('End');
    await expect.poll(table, { timeout: 10_000 }).toEqual(driftExpected(6, 1, 0, 'forme'));
    expect(await text('derive-matrices', 'N')).toContain(fr(1e6, 0));
  });

  it('the correction radios (keyboard) fill the corrected column with the core’s values', async () => {
    await hash('#derive-matrices?n=4&angle=1&k=0&mesure=forme');
    await fig('derive-matrices').locator('input[data-field="k"][value="0"]').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => cells('derive-matrices', 'erreurs')).toEqual(driftExpected(4, 1, 10, 'forme'));
  });

  it('restores its state from the URL hash: angle errors, corrected every 100 steps', async () => {
    await hash('#derive-matrices?n=5&angle=2.5&k=100&mesure=angle');
    await expect.poll(() => cells('derive-matrices', 'erreurs')).toEqual(driftExpected(5, 2.5, 100, 'angle'));
    expect(await fig('derive-matrices').locator('input[data-field="mesure"][value="angle"]').isChecked()).toBe(true);
  });

  it('runs 10⁶ products off the main thread: « calcul en cours » at once, then the core’s values', async () => {
    const during = await page.evaluate(async () => {
      location.hash = '#derive-matrices?n=6&angle=0.7&k=100&mesure=forme';
      await new Promise((r) => setTimeout(r, 0));
      const t = performance.now();
      const shown = document.querySelector('figure[data-instance="derive-matrices"] [data-key="N"]')?.textContent ?? '';
      // the time the worker takes, from the main thread: the readout fills in
      while (document.querySelector('figure[data-instance="derive-matrices"] [data-key="N"]')?.textContent?.includes('en cours'))
        await new Promise((r) => setTimeout(r, 5));
      return { shown, ms: performance.now() - t };
    });
    console.log(`derive-matrices: 2 × 10⁶ products in the worker, ${during.ms.toFixed(0)} ms`);
    expect(during.shown, 'the main thread answers before the worker').toContain('calcul en cours');
    await expect.poll(() => cells('derive-matrices', 'erreurs'), { timeout: 10_000 }).toEqual(driftExpected(6, 0.7, 100, 'forme'));
    expect(w.errors).toEqual([]);
    expect(w.external).toEqual([]);
  });
});
