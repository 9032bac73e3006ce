// Lesson 18 of chapter 2 (quaternion-matrice) and its two widgets, on one page of the built site:
// quaternion-vers-matrice (a typed quaternion → the course's M, the focused cell and the
// components it uses, −q giving the same M, the round trip back; the zero quaternion refused in
// French, the state kept) and matrice-vers-quaternion (a typed rotation → the four candidates of
// the largest-component method, the one chosen, the core's quaternion, the round trip). Each view
// draws with WebGL; keyboard changes and typed French values give the core's numbers, computed
// here through the bindings and formatted with web/format.mjs; the URL hash restores a state
// (hashchange, no reload); no console error and no axe violation in the figures, after the interactions, in the light and dark themes (the whole page: pages.test.ts).
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { fr, frQuat, frSci } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { stagePixels, waitLive, type Watch } from './browser';
import { expectDrawn, expectFiguresAccessible, useLessonPage } from './lesson';

const URL_PATH = '/chapitre-2/quaternion-matrice/';
const QM = 'quaternion-vers-matrice';
const MQ = 'matrice-vers-quaternion';
const START_Q = [0.8, 0.4, 0.2, 0.4];
const START_M = [0.6, 0.8, 0, -0.48, 0.36, 0.8, 0.64, -0.48, 0.6];

let page: Page;
let w: Watch;
useLessonPage(URL_PATH, [QM, MQ], (l) => {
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
const q4 = (q: ArrayLike<number>) => frQuat(q, 4, { fixed: true });
const gap = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.max(...Array.from(a, (x, i) => Math.abs(x - b[i])));

/** What quaternion-vers-matrice must show for a typed q, from the core. */
function qmExpected(typed: number[]) {
  const q = core.quatNormalize(new Float64Array(typed));
  const M = core.quaternionToMatrix(q);
  const back = core.matrixToQuaternion(M);
  const negated = gap(core.quatNegate(q), back) < gap(q, back);
  return {
    unitaire: q4(q),
    M: Array.from(M, f4),
    oppose: frSci(gap(M, core.quaternionToMatrix(core.quatNegate(q))), 1),
    transposee: Array.from(core.quaternionToMatrix(core.quatConjugate(q)), f4),
    retour: q4(back),
    negated,
  };
}
async function qmShown() {
  return {
    unitaire: await text(QM, 'unitaire'),
    M: await fig(QM)
      .locator('[data-key="formules"] tbody tr')
      .evaluateAll((rows) => rows.map((r) => r.lastElementChild?.textContent ?? '')),
    oppose: (await text(QM, 'retour'))!.split('à M\u00a0: ')[1],
    transposee: await cells(QM, 'transposee'),
    retour: (await text(QM, 'retour'))!.split(', soit')[0],
    negated: (await text(QM, 'retour'))!.includes('soit −q'),
  };
}

/** What matrice-vers-quaternion must show for a typed rotation, from the core. */
function mqExpected(typed: number[]) {
  const M = core.orthonormalize(new Float64Array(typed));
  const flat = core.matrixToQuaternionCandidates(M);
  const q = core.matrixToQuaternion(M);
  const again = core.quaternionToMatrix(q);
  return {
    chosen: flat[4],
    squares: Array.from(flat.slice(0, 4), (v) => (v !== 0 && Math.abs(v) < 1e-3 ? frSci(v, 2) : f4(v))),
    q: q4(q),
    retour: Array.from(again, f4),
    ecart: frSci(gap(M, again), 1),
  };
}
async function mqShown() {
  const rows = await fig(MQ)
    .locator('[data-key="candidats"] tbody tr')
    .evaluateAll((trs) => trs.map((r) => Array.from(r.children, (c) => c.textContent ?? '')));
  return {
    chosen: rows.findIndex((r) => r[4] === 'oui'),
    squares: rows.map((r) => r[2]),
    q: await text(MQ, 'q'),
    retour: await cells(MQ, 'retour'),
    ecart: await text(MQ, 'ecart'),
  };
}
/** A 6-decimal copy of the matrix of `deg` degrees about `axis`, as the model's actions write it. */
const turn = (axis: number[], deg: number) =>
  Array.from(
    core.quaternionToMatrix(core.quatFromAxisAngle(new Float64Array(axis), core.radians(deg))),
    (v) => Math.round(v * 1e6) / 1e6 + 0,
  );

describe('quaternion-vers-matrice', () => {
  it('draws with WebGL: ink and many colours, the poster hidden', async () => {
    await expectDrawn(page, QM);
  });

  it('starts at [0,8 (0,4 0,2 0,4)]: M is lesson 17’s exact matrix, m₁₂ = 2xy + 2wz uses all four components', async () => {
    expect(await qmShown()).toEqual(qmExpected(START_Q));
    const M = core.quaternionToMatrix(new Float64Array(START_Q));
    expect(gap(M, START_M), 'the core’s M against the exact matrix').toBeLessThan(1e-15);
    expect(await text(QM, 'cellule')).toBe(
      `w = ${f4(0.8)}\u00a0; x = ${f4(0.4)}\u00a0; y = ${f4(0.2)}\u00a0; z = ${f4(0.4)}\u00a0; donc m₁₂ = ${f4(M[1])}`,
    );
    expect(await activeRow(QM, 'formules')).toBe(1);
  });

  it('Enter on « −q » keeps M and turns the round trip’s sign; a typed French quaternion is normalized', async () => {
    await fig(QM).locator('button[data-action="oppose"]').focus();
    await page.keyboard.press('Enter');
    const minus = Array.from(core.quatNegate(new Float64Array(START_Q)));
    await expect.poll(qmShown).toEqual(qmExpected(minus));
    expect((await qmShown()).M).toEqual(qmExpected(START_Q).M);
    expect((await qmShown()).negated, 'the round trip gives −(−q)').toBe(true);
    const entries = fig(QM).locator('input[type="text"][data-field="q"]');
    const typed = ['1', '0', '1', '0'];
    for (let i = 0; i < 4; i++) await entries.nth(i).fill(typed[i]);
    await entries.nth(3).press('Enter');
    await expect.poll(qmShown).toEqual(qmExpected([1, 0, 1, 0]));
    expect(await fig(QM).locator('.widget-readouts').textContent()).toContain(
      `‖q‖ saisi = ${f4(core.quatNorm(new Float64Array([1, 0, 1, 0])))}`,
    );
  });

  it('refuses the zero quaternion in French and keeps the state', async () => {
    // from [0 (0 1 0)], one typed 0 makes the zero quaternion (no valid state on the way)
    await hash(`#${QM}?q=0,0,1,0&cellule=m12`);
    await expect.poll(qmShown).toEqual(qmExpected([0, 0, 1, 0]));
    const before = await qmShown();
    const entries = fig(QM).locator('input[type="text"][data-field="q"]');
    await entries.nth(2).fill('0');
    await entries.nth(2).press('Enter');
    await expect.poll(() => fig(QM).locator('[data-error="q"]').textContent()).toContain('quaternion nul');
    expect(await qmShown()).toEqual(before);
  });

  it('the cell radios (keyboard) move the focus; the URL hash restores a state', async () => {
    await hash(`#${QM}?q=0,0,1,0&cellule=m11`);
    await expect.poll(qmShown).toEqual(qmExpected([0, 0, 1, 0]));
    await fig(QM).locator('input[data-field="cellule"][value="m11"]').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => activeRow(QM, 'formules')).toBe(1);
    const M = core.quaternionToMatrix(new Float64Array([0, 0, 1, 0]));
    expect(await text(QM, 'cellule')).toBe(
      `w = ${f4(0)}\u00a0; x = ${f4(0)}\u00a0; y = ${f4(1)}\u00a0; z = ${f4(0)}\u00a0; donc m₁₂ = ${f4(M[1])}`,
    );
  });
});

describe('matrice-vers-quaternion', () => {
  it('draws with WebGL: ink and many colours', async () => {
    await waitLive(page, MQ);
    const { ink, colors } = await stagePixels(page, MQ);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink).toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('starts on the exact matrix: four candidates, w chosen, q = [0,8 (0,4 0,2 0,4)], the round trip', async () => {
    const e = mqExpected(START_M);
    expect(await mqShown()).toEqual(e);
    expect(e.chosen).toBe(0);
    expect(e.q).toBe(q4(START_Q));
  });

  it('Enter on « Demi-tour autour de y »: only the y candidate exists, the trace divides by 0', async () => {
    await fig(MQ).locator('button[data-action="demi-tour"]').focus();
    await page.keyboard.press('Enter');
    const M = turn([0, 1, 0], 180);
    await expect.poll(mqShown).toEqual(mqExpected(M));
    expect((await mqShown()).chosen).toBe(2);
    expect(await text(MQ, 'suivi')).toContain('division par 0');
    await fig(MQ).locator('input[data-field="candidat"][value="w"]').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => activeRow(MQ, 'candidats')).toBe(1);
  });

  it('refuses a typed matrix that is not a rotation, in French, and keeps the state; a typed rotation is read', async () => {
    await hash(`#${MQ}?M=${START_M.join(',')}&candidat=w`);
    await expect.poll(mqShown).toEqual(mqExpected(START_M));
    const before = await mqShown();
    const cell = fig(MQ).locator('input[data-field="M"]').first();
    await cell.fill('2');
    await cell.press('Enter');
    await expect.poll(() => fig(MQ).locator('[data-error="M"]').textContent()).toContain('n’est pas une rotation');
    expect(await mqShown()).toEqual(before);
    // the tie: 120° about (1 ; 1 ; 1), typed cell by cell in French
    const tie = [0, 1, 0, 0, 0, 1, 1, 0, 0];
    const all = fig(MQ).locator('input[data-field="M"]');
    for (let i = 0; i < 9; i++) await all.nth(i).fill(fr(tie[i], 1));
    await all.nth(8).press('Enter');
    await expect.poll(mqShown).toEqual(mqExpected(tie));
  });

  it('restores almost a half turn from the URL hash: the x candidate divides by rounding noise', async () => {
    const M = turn([0, 1, 0], 179.9);
    await hash(`#${MQ}?M=${M.join(',')}&candidat=x`);
    await expect.poll(mqShown).toEqual(mqExpected(M));
    expect(await activeRow(MQ, 'candidats')).toBe(1);
    const flat = core.matrixToQuaternionCandidates(core.orthonormalize(new Float64Array(M)));
    const q = core.matrixToQuaternion(core.orthonormalize(new Float64Array(M)));
    const x = flat.slice(11, 15);
    const wrong = Math.min(gap(x, q), gap(core.quatNegate(x), q));
    expect(wrong, 'the x branch is far from the chosen quaternion').toBeGreaterThan(0.5);
    expect(await text(MQ, 'suivi')).toBe(`${q4(x)}, écart au choisi au signe près ${f4(wrong)}`);
  });
});

describe('the page', () => {
  it('has no console error, and no axe violation in its figures, in the light and dark themes', async () => {
    expect(w.errors).toEqual([]);
    await expectFiguresAccessible(page);
  });
});
