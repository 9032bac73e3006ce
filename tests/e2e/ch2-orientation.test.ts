// Lesson 01 of chapter 2 (orientation) and its two widgets, on one page of the built site: each
// view draws in WebGL; keyboard changes and typed French values give the core's numbers,
// computed here through the bindings and formatted with web/format.mjs; twisting leaves the
// arrow unchanged and turns the plane; the displacement d satisfies d·q(A) = q(B); the URL
// hash restores a state (axe in both themes: pages.test.ts).
import { beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { frDeg, frQuat, frTuple, fr } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { stagePixels, waitLive, type Watch } from './browser';
import { useLessonPage } from './lesson';

const URL_ = '/chapitre-2/orientation/';
const IDS = ['orientation-direction', 'deplacement-angulaire'];

let page: Page;
let w: Watch;
useLessonPage(URL_, [], (l) => {
  ({ page, w } = l);
});
// the figures are brought on screen one by one (content-visibility), then waited for
beforeAll(async () => {
  for (const id of IDS) {
    await reach(id);
    await waitLive(page, id);
  }
}, 120_000);

const r = (deg: number) => core.radians(deg);
const q = (h: number, p: number, b: number) => core.eulerToQuaternion(r(h), r(p), r(b));
const X = new Float64Array([1, 0, 0]);
const Z = new Float64Array([0, 0, 1]);
const tuple = (v: ArrayLike<number>) => frTuple(v, 4, { fixed: true });
const quat = (v: ArrayLike<number>) => frQuat(v, 4, { fixed: true });
const fig = (id: string) => page.locator(`figure[data-instance="${id}"]`);
const readout = (id: string, key: string) => fig(id).locator(`[data-key="${key}"]`);
const slider = (id: string, n: number) => fig(id).locator('input[type="range"]').nth(n);
const textField = (id: string, n: number) => fig(id).locator('.control input[type="text"]').nth(n);

/** The displacement from a to b as the widget shows it: quatDifference, its sign chosen w ≥ 0. */
function shortest(a: Float64Array, b: Float64Array) {
  const raw = core.quatDifference(a, b);
  return raw[0] < 0 ? core.quatNegate(raw) : raw;
}

/**
 * Brings a figure on screen: the sections far from the screen are laid out only when near it
 * (content-visibility), so one scroll can land beside the figure once they take their height;
 * the scroll is repeated until the figure stays in view.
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

/**
 * Sets a widget's state through the URL hash, as a shared link does, and returns once the
 * runtime has handled the hashchange (its listener runs before this one), not after a guess of
 * a delay; a hash equal to the current one fires no event, hence the bound.
 */
async function link(hash: string) {
  await page.evaluate(
    (h) =>
      new Promise<void>((done) => {
        addEventListener('hashchange', () => done(), { once: true });
        setTimeout(done, 1000);
        location.hash = h;
      }),
    hash,
  );
}

async function typeIn(id: string, n: number, text: string) {
  const field = textField(id, n);
  await field.fill(text);
  await field.press('Enter');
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

describe('orientation-direction', () => {
  const id = 'orientation-direction';

  it('End on the twist b: the arrow’s tip does not move, the plane’s right wing turns, as the core says', async () => {
    await link(`#${id}?h=30&p=-20&b=60`);
    await expect.poll(() => readout(id, 'fleche').textContent()).toBe(tuple(core.quatRotateVector(q(30, -20, 60), Z)));
    const before = await readout(id, 'fleche').textContent();
    await slider(id, 2).focus();
    await page.keyboard.press('End');
    await expect.poll(() => readout(id, 'aile').textContent()).toBe(tuple(core.quatRotateVector(q(30, -20, 180), X)));
    expect(await readout(id, 'fleche').textContent(), 'the arrow is the same').toBe(before);
    expect(await readout(id, 'fleche').textContent(), 'the arrow is the untwisted one').toBe(await readout(id, 'fleche0').textContent());
    expect(await readout(id, 'nez').textContent()).toBe(tuple(core.sphericalHpToCartesian(1, r(30), r(-20))));
    expect(await readout(id, 'torsion').textContent()).toContain(frDeg(core.degrees(core.quatAngle(q(30, -20, 180), q(30, -20, 0))), 1));
    expect(await slider(id, 2).getAttribute('aria-valuetext')).toBe('180 degrés');
    await expect.poll(() => new URL(page.url()).hash).toContain('b=180');
  });

  it('a typed French value « −45,5 » for h and PageUp on p give the core’s nose and wing', async () => {
    await link(`#${id}?h=30&p=-20&b=60`);
    await typeIn(id, 0, '−45,5');
    await slider(id, 1).focus();
    await page.keyboard.press('PageUp');
    await expect.poll(async () => Number(await slider(id, 1).inputValue())).toBeGreaterThan(-20);
    const p = Number(await slider(id, 1).inputValue());
    await expect.poll(() => readout(id, 'nez').textContent()).toBe(tuple(core.quatRotateVector(q(-45.5, p, 60), Z)));
    expect(await readout(id, 'aile').textContent()).toBe(tuple(core.quatRotateVector(q(-45.5, p, 60), X)));
    expect(await readout(id, 'nombres').textContent()).toMatch(/^flèche\u00a0: 2, .*avion\u00a0: 3, /);
  });

  it('the hash restores a state: no twist, nothing changes; straight up, the heading only twists the plane', async () => {
    await link(`#${id}?h=120&p=-90&b=0`);
    await expect.poll(() => readout(id, 'aile').textContent()).toBe(tuple(core.quatRotateVector(q(120, -90, 0), X)));
    expect(await readout(id, 'torsion').textContent()).toMatch(/^rien/);
    expect(await readout(id, 'fleche').textContent()).toBe(tuple(core.sphericalHpToCartesian(1, r(30), r(-90))));
  });
});

describe('deplacement-angulaire', () => {
  const id = 'deplacement-angulaire';
  const base = { ha: -60, pa: 20, ba: 0, hb: 40, pb: -30, bb: 60, t: 1 };
  const hash = (s: Record<string, number>) =>
    `#${id}?${Object.entries(s)
      .map(([k, v]) => `${k}=${v}`)
      .join('&')}`;
  /** Links to the base state until the widget shows it (a previous change may write its own hash a moment later). */
  async function toBase() {
    const want = quat(q(base.hb, base.pb, base.bb));
    await link(hash(base));
    await expect
      .poll(async () => {
        if (
          (await readout(id, 'qb').textContent()) !== want ||
          (await readout(id, 'qa').textContent()) !== quat(q(base.ha, base.pa, base.ba))
        )
          await link(hash(base));
        return readout(id, 'qb').textContent();
      })
      .toBe(want);
  }

  it('ArrowRight on the heading of B: d, its axis and angle are the core’s, and d·q(A) = q(B)', async () => {
    await toBase();
    await slider(id, 3).focus();
    await page.keyboard.press('ArrowRight');
    const qa = q(-60, 20, 0);
    const qb = q(41, -30, 60);
    const d = shortest(qa, qb);
    const aa = core.quatToAxisAngle(d);
    await expect.poll(() => readout(id, 'd').textContent()).toBe(quat(d));
    expect(await readout(id, 'axe').textContent()).toBe(tuple(aa.slice(0, 3)));
    expect(await readout(id, 'angle').textContent()).toBe(`${fr(core.degrees(aa[3]), 2, { fixed: true })}°`);
    expect(core.quatAngle(core.quatMultiply(d, qa), qb), 'd·q(A) = q(B), through the core').toBeLessThan(1e-12);
    expect(await readout(id, 'verif').textContent()).toContain(quat(core.quatMultiply(d, qa)));
  });

  it('t typed « 0,5 »: the opaque plane is d^½·q(A), the core’s quatPow', async () => {
    await toBase();
    await typeIn(id, 6, '0,5');
    const qa = q(-60, 20, 0);
    const d = shortest(qa, q(40, -30, 60));
    await expect.poll(() => readout(id, 'qt').textContent()).toBe(quat(core.quatMultiply(core.quatPow(d, 0.5), qa)));
  });

  it('« A = orientation de référence »: d is the quaternion of B', async () => {
    await toBase();
    await fig(id).getByRole('button', { name: 'A = orientation de référence' }).click();
    const qb = q(40, -30, 60);
    await expect.poll(() => readout(id, 'd').textContent()).toBe(quat(qb[0] < 0 ? core.quatNegate(qb) : qb));
    expect(await readout(id, 'qa').textContent()).toBe(quat(q(0, 0, 0)));
  });

  it('the hash restores a state: 170° to −170° turns by 20°, and A = B has no axis', async () => {
    await link(hash({ ha: 170, pa: 0, ba: 0, hb: -170, pb: 0, bb: 0, t: 1 }));
    await expect.poll(() => readout(id, 'angle').textContent()).toBe('20,00°');
    expect(await readout(id, 'axe').textContent()).toBe(tuple(core.quatToAxisAngle(shortest(q(170, 0, 0), q(-170, 0, 0))).slice(0, 3)));
    await link(hash({ ha: 30, pa: 45, ba: 60, hb: 30, pb: 45, bb: 60, t: 0.3 }));
    await expect.poll(() => readout(id, 'axe').textContent()).toMatch(/^aucun/);
    expect(await readout(id, 'angle').textContent()).toBe('0,00°');
  });
});

describe('the page', () => {
  it('logged no console error and asked no other origin through all of the above', () => {
    expect(w.errors).toEqual([]);
    expect(w.external).toEqual([]);
  });
});
