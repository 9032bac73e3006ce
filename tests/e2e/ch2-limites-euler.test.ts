// The lesson « Les angles d’Euler : forces et alias » and its two widgets: euler-avantages (any
// triple is an orientation; three numbers; the weaknesses previewed) and alias-euler (two ghost
// planes for two triples, the canonical form step by step). Each draws in WebGL, answers the
// keyboard and French typing with readouts equal to the core's values for the same state,
// restores its state from the URL hash (axe in both themes: pages.test.ts). One site, one page.
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { fr, frDeg, frQuat, frTuple } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { stagePixels, waitLive, type Watch } from './browser';
import { useLessonPage } from './lesson';

const URL_LESSON = '/chapitre-2/limites-euler/';
const V = 'euler-avantages';
const A = 'alias-euler';
const rad = (deg: number) => core.radians(deg);
/** A triple in degrees as the widgets write it: `(400° ; 120° ; −30°)`. */
const triple = (deg: ArrayLike<number>, digits = 0) => `(${Array.from(deg, (d) => frDeg(d, digits)).join('\u00a0; ')})`;
/** A triple in radians, written in degrees. */
const tripleRad = (r: ArrayLike<number>, digits = 0) =>
  triple(
    Array.from(r, (x) => core.degrees(x)),
    digits,
  );
const fixed4 = (x: number) => fr(x, 4, { fixed: true });

let page: Page;
let watch: Watch;
useLessonPage(URL_LESSON, [V], (l) => {
  ({ page, w: watch } = l);
});

const readout = (id: string, key: string) => page.locator(`figure[data-instance="${id}"] [data-key="${key}"]`);
const slider = (id: string, key: string) => page.locator(`#${id}-${key}-range`);
const field = (id: string, key: string) => page.locator(`#${id}-${key}-text`);
const button = (id: string, action: string) => page.locator(`figure[data-instance="${id}"] button[data-action="${action}"]`);

/** Types a French value in a field and validates it with Enter. */
async function type(id: string, key: string, text: string) {
  await field(id, key).fill(text);
  await field(id, key).press('Enter');
}

/** The readouts of euler-avantages for (h ; p ; b) in degrees, from the core. */
function avantages(h: number, p: number, b: number) {
  const M = core.eulerToMatrix(rad(h), rad(p), rad(b));
  const canon = core.canonicalEuler(rad(h), rad(p), rad(b));
  return {
    triplet: triple([h, p, b]),
    valide: `oui\u00a0: M est une rotation (écart à l’orthonormalité ${fixed4(core.matrixOrthonormalityError(M))}, déterminant ${fixed4(core.matrixDeterminant(M))})`,
    cells: Array.from(M, fixed4),
    canon: tripleRad(canon),
    q: frQuat(core.eulerToQuaternion(rad(h), rad(p), rad(b)), 4, { fixed: true }),
  };
}

async function expectAvantages(h: number, p: number, b: number) {
  const want = avantages(h, p, b);
  await expect.poll(() => readout(V, 'triplet').textContent()).toBe(want.triplet);
  expect(await readout(V, 'valide').textContent()).toBe(want.valide);
  expect(await page.locator(`figure[data-instance="${V}"] table[data-key="M"] td`).allTextContents()).toEqual(want.cells);
  expect(await readout(V, 'q').textContent()).toMatch(new RegExp(`^${want.q.replace(/[[\]()]/g, '\\$&')}, de norme`));
  expect(await readout(V, 'alias').textContent()).toContain(want.canon);
}

/** The core's steps of the canonical form of (h ; p ; b) in degrees: the state after each. */
const statesAfter = (h: number, p: number, b: number) => {
  const flat = core.canonicalEulerSteps(rad(h), rad(p), rad(b));
  const out: Float64Array[] = [];
  for (let i = 0; i + 5 < flat.length; i += 6) out.push(flat.slice(i + 3, i + 6));
  return out;
};

describe('euler-avantages', () => {
  it('draws the plane and its nose’s path in WebGL: ink and several colours, the poster hidden', async () => {
    await waitLive(page, V);
    expect(await page.locator(`figure[data-instance="${V}"] .widget-poster`).isVisible()).toBe(false);
    const { ink, colors } = await stagePixels(page, V);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink, 'share of drawn pixels (a black or uniform canvas fails)').toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('starts at (400° ; 120° ; −30°): a rotation, its q and M, and its canonical form are the core’s', async () => {
    await expectAvantages(400, 120, -30);
    expect(await readout(V, 'alias').textContent()).toBe('(−140°\u00a0; 60°\u00a0; 150°)\u00a0: un autre triplet pour la même orientation');
  });

  it('ArrowRight on h, End on p, a typed « −3π/4 » for b: every readout follows the core', async () => {
    await slider(V, 'h').focus();
    await page.keyboard.press('ArrowRight');
    await expectAvantages(401, 120, -30);
    expect(await slider(V, 'h').getAttribute('aria-valuetext')).toBe('401 degrés');
    await slider(V, 'p').focus();
    await page.keyboard.press('End');
    await expectAvantages(401, 720, -30);
    await type(V, 'b', '−3π/4');
    await expectAvantages(401, 720, -135);
    // p = 720° is a pitch of 0 after two turns: far from the gimbal lock
    const canon = core.canonicalEuler(rad(401), rad(720), rad(-135));
    expect(await readout(V, 'blocage').textContent()).toBe(
      `tangage canonique ${frDeg(core.degrees(canon[1]), 0)}\u00a0: le blocage survient quand il vaut ±90°`,
    );
    // a bad entry explains in French and changes nothing
    await type(V, 'b', 'douze');
    await expect.poll(() => page.locator(`figure[data-instance="${V}"] [data-error="b"]`).textContent()).not.toBe('');
    await expectAvantages(401, 720, -135);
  });

  it('« Trois nombres au hasard » gives a triple that is still a rotation; « Tangage à 90° » announces the gimbal lock', async () => {
    for (let i = 0; i < 3; i++) {
      await button(V, 'hasard').click();
      await page.waitForTimeout(50);
      const [h, p, b] = await Promise.all(['h', 'p', 'b'].map(async (k) => Number(await slider(V, k).inputValue())));
      await expectAvantages(h, p, b);
    }
    await button(V, 'pole').click();
    await expect
      .poll(() => readout(V, 'blocage').textContent())
      .toMatch(/^tangage canonique 90°\u00a0: le cap et le roulis tournent autour du même axe/);
    expect(watch.errors).toEqual([]);
  });
});

describe('alias-euler', () => {
  it('draws the two ghosts and their paths in WebGL: ink and several colours', async () => {
    await waitLive(page, A);
    const { ink, colors } = await stagePixels(page, A);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink).toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('starts on the deck’s pair (180° ; 45° ; 180°) and (0° ; 135° ; 0°): the core finds no angle between them, one nose', async () => {
    const qA = core.eulerToQuaternion(rad(180), rad(45), rad(180));
    const qB = core.eulerToQuaternion(0, rad(135), 0);
    const angle = core.degrees(core.quatAngle(qA, qB));
    expect(await readout(A, 'ecart').textContent()).toBe(`${frDeg(angle, 2)}\u00a0: des alias, la même orientation`);
    expect(await readout(A, 'ecart').getAttribute('data-flag')).toBeNull();
    const nose = (q: Float64Array) => frTuple(core.quatRotateVector(q, new Float64Array([0, 0, 1])), 4, { fixed: true });
    expect(await readout(A, 'nez').textContent()).toBe(`${nose(qA)}, ${nose(qB)}`);
    expect(nose(qA)).toBe(nose(qB));
    const canonB = core.canonicalEuler(0, rad(135), 0);
    expect(await readout(A, 'etat').textContent()).toBe(`B, étape 5\u00a0: ${tripleRad(canonB, 2)}`);
    expect(await readout(A, 'etat').textContent()).toBe('B, étape 5\u00a0: (180°\u00a0; 45°\u00a0; 180°)');
  });

  it('Home and ArrowRight on the step slider replay the core’s steps; the step on view is marked', async () => {
    const states = statesAfter(0, 135, 0);
    await slider(A, 'etape').focus();
    await page.keyboard.press('Home');
    await expect.poll(() => readout(A, 'etat').textContent()).toBe(`B, étape 0\u00a0: ${triple([0, 135, 0], 2)}`);
    expect(await readout(A, 's0').locator('..').getAttribute('aria-current')).toBe('step');
    for (let i = 1; i <= 5; i++) {
      await page.keyboard.press('ArrowRight');
      await expect.poll(() => readout(A, 'etat').textContent()).toBe(`B, étape ${i}\u00a0: ${tripleRad(states[i - 1], 2)}`);
      expect(await readout(A, `s${i}`).locator('..').getAttribute('aria-current'), `step ${i} marked`).toBe('step');
      expect(await readout(A, `s${i}`).textContent()).toMatch(/^▶ /);
    }
    expect(await slider(A, 'etape').getAttribute('aria-valuetext')).toBe('5');
    // only step 2 acts on (0° ; 135° ; 0°): the half-turn alias
    expect(await readout(A, 's2').textContent()).toContain('le demi-tour');
  });

  it('a typed roll of 10° for B parts the ghosts by the core’s angle, flagged; the half-turn button brings them back', async () => {
    await type(A, 'bB', '10');
    const angle = core.degrees(
      core.quatAngle(core.eulerToQuaternion(rad(180), rad(45), rad(180)), core.eulerToQuaternion(0, rad(135), rad(10))),
    );
    await expect.poll(() => readout(A, 'ecart').textContent()).toBe(`${frDeg(angle, 2)}\u00a0: pas des alias, deux orientations`);
    expect(await readout(A, 'ecart').getAttribute('data-flag')).toBe('faux');
    await button(A, 'demi-tour').click();
    await expect.poll(() => field(A, 'hB').inputValue()).toBe('360°');
    const qB = core.eulerToQuaternion(rad(360), rad(135), rad(360));
    const back = core.degrees(core.quatAngle(core.eulerToQuaternion(rad(180), rad(45), rad(180)), qB));
    await expect.poll(() => readout(A, 'ecart').textContent()).toBe(`${frDeg(back, 2)}\u00a0: des alias, la même orientation`);
    expect(watch.errors).toEqual([]);
  });
});

describe('the lesson page', () => {
  it('restores both widgets from the URL hash (hashchange, no reload)', async () => {
    const hash = `#${V}.h=-700&${V}.p=90&${V}.b=15&${A}.hA=30&${A}.pA=-90&${A}.bA=20&${A}.qui=A&${A}.etape=3`;
    await page.evaluate((h) => {
      location.hash = h;
    }, hash);
    await expectAvantages(-700, 90, 15);
    const states = statesAfter(30, -90, 20);
    await expect.poll(() => readout(A, 'etat').textContent()).toBe(`A, étape 3\u00a0: ${tripleRad(states[2], 2)}`);
    // at the south pole the bank goes into the heading as h + b: (50° ; −90° ; 0°)
    expect(await readout(A, 'etat').textContent()).toBe('A, étape 3\u00a0: (50°\u00a0; −90°\u00a0; 0°)');
    expect(await field(A, 'pA').inputValue()).toBe('−90°');
    expect(watch.errors).toEqual([]);
  });
});
