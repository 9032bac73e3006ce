// Lesson 07 of chapter 2 (blocage-cardan) and its widget, on one page of the built site: the
// two gimbals draw in WebGL; keyboard changes and typed French values give the core's matrices
// and the determinant of the rings' axes, computed here through the bindings and formatted with
// web/format.mjs; the deck's two sequences, played (at once under reduced motion), end on the
// same matrix, compared through the core; a key on a slider pauses the animation; the turn
// about the lost axis gives the core's triple; the URL hash restores a state
// (axe in both themes: pages.test.ts).
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { fr, frDeg } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { stagePixels, type Watch } from './browser';
import { useLessonPage } from './lesson';

const URL_ = '/chapitre-2/blocage-cardan/';
const ID = 'blocage-cardan';
const NBSP = '\u00a0';

let page: Page;
let w: Watch;
useLessonPage(URL_, [ID], (l) => {
  ({ page, w } = l);
});

type Triple = [number, number, number];
const r = (deg: number) => core.radians(deg);
const fig = () => page.locator(`figure[data-instance="${ID}"]`);
const readout = (key: string) => fig().locator(`[data-key="${key}"]`);
const slider = (n: number) => fig().locator('input[type="range"]').nth(n);
const textField = (n: number) => fig().locator('.control input[type="text"]').nth(n);
/** A triple in degrees as the widget shows it: « (45° ; 90° ; −45°) », 2 decimals at most. */
const tripleText = (e: Triple) => `(${e.map((a) => frDeg(a, 2)).join(`${NBSP}; `)})`;
const M = (e: Triple) => core.eulerToMatrix(r(e[0]), r(e[1]), r(e[2]));
const cells = (m: ArrayLike<number>) => Array.from(m, (v) => fr(v, 4, { fixed: true }));
/** det(a_p, a_h, a_b): the pitch axis (H's first row), the vertical, the nose (M's third row), from the core. */
function det(e: Triple): number {
  const ap = core.matrixApply(M([e[0], 0, 0]), new Float64Array([1, 0, 0]));
  const ab = core.matrixApply(M(e), new Float64Array([0, 0, 1]));
  return core.matrixDeterminant(Float64Array.from([...ap, 0, 1, 0, ...ab]));
}
/** The triple (degrees) the core finds for the plane e turned by 10° about the horizontal axis perpendicular to the heading and pitch axes. */
function nudged(e: Triple): Triple {
  const axis = core.matrixApply(M([e[0], 0, 0]), new Float64Array([0, 0, 1]));
  const turn = core.quaternionToMatrix(core.quatFromAxisAngle(axis, r(10)));
  return Array.from(core.matrixToEuler(core.matrixMultiply(M(e), turn)), (a) => core.degrees(a)) as Triple;
}
const matrixCells = async (key: string) => readout(key).locator('td, [data-cell]').allTextContents();
/** The six sliders' values: left (h ; p ; b), right (h ; p ; b). */
const sliders = async () => Promise.all([0, 1, 2, 3, 4, 5].map(async (n) => Number(await slider(n).inputValue())));

/** Sets the widget's state through the URL hash, as a shared link does. */
async function link(s: { h: number; p: number; b: number; h2: number; p2: number; b2: number }) {
  const hash = `#${ID}?${Object.entries(s)
    .map(([k, v]) => `${k}=${v}`)
    .join('&')}`;
  await page.evaluate((h) => {
    location.hash = h;
  }, hash);
  await expect.poll(() => readout('gauche').textContent()).toBe(tripleText([s.h, s.p, s.b]));
}

async function typeIn(n: number, text: string) {
  const field = textField(n);
  await field.fill(text);
  await field.press('Enter');
}

describe('blocage-cardan', () => {
  it('draws two gimbals on its canvas, not a blank or black square', async () => {
    expect(await fig().locator('.widget-poster').isVisible(), 'the poster is hidden once live').toBe(false);
    const { ink, colors } = await stagePixels(page, ID);
    expect(ink, 'share of drawn pixels').toBeGreaterThan(0.01);
    expect(ink, 'share of drawn pixels (a black or uniform canvas fails)').toBeLessThan(0.9);
    expect(colors, 'distinct colours').toBeGreaterThan(12);
  });

  it('End on the left pitch locks the gimbal: M is the core’s, the determinant of the rings’ axes is the core’s 0, and an axis is lost only then', async () => {
    await link({ h: 30, p: 40, b: 20, h2: 0, p2: 0, b2: 0 });
    expect(await readout('det').textContent()).toBe(`${fr(det([30, 40, 20]), 4, { fixed: true })}${NBSP}: trois axes indépendants`);
    // away from the lock no axis is lost, and the readout says so rather than a turn's triple
    expect(await readout('perdu').textContent()).toBe('aucun (tangage à 40°, pas à ±90°)');
    await slider(1).focus();
    await page.keyboard.press('End');
    await expect.poll(() => readout('gauche').textContent()).toBe(tripleText([30, 90, 20]));
    expect(await slider(1).getAttribute('aria-valuetext')).toBe('90 degrés');
    expect(await readout('det').textContent()).toBe(
      `${fr(det([30, 90, 20]), 4, { fixed: true })}${NBSP}: cap et roulis confondus, un degré de liberté perdu`,
    );
    expect(Math.abs(det([30, 90, 20])), 'the core’s determinant at the lock').toBeLessThan(1e-12);
    expect(await matrixCells('ML')).toEqual(cells(M([30, 90, 20])));
    await expect.poll(() => new URL(page.url()).hash).toContain('p=90');
  });

  it('ArrowRight on h and typed « 0 », « 90° », « −11 » on the right give the same matrix: at p = 90° only h − b counts', async () => {
    await link({ h: 30, p: 90, b: 20, h2: 0, p2: 0, b2: 0 });
    await slider(0).focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => readout('gauche').textContent()).toBe(tripleText([31, 90, 20]));
    const after = cells(M([31, 90, 20]));
    expect(await matrixCells('ML')).toEqual(after);
    // on the right: h − b = 31° again, typed the French way
    await typeIn(3, '0');
    await typeIn(4, '90°');
    await typeIn(5, '−11');
    await expect.poll(() => readout('droite').textContent()).toBe(tripleText([0, 90, -11]));
    expect(await matrixCells('MR')).toEqual(cells(M([0, 90, -11])));
    expect(await matrixCells('MR')).toEqual(after);
    expect(await readout('ecart').textContent()).toBe(`${frDeg(0, 2)}${NBSP}: même orientation`);
  });

  it('« Jouer les deux séquences » under reduced motion ends both sequences at once, on the same matrix (compared through the core)', async () => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await link({ h: 0, p: 0, b: 0, h2: 0, p2: 0, b2: 0 });
    await fig().getByRole('button', { name: 'Jouer les deux séquences' }).click();
    await expect.poll(() => fig().locator('.widget-status').textContent()).toContain('Rotation 1 sur 2');
    expect(await readout('gauche').textContent(), 'no in-between frame: the first rotation done at once').toBe(tripleText([45, 0, 0]));
    await expect.poll(() => readout('droite').textContent(), { timeout: 5000 }).toBe(tripleText([0, 90, -45]));
    await expect.poll(() => readout('gauche').textContent()).toBe(tripleText([45, 90, 0]));
    const v = await sliders();
    const left = M([v[0], v[1], v[2]]);
    const right = M([v[3], v[4], v[5]]);
    for (let i = 0; i < 9; i++) expect(Math.abs(left[i] - right[i]), `entry ${i} of the two matrices`).toBeLessThan(1e-12);
    // row 1 (0,7071 ; 0 ; −0,7071), row 3 (0 ; −1 ; 0), as CONVENTIONS §6 says
    expect(cells(left.slice(0, 3))).toEqual(['0,7071', '0,0000', '−0,7071']);
    expect(cells(left.slice(6))).toEqual(['0,0000', '−1,0000', '0,0000']);
    expect(await matrixCells('ML')).toEqual(await matrixCells('MR'));
    // the deck's bank of +45° is another orientation, 90° away
    expect(core.degrees(core.quatAngle(core.eulerToQuaternion(0, r(90), r(45)), core.eulerToQuaternion(r(45), r(90), 0)))).toBeCloseTo(
      90,
      9,
    );
    await page.emulateMedia({ reducedMotion: 'no-preference' });
  });

  it('a key on a slider pauses the animation; the step buttons show each rotation', async () => {
    // not the previous link: an animation does not write the hash, and the same hash is no change
    await link({ h: 0, p: 0, b: 5, h2: 0, p2: 0, b2: 0 });
    await fig().getByRole('button', { name: 'Jouer les deux séquences' }).click();
    await expect.poll(() => fig().locator('.widget-status').textContent()).toContain('Rotation 1 sur 2');
    await slider(5).focus();
    await page.keyboard.press('Home');
    await expect.poll(() => fig().locator('.widget-status').textContent(), 'the status of the stopped step goes').toBe('');
    const paused = await sliders();
    await page.waitForTimeout(300);
    expect(await sliders(), 'nothing moves once paused').toEqual(paused);
    expect(paused[5]).toBe(-180);
    await fig().getByRole('button', { name: 'Après la 1ʳᵉ rotation' }).click();
    await expect.poll(() => readout('droite').textContent()).toBe(tripleText([0, 90, 0]));
    expect(await readout('gauche').textContent()).toBe(tripleText([45, 0, 0]));
    await fig().getByRole('button', { name: 'Après la 2ᵉ rotation' }).click();
    await expect.poll(() => readout('droite').textContent()).toBe(tripleText([0, 90, -45]));
    expect(await readout('ecart').textContent()).toBe(`${frDeg(0, 2)}${NBSP}: même orientation`);
  });

  it('turning the locked plane by 10° about the lost axis needs the core’s triple, a jump of 90°', async () => {
    await link({ h: 45, p: 90, b: 0, h2: 0, p2: 90, b2: -45 });
    const target = nudged([45, 90, 0]);
    expect(await readout('perdu').textContent()).toBe(`${tripleText(target)}, un saut de ${frDeg(90, 2)}`);
    await fig()
      .getByRole('button', { name: /autour de l’axe perdu/ })
      .click();
    await expect.poll(() => readout('gauche').textContent()).toBe(tripleText(target));
    expect(tripleText(target)).toBe(`(135°${NBSP}; 80°${NBSP}; 90°)`);
    const v = await sliders();
    const got = M([v[0], v[1], v[2]]);
    const want = core.matrixMultiply(
      M([45, 90, 0]),
      core.quaternionToMatrix(core.quatFromAxisAngle([Math.SQRT1_2, 0, Math.SQRT1_2], r(10))),
    );
    for (let i = 0; i < 9; i++) expect(Math.abs(got[i] - want[i]), `entry ${i}`).toBeLessThan(1e-6);
  });

  it('the hash restores a state: at p = −90° only h + b counts', async () => {
    await link({ h: 30, p: -90, b: 20, h2: 50, p2: -90, b2: 0 });
    expect(await readout('droite').textContent()).toBe(tripleText([50, -90, 0]));
    const angle = core.quatAngle(core.eulerToQuaternion(r(30), r(-90), r(20)), core.eulerToQuaternion(r(50), r(-90), 0));
    expect(await readout('ecart').textContent()).toBe(`${frDeg(core.degrees(angle), 2)}${NBSP}: même orientation`);
    expect(await matrixCells('ML')).toEqual(cells(M([50, -90, 0])));
    expect(await slider(1).inputValue()).toBe('-90');
  });
});

describe('the page', () => {
  it('logged no console error and asked no other origin through all of the above', () => {
    expect(w.errors).toEqual([]);
    expect(w.external).toEqual([]);
  });
});
