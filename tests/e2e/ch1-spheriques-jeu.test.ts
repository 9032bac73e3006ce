// Lesson 05 of chapter 1 (spheriques-jeu) and its three widgets, on one page of the built site:
// each view draws in WebGL; keyboard changes and typed French values give the core's numbers,
// computed here through the bindings and formatted with web/format.mjs; the URL hash restores a
// state; the step-by-step canonical form marks the step shown in words (axe in both themes: pages.test.ts).
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { fr, frDeg, frTuple } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { stagePixels, waitLive, type Watch } from './browser';
import { useLessonPage } from './lesson';

const URL_ = '/chapitre-1/spheriques-jeu/';
const IDS = ['spheriques-jeu', 'alias-spheriques', 'vecteurs-polaires'];
const NBSP = '\u00a0';

let page: Page;
let w: Watch;
useLessonPage(URL_, IDS, (l) => {
  ({ page, w } = l);
});

const r = (deg: number) => core.radians(deg);
const fig = (id: string) => page.locator(`figure[data-instance="${id}"]`);
const readout = (id: string, key: string) => fig(id).locator(`[data-key="${key}"]`);
const slider = (id: string, n: number) => fig(id).locator('input[type="range"]').nth(n);
const textField = (id: string, n: number) => fig(id).locator('.control input[type="text"]').nth(n);
const tuple3 = (v: ArrayLike<number>) => frTuple(v, 3, { fixed: true });
const angle = (rad: number) => frDeg(core.degrees(rad), 1);
/** (r ; h ; p) or (r ; θ ; φ) as the widgets show them: r with 3 decimals, angles with 1 at most. */
const rAngles = (v: ArrayLike<number>) => `(${fr(v[0], 3, { fixed: true })}${NBSP}; ${angle(v[1])}${NBSP}; ${angle(v[2])})`;
/** (r ; h ; p) as the alias widget shows it: r with 2 decimals at most. */
const rhp = (v: ArrayLike<number>) => `(${fr(v[0], 2)}${NBSP}; ${angle(v[1])}${NBSP}; ${angle(v[2])})`;

/** Sets a widget's state through the URL hash, as a shared link does, and waits for the readout. */
async function link(hash: string) {
  await page.evaluate((h) => {
    location.hash = h;
  }, hash);
  await page.waitForTimeout(150);
}

async function typeIn(id: string, n: number, text: string) {
  const field = textField(id, n);
  await field.fill(text);
  await field.press('Enter');
}

describe('the three views draw', () => {
  it.each(IDS)('%s: its canvas shows a drawing, not a blank or black square', async (id) => {
    await fig(id).scrollIntoViewIfNeeded();
    await waitLive(page, id);
    expect(await fig(id).locator('.widget-poster').isVisible(), 'the poster is hidden once live').toBe(false);
    const { ink, colors } = await stagePixels(page, id);
    expect(ink, `${id}: share of drawn pixels`).toBeGreaterThan(0.01);
    expect(ink, `${id}: share of drawn pixels (a black or uniform canvas fails)`).toBeLessThan(0.9);
    expect(colors, `${id}: distinct colours`).toBeGreaterThan(12);
  });
});

describe('spheriques-jeu', () => {
  it('ArrowRight on h turns by 1°: (x ; y ; z) and the math frame’s (r ; θ ; φ) are the core’s; the hash follows', async () => {
    await link('#spheriques-jeu?mode=spherique&r=2&h=50&p=-30&x=1&y=1&z=1');
    await slider('spheriques-jeu', 1).focus();
    await page.keyboard.press('ArrowRight');
    const v = core.sphericalHpToCartesian(2, r(51), r(-30));
    await expect.poll(() => readout('spheriques-jeu', 'xyz').textContent()).toBe(tuple3(v));
    // the math frame: (X ; Y ; Z) = (x ; z ; y), then the core's cartesianToSpherical
    expect(await readout('spheriques-jeu', 'XYZ').textContent()).toBe(tuple3([v[0], v[2], v[1]]));
    const math = core.cartesianToSpherical(v[0], v[2], v[1]);
    expect(await readout('spheriques-jeu', 'rtp').textContent()).toBe(rAngles(math));
    expect(core.degrees(math[1]), 'θ = 90° − h').toBeCloseTo(39, 9);
    expect(core.degrees(math[2]), 'φ = 90° + p').toBeCloseTo(60, 9);
    expect(await slider('spheriques-jeu', 1).getAttribute('aria-valuetext')).toBe('51 degrés');
    await expect.poll(() => new URL(page.url()).hash).toContain('h=51');
  });

  it('End on p looks straight down (p = 90°): the point is (0 ; −r ; 0)', async () => {
    await link('#spheriques-jeu?mode=spherique&r=2&h=50&p=-30&x=1&y=1&z=1');
    await slider('spheriques-jeu', 2).focus();
    await page.keyboard.press('End');
    await expect.poll(() => readout('spheriques-jeu', 'xyz').textContent()).toBe(tuple3(core.sphericalHpToCartesian(2, r(50), r(90))));
    expect(await readout('spheriques-jeu', 'xyz').textContent()).toBe(`(0,000${NBSP}; −2,000${NBSP}; 0,000)`);
  });

  it('Cartesian mode: typed French values (« 0 », « −1,5 ») give the core’s canonical (r ; h ; p)', async () => {
    await link('#spheriques-jeu?mode=cartesien&r=2&h=50&p=-30&x=1&y=1&z=1');
    // text fields: r, h, p, then x, y, z
    await typeIn('spheriques-jeu', 3, '0');
    await typeIn('spheriques-jeu', 4, '0');
    await typeIn('spheriques-jeu', 5, '−1,5');
    const hp = core.cartesianToSphericalHp(0, 0, -1.5);
    await expect.poll(() => readout('spheriques-jeu', 'rhp').textContent()).toBe(rAngles(hp));
    expect(await readout('spheriques-jeu', 'rhp').textContent(), 'straight behind: a heading of 180°').toBe(
      `(1,500${NBSP}; 180°${NBSP}; 0°)`,
    );
  });

  it('choosing « ses cartésiennes » keeps the point: (x ; y ; z) are set to it, the readouts unchanged', async () => {
    await link('#spheriques-jeu?mode=spherique&r=2&h=50&p=-30&x=1&y=1&z=1');
    const v = core.sphericalHpToCartesian(2, r(50), r(-30));
    await expect.poll(() => readout('spheriques-jeu', 'xyz').textContent()).toBe(tuple3(v));
    await page.locator('#spheriques-jeu-mode-cartesien').check();
    await expect.poll(() => new URL(page.url()).hash).toContain('mode=cartesien');
    // x, y, z carried two decimals finer than the sliders' step: the point moves by < 0,005
    const carried = [v[0], v[1], v[2]].map((c) => Number(c.toFixed(2)));
    expect(await readout('spheriques-jeu', 'xyz').textContent()).toBe(tuple3(carried));
    expect(new URL(page.url()).hash).toContain(`x=${carried[0]}`);
  });

  it('the hash restores a state: straight up is p = −90°, h = 0', async () => {
    await link('#spheriques-jeu?mode=cartesien&r=2&h=0&p=0&x=0&y=3&z=0');
    const hp = core.cartesianToSphericalHp(0, 3, 0);
    await expect.poll(() => readout('spheriques-jeu', 'rhp').textContent()).toBe(rAngles(hp));
    expect(await readout('spheriques-jeu', 'rhp').textContent()).toBe(`(3,000${NBSP}; 0°${NBSP}; −90°)`);
    expect(await page.locator('#spheriques-jeu-mode-cartesien').isChecked()).toBe(true);
  });
});

describe('alias-spheriques', () => {
  it('the alias (r ; h + 180° ; 180° − p) is the core’s and lands on the same point', async () => {
    await link('#alias-spheriques?r=2&h=30&p=120&etape=0&eventail=0');
    await slider('alias-spheriques', 1).focus();
    await page.keyboard.press('ArrowRight');
    const v = core.sphericalHpToCartesian(2, r(31), r(120));
    const a = core.sphericalHpAlias(2, r(31), r(120));
    await expect.poll(() => readout('alias-spheriques', 'donne').textContent()).toBe(`${rhp([2, r(31), r(120)])} → ${tuple3(v)}`);
    expect(await readout('alias-spheriques', 'alias').textContent()).toBe(
      `${rhp(a)} → ${tuple3(core.sphericalHpToCartesian(a[0], a[1], a[2]))}`,
    );
    expect(tuple3(core.sphericalHpToCartesian(a[0], a[1], a[2]))).toBe(tuple3(v));
  });

  it('typed values, then « Étape suivante » six times: each step is the core’s, the one shown is marked in words', async () => {
    await link('#alias-spheriques?r=2&h=30&p=120&etape=0&eventail=0');
    await typeIn('alias-spheriques', 0, '−2');
    await typeIn('alias-spheriques', 1, '400');
    await typeIn('alias-spheriques', 2, '120°');
    const flat = core.canonicalSphericalHpSteps(-2, r(400), r(120));
    await expect
      .poll(() => readout('alias-spheriques', 'etape0').textContent())
      .toBe(`▶ étape affichée${NBSP}: ${rhp([-2, r(400), r(120)])}`);
    const next = fig('alias-spheriques').getByRole('button', { name: 'Étape suivante' });
    for (let k = 1; k <= 6; k++) {
      await next.click();
      const s = flat.slice(6 * (k - 1), 6 * k);
      await expect
        .poll(() => readout('alias-spheriques', `etape${k}`).textContent(), { message: `step ${k}` })
        .toContain(`→ ${rhp(s.slice(3))}`);
      expect(await readout('alias-spheriques', `etape${k}`).textContent()).toMatch(/^▶ étape affichée/);
      expect(await readout('alias-spheriques', `etape${k - 1}`).textContent(), 'the previous step is no longer marked').not.toMatch(/^▶/);
    }
    const c = core.canonicalSphericalHp(-2, r(400), r(120));
    expect(await readout('alias-spheriques', 'canonique').textContent()).toBe(rhp(c));
    expect(rhp(c)).toBe(`(2${NBSP}; 40°${NBSP}; −60°)`);
    // Home on the step slider goes back to the start
    await slider('alias-spheriques', 3).focus();
    await page.keyboard.press('Home');
    await expect.poll(() => readout('alias-spheriques', 'etape0').textContent()).toMatch(/^▶ étape affichée/);
    expect(await readout('alias-spheriques', 'etape6').textContent()).toBe('à venir');
  });

  it('« Au pôle » sets p = 90°: every heading gives the same point, the canonical heading is 0', async () => {
    await link('#alias-spheriques?r=2&h=70&p=20&etape=0&eventail=0');
    await fig('alias-spheriques')
      .getByRole('button', { name: /Au pôle/ })
      .click();
    await expect
      .poll(() => readout('alias-spheriques', 'donne').textContent())
      .toBe(`${rhp([2, r(70), r(90)])} → ${tuple3(core.sphericalHpToCartesian(2, r(70), r(90)))}`);
    expect(tuple3(core.sphericalHpToCartesian(2, r(70), r(90)))).toBe(tuple3(core.sphericalHpToCartesian(2, r(-110), r(90))));
    expect(await readout('alias-spheriques', 'canonique').textContent()).toBe(rhp(core.canonicalSphericalHp(2, r(70), r(90))));
    expect(await fig('alias-spheriques').locator('input[type="checkbox"]').isChecked(), 'the fan is shown').toBe(true);
  });

  it('the hash restores a state, the step included', async () => {
    await link('#alias-spheriques?r=1&h=90&p=135&etape=6&eventail=0');
    const c = core.canonicalSphericalHp(1, r(90), r(135));
    await expect.poll(() => readout('alias-spheriques', 'etape6').textContent()).toBe(`▶ étape affichée${NBSP}: sans effet → ${rhp(c)}`);
    expect(rhp(c)).toBe(`(1${NBSP}; −90°${NBSP}; 45°)`);
  });
});

describe('vecteurs-polaires', () => {
  it('PageUp on h: the components are the core’s sphericalHpToCartesian, and the way back its canonical form', async () => {
    await link('#vecteurs-polaires?dim=espace&L=3&theta=30&h=40&p=-25');
    await slider('vecteurs-polaires', 2).focus();
    await page.keyboard.press('PageUp');
    await expect.poll(async () => Number(await slider('vecteurs-polaires', 2).inputValue())).toBeGreaterThan(40);
    const h = Number(await slider('vecteurs-polaires', 2).inputValue());
    const v = core.sphericalHpToCartesian(3, r(h), r(-25));
    await expect.poll(() => readout('vecteurs-polaires', 'composantes').textContent()).toBe(tuple3(v));
    expect(await readout('vecteurs-polaires', 'retour').textContent()).toBe(rAngles(core.cartesianToSphericalHp(v[0], v[1], v[2])));
  });

  it('in the plane, « π/6 » typed for θ gives (L cos 30° ; L sin 30°)', async () => {
    await link('#vecteurs-polaires?dim=espace&L=3&theta=30&h=40&p=-25');
    await fig('vecteurs-polaires').locator('input[type="radio"][value="plan"]').check();
    await typeIn('vecteurs-polaires', 1, 'π/6');
    await typeIn('vecteurs-polaires', 0, '2,5');
    const v = core.polarToCartesian(2.5, Math.PI / 6);
    await expect.poll(() => readout('vecteurs-polaires', 'composantes').textContent()).toBe(tuple3(v));
    const back = core.cartesianToPolar(v[0], v[1]);
    expect(await readout('vecteurs-polaires', 'retour').textContent()).toBe(
      `(${fr(back[0], 3, { fixed: true })}${NBSP}; ${angle(back[1])})`,
    );
  });

  it('the hash restores a state', async () => {
    await link('#vecteurs-polaires?dim=plan&L=2&theta=90&h=0&p=0');
    await expect.poll(() => readout('vecteurs-polaires', 'composantes').textContent()).toBe(tuple3(core.polarToCartesian(2, r(90))));
    expect(await readout('vecteurs-polaires', 'composantes').textContent()).toBe(`(0,000${NBSP}; 2,000)`);
  });
});

describe('the page', () => {
  it('logged no console error and asked no other origin through all of the above', () => {
    expect(w.errors).toEqual([]);
    expect(w.external).toEqual([]);
  });
});
