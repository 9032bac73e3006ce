// Lesson 19 of chapter 2 (euler-quaternion) and its two widgets, on one page of the built site:
// euler-vers-quaternion (angles → q = h·p·b, the focused component and its two terms, the round
// trip that may give −q) and quaternion-vers-euler (a typed quaternion → canonical angles, the
// general or gimbal-lock branch; the zero quaternion refused in French, the state kept; a
// non-unit one normalised). Each view draws with WebGL; keyboard changes and typed French values
// give the core's numbers, computed here through the bindings and formatted with web/format.mjs;
// the URL hash restores a state (hashchange, no reload); no console error and no axe violation
// in the figures, after the interactions, in the light and dark themes (the whole page: pages.test.ts).
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { fr, frDeg, frQuat, frSci } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { stagePixels, waitLive, type Watch } from './browser';
import { expectDrawn, expectFiguresAccessible, useLessonPage } from './lesson';

const URL_PATH = '/chapitre-2/euler-quaternion/';
const EQ = 'euler-vers-quaternion';
const QE = 'quaternion-vers-euler';
const START = [0.8, 0.4, 0.2, 0.4];

let page: Page;
let w: Watch;
useLessonPage(URL_PATH, [EQ, QE], (l) => {
  ({ page, w } = l);
});

const fig = (id: string) => page.locator(`figure[data-instance="${id}"]`);
const text = (id: string, key: string) => fig(id).locator(`[data-key="${key}"]`).textContent();
const lastColumn = (id: string, key: string) =>
  fig(id)
    .locator(`[data-key="${key}"] tbody tr`)
    .evaluateAll((rows) => rows.map((r) => r.lastElementChild?.textContent));
const activeRow = (id: string, key: string) =>
  fig(id)
    .locator(`[data-key="${key}"] tbody tr`)
    .evaluateAll((rows) => rows.findIndex((r) => r.getAttribute('aria-current') === 'true'));
const hash = (h: string) => page.evaluate((v) => (location.hash = v), h);
const f4 = (x: number) => fr(x, 4, { fixed: true });
const q4 = (q: ArrayLike<number>) => frQuat(q, 4, { fixed: true });
const rad = (d: number) => core.radians(d);
const triple = (e: ArrayLike<number>) => `(${Array.from(e, (x) => frDeg(core.degrees(x), 2)).join('\u00a0; ')})`;
const gap = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.max(...Array.from(a, (x, i) => Math.abs(x - b[i])));

/** The round trip of canonical angles e back to ±u, as the readouts say it. */
function trip(e: ArrayLike<number>, u: Float64Array, name: string) {
  const back = core.eulerToQuaternion(e[0], e[1], e[2]);
  const opposite = core.quatDot(back, u) < 0;
  const text = `${q4(back)}${opposite ? `, c’est −${name}\u00a0: la même orientation` : `, c’est ${name}`}`;
  return { text, ecart: frSci(gap(back, opposite ? core.quatNegate(u) : u), 1) };
}

/** What euler-vers-quaternion must show for (h, p, b) in degrees, from the core. */
function eqExpected(h: number, p: number, b: number) {
  const q = core.eulerToQuaternion(rad(h), rad(p), rad(b));
  const back = core.quaternionToEuler(q);
  const t = trip(back, q, 'q');
  return { valeurs: Array.from(q, f4), retour: triple(back), retourQ: t.text, ecart: t.ecart };
}
async function eqShown() {
  return {
    valeurs: await lastColumn(EQ, 'formules'),
    retour: await text(EQ, 'retour'),
    retourQ: await text(EQ, 'retour-q'),
    ecart: await text(EQ, 'ecart'),
  };
}

/** What quaternion-vers-euler must show for a typed q, from the core. */
function qeExpected(typed: number[]) {
  const t = new Float64Array(typed);
  const u = core.quatNormalize(t);
  const e = core.quaternionToEuler(t);
  const r = trip(e, u, 'q/‖q‖');
  return {
    angles: triple(e),
    valeurs: [e[1], e[0], e[2]].map((x) => frDeg(core.degrees(x), 2)),
    retour: r.text,
    ecart: r.ecart,
    pole: Math.abs(e[1]) === Math.PI / 2,
  };
}
async function qeShown() {
  return {
    angles: await text(QE, 'angles'),
    valeurs: await lastColumn(QE, 'formules'),
    retour: await text(QE, 'retour'),
    ecart: await text(QE, 'ecart'),
    pole: (await text(QE, 'branche'))!.startsWith('blocage'),
  };
}
/** A 6-decimal copy of the quaternion of (h, p, b) in degrees, as the model's actions write it. */
const quatOf = (h: number, p: number, b: number) =>
  Array.from(core.eulerToQuaternion(rad(h), rad(p), rad(b)), (v) => Math.round(v * 1e6) / 1e6 + 0);

describe('euler-vers-quaternion', () => {
  it('draws with WebGL: ink and many colours, the poster hidden', async () => {
    await expectDrawn(page, EQ);
  });

  it('starts at (30° ; 45° ; 60°): q, h·p·b, the round trip are the core’s; w’s two terms sum to w', async () => {
    expect(await eqShown()).toEqual(eqExpected(30, 45, 60));
    const q = core.eulerToQuaternion(rad(30), rad(45), rad(60));
    const hpb = core.quatMultiply(
      core.quatMultiply(
        core.quatFromAxisAngle(new Float64Array([0, 1, 0]), rad(30)),
        core.quatFromAxisAngle(new Float64Array([1, 0, 0]), rad(45)),
      ),
      core.quatFromAxisAngle(new Float64Array([0, 0, 1]), rad(60)),
    );
    expect(await text(EQ, 'hpb'), 'h·p·b (quatMultiply)').toBe(q4(hpb));
    expect(await text(EQ, 'q'), 'eulerToQuaternion').toBe(q4(q));
    expect(await text(EQ, 'ecart-produit')).toBe(frSci(gap(hpb, q), 1));
    const shown = (await text(EQ, 'composante'))!;
    expect(shown.endsWith(`donc w = ${f4(q[0])}`), shown).toBe(true);
    const [a, b] = [...shown.matchAll(/= (−?\d+,\d{4})/g)].slice(0, 2).map((m) => Number(m[1].replace('−', '-').replace(',', '.')));
    expect(a + b, 'the two terms of w').toBeCloseTo(q[0], 3);
    expect(await activeRow(EQ, 'formules')).toBe(0);
  });

  it('ArrowRight on h, End on p (the pole), Home on h: the round trip is canonical, and −q at h = −180°', async () => {
    const slider = (k: string) => fig(EQ).locator(`input[type="range"][data-field="${k}"]`);
    await slider('h').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(eqShown).toEqual(eqExpected(31, 45, 60));
    expect(await slider('h').getAttribute('aria-valuetext')).toBe('31 degrés');
    await slider('p').focus();
    await page.keyboard.press('End');
    await expect.poll(eqShown).toEqual(eqExpected(31, 90, 60));
    expect(await text(EQ, 'retour')).toBe(triple([rad(-29), rad(90), 0]));
    await slider('p').press('PageDown');
    await slider('h').focus();
    await page.keyboard.press('Home');
    const p = Number(await slider('p').inputValue());
    await expect.poll(eqShown).toEqual(eqExpected(-180, p, 60));
    expect(await text(EQ, 'retour-q')).toContain('c’est −q');
  });

  it('the component radios (keyboard) move the focus to x; a typed French angle is read', async () => {
    await hash(`#${EQ}?h=30&p=45&b=60&composante=w`);
    await expect.poll(eqShown).toEqual(eqExpected(30, 45, 60));
    await fig(EQ).locator('input[data-field="composante"][value="w"]').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => activeRow(EQ, 'formules')).toBe(1);
    const q = core.eulerToQuaternion(rad(30), rad(45), rad(60));
    expect(await text(EQ, 'composante')).toMatch(new RegExp(`donc x = ${f4(q[1])}$`));
    const entry = fig(EQ).locator('input[type="text"][data-field="p"]');
    await entry.fill('−20,5');
    await entry.press('Enter');
    await expect.poll(eqShown).toEqual(eqExpected(30, -20.5, 60));
  });

  it('restores a state from the URL hash: a heading alone, the component y', async () => {
    await hash(`#${EQ}?h=90&p=0&b=0&composante=y`);
    await expect.poll(eqShown).toEqual(eqExpected(90, 0, 0));
    expect(await activeRow(EQ, 'formules')).toBe(2);
    expect(await fig(EQ).locator('input[data-field="composante"][value="y"]').isChecked()).toBe(true);
  });
});

describe('quaternion-vers-euler', () => {
  it('draws with WebGL: ink and many colours', async () => {
    await waitLive(page, QE);
    const { ink, colors } = await stagePixels(page, QE);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink).toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('starts on [0,8 ; 0,4 ; 0,2 ; 0,4]: the general branch, the core’s angles, h from m₃₁ and m₃₃', async () => {
    expect(await qeShown()).toEqual({ ...qeExpected(START), pole: false });
    const M = core.quaternionToMatrix(new Float64Array(START));
    expect(await text(QE, 'termes')).toBe(`2(xz + wy) = m₃₁ = ${f4(M[6])}\u00a0; 1 − 2(x² + y²) = m₃₃ = ${f4(M[8])}`);
    expect(core.atan2(M[6], M[8])).toBeCloseTo(core.quaternionToEuler(new Float64Array(START))[0], 12);
  });

  it('normalises a typed non-unit q (a French decimal in w) and says so; 2q keeps the angles', async () => {
    const cell = fig(QE).locator('input[data-field="q"]').first();
    await cell.fill('1,6');
    await cell.press('Enter');
    const typed = [1.6, 0.4, 0.2, 0.4];
    await expect.poll(qeShown).toEqual({ ...qeExpected(typed), pole: false });
    const u = core.quatNormalize(new Float64Array(typed));
    expect(await text(QE, 'norme')).toBe(
      `${f4(core.quatNorm(new Float64Array(typed)))}\u00a0: q n’est pas unitaire, le calcul prend q/‖q‖ = ${q4(u)}`,
    );
    await hash(`#${QE}?q=1.6,0.8,0.4,0.8&sortie=h`);
    await expect.poll(qeShown).toEqual({ ...qeExpected([1.6, 0.8, 0.4, 0.8]), pole: false });
    expect((await qeShown()).angles, '2q has the angles of q').toBe(qeExpected(START).angles);
  });

  it('refuses the zero quaternion in French and keeps the state', async () => {
    await hash(`#${QE}?q=1,0,0,0&sortie=h`);
    await expect.poll(qeShown).toEqual({ ...qeExpected([1, 0, 0, 0]), pole: false });
    const before = await qeShown();
    const cell = fig(QE).locator('input[data-field="q"]').first();
    await cell.fill('0');
    await cell.press('Enter');
    await expect.poll(() => fig(QE).locator('[data-error="q"]').textContent()).toContain('Ce quaternion est nul');
    expect(await qeShown()).toEqual(before);
    await cell.fill('1');
    await cell.press('Enter');
    await expect.poll(() => fig(QE).locator('[data-error="q"]').textContent()).toBe('');
  });

  it('Enter on « Au pôle » takes the gimbal branch: (−30° ; 90° ; 0°), b uses no term; −q keeps the angles', async () => {
    await fig(QE).locator('button[data-action="nord"]').focus();
    await page.keyboard.press('Enter');
    const q = quatOf(20, 90, 50);
    await expect.poll(qeShown).toEqual({ ...qeExpected(q), pole: true });
    expect(await text(QE, 'angles')).toBe(triple([rad(-30), rad(90), 0]));
    await fig(QE).locator('input[data-field="sortie"][value="h"]').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => text(QE, 'termes')).toBe('aucun terme');
    expect(await activeRow(QE, 'formules')).toBe(2);
    await fig(QE).locator('button[data-action="oppose"]').focus();
    await page.keyboard.press('Enter');
    await expect.poll(qeShown).toEqual({ ...qeExpected(q.map((v) => -v)), pole: true });
    expect(await text(QE, 'retour')).toContain('c’est −q/‖q‖');
  });

  it('restores the other pole from the URL hash: (30° ; −90° ; 20°) gives (50° ; −90° ; 0°)', async () => {
    const q = quatOf(30, -90, 20);
    await hash(`#${QE}?q=${q.join(',')}&sortie=p`);
    await expect.poll(qeShown).toEqual({ ...qeExpected(q), pole: true });
    expect(await text(QE, 'angles')).toBe(triple([rad(50), rad(-90), 0]));
    expect(await activeRow(QE, 'formules')).toBe(0);
  });
});

describe('the page', () => {
  it('has no console error, and no axe violation in its figures, in the light and dark themes', async () => {
    expect(w.errors).toEqual([]);
    await expectFiguresAccessible(page);
  });
});
