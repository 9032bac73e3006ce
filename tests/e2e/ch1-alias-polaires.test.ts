// The lesson « Alias et forme canonique des coordonnées polaires » and its two widgets:
// alias-polaires (a point and its aliases ((−1)ᵏ r ; θ + k·180°)) and forme-canonique-polaire
// (the canonicalization step by step). Each draws in WebGL, answers the keyboard and French
// typing with readouts equal to the core's values for the same state, restores its state from
// the URL hash (axe in both themes: pages.test.ts). One site, one page for
// the keyboard checks.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { fr, frDeg, frTuple } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { newPage, stagePixels, waitLive, type Site, type Watch } from './browser';
import { useLessonPage } from './lesson';

const URL_LESSON = '/chapitre-1/alias-polaires/';
const A = 'alias-polaires';
const F = 'forme-canonique-polaire';
const rad = (deg: number) => core.radians(deg);
/** A polar pair as the widgets show it: `(−2,5 ; 220°)`. */
const pair = (r: number, thetaDeg: number) => `(${fr(r, 2)}\u00a0; ${frDeg(thetaDeg, 2)})`;
const xy3 = (v: ArrayLike<number>) => frTuple(v, 3, { fixed: true });

let site: Site;
let page: Page;
let watch: Watch;
useLessonPage(URL_LESSON, [A, F], (l) => {
  ({ site, page, w: watch } = l);
});

const readout = (id: string, key: string) => page.locator(`figure[data-instance="${id}"] [data-key="${key}"]`);
const slider = (id: string, key: string) => page.locator(`#${id}-${key}-range`);
const field = (id: string, key: string) => page.locator(`#${id}-${key}-text`);

/** Types a French value in a field and validates it with Enter. */
async function type(id: string, key: string, text: string) {
  await field(id, key).fill(text);
  await field(id, key).press('Enter');
}

describe('alias-polaires', () => {
  it('draws its constructions in WebGL: ink and several colours, the poster hidden', async () => {
    // back in view (the figure below may have taken its WebGL context meanwhile)
    await waitLive(page, A);
    expect(await page.locator(`figure[data-instance="${A}"] .widget-poster`).isVisible()).toBe(false);
    const { ink, colors } = await stagePixels(page, A);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink, 'share of drawn pixels (a black or uniform canvas fails)').toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('ArrowRight on r, End on k: the alias on view and the point are the core’s, and every alias lands on P', async () => {
    await slider(A, 'r').focus();
    await page.keyboard.press('ArrowRight');
    const P = core.polarToCartesian(2.6, rad(40));
    await expect.poll(() => readout(A, 'P').textContent()).toBe(xy3(P));
    await slider(A, 'k').focus();
    await page.keyboard.press('End');
    const [r4, t4] = core.polarAlias(2.6, rad(40), 4);
    await expect
      .poll(() => readout(A, 'focus').textContent())
      .toBe(
        `k = 4 (hors de la plage choisie, de −1 à 2)\u00a0: ${pair(r4, core.degrees(t4))}, tourner de ${frDeg(core.degrees(t4), 2)}, puis avancer de 2,6`,
      );
    expect(await readout(A, 'focusXY').textContent()).toBe(xy3(core.polarToCartesian(r4, t4)));
    expect(await readout(A, 'focusXY').textContent()).toBe(xy3(P));
    expect(await slider(A, 'k').getAttribute('aria-valuetext')).toBe('4');
    // Home takes k to −4: four half-turns the other way, and the walk forwards again
    await page.keyboard.press('Home');
    const [rm, tm] = core.polarAlias(2.6, rad(40), -4);
    await expect.poll(() => readout(A, 'focus').textContent()).toContain(pair(rm, core.degrees(tm)));
  });

  it('reads θ typed the French way (« 3π/4 », « −1,5 rad »); the list holds the core’s aliases', async () => {
    await type(A, 'theta', '3π/4');
    await slider(A, 'k').focus();
    await page.keyboard.press('End');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    const [r2, t2] = core.polarAlias(2.6, (3 * Math.PI) / 4, 2);
    await expect
      .poll(() => readout(A, 'focus').textContent())
      .toBe(`k = 2\u00a0: ${pair(r2, core.degrees(t2))}, tourner de ${frDeg(core.degrees(t2), 2)}, puis avancer de 2,6`);
    const list = [-1, 0, 1, 2].map((k) => {
      const [r, t] = core.polarAlias(2.6, (3 * Math.PI) / 4, k);
      return `k = ${fr(k)}\u00a0: ${pair(r, core.degrees(t))}`;
    });
    expect(await readout(A, 'liste').textContent()).toBe(list.join(' · '));
    await type(A, 'theta', '−1,5 rad');
    const [cr, ct] = core.canonicalPolar(2.6, -1.5);
    await expect.poll(() => readout(A, 'canonique').textContent()).toBe(pair(cr, core.degrees(ct)));
    // a bad entry explains in French and changes nothing
    await type(A, 'theta', '12 pommes');
    await expect.poll(() => page.locator(`figure[data-instance="${A}"] [data-error="theta"]`).textContent()).not.toBe('');
    expect(await readout(A, 'canonique').textContent()).toBe(pair(cr, core.degrees(ct)));
    expect(watch.errors).toEqual([]);
  });
});

describe('alias-polaires with k outside its range', () => {
  it('k = 4 with kmin = kmax = 0: the readout says the alias on view lies outside the listed range', async () => {
    const { context: c, page: p } = await newPage(site);
    await p.goto(`${site.url}${URL_LESSON}#${A}?r=2.5&theta=40&kmin=0&kmax=0&k=4`, { waitUntil: 'networkidle' });
    const [r4, t4] = core.polarAlias(2.5, rad(40), 4);
    const [r0, t0] = core.polarAlias(2.5, rad(40), 0);
    const focus = p.locator(`figure[data-instance="${A}"] [data-key="focus"]`);
    await expect
      .poll(() => focus.textContent())
      .toBe(
        `k = 4 (hors de la plage choisie, de 0 à 0)\u00a0: ${pair(r4, core.degrees(t4))}, tourner de ${frDeg(core.degrees(t4), 2)}, puis avancer de 2,5`,
      );
    expect(await p.locator(`figure[data-instance="${A}"] [data-key="liste"]`).textContent()).toBe(
      `k = 0\u00a0: ${pair(r0, core.degrees(t0))}`,
    );
    await c.close();
  });
});

describe('forme-canonique-polaire', () => {
  it('draws in WebGL: ink and several colours', async () => {
    await waitLive(page, F);
    const { ink, colors } = await stagePixels(page, F);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink).toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('starts at the reference (−5 ; −720°), step 0, and steps with the buttons: the state is the core’s, the point never moves', async () => {
    const steps = core.canonicalPolarSteps(-5, rad(-720));
    const P = xy3(core.polarToCartesian(-5, rad(-720)));
    const next = page.locator(`figure[data-instance="${F}"] button[data-action="suivante"]`);
    expect(await readout(F, 'etat').textContent()).toBe(`étape 0\u00a0: ${pair(-5, -720)}`);
    expect(await readout(F, 's0').locator('..').getAttribute('aria-current')).toBe('step');
    for (let i = 1; i <= 3; i++) {
      await next.click();
      const [r, t] = [steps[5 * (i - 1) + 3], steps[5 * (i - 1) + 4]];
      await expect.poll(() => readout(F, 'etat').textContent()).toBe(`étape ${i}\u00a0: ${pair(r, core.degrees(t))}`);
      expect(await readout(F, 'xy').textContent(), `the point after step ${i}`).toBe(P);
      // the step on view is marked (aria-current, ▶ and bold), the others are not
      expect(await readout(F, `s${i}`).locator('..').getAttribute('aria-current')).toBe('step');
      expect(
        await readout(F, `s${i - 1}`)
          .locator('..')
          .getAttribute('aria-current'),
      ).toBeNull();
      expect(await readout(F, `s${i}`).textContent()).toMatch(/^▶ /);
      expect(await readout(F, `s${i}`).evaluate((e) => Number(getComputedStyle(e).fontWeight))).toBeGreaterThanOrEqual(700);
    }
    const [cr, ct] = core.canonicalPolar(-5, rad(-720));
    expect(await readout(F, 'canonique').textContent()).toBe(pair(cr, core.degrees(ct)));
    expect(await readout(F, 'canonique').textContent()).toBe('(5\u00a0; 180°)');
  });

  it('reads a pair typed the French way (« −2 », « 7,5 rad »); Home and ArrowRight on the step slider replay it', async () => {
    await type(F, 'r', '−2');
    await type(F, 'theta', '7,5 rad');
    const [cr, ct] = core.canonicalPolar(-2, 7.5);
    await expect.poll(() => readout(F, 'canonique').textContent()).toBe(pair(cr, core.degrees(ct)));
    await slider(F, 'etape').focus();
    await page.keyboard.press('Home');
    await expect.poll(() => readout(F, 'etat').textContent()).toBe(`étape 0\u00a0: ${pair(-2, core.degrees(7.5))}`);
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    const s = core.canonicalPolarSteps(-2, 7.5);
    await expect.poll(() => readout(F, 'etat').textContent()).toBe(`étape 2\u00a0: ${pair(s[8], core.degrees(s[9]))}`);
    expect(await slider(F, 'etape').getAttribute('aria-valuetext')).toBe('2');
    expect(await readout(F, 'xy').textContent()).toBe(xy3(core.polarToCartesian(-2, 7.5)));
    expect(watch.errors).toEqual([]);
  });
});

describe('the lesson page', () => {
  it('restores both widgets from the URL hash', async () => {
    const { context: c, page: p } = await newPage(site);
    const hash = `#${A}.r=-2&${A}.theta=180&${A}.k=3&${F}.r=3&${F}.theta=-180&${F}.etape=3`;
    await p.goto(`${site.url}${URL_LESSON}${hash}`, { waitUntil: 'networkidle' });
    await waitLive(p, A);
    await waitLive(p, F);
    const [r3, t3] = core.polarAlias(-2, Math.PI, 3);
    const at = (id: string, key: string) => p.locator(`figure[data-instance="${id}"] [data-key="${key}"]`).textContent();
    await expect
      .poll(() => at(A, 'focus'))
      .toBe(
        `k = 3 (hors de la plage choisie, de −1 à 2)\u00a0: ${pair(r3, core.degrees(t3))}, tourner de ${frDeg(core.degrees(t3), 2)}, puis avancer de 2`,
      );
    const [cr, ct] = core.canonicalPolar(3, -Math.PI);
    await expect.poll(() => at(F, 'etat')).toBe(`étape 3\u00a0: ${pair(cr, core.degrees(ct))}`);
    expect(await at(F, 'etat')).toBe('étape 3\u00a0: (3\u00a0; 180°)');
    await c.close();
  });
});
