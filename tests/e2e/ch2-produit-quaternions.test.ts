// Lesson 10 of chapter 2 (produit-quaternions) and its two widgets, on one page of the built
// site: each view draws in WebGL; keyboard changes and typed French values give the core's
// numbers, computed here through the bindings and formatted with web/format.mjs; ab and ba
// differ, (ab)c = a(bc), ‖ab‖ = ‖a‖‖b‖; « a then b » on a vector equals the single product ba;
// the URL hash restores a state; no axe violation in the figures, after the interactions, in the light and dark themes (the whole page: pages.test.ts).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { fr, frQuat, frTuple } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { newPage, openSite, stagePixels, waitLive, type Site, type Watch } from './browser';
import { expectFiguresAccessible } from './lesson';

const URL_ = '/chapitre-2/produit-quaternions/';
const IDS = ['quaternion-produit', 'quaternion-rotation-vecteur'];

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

const AXIS = { x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1] } as const;
const quat = (v: ArrayLike<number>) => frQuat(v, 4, { fixed: true });
const tuple = (v: ArrayLike<number>) => frTuple(v, 4, { fixed: true });
const num = (x: number) => fr(x, 4, { fixed: true });
/** The rotation of `deg` degrees about `n`, times the real number k (a product in the core). */
const rot = (n: ArrayLike<number>, deg: number, k = 1) =>
  core.quatMultiply(new Float64Array([k, 0, 0, 0]), core.quatFromAxisAngle(new Float64Array(n), core.radians(deg)));
const fig = (id: string) => page.locator(`figure[data-instance="${id}"]`);
const readout = (id: string, key: string) => fig(id).locator(`[data-key="${key}"]`);
const slider = (id: string, n: number) => fig(id).locator('input[type="range"]').nth(n);
const entry = (id: string, key: string, n: number) => fig(id).locator(`input[type="text"][data-field="${key}"]`).nth(n);

/**
 * Brings a figure on screen: the sections far from the screen are laid out only when near it
 * (content-visibility), so the scroll is repeated until the figure stays in view.
 */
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

/** Sets a widget's state through the URL hash, as a shared link does, until `key` shows `want`. */
async function link(id: string, params: string, key: string, want: string) {
  const go = () =>
    page.evaluate((h) => {
      location.hash = h;
    }, `#${id}?${params}`);
  await go();
  await expect
    .poll(async () => {
      const now = await readout(id, key).textContent();
      if (now !== want) await go();
      return now;
    })
    .toBe(want);
}

describe('the two views draw', () => {
  it.each(IDS)('%s: its canvas shows a drawing, not a blank or black square', async (id) => {
    await reach(id);
    expect(await fig(id).locator('.widget-poster').isVisible(), 'the poster is hidden once live').toBe(false);
    const { ink, colors } = await stagePixels(page, id);
    expect(ink, `${id}: share of drawn pixels`).toBeGreaterThan(0.01);
    expect(ink, `${id}: share of drawn pixels (a black or uniform canvas fails)`).toBeLessThan(0.9);
    expect(colors, `${id}: distinct colours`).toBeGreaterThan(12);
  });
});

describe('quaternion-produit', () => {
  const id = 'quaternion-produit';
  const base = 'axeA=y&ta=90&na=1&axeB=z&tb=90&nb=1&c=1,0,0,45';
  const a = rot(AXIS.y, 90);
  const b = rot(AXIS.z, 90);

  it('ab and ba are the core’s products, 120° apart: the product does not commute', async () => {
    await reach(id);
    await link(id, base, 'ab', quat(core.quatMultiply(a, b)));
    expect(await readout(id, 'ba').textContent()).toBe(quat(core.quatMultiply(b, a)));
    const gap = core.degrees(core.quatAngle(core.quatMultiply(a, b), core.quatMultiply(b, a)));
    expect(await readout(id, 'ecart').textContent()).toMatch(new RegExp(`^${fr(gap, 2, { fixed: true })}°`));
    expect(await readout(id, 'ecart').textContent()).toContain('ab ≠ ba');
  });

  it('ArrowRight on ‖a‖ gives ‖ab‖ = ‖a‖‖b‖, from the core, and the URL follows', async () => {
    await link(id, base, 'ab', quat(core.quatMultiply(a, b)));
    await slider(id, 1).focus();
    await page.keyboard.press('ArrowRight');
    const a2 = rot(AXIS.y, 90, 1.1);
    await expect.poll(() => readout(id, 'normAb').textContent()).toBe(num(core.quatNorm(core.quatMultiply(a2, b))));
    expect(await readout(id, 'ab').textContent()).toBe(quat(core.quatMultiply(a2, b)));
    expect(await readout(id, 'normes').textContent()).toBe(
      `${num(core.quatNorm(a2))} × ${num(core.quatNorm(b))} = ${num(core.quatNorm(a2) * core.quatNorm(b))}`,
    );
    expect(await readout(id, 'normAb').textContent()).toBe('1,1000');
    await expect.poll(() => new URL(page.url()).hash).toContain('na=1.1');
  });

  it('a typed French angle « 22,5 » for c keeps (ab)c = a(bc), both the core’s', async () => {
    await link(id, base, 'ab', quat(core.quatMultiply(a, b)));
    const angle = entry(id, 'c', 3);
    await angle.fill('22,5');
    await angle.press('Enter');
    const c = rot(AXIS.x, 22.5);
    await expect.poll(() => readout(id, 'abc1').textContent()).toBe(quat(core.quatMultiply(core.quatMultiply(a, b), c)));
    expect(await readout(id, 'abc2').textContent()).toBe(`${quat(core.quatMultiply(a, core.quatMultiply(b, c)))}\u00a0: égal à (ab)c`);
  });

  it('the hash restores a state: two rotations about one axis commute', async () => {
    const a3 = rot(AXIS.x, 45);
    const b3 = rot(AXIS.x, -120, 2);
    await link(id, 'axeA=x&ta=45&na=1&axeB=x&tb=-120&nb=2&c=0,1,0,30', 'ab', quat(core.quatMultiply(a3, b3)));
    expect(await readout(id, 'ba').textContent()).toBe(quat(core.quatMultiply(b3, a3)));
    expect(await readout(id, 'ecart').textContent()).toMatch(/^0,00°\u00a0: ici ab et ba donnent la même orientation/);
    expect(await slider(id, 2).getAttribute('aria-valuetext')).toBe('−120 degrés');
  });
});

describe('quaternion-rotation-vecteur', () => {
  const id = 'quaternion-rotation-vecteur';
  const base = 'vx=0&vy=1&vz=1&a=0,1,0,90&b=0,0,1,90&t=2';
  const a = rot(AXIS.y, 90);
  const b = rot(AXIS.z, 90);
  const v = new Float64Array([0, 1, 1]);
  const ba = core.quatMultiply(b, a);

  it('a then b equals the single product ba; ab sends v elsewhere; all the core’s', async () => {
    await reach(id);
    await link(id, base, 'single', `${quat([0, ...core.quatRotateVector(ba, v)])}\u00a0: égal à p₂`);
    const v1 = core.quatRotateVector(a, v);
    expect(await readout(id, 'p1').textContent()).toBe(quat([0, ...v1]));
    expect(await readout(id, 'p2').textContent()).toBe(quat([0, ...core.quatRotateVector(b, v1)]));
    expect(await readout(id, 'ba').textContent()).toBe(quat(ba));
    expect(await readout(id, 'other').textContent()).toBe(
      `${quat([0, ...core.quatRotateVector(core.quatMultiply(a, b), v)])}\u00a0: un autre vecteur`,
    );
    expect(await readout(id, 'matrice').textContent()).toBe(tuple(core.matrixApply(core.quaternionToMatrix(ba), v)));
  });

  it('Home and End on the step t: the vector at t = 0 is v, at t = 2 it is v′', async () => {
    await link(id, base, 'ba', quat(ba));
    // t is the first slider: the key control, next to the figure
    const t = slider(id, 0);
    await t.focus();
    await page.keyboard.press('Home');
    await expect.poll(() => readout(id, 'now').textContent()).toBe(tuple(core.quatRotateVector(rot(AXIS.y, 0), v)));
    await page.keyboard.press('End');
    await expect.poll(() => readout(id, 'now').textContent()).toBe(tuple(core.quatRotateVector(ba, v)));
    await page.keyboard.press('PageDown');
    await expect.poll(async () => Number(await t.inputValue())).toBeLessThan(2);
  });

  it('ArrowRight on x of v and a typed French angle « 45,5 » for a give the core’s vectors', async () => {
    await link(id, base, 'ba', quat(ba));
    await slider(id, 1).focus();
    await page.keyboard.press('ArrowRight');
    const angle = entry(id, 'a', 3);
    await angle.fill('45,5');
    await angle.press('Enter');
    const v2 = new Float64Array([0.1, 1, 1]);
    const a2 = rot(AXIS.y, 45.5);
    await expect.poll(() => readout(id, 'p1').textContent()).toBe(quat([0, ...core.quatRotateVector(a2, v2)]));
    expect(await readout(id, 'p2').textContent()).toBe(quat([0, ...core.quatRotateVector(b, core.quatRotateVector(a2, v2))]));
    expect(await readout(id, 'ba').textContent()).toBe(quat(core.quatMultiply(b, a2)));
  });

  it('the hash restores a state: a vector on the axis of both rotations does not move', async () => {
    const a4 = rot(AXIS.z, 60);
    const b4 = rot(AXIS.z, -150);
    const v4 = new Float64Array([0, 0, 2]);
    await link(id, 'vx=0&vy=0&vz=2&a=0,0,1,60&b=0,0,1,-150&t=1', 'ba', quat(core.quatMultiply(b4, a4)));
    expect(await readout(id, 'p2').textContent()).toBe(quat([0, ...core.quatRotateVector(b4, core.quatRotateVector(a4, v4))]));
    expect(await readout(id, 'now').textContent()).toBe(tuple(core.quatRotateVector(a4, v4)));
    expect(await readout(id, 'other').textContent()).toContain('ici le même');
  });
});

describe('the page', () => {
  it('has no console error, and no axe violation in its figures, in the light and dark themes', async () => {
    // axe is injected by evaluate once the page's CSP refuses its script tag: errors first
    expect(w.errors).toEqual([]);
    await expectFiguresAccessible(page);
  });
});
