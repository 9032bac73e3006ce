// Lesson 09 of chapter 2 (quaternions) and its widgets, on one page of the built site: each
// view draws in WebGL; keyboard changes and typed French values give the core's numbers,
// computed here through the bindings and formatted with web/format.mjs; the URL hash restores
// a state; no axe violation in the figures, after the interactions, in the light and dark themes (the whole page: pages.test.ts).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { fr, frQuat, frTuple } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { newPage, openSite, stagePixels, waitLive, type Site, type Watch } from './browser';
import { expectFiguresAccessible } from './lesson';

const URL_ = '/chapitre-2/quaternions/';
const IDS = ['quaternion-axe-angle', 'quaternion-negation-identite', 'quaternion-norme-conjugue'];

let site: Site;
let context: BrowserContext;
let page: Page;
let w: Watch;

beforeAll(async () => {
  site = await openSite();
  ({ context, page, w } = await newPage(site));
  await page.goto(site.url + URL_, { waitUntil: 'networkidle' });
  for (const id of IDS) {
    await reach(id);
    await waitLive(page, id);
  }
}, 120_000);
afterAll(async () => {
  await context?.close();
  await site?.close();
});

const r = (deg: number) => core.radians(deg);
const axis = (h: number, p: number) => core.sphericalHpToCartesian(1, r(h), r(p));
const turn = (n: Float64Array, deg: number) => core.quatFromAxisAngle(n, r(deg));
const Z = new Float64Array([0, 0, 1]);
const Y = new Float64Array([0, 1, 0]);
const tuple = (v: ArrayLike<number>) => frTuple(v, 4, { fixed: true });
const quat = (v: ArrayLike<number>) => frQuat(v, 4, { fixed: true });
const four = (x: number) => fr(x, 4, { fixed: true });
const fig = (id: string) => page.locator(`figure[data-instance="${id}"]`);
const readout = (id: string, key: string) => fig(id).locator(`[data-key="${key}"]`);
const slider = (id: string, n: number) => fig(id).locator('input[type="range"]').nth(n);
const textField = (id: string, n: number) => fig(id).locator('.control input[type="text"]').nth(n);
/** The cells of a table readout's row, as the page shows them. */
const row = (id: string, key: string, n: number) => readout(id, key).locator('tbody tr').nth(n).locator('td').allTextContents();

/** Brings a figure on screen, repeating the scroll until it stays (sections lay out when near). */
async function reach(id: string) {
  for (let i = 0; i < 8; i++) {
    const top = await fig(id).evaluate((e) => {
      e.scrollIntoView({ block: 'start' });
      return e.getBoundingClientRect().top;
    });
    await page.waitForTimeout(120);
    const now = await fig(id).evaluate((e) => e.getBoundingClientRect().top);
    if (Math.abs(now - top) < 2 && Math.abs(now) < 50) return;
  }
}

/** Sets a widget's state through the URL hash, as a shared link does. */
async function link(hash: string) {
  await page.evaluate((h) => {
    location.hash = h;
  }, hash);
  await page.waitForTimeout(150);
}

/** Links to a state until the widget shows `want` in readout `key` (a previous change may write its own hash a moment later). */
async function linkUntil(id: string, hash: string, key: string, want: string) {
  await link(hash);
  await expect
    .poll(async () => {
      const now = await readout(id, key).textContent();
      if (now !== want) await link(hash);
      return now;
    })
    .toBe(want);
}

async function typeIn(id: string, n: number, text: string) {
  const field = textField(id, n);
  await field.fill(text);
  await field.press('Enter');
}

describe('the views draw', () => {
  it.each(IDS)('%s: its canvas shows a drawing, not a blank or black square', async (id) => {
    await reach(id);
    expect(await fig(id).locator('.widget-poster').isVisible(), 'the poster is hidden once live').toBe(false);
    const { ink, colors } = await stagePixels(page, id);
    expect(ink, `${id}: share of drawn pixels`).toBeGreaterThan(0.01);
    expect(ink, `${id}: share of drawn pixels (a black or uniform canvas fails)`).toBeLessThan(0.9);
    expect(colors, `${id}: distinct colours`).toBeGreaterThan(12);
  });
});

describe('quaternion-axe-angle', () => {
  const id = 'quaternion-axe-angle';
  const base = `#${id}?ah=40&ap=-50&theta=120`;

  it('End on θ: a full turn, q = [−1 (0 0 0)] from the core, the nose back where it started', async () => {
    await linkUntil(id, base, 'q', quat(turn(axis(40, -50), 120)));
    await slider(id, 2).focus();
    await page.keyboard.press('End');
    const q = turn(axis(40, -50), 360);
    await expect.poll(() => readout(id, 'q').textContent()).toBe(quat(q));
    expect(await readout(id, 'cos').textContent()).toBe(four(q[0]));
    expect(await readout(id, 'nez').textContent()).toBe(tuple(core.quatRotateVector(q, Z)));
    expect(await row(id, 'composantes', 0)).toEqual(['q', ...Array.from(q, four)]);
    expect(await slider(id, 2).getAttribute('aria-valuetext')).toBe('360 degrés');
    await expect.poll(() => new URL(page.url()).hash).toContain('theta=360');
  });

  it('a typed French value « −12,5 » for the axis heading and PageUp on its pitch give the core’s axis and q', async () => {
    await linkUntil(id, base, 'q', quat(turn(axis(40, -50), 120)));
    await typeIn(id, 0, '−12,5');
    await slider(id, 1).focus();
    await page.keyboard.press('PageUp');
    await expect.poll(async () => Number(await slider(id, 1).inputValue())).toBeGreaterThan(-50);
    const p = Number(await slider(id, 1).inputValue());
    const n = axis(-12.5, p);
    await expect.poll(() => readout(id, 'axe').textContent()).toBe(tuple(n));
    expect(await readout(id, 'q').textContent()).toBe(quat(turn(n, 120)));
    expect(await readout(id, 'sin').textContent()).toBe(four(core.quatDot(turn(n, 120), new Float64Array([0, ...n]))));
    expect(await readout(id, 'norme').textContent()).toBe(four(core.quatNorm(turn(n, 120))));
  });

  it('the hash restores a state: a half-turn about y has w = 0', async () => {
    const q = turn(Y, 180);
    await linkUntil(id, `#${id}?ah=0&ap=-90&theta=180`, 'q', quat(q));
    expect(await readout(id, 'cos').textContent()).toBe(four(q[0]));
    expect(await readout(id, 'demi').textContent()).toBe('90,00°');
  });
});

describe('quaternion-negation-identite', () => {
  const id = 'quaternion-negation-identite';

  it('the hash restores θ = 360°: the plane is back, the quaternion is [−1 (0 0 0)], q and −q turn the nose alike', async () => {
    const n = axis(40, -50);
    const q = turn(n, 360);
    await linkUntil(id, `#${id}?theta=360&axe=oblique`, 'nez-q', tuple(core.quatRotateVector(q, Z)));
    expect(await readout(id, 'nez-moins-q').textContent()).toBe(tuple(core.quatRotateVector(core.quatNegate(q), Z)));
    expect(await readout(id, 'avion').textContent()).toBe('oui');
    expect(await readout(id, 'quaternion').textContent()).toMatch(/^non\u00a0: q = \[−1 \(0 0 0\)\]/);
    expect(await row(id, 'q', 1)).toEqual(['−q', ...Array.from(core.quatNegate(q), four)]);
  });

  it('ArrowRight from 360° gives the core’s q at 361°; Home brings both back to the identity', async () => {
    await linkUntil(id, `#${id}?theta=360&axe=y`, 'nez-q', tuple(core.quatRotateVector(turn(Y, 360), Z)));
    await slider(id, 0).focus();
    await page.keyboard.press('ArrowRight');
    const q = turn(Y, 361);
    await expect.poll(() => row(id, 'q', 0)).toEqual(['q', ...Array.from(q, four)]);
    expect(await readout(id, 'fois-moins-un').textContent()).toBe(quat(core.quatMultiply(q, new Float64Array([-1, 0, 0, 0]))));
    expect(await readout(id, 'avion').textContent()).toBe(
      `non\u00a0: il en est à ${fr(core.degrees(core.quatAngle(new Float64Array([1, 0, 0, 0]), q)), 2, { fixed: true })}°`,
    );
    await page.keyboard.press('Home');
    await expect.poll(() => readout(id, 'quaternion').textContent()).toBe('oui\u00a0: q = [1 (0 0 0)]');
    expect(await readout(id, 'avion').textContent()).toBe('oui');
    await expect.poll(() => new URL(page.url()).hash).toContain('theta=0');
  });

  it('the axis choice x (ArrowRight from y) at 720° gives the identity again, from the core', async () => {
    await linkUntil(id, `#${id}?theta=720&axe=y`, 'quaternion', 'oui\u00a0: q = [1 (0 0 0)]');
    await fig(id).locator('input[type="radio"][value="y"]').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => fig(id).locator('input[type="radio"][value="x"]').isChecked()).toBe(true);
    const q = turn(new Float64Array([1, 0, 0]), 720);
    await expect.poll(() => readout(id, 'fois-un').textContent()).toBe(quat(q));
    expect(await readout(id, 'quaternion').textContent()).toBe('oui\u00a0: q = [1 (0 0 0)]');
  });
});

describe('quaternion-norme-conjugue', () => {
  const id = 'quaternion-norme-conjugue';
  const n = axis(40, -50);
  /** q = k·(the rotation of θ about the oblique axis), through the core. */
  const qOf = (theta: number, k: number) => core.quatMultiply(new Float64Array([k, 0, 0, 0]), turn(n, theta));
  const scaleOf = (m: Float64Array) => `× ${four(core.quatNorm(core.quatMultiply(m, core.quatConjugate(m))))}`;
  const base = `#${id}?axe=oblique&theta=100&k=1.25&inverse=inverse&etape=retour`;

  it('the hash restores the true inverse: r q is the identity, the plane back at its size', async () => {
    const q = qOf(100, 1.25);
    const product = core.quatMultiply(core.quatInverse(q), q);
    await linkUntil(id, base, 'produit', `${quat(product)}\u00a0: l’identité, retour au départ`);
    expect(await readout(id, 'echelle').textContent()).toBe(scaleOf(product));
    expect(await row(id, 'candidats', 2)).toEqual(['q⁻¹', ...Array.from(core.quatInverse(q), four)]);
    expect(await readout(id, 'norme2').textContent()).toBe(four(core.quatDot(q, q)));
  });

  it('« Essayer la formule du diaporama »: r q = [‖q‖ (0 0 0)], flagged wrong, the plane scaled by ‖q‖²', async () => {
    const q = qOf(100, 1.25);
    await linkUntil(id, base, 'norme', four(core.quatNorm(q)));
    await fig(id).getByRole('button', { name: 'Essayer la formule du diaporama' }).click();
    const product = core.quatMultiply(core.quatNormalize(core.quatConjugate(q)), q);
    await expect.poll(() => readout(id, 'produit').textContent()).toBe(`${quat(product)}\u00a0: faux, ce n’est pas [1 (0 0 0)]`);
    expect(await readout(id, 'produit').getAttribute('data-flag')).toBe('faux');
    expect(await readout(id, 'echelle').textContent()).toBe(scaleOf(product));
  });

  it('q alone, Home on its norm: the plane scaled by ‖q‖² = 0,25, from the core', async () => {
    await linkUntil(id, `#${id}?axe=oblique&theta=100&k=1.25&inverse=inverse&etape=q`, 'norme', four(core.quatNorm(qOf(100, 1.25))));
    await slider(id, 1).focus();
    await page.keyboard.press('Home');
    const q = qOf(100, 0.5);
    await expect.poll(() => readout(id, 'echelle').textContent()).toBe(scaleOf(q));
    expect(await row(id, 'candidats', 0)).toEqual(['q', ...Array.from(q, four)]);
    expect(await slider(id, 1).getAttribute('aria-valuetext')).toBe('0,5');
  });
});

describe('the notation of the products', () => {
  it('writes the Hamilton product by juxtaposition in the widgets: the dot only in the dot product q · q', async () => {
    // a figure far down is laid out only near the screen (content-visibility): its innerText is
    // empty until then, so each is brought on screen and read once it has text
    const shownText = async (id: string) => {
      await fig(id).scrollIntoViewIfNeeded();
      await expect.poll(async () => (await fig(id).innerText()).length, { message: `${id} laid out` }).toBeGreaterThan(100);
      return fig(id).innerText();
    };
    for (const id of ['quaternion-negation-identite', 'quaternion-norme-conjugue']) {
      const text = (await shownText(id)).replace(/‖q‖² = q · q/g, '');
      expect(text.match(/.{0,12}·.{0,12}/g), `${id} : un point hors du produit scalaire`).toBeNull();
    }
    expect(await shownText('quaternion-negation-identite')).toContain('q [−1 (0 0 0)]');
    expect(await shownText('quaternion-norme-conjugue')).toContain('r q, r appliqué après q');
  });
});

describe('the page', () => {
  it('logged no console error and asked no other origin through all of the above', () => {
    expect(w.errors).toEqual([]);
    expect(w.external).toEqual([]);
  });

  // after the console check: the page's CSP refuses axe's script tag, an error in the console
  it('has no axe violation in its figures, in the light and dark themes', async () => {
    await expectFiguresAccessible(page);
  });
});
