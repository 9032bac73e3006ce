// The three reference widgets answer the keyboard (APG slider keys, French text input), and
// their readouts are the core's values; the URL hash restores a state; a bad hash gets a
// French notice and the default state.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { core } from '../helpers/core';
import { fr, frQuat } from '../../web/format.mjs';
import { newPage, openSite, waitLive, type Site } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

const r = (deg: number) => core.radians(deg);
const readout = (page: Page, id: string, key: string) => page.locator(`figure[data-widget="${id}"] [data-key="${key}"]`);
const matrixCells = (page: Page, id: string) =>
  page.locator(`figure[data-widget="${id}"] table[data-key="M"] td`).allTextContents();
const slider = (page: Page, id: string, n: number) => page.locator(`figure[data-widget="${id}"] input[type="range"]`).nth(n);
const textField = (page: Page, id: string, n: number) => page.locator(`figure[data-widget="${id}"] .control input[type="text"]`).nth(n);

async function open(url: string, id: string) {
  const { context, page, w } = await newPage(site);
  await page.goto(site.url + url, { waitUntil: 'networkidle' });
  await waitLive(page, id);
  return { context, page, w };
}

describe('polaire-2d', () => {
  it('ArrowRight on r moves P by one step; x and y are the core’s', async () => {
    const { context, page, w } = await open('/chapitre-1/polaires-plan/', 'polaire-2d');
    await slider(page, 'polaire-2d', 0).focus();
    await page.keyboard.press('ArrowRight');
    const [x, y] = core.polarToCartesian(2.6, r(40));
    await expect.poll(() => readout(page, 'polaire-2d', 'x').textContent()).toBe(fr(x, 3));
    expect(await readout(page, 'polaire-2d', 'y').textContent()).toBe(fr(y, 3));
    expect(await readout(page, 'polaire-2d', 'r').textContent()).toBe('2,6');
    // the focused slider shows a visible focus ring
    const outline = await slider(page, 'polaire-2d', 0).evaluate((e) => getComputedStyle(e).outlineStyle);
    expect(outline).not.toBe('none');
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('Home and End take θ to its bounds (the APG slider keys)', async () => {
    const { context, page } = await open('/chapitre-1/polaires-plan/', 'polaire-2d');
    await slider(page, 'polaire-2d', 1).focus();
    await page.keyboard.press('End');
    await expect.poll(() => readout(page, 'polaire-2d', 'theta').textContent()).toBe('360°');
    await page.keyboard.press('Home');
    await expect.poll(() => readout(page, 'polaire-2d', 'theta').textContent()).toBe('−360°');
    expect(await slider(page, 'polaire-2d', 1).getAttribute('aria-valuetext')).toBe('−360 degrés');
    await context.close();
  });

  it('the θ field reads French syntax: « π/4 » is 45°, « 1,5 rad » too; a bad entry explains and changes nothing', async () => {
    const { context, page } = await open('/chapitre-1/polaires-plan/', 'polaire-2d');
    const theta = textField(page, 'polaire-2d', 1);
    await theta.fill('π/4');
    await theta.press('Enter');
    await expect.poll(() => readout(page, 'polaire-2d', 'theta').textContent()).toBe('45°');
    const [x] = core.polarToCartesian(2.5, Math.PI / 4);
    expect(await readout(page, 'polaire-2d', 'x').textContent()).toBe(fr(x, 3));
    await theta.fill('1,5 rad');
    await theta.press('Enter');
    await expect.poll(() => readout(page, 'polaire-2d', 'theta').textContent()).toBe(`${fr(core.degrees(1.5), 1)}°`);
    await theta.fill('45 degrés');
    await theta.press('Enter');
    const error = page.locator('figure[data-widget="polaire-2d"] .control-error').nth(1);
    await expect.poll(() => error.textContent()).toContain('ne se lit pas comme un nombre');
    expect(await theta.getAttribute('aria-invalid')).toBe('true');
    expect(await readout(page, 'polaire-2d', 'theta').textContent(), 'unchanged').toBe(`${fr(core.degrees(1.5), 1)}°`);
    expect(await theta.inputValue(), 'the entry stays, to be corrected').toBe('45 degrés');
    await context.close();
  });

  it('dragging the point in the view sets r and θ (a second way)', async () => {
    const { context, page } = await open('/chapitre-1/polaires-plan/', 'polaire-2d');
    const box = (await page.locator('figure[data-widget="polaire-2d"] canvas').boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.25, box.y + box.height / 2, { steps: 4 });
    await page.mouse.up();
    // due west of the pole: θ = 180° (canonical), x < 0, y = 0
    await expect.poll(() => readout(page, 'polaire-2d', 'theta').textContent()).toBe('180°');
    expect(await readout(page, 'polaire-2d', 'y').textContent()).toBe('0');
    await context.close();
  });
});

describe('euler-conventions', () => {
  it('ArrowRight on h turns by 1°; M and q are the core’s', async () => {
    const { context, page } = await open('/chapitre-2/angles-euler/', 'euler-conventions');
    await slider(page, 'euler-conventions', 0).focus();
    await page.keyboard.press('ArrowRight');
    const m = core.eulerToMatrix(r(31), r(45), r(60));
    await expect.poll(() => matrixCells(page, 'euler-conventions')).toEqual(Array.from(m, (v) => fr(v, 4, { fixed: true })));
    expect(await readout(page, 'euler-conventions', 'q').textContent()).toBe(frQuat(core.eulerToQuaternion(r(31), r(45), r(60)), 4));
    await context.close();
  });

  it('PageDown on p moves by a large step; the text field accepts « −30 »', async () => {
    const { context, page } = await open('/chapitre-2/angles-euler/', 'euler-conventions');
    await slider(page, 'euler-conventions', 1).focus();
    await page.keyboard.press('PageDown');
    const after = Number(await slider(page, 'euler-conventions', 1).inputValue());
    expect(after).toBeLessThan(45);
    const b = textField(page, 'euler-conventions', 2);
    await b.fill('−30');
    await b.press('Enter');
    const q = core.eulerToQuaternion(r(30), r(after), r(-30));
    await expect.poll(() => readout(page, 'euler-conventions', 'q').textContent()).toBe(frQuat(q, 4));
    await context.close();
  });

  it('“Jouer les trois rotations” plays three stages and ends on the state', async () => {
    const { context, page } = await open('/chapitre-2/angles-euler/', 'euler-conventions');
    await page.getByRole('button', { name: 'Jouer les trois rotations' }).click();
    const status = page.locator('figure[data-widget="euler-conventions"] .widget-status');
    await expect.poll(() => status.textContent()).toContain('Étape 1 sur 3');
    await expect.poll(() => status.textContent(), { timeout: 15_000 }).toContain('Les trois rotations sont faites');
    await context.close();
  });
});

describe('slerp', () => {
  it('ArrowRight on t moves by 0,01; slerp(q0, q1, t) is the core’s', async () => {
    const { context, page } = await open('/chapitre-2/slerp/', 'slerp');
    await slider(page, 'slerp', 6).focus();
    await page.keyboard.press('ArrowRight');
    const q0 = core.eulerToQuaternion(0, 0, 0);
    const q1 = core.eulerToQuaternion(r(150), r(-30), r(60));
    await expect.poll(() => readout(page, 'slerp', 'q').textContent()).toBe(frQuat(core.slerp(q0, q1, 0.36), 4));
    expect(await readout(page, 'slerp', 't').textContent()).toBe('0,36');
    await context.close();
  });

  it('the long way gives slerpLong', async () => {
    const { context, page } = await open('/chapitre-2/slerp/', 'slerp');
    await page.locator('figure[data-widget="slerp"] input[type="radio"][value="long"]').check();
    const q0 = core.eulerToQuaternion(0, 0, 0);
    const q1 = core.eulerToQuaternion(r(150), r(-30), r(60));
    await expect.poll(() => readout(page, 'slerp', 'q').textContent()).toBe(frQuat(core.slerpLong(q0, q1, 0.35), 4));
    await context.close();
  });
});

describe('the URL hash', () => {
  it('restores a widget’s state, and the state of a change survives a reload', async () => {
    const { context, page } = await newPage(site);
    await page.goto(`${site.url}/chapitre-2/angles-euler/#euler-conventions?h=10&p=20&b=30`, { waitUntil: 'networkidle' });
    await waitLive(page, 'euler-conventions');
    const m = core.eulerToMatrix(r(10), r(20), r(30));
    await expect.poll(() => matrixCells(page, 'euler-conventions')).toEqual(Array.from(m, (v) => fr(v, 4, { fixed: true })));
    await slider(page, 'euler-conventions', 2).focus();
    await page.keyboard.press('ArrowLeft');
    await page.waitForTimeout(500);
    expect(new URL(page.url()).hash).toBe('#euler-conventions?h=10&p=20&b=29');
    await page.reload({ waitUntil: 'networkidle' });
    await waitLive(page, 'euler-conventions');
    const m2 = core.eulerToMatrix(r(10), r(20), r(29));
    await expect.poll(() => matrixCells(page, 'euler-conventions')).toEqual(Array.from(m2, (v) => fr(v, 4, { fixed: true })));
    await context.close();
  });

  it('a bad value gets a French notice and the default state', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(`${site.url}/chapitre-2/angles-euler/#euler-conventions?h=abc&p=500`, { waitUntil: 'networkidle' });
    await waitLive(page, 'euler-conventions');
    const status = page.locator('figure[data-widget="euler-conventions"] .widget-status');
    await expect.poll(() => status.textContent()).toContain('Le lien ne décrit pas un état valide');
    expect(await status.textContent()).toContain('doit être un nombre');
    const m = core.eulerToMatrix(r(30), r(45), r(60));
    expect(await matrixCells(page, 'euler-conventions')).toEqual(Array.from(m, (v) => fr(v, 4, { fixed: true })));
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('a link to a widget that is not on the page gets a page notice', async () => {
    const { context, page } = await newPage(site);
    await page.goto(`${site.url}/chapitre-2/slerp/#inconnu?x=1`, { waitUntil: 'networkidle' });
    await expect.poll(() => page.locator('.page-notice').textContent()).toContain('n’est pas sur cette page');
    await context.close();
  });

  it('a mangled hash (bad percent-encoding) does not break the page', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(`${site.url}/chapitre-2/slerp/#slerp?t=%E0%A4%A`, { waitUntil: 'networkidle' });
    await waitLive(page, 'slerp');
    await expect.poll(() => page.locator('figure[data-widget="slerp"] .widget-status').textContent()).toContain('état de départ est rétabli');
    expect(w.errors).toEqual([]);
    await context.close();
  });
});
