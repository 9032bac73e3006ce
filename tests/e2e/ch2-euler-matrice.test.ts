// Lesson 17 of chapter 2 (euler-matrice) and its two widgets, on one page of the built site:
// euler-vers-matrice (angles → M = B·P·H, the focused cell and its factors, the round trip) and
// matrice-vers-euler (a typed rotation → canonical angles, the general or gimbal-lock branch,
// the round trip; a matrix that is not a rotation refused in French, the state kept). Each view
// draws with WebGL; keyboard changes and typed French values give the core's numbers, computed
// here through the bindings and formatted with web/format.mjs; the URL hash restores a state
// (hashchange, no reload); no console error and no axe violation in the figures, after the interactions, in the light and dark themes (the whole page: pages.test.ts).
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { fr, frDeg, frSci } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { stagePixels, waitLive, type Watch } from './browser';
import { expectFiguresAccessible, useLessonPage } from './lesson';

const URL_PATH = '/chapitre-2/euler-matrice/';
const EM = 'euler-vers-matrice';
const ME = 'matrice-vers-euler';
const START = [0.6, 0.8, 0, -0.48, 0.36, 0.8, 0.64, -0.48, 0.6];

let page: Page;
let w: Watch;
useLessonPage(URL_PATH, [EM, ME], (l) => {
  ({ page, w } = l);
});

const fig = (id: string) => page.locator(`figure[data-instance="${id}"]`);
const text = (id: string, key: string) => fig(id).locator(`[data-key="${key}"]`).textContent();
const cells = (id: string, key: string) => fig(id).locator(`[data-key="${key}"] td`).allTextContents();
const activeRow = (id: string, key: string) =>
  fig(id)
    .locator(`[data-key="${key}"] tbody tr`)
    .evaluateAll((rows) => rows.findIndex((r) => r.getAttribute('aria-current') === 'true'));
const hash = (h: string) => page.evaluate((v) => (location.hash = v), h);
const f4 = (x: number) => fr(x, 4, { fixed: true });
const deg2 = (x: number) => frDeg(core.degrees(x), 2);
const triple = (e: ArrayLike<number>) => `(${Array.from(e, deg2).join('\u00a0; ')})`;
const NAMES = ['m₁₁', 'm₁₂', 'm₁₃', 'm₂₁', 'm₂₂', 'm₂₃', 'm₃₁', 'm₃₂', 'm₃₃'];

/** What euler-vers-matrice must show for (h, p, b) in degrees, from the core. */
function emExpected(h: number, p: number, b: number) {
  const M = core.eulerToMatrix(core.radians(h), core.radians(p), core.radians(b));
  const back = core.matrixToEuler(M);
  const again = core.eulerToMatrix(back[0], back[1], back[2]);
  const gap = Math.max(...Array.from(M, (m, i) => Math.abs(m - again[i])));
  return { M: Array.from(M, f4), retour: triple(back), ecart: frSci(gap, 1) };
}
async function emShown() {
  return { M: await cells(EM, 'M'), retour: await text(EM, 'retour'), ecart: await text(EM, 'ecart') };
}

/** What matrice-vers-euler must show for a typed rotation M, from the core. */
function meExpected(typed: number[]) {
  const M = core.orthonormalize(new Float64Array(typed));
  const e = core.matrixToEuler(M);
  const again = core.eulerToMatrix(e[0], e[1], e[2]);
  const gap = Math.max(...Array.from(M, (m, i) => Math.abs(m - again[i])));
  return {
    angles: triple(e),
    valeurs: [e[1], e[0], e[2]].map(deg2),
    retour: Array.from(again, f4),
    ecart: frSci(gap, 1),
    pole: Math.abs(e[1]) === Math.PI / 2,
  };
}
async function meShown() {
  const table = await fig(ME)
    .locator('[data-key="formules"] tbody tr')
    .evaluateAll((rows) => rows.map((r) => r.lastElementChild?.textContent));
  return {
    angles: await text(ME, 'angles'),
    valeurs: table,
    retour: await cells(ME, 'retour'),
    ecart: await text(ME, 'ecart'),
    pole: (await text(ME, 'branche'))!.startsWith('blocage'),
  };
}
/** A 6-decimal copy of the matrix of (h, p, b) in degrees, as the model's actions write it. */
const matrixOf = (h: number, p: number, b: number) =>
  Array.from(core.eulerToMatrix(core.radians(h), core.radians(p), core.radians(b)), (v) => Math.round(v * 1e6) / 1e6 + 0);

describe('euler-vers-matrice', () => {
  it('draws with WebGL: ink and many colours, the poster hidden', async () => {
    await waitLive(page, EM);
    expect(await fig(EM).locator('.widget-poster').isVisible()).toBe(false);
    const { ink, colors } = await stagePixels(page, EM);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink, 'share of drawn pixels (a black or uniform canvas fails)').toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('starts at (30° ; 45° ; 60°): M, the round trip and its gap are the core’s; m₃₁ = sin h · cos p', async () => {
    expect(await emShown()).toEqual(emExpected(30, 45, 60));
    const [ch, sh] = core.polarToCartesian(1, core.radians(30));
    const [cp] = core.polarToCartesian(1, core.radians(45));
    const M = core.eulerToMatrix(core.radians(30), core.radians(45), core.radians(60));
    // the widget's formula for m₃₁ and its factors agree with the core's cell
    expect(sh * cp, 'sin h cos p against the core’s m₃₁').toBeCloseTo(M[6], 12);
    expect(ch).toBeGreaterThan(0);
    expect(await text(EM, 'cellule')).toBe(`sin h = ${f4(sh)}\u00a0; cos p = ${f4(cp)}\u00a0; donc m₃₁ = ${f4(M[6])}`);
    expect(await activeRow(EM, 'formules')).toBe(6);
  });

  it('ArrowRight on h, End on p (the pole), Home on b: M and the canonical round trip follow the core', async () => {
    const slider = (k: string) => fig(EM).locator(`input[type="range"][data-field="${k}"]`);
    await slider('h').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(emShown).toEqual(emExpected(31, 45, 60));
    expect(await slider('h').getAttribute('aria-valuetext')).toBe('31 degrés');
    await slider('p').focus();
    await page.keyboard.press('End');
    await expect.poll(emShown).toEqual(emExpected(31, 90, 60));
    // at the pole the round trip is canonical: b = 0, h − b kept
    expect(await text(EM, 'retour')).toBe(triple([core.radians(-29), core.radians(90), 0]));
    await slider('b').focus();
    await page.keyboard.press('Home');
    await expect.poll(emShown).toEqual(emExpected(31, 90, -180));
  });

  it('the cell radios (keyboard) move the focus to m₃₂ = −sin p; a typed French angle is read', async () => {
    await hash(`#${EM}?h=30&p=45&b=60&cellule=m31`);
    await expect.poll(emShown).toEqual(emExpected(30, 45, 60));
    await fig(EM).locator('input[data-field="cellule"][value="m31"]').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => activeRow(EM, 'formules')).toBe(7);
    const [, sp] = core.polarToCartesian(1, core.radians(45));
    const M = core.eulerToMatrix(core.radians(30), core.radians(45), core.radians(60));
    expect(-sp, '−sin p against the core’s m₃₂').toBeCloseTo(M[7], 12);
    expect(await text(EM, 'cellule')).toBe(`sin p = ${f4(sp)}\u00a0; donc ${NAMES[7]} = ${f4(M[7])}`);
    const entry = fig(EM).locator('input[type="text"][data-field="p"]');
    await entry.fill('−20');
    await entry.press('Enter');
    await expect.poll(emShown).toEqual(emExpected(30, -20, 60));
  });

  it('restores a state from the URL hash: a negative heading, the cell m₁₃', async () => {
    await hash(`#${EM}?h=-45&p=0&b=0&cellule=m13`);
    await expect.poll(emShown).toEqual(emExpected(-45, 0, 0));
    expect(await activeRow(EM, 'formules')).toBe(2);
    expect(await fig(EM).locator('input[data-field="cellule"][value="m13"]').isChecked()).toBe(true);
  });
});

describe('matrice-vers-euler', () => {
  it('draws with WebGL: ink and many colours', async () => {
    await waitLive(page, ME);
    const { ink, colors } = await stagePixels(page, ME);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink).toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('starts on the exact matrix: the general branch, the core’s angles, a round trip within 10⁻¹⁵', async () => {
    expect(await meShown()).toEqual({ ...meExpected(START), pole: false });
    expect(await text(ME, 'cellules')).toBe(`m₃₁ = ${f4(0.64)}\u00a0; m₃₃ = ${f4(0.6)}`);
    // the general formula h = atan2(m₃₁, m₃₃) is the core's heading
    const e = core.matrixToEuler(core.orthonormalize(new Float64Array(START)));
    expect(core.atan2(START[6], START[8])).toBeCloseTo(e[0], 12);
  });

  it('refuses a typed matrix that is not a rotation, in French, and keeps the state', async () => {
    const before = await meShown();
    const cell = fig(ME).locator('input[data-field="M"]').first();
    await cell.fill('0,5');
    await cell.press('Enter');
    await expect.poll(() => fig(ME).locator('[data-error="M"]').textContent()).toContain('n’est pas une rotation');
    expect(await meShown()).toEqual(before);
    await cell.fill('0,6');
    await cell.press('Enter');
    await expect.poll(() => fig(ME).locator('[data-error="M"]').textContent()).toBe('');
  });

  it('Enter on « Au pôle » takes the gimbal branch: (45° ; 90° ; 0°), b uses no cell', async () => {
    await fig(ME).locator('button[data-action="nord"]').focus();
    await page.keyboard.press('Enter');
    const M = matrixOf(0, 90, -45);
    await expect.poll(meShown).toEqual({ ...meExpected(M), pole: true });
    expect(await text(ME, 'angles')).toBe(triple([core.radians(45), core.radians(90), 0]));
    await fig(ME).locator('input[data-field="sortie"][value="h"]').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => text(ME, 'cellules')).toBe('aucune');
    expect(await activeRow(ME, 'formules')).toBe(2);
  });

  it('restores the other pole from the URL hash: (30° ; −90° ; 20°) gives (50° ; −90° ; 0°)', async () => {
    const M = matrixOf(30, -90, 20);
    await hash(`#${ME}?M=${M.join(',')}&sortie=p`);
    await expect.poll(meShown).toEqual({ ...meExpected(M), pole: true });
    expect(await text(ME, 'angles')).toBe(triple([core.radians(50), core.radians(-90), 0]));
    expect(await activeRow(ME, 'formules')).toBe(0);
  });

  it('refuses a link whose matrix is not a rotation, in French, and shows the lesson’s state (not « cannot be drawn »)', async () => {
    await hash(`#${ME}?M=1,0,0,0,1,0,0,0,0`);
    const status = fig(ME).locator('.widget-status');
    await expect.poll(() => status.textContent()).toContain('Le lien ne décrit pas un état valide');
    expect(await status.textContent()).toContain('n’est pas une rotation');
    expect(await status.textContent()).not.toContain('ne peut pas être dessiné');
    await expect.poll(meShown).toEqual({ ...meExpected(START), pole: false });
  });
});

describe('the page', () => {
  it('has no console error, and no axe violation in its figures, in the light and dark themes', async () => {
    expect(w.errors).toEqual([]);
    await expectFiguresAccessible(page);
  });
});
