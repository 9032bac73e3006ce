// Lesson 11 of chapter 2 (difference-produit-scalaire) and its two widgets, on one page of the
// built site: each view draws in WebGL; keyboard changes and typed French values give the
// core's numbers, computed here through the bindings and formatted with web/format.mjs; d·a = b
// and (−d)·a = −b; the dot product, its sign and what slerp does with it; the URL hash restores
// a state; no axe violation in the figures, after the interactions, in the light and dark themes (the whole page: pages.test.ts).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, Page } from 'playwright-core';
import { fr, frQuat, frTuple } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { newPage, openSite, stagePixels, waitLive, type Site, type Watch } from './browser';
import { expectFiguresAccessible } from './lesson';

const URL_ = '/chapitre-2/difference-produit-scalaire/';
const IDS = ['quaternion-difference', 'quaternion-produit-scalaire'];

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

const quat = (v: ArrayLike<number>) => frQuat(v, 4, { fixed: true });
const tuple = (v: ArrayLike<number>) => frTuple(v, 4, { fixed: true });
const num = (x: number) => fr(x, 4, { fixed: true });
const deg2 = (rad: number) => `${fr(core.degrees(rad), 2, { fixed: true })}°`;
/** The rotation of `deg` degrees about `n` (the core's). */
const rot = (n: number[], deg: number) => core.quatFromAxisAngle(new Float64Array(n), core.radians(deg));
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

describe('quaternion-difference', () => {
  const id = 'quaternion-difference';
  const base = 'a=0,1,0,90&b=1,0,0,90&signe=d&t=1';
  const a = rot([0, 1, 0], 90);
  const b = rot([1, 0, 0], 90);
  const d = core.quatDifference(a, b);

  it('d = b a⁻¹ is the core’s, of 120°, and d a = b; −d gives −b, the same orientation', async () => {
    await reach(id);
    await link(id, base, 'd', quat(d));
    const aa = core.quatToAxisAngle(d);
    expect(await readout(id, 'axe-d').textContent()).toBe(`axe ${tuple(aa.subarray(0, 3))}, angle ${deg2(aa[3])}`);
    expect(await readout(id, 'axe-d').textContent()).toContain('120,00°');
    expect(await readout(id, 'verif').textContent()).toBe(`${quat(core.quatMultiply(d, a))} = b`);
    const md = core.quatNegate(d);
    expect(await readout(id, 'md').textContent()).toBe(quat(md));
    expect(await readout(id, 'verif-md').textContent()).toBe(`${quat(core.quatMultiply(md, a))} = −b, la même orientation que b`);
    expect(await readout(id, 'w').textContent()).toBe(num(core.quatDot(a, b)));
    const local = core.quatMultiply(core.quatInverse(a), b);
    const gap = core.quatAngle(core.quatMultiply(local, a), b);
    expect(await readout(id, 'autre-ordre').textContent()).toBe(`${quat(local)}\u00a0: (a⁻¹b) a est à ${deg2(gap)} de b`);
  });

  it('Home, ArrowRight and End on t give dᵗ a from the core; the URL follows', async () => {
    await link(id, base, 'd', quat(d));
    const t = slider(id, 0);
    await t.focus();
    await page.keyboard.press('Home');
    await expect.poll(() => readout(id, 'qt').textContent()).toBe(quat(a));
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => readout(id, 'qt').textContent()).toBe(quat(core.quatMultiply(core.quatPow(d, 0.01), a)));
    await expect.poll(() => new URL(page.url()).hash).toContain('t=0.01');
    await page.keyboard.press('End');
    await expect.poll(() => readout(id, 'qt').textContent()).toBe(quat(core.quatMultiply(d, a)));
  });

  it('typed French angles « 150 » and « −150,5 » about y: d has w < 0, −d takes the short way', async () => {
    await link(id, base, 'd', quat(d));
    const angleA = entry(id, 'a', 3);
    await angleA.fill('150');
    await angleA.press('Enter');
    for (const [i, v] of ['0', '1', '0', '−150,5'].entries()) {
      const f = entry(id, 'b', i);
      await f.fill(v);
      await f.press('Enter');
    }
    const a2 = rot([0, 1, 0], 150);
    const b2 = rot([0, 1, 0], -150.5);
    const d2 = core.quatDifference(a2, b2);
    await expect.poll(() => readout(id, 'd').textContent()).toBe(quat(d2));
    expect(d2[0], 'the raw difference has a negative real part').toBeLessThan(0);
    const m = core.quatToAxisAngle(core.quatNegate(d2));
    expect(await readout(id, 'axe-md').textContent()).toBe(`axe ${tuple(m.subarray(0, 3))}, angle ${deg2(m[3])}`);
    expect(await readout(id, 'w').textContent()).toBe(num(core.quatDot(a2, b2)));
    expect(await readout(id, 'autre-ordre').textContent()).toContain('ici a et b commutent');
  });

  it('the hash restores a state with −d at half way: (−d)^½ a, from the core', async () => {
    const a3 = rot([1, 1, 0], 40);
    const b3 = rot([0, 0, 1], -100);
    const md = core.quatNegate(core.quatDifference(a3, b3));
    await link(id, 'a=1,1,0,40&b=0,0,1,-100&signe=moins-d&t=0.5', 'qt', quat(core.quatMultiply(core.quatPow(md, 0.5), a3)));
    expect(await readout(id, 'qa').textContent()).toBe(quat(a3));
    expect(await fig(id).locator('input[type="radio"][value="moins-d"]').isChecked(), 'the radio −d is checked').toBe(true);
    expect(await slider(id, 0).getAttribute('aria-valuetext')).toMatch(/^0,5/);
  });
});

describe('quaternion-produit-scalaire', () => {
  const id = 'quaternion-produit-scalaire';
  const base = 'a=0,1,0,0&axeB=y&tb=90';
  const a = rot([0, 1, 0], 0);
  /** The readouts the model shows for b at `tb` degrees about `n`, computed here from the core. */
  const expected = (qa: Float64Array, n: number[], tb: number) => {
    const qb = rot(n, tb);
    const dot = core.quatDot(qa, qb);
    return {
      qb: quat(qb),
      dot: `${num(dot)}\u00a0: ${dot > 0 ? 'positif' : 'négatif'}`,
      omega: deg2(core.quatNorm(core.quatLog(core.quatDifference(qa, qb)))),
      theta: deg2(core.quatAngle(qa, qb)),
      abs: num(Math.abs(dot)),
      mid: quat(core.slerp(qa, qb, 0.5)),
      dotValue: dot,
      qbRaw: qb,
    };
  };

  it('from the identity to 90° about y: a·b = √2/2, ω = 45°, θ = 90°, the core’s', async () => {
    await reach(id);
    const e = expected(a, [0, 1, 0], 90);
    await link(id, base, 'qb', e.qb);
    for (const key of ['dot', 'omega', 'theta', 'abs', 'mid'] as const) expect(await readout(id, key).textContent(), key).toBe(e[key]);
    expect(await readout(id, 'omega').textContent()).toBe('45,00°');
    expect(await readout(id, 'slerp').textContent()).toBe('b tel quel, car a·b ≥ 0');
  });

  it('End then ArrowLeft on θ: b at 359°, a·b < 0, slerp goes towards −b; the URL follows', async () => {
    await link(id, base, 'qb', expected(a, [0, 1, 0], 90).qb);
    const t = slider(id, 0);
    await t.focus();
    await page.keyboard.press('End');
    await page.keyboard.press('ArrowLeft');
    const e = expected(a, [0, 1, 0], 359);
    await expect.poll(() => readout(id, 'dot').textContent()).toBe(e.dot);
    expect(e.dotValue, 'b at 359° has a negative dot product with the identity').toBeLessThan(0);
    expect(await readout(id, 'theta').textContent()).toBe(e.theta);
    const minus = core.quatNegate(e.qbRaw);
    expect(await readout(id, 'slerp').textContent()).toBe(
      `−b = ${quat(minus)}, car a·b < 0\u00a0; a·(−b) = ${num(core.quatDot(a, minus))}`,
    );
    await expect.poll(() => new URL(page.url()).hash).toContain('tb=359');
  });

  it('a typed French angle « 170 » for a and θ = −170 from the hash: a·b = cos 170°, 20° apart', async () => {
    await link(id, 'a=0,1,0,0&axeB=y&tb=-170', 'qb', expected(a, [0, 1, 0], -170).qb);
    const angle = entry(id, 'a', 3);
    await angle.fill('170');
    await angle.press('Enter');
    const a2 = rot([0, 1, 0], 170);
    const e = expected(a2, [0, 1, 0], -170);
    await expect.poll(() => readout(id, 'dot').textContent()).toBe(e.dot);
    expect(await readout(id, 'theta').textContent()).toBe(e.theta);
    expect(await readout(id, 'theta').textContent()).toBe('20,00°');
    expect(await readout(id, 'mid').textContent()).toBe(e.mid);
  });

  it('the action « Remplacer b par −b » flips the sign of a·b and keeps θ', async () => {
    const a3 = rot([1, 0, 0], 30);
    const e = expected(a3, [1, 1, 1], 120);
    await link(id, 'a=1,0,0,30&axeB=d&tb=120', 'dot', e.dot);
    await fig(id).locator('button[data-action="oppose"]').click();
    const f = expected(a3, [1, 1, 1], -240);
    await expect.poll(() => readout(id, 'dot').textContent()).toBe(f.dot);
    expect(f.dotValue, 'the dot product changes sign').toBeCloseTo(-e.dotValue, 12);
    expect(await readout(id, 'theta').textContent()).toBe(e.theta);
  });
});

describe('the page', () => {
  it('has no console error, and no axe violation in its figures, in the light and dark themes', async () => {
    // axe is injected by evaluate once the page's CSP refuses its script tag: errors first
    expect(w.errors).toEqual([]);
    await expectFiguresAccessible(page);
  });
});
