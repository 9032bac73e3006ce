// Lesson 16 of chapter 2 (avantages-comparaison) and its widgets, on one page of the built site:
// each view draws in WebGL; buttons, keys and typed French values give the core's numbers,
// computed here through the bindings and formatted with web/format.mjs; the URL hash restores a
// state; no axe violation in the figures, after the interactions, in the light and dark themes (the whole page: pages.test.ts).
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { fr, frQuat, frTuple } from '../../web/format.mjs';
import { core } from '../helpers/core';
import type { Watch } from './browser';
import { expectDrawn, expectFiguresAccessible, useLessonPage } from './lesson';

const URL_ = '/chapitre-2/avantages-comparaison/';

let page: Page;
let w: Watch;
// the figures lie far down the page: each test brings its own on screen (reach)
useLessonPage(URL_, [], (l) => {
  ({ page, w } = l);
});

const rad = (d: number) => core.radians(d);
const deg1 = (r: number) => `${fr(core.degrees(r), 1, { fixed: true })}°`;
const quat4 = (q: ArrayLike<number>) => frQuat(q, 4, { fixed: true });
const tuple4 = (v: ArrayLike<number>) => frTuple(v, 4, { fixed: true });
const num4 = (x: number) => fr(x, 4, { fixed: true });
const euler = (h: number, p: number, b: number) => core.eulerToQuaternion(rad(h), rad(p), rad(b));
const I = new Float64Array([1, 0, 0, 0]);

const fig = (id: string) => page.locator(`figure[data-instance="${id}"]`);
const readout = (id: string, key: string) => fig(id).locator(`[data-key="${key}"]`);
const slider = (id: string, key: string) => fig(id).locator(`input[type="range"][data-field="${key}"]`);
const entry = (id: string, key: string) => fig(id).locator(`input[type="text"][data-field="${key}"]`);

/** Brings the figure on screen (sections far away are laid out only when near: repeated). */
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

async function expectReadouts(id: string, want: Record<string, string>) {
  for (const [key, text] of Object.entries(want)) expect(await readout(id, key).textContent(), key).toBe(text);
}

describe('quaternion-avantages', () => {
  const id = 'quaternion-avantages';
  /** The interpolation demo at s: slerp and the Euler angles interpolated, from the core. */
  const interpolation = (s: number) => {
    const q1 = euler(120, 60, 150);
    const whole = core.quatAngle(I, q1);
    const e = core.lerpEuler(new Float64Array(3), new Float64Array([rad(120), rad(60), rad(150)]), s / 100, false);
    const turnedS = core.quatAngle(I, core.slerp(I, q1, s / 100));
    const turnedE = core.quatAngle(I, core.eulerToQuaternion(e[0], e[1], e[2]));
    const share = (a: number) => `${fr((100 * a) / whole, 1, { fixed: true })}\u00a0% du trajet`;
    return {
      r1: fr(s / 100, 2, { fixed: true }),
      r2: deg1(whole),
      r3: `${deg1(turnedS)}, ${share(turnedS)}`,
      r4: `${deg1(turnedE)}, ${share(turnedE)}`,
    };
  };

  it('its canvas shows a drawing, not a blank or black square', async () => {
    await reach(id);
    await expectDrawn(page, id);
  });

  it('ArrowRight, PageUp, Home and End on s give the core’s slerp and Euler interpolation', async () => {
    await link(id, 'demo=interpolation&s=50', 'r3', interpolation(50).r3);
    await expectReadouts(id, interpolation(50));
    const s = slider(id, 's');
    await s.focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => readout(id, 'r3').textContent()).toBe(interpolation(51).r3);
    await expectReadouts(id, interpolation(51));
    await page.keyboard.press('PageUp');
    await expect.poll(async () => Number(await s.inputValue())).toBeGreaterThan(51);
    await expectReadouts(id, interpolation(Number(await s.inputValue())));
    await page.keyboard.press('Home');
    await expect.poll(() => readout(id, 'r1').textContent()).toBe('0,00');
    await expectReadouts(id, interpolation(0));
    await page.keyboard.press('End');
    await expect.poll(() => readout(id, 'r1').textContent()).toBe('1,00');
    await expectReadouts(id, interpolation(100));
    await expect.poll(() => new URL(page.url()).hash).toMatch(/s=100/);
  });

  it('the button « pas de blocage de cardan » shows q moving by 2° while the canonical heading jumps', async () => {
    await fig(id).locator('button[data-action="cardan"]').click();
    const pole = euler(0, 90, 0);
    const q = core.quatMultiply(core.quatFromAxisAngle(new Float64Array([0, 0, 1]), rad(2)), pole);
    const e = core.quaternionToEuler(q);
    await expect.poll(() => readout(id, 'r2').textContent()).toBe(quat4(q));
    await expectReadouts(id, {
      r3: deg1(core.quatAngle(pole, q)),
      r4: `(${Array.from(e, (x) => deg1(x)).join('\u00a0; ')})`,
    });
    expect(Math.abs(core.degrees(e[0])), 'the heading jumps to ±90°').toBeGreaterThan(80);
  });

  it('a typed French value « 25 » for s in « normaliser » gives the lengths of q p q⁻¹ and q p q*', async () => {
    await fig(id).locator('button[data-action="unitaire"]').click();
    await expect
      .poll(() => readout(id, 'r4').textContent())
      .toBe(
        num4(
          core.quatDot(
            core.quatMultiply(new Float64Array([1.08, 0, 0, 0]), euler(30, 0, 0)),
            core.quatMultiply(new Float64Array([1.08, 0, 0, 0]), euler(30, 0, 0)),
          ),
        ),
      );
    const text = entry(id, 's');
    await text.fill('25');
    await text.press('Enter');
    const q = core.quatMultiply(new Float64Array([1.05, 0, 0, 0]), euler(30, 0, 0));
    const nose = new Float64Array([0, 0, 0, 1.65]);
    const star = core.quatMultiply(core.quatMultiply(q, nose), core.quatConjugate(q));
    await expect.poll(() => readout(id, 'r4').textContent()).toBe(num4(core.quatDot(q, q)));
    await expectReadouts(id, { r1: num4(core.quatNorm(q)), r2: tuple4(star.subarray(1)) });
  });

  it('the hash restores a state: q and −q, the same matrix, a dot product of −1', async () => {
    const q = euler(3.6 * 30 - 180, 45, 60);
    await link(id, 'demo=double&s=30', 'r1', quat4(q));
    await expectReadouts(id, { r2: quat4(core.quatNegate(q)), r3: num4(core.quatDot(q, core.quatNegate(q))) });
    expect(await fig(id).locator('input[data-field="demo"][value="double"]').isChecked()).toBe(true);
  });
});

describe('comparaison', () => {
  const id = 'comparaison';
  const NB = '\u00a0';
  const degrees3 = (e: ArrayLike<number>) => `(${Array.from(e, (x) => `${fr(x, 1, { fixed: true })}°`).join(`${NB}; `)})`;
  const a = (s: number) => [s * 3.6 - 180, 30, 20];
  /** The concatenation row at s: Ma·Mb, the sum of the triples, b·a; from the core. */
  const concat = (s: number) => {
    const e = a(s);
    const qa = euler(e[0], e[1], e[2]);
    const qb = core.quatFromAxisAngle(new Float64Array([1, 0, 0]), rad(90));
    const ba = core.quatMultiply(qb, qa);
    const eb = core.quaternionToEuler(qb);
    const sum = e.map((x, i) => core.degrees(rad(x) + eb[i]));
    const qsum = euler(sum[0], sum[1], sum[2]);
    return {
      a: degrees3(e),
      quaternion: quat4(ba),
      euler: `${degrees3(sum)}, à ${fr(core.degrees(core.quatAngle(qsum, ba)), 1, { fixed: true })}° de la bonne`,
    };
  };

  it('its canvas shows a drawing, not a blank or black square', async () => {
    await reach(id);
    await expectDrawn(page, id);
  });

  it('the table is real HTML with the chosen row marked aria-current', async () => {
    await link(id, 'tache=concatener&s=60', 'quaternion', concat(60).quaternion);
    const rows = fig(id).locator('table[data-key="tableau"] tbody tr');
    expect(await rows.count()).toBe(8);
    expect(await rows.nth(1).getAttribute('aria-current')).toBe('true');
    expect(await fig(id).locator('table[data-key="tableau"] tr[aria-current]').count()).toBe(1);
  });

  it('ArrowRight, Home and End on s give the core’s b·a and the wrong sum of the triples', async () => {
    await link(id, 'tache=concatener&s=60', 'quaternion', concat(60).quaternion);
    await expectReadouts(id, concat(60));
    const s = slider(id, 's');
    await s.focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => readout(id, 'quaternion').textContent()).toBe(concat(61).quaternion);
    await expectReadouts(id, concat(61));
    await page.keyboard.press('Home');
    await expect.poll(() => readout(id, 'quaternion').textContent()).toBe(concat(0).quaternion);
    await expectReadouts(id, concat(0));
    await page.keyboard.press('End');
    await expect.poll(() => readout(id, 'quaternion').textContent()).toBe(concat(100).quaternion);
    await expectReadouts(id, concat(100));
  });

  it('the keyboard moves along the rows: ArrowDown on « Concaténer » chooses « Inverser » (q*, Mᵀ)', async () => {
    await link(id, 'tache=concatener&s=60', 'quaternion', concat(60).quaternion);
    await fig(id).locator('input[data-field="tache"][value="concatener"]').focus();
    await page.keyboard.press('ArrowDown');
    const q = euler(...(a(60) as [number, number, number]));
    await expect.poll(() => readout(id, 'quaternion').textContent()).toBe(quat4(core.quatConjugate(q)));
    const back = core.quaternionToEuler(core.quatConjugate(q));
    expect(await readout(id, 'euler').textContent()).toBe(degrees3(Array.from(back, (x) => core.degrees(x))));
    expect(await fig(id).locator('table[data-key="tableau"] tbody tr').nth(2).getAttribute('aria-current')).toBe('true');
  });

  it('a typed French value « 12,0 » for s, then the hash: validity, a matrix that is not a rotation', async () => {
    await link(id, 'tache=validite&s=60', 'a', degrees3(a(60)));
    const text = entry(id, 's');
    await text.fill('12,0');
    await text.press('Enter');
    await expect.poll(() => readout(id, 'a').textContent()).toBe(degrees3(a(12)));
    const e = a(12);
    const M = core.quaternionToMatrix(euler(e[0], e[1], e[2]));
    const bad = Float64Array.from(M, (x, i) => (i === 0 ? x + 0.2 : x));
    expect(await readout(id, 'matrice').textContent()).toBe(
      `${num4(core.matrixOrthonormalityError(bad))}, déterminant ${num4(core.matrixDeterminant(bad))}${NB}: plus une rotation`,
    );
  });
});

describe('the page', () => {
  it('has no console error, and no axe violation in its figures, in the light and dark themes', async () => {
    expect(w.errors).toEqual([]);
    await expectFiguresAccessible(page);
  });
});
