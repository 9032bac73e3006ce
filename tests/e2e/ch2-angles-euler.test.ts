// Lesson 05 of chapter 2 (angles-euler) and the convention switcher of its widget, on one page
// of the built site (the shared fixture of lesson.ts): the figure draws in WebGL; a keyboard
// change (a slider, a radio) gives readouts equal to the core's values, computed here through
// the bindings and formatted with web/format.mjs; the three.js numbers shown, fed to three.js's
// own Euler and Quaternion, give back the orientation drawn; « Copier le code » puts the chosen
// convention's line on the clipboard and says so in French, or says it in the status line when
// refused; a new choice brings its result on screen; garbage typed in an angle field gets a French
// message and changes nothing; the URL hash restores a state, and two windows keep their own
// choice; no axe violation in the figures, after the interactions, in the light and dark themes (the whole page: pages.test.ts).
import type { BrowserContext, Page } from 'playwright-core';
import { Euler, Quaternion } from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import { fr } from '../../web/format.mjs';
import { core } from '../helpers/core';
import { stagePixels, waitLive, type Site, type Watch } from './browser';
import { expectFiguresAccessible, useLessonPage } from './lesson';

const URL_ = '/chapitre-2/angles-euler/';
const IDS = ['euler-conventions'];
const NBSP = '\u00a0';

let site: Site;
let context: BrowserContext;
let page: Page;
let w: Watch;
useLessonPage(URL_, IDS, (l) => {
  ({ site, context, page, w } = l);
});
beforeAll(async () => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(site.url).origin });
});

const r = (deg: number) => core.radians(deg);
const fig = (id: string) => page.locator(`figure[data-instance="${id}"]`);
const readout = (id: string, key: string) => fig(id).locator(`[data-key="${key}"]`);
const M = (h: number, p: number, b: number) => core.eulerToMatrix(r(h), r(p), r(b));
/** The core's angles (radians) of the course's (h, p, b) in an order code and a frame code. */
const angles = (hpb: [number, number, number], order: number, frame: number) =>
  Array.from(core.matrixToEulerOrder(M(...hpb), order, frame));
/** How the widget writes three radians named x, y, z: `x = −0,7854 rad ; …`. */
const radiansText = (v: number[], names: string[]) =>
  v.map((x, i) => `${names[i]} = ${fr(x, 4, { fixed: true })}${NBSP}rad`).join(`${NBSP}; `);
/** A number as a line of code writes it (6 decimals, a point). */
const code6 = (x: number) => {
  const s = x.toFixed(6);
  return /^-0\.0+$/.test(s) ? s.slice(1) : s;
};

async function link(hash: string) {
  await page.evaluate((h) => {
    location.hash = h;
  }, hash);
  await page.waitForTimeout(150);
}

describe('the figure draws', () => {
  it.each(IDS)('%s: its canvas shows a drawing, not a blank or black square', async (id) => {
    await fig(id).scrollIntoViewIfNeeded();
    expect(await fig(id).locator('.widget-poster').isVisible()).toBe(false);
    const { ink, colors } = await stagePixels(page, id);
    expect(ink, `${id}: share of drawn pixels`).toBeGreaterThan(0.01);
    expect(ink, `${id}: share of drawn pixels (a uniform canvas fails)`).toBeLessThan(0.9);
    expect(colors, `${id}: distinct colours`).toBeGreaterThan(12);
  });
});

describe('the keyboard', () => {
  it('ArrowRight on the heading: every convention’s numbers are the core’s for (31° ; 45° ; 60°)', async () => {
    const h = fig('euler-conventions').locator('input[type="range"]').first();
    await h.focus();
    await page.keyboard.press('ArrowRight');
    // three.js, 'YXZ' in three.js's frame: the core lists y, x, z; the widget shows x, y, z
    const [y, x, z] = angles([31, 45, 60], 2, 1);
    await expect.poll(() => readout('euler-conventions', 'angles-threejs').textContent()).toBe(radiansText([x, y, z], ['x', 'y', 'z']));
    // Unity: extrinsic Z, X, Y in the course's frame, in degrees, shown x, y, z
    const [uz, ux, uy] = angles([31, 45, 60], 10, 0).map((a) => core.degrees(a));
    expect(await readout('euler-conventions', 'angles-unity').textContent()).toBe(
      `x = ${fr(ux, 2, { fixed: true })}°${NBSP}; y = ${fr(uy, 2, { fixed: true })}°${NBSP}; z = ${fr(uz, 2, { fixed: true })}°`,
    );
    await page.keyboard.press('ArrowLeft');
  });

  it('the arrow keys move through the conventions: Blender’s line of code is the core’s', async () => {
    const id = 'euler-conventions';
    await link(`#${id}?h=30&p=45&b=60&systeme=unity&ordre=YXZ`);
    await fig(id).locator('input[data-field="systeme"]:checked').focus();
    await page.keyboard.press('ArrowRight');
    expect(await fig(id).locator('input[value="blender"]').isChecked()).toBe(true);
    // Blender, mode 'YXZ' (the order field), extrinsic, z up: the core lists y, x, z
    const [y, x, z] = angles([30, 45, 60], 8, 2);
    await expect
      .poll(() => readout(id, 'code').textContent())
      .toBe(`obj.rotation_mode = 'YXZ'; obj.rotation_euler = (${code6(x)}, ${code6(y)}, ${code6(z)})`);
    expect(await readout(id, 'repere').textContent()).toBe(`Blender${NBSP}: main droite, z vers le haut, y vers l’avant`);
    expect(await readout(id, 'rotations').textContent()).toBe(`extrinsèques (axes fixes)${NBSP}: Y puis X puis Z`);
  });
});

describe('three.js itself', () => {
  it.each(['XYZ', 'YXZ', 'ZYX'])("the numbers of « new THREE.Euler(…, '%s') » give back the orientation drawn", async (order) => {
    const id = 'euler-conventions';
    await link(`#${id}?h=-120&p=89&b=33&systeme=threejs&ordre=${order}`);
    const line = (await readout(id, 'code').textContent()) ?? '';
    const m = line.match(/^new THREE\.Euler\((-?[\d.]+), (-?[\d.]+), (-?[\d.]+), '(\w+)'\);$/);
    expect(m, line).not.toBeNull();
    const [x, y, z] = m!.slice(1, 4).map(Number);
    expect(m![4]).toBe(order);
    const t = new Quaternion().setFromEuler(new Euler(x, y, z, order as 'XYZ'));
    const drawn = core.toThreeQuaternion(core.eulerToQuaternion(r(-120), r(89), r(33)));
    const gap = Math.min(
      Math.max(...[t.x, t.y, t.z, t.w].map((v, i) => Math.abs(v - drawn[i]))),
      Math.max(...[t.x, t.y, t.z, t.w].map((v, i) => Math.abs(v + drawn[i]))),
    );
    // the line writes 6 decimals: the rotation agrees to that precision
    expect(gap, `${line} → ${[t.x, t.y, t.z, t.w]}, drawn ±${Array.from(drawn)}`).toBeLessThan(1e-5);
  });
});

describe('« Copier le code »', () => {
  it('puts the line shown on the clipboard and says so', async () => {
    const id = 'euler-conventions';
    await link(`#${id}?h=10&p=20&b=30&systeme=glam-ex&ordre=ZXY`);
    const [a, b, c] = angles([10, 20, 30], 10, 1);
    const expected = `DQuat::from_euler(EulerRot::ZXYEx, ${code6(a)}, ${code6(b)}, ${code6(c)});`;
    await expect.poll(() => readout(id, 'code').textContent()).toBe(expected);
    await fig(id).locator('button[data-action="copier-code"]').click();
    await expect
      .poll(() => fig(id).locator('.widget-status').textContent())
      .toBe(`Code glam, EulerRot …Ex extrinsèque copié${NBSP}: ${expected}`);
    expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(expected);
  });

  it('after a keyboard change of system, copies the new system’s line, the core’s', async () => {
    const id = 'euler-conventions';
    await link(`#${id}?h=10&p=20&b=30&systeme=unity&ordre=ZXY`);
    await fig(id).locator('input[data-field="systeme"]:checked').focus();
    // Unity → Blender, mode 'ZXY' (the order field), extrinsic, z up: the core lists z, x, y
    await page.keyboard.press('ArrowRight');
    const [z, x, y] = angles([10, 20, 30], 10, 2);
    const expected = `obj.rotation_mode = 'ZXY'; obj.rotation_euler = (${code6(x)}, ${code6(y)}, ${code6(z)})`;
    await expect.poll(() => readout(id, 'code').textContent()).toBe(expected);
    await fig(id).locator('button[data-action="copier-code"]').click();
    await expect.poll(() => fig(id).locator('.widget-status').textContent()).toBe(`Code Blender copié${NBSP}: ${expected}`);
    expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(expected);
  });

  it('when the clipboard is refused, the status line holds the line to copy', async () => {
    const id = 'euler-conventions';
    await page.evaluate(() => {
      navigator.clipboard.writeText = () => Promise.reject(new DOMException('refusé', 'NotAllowedError'));
    });
    await fig(id).locator('button[data-action="copier-code"]').click();
    const line = (await readout(id, 'code').textContent()) ?? '';
    await expect.poll(() => fig(id).locator('.widget-status').textContent()).toContain(`copiez cette ligne`);
    expect(await fig(id).locator('.widget-status').textContent()).toContain(line);
  });
});

describe('a new choice of convention', () => {
  /** Top and bottom of an element of the figure, in the viewport. */
  const span = (sel: string) =>
    fig('euler-conventions')
      .locator(sel)
      .evaluate((e) => {
        const r = e.getBoundingClientRect();
        return { top: Math.round(r.top), bottom: Math.round(r.bottom), vh: innerHeight };
      });
  const onScreen = (b: { top: number; bottom: number; vh: number }) => b.top >= 0 && b.bottom <= b.vh;

  it.each([
    [390, 844, 'reduce', 20],
    [1280, 900, 'no-preference', 25],
  ] as const)(
    'at %i×%i (motion: %s), its numbers and its line of code come on screen, the radio stays',
    async (width, height, motion, h) => {
      const id = 'euler-conventions';
      await page.setViewportSize({ width, height });
      await page.emulateMedia({ reducedMotion: motion });
      // a heading of its own: a link equal to the hash in place would not be followed
      await link(`#${id}?h=${h}&p=45&b=60&systeme=cours&ordre=YXZ`);
      // the reader is at the radios, in the middle of the screen; the results lie below it
      const radio = fig(id).locator('input[data-field="systeme"]:checked');
      await radio.evaluate((e) => e.scrollIntoView({ block: 'center' }));
      expect(onScreen(await span('[data-key="code"]')), 'the line of code starts off screen').toBe(false);
      await radio.focus();
      await page.keyboard.press('ArrowRight');
      expect(await fig(id).locator('input[value="threejs"]').isChecked()).toBe(true);
      const [yy, xx, zz] = angles([h, 45, 60], 2, 1);
      await expect.poll(() => readout(id, 'choisie').textContent()).toBe(`three.js${NBSP}: ${radiansText([xx, yy, zz], ['x', 'y', 'z'])}`);
      await expect.poll(async () => onScreen(await span('[data-key="code"]')), { timeout: 3000 }).toBe(true);
      const where = {
        choisie: await span('[data-key="choisie"]'),
        code: await span('[data-key="code"]'),
        radio: await span('input[data-field="systeme"]:checked'),
      };
      expect(onScreen(where.choisie), `the chosen convention's numbers on screen: ${JSON.stringify(where)}`).toBe(true);
      expect(onScreen(where.radio), `the radio just pressed stays on screen: ${JSON.stringify(where)}`).toBe(true);
      await page.setViewportSize({ width: 1280, height: 900 });
      await page.emulateMedia({ reducedMotion: 'no-preference' });
    },
  );
});

describe('bad input', () => {
  it('garbage typed in an angle field gets a French message and changes nothing', async () => {
    const id = 'euler-conventions';
    await link(`#${id}?h=30&p=45&b=60&systeme=unity&ordre=YXZ`);
    const before = await fig(id).locator('.widget-readouts').textContent();
    const field = fig(id).locator('.control input[type="text"]').first();
    await field.fill('trente degrés');
    await field.press('Enter');
    const error = fig(id).locator('.control-error').first();
    await expect.poll(() => error.textContent()).not.toBe('');
    // the parser's French sentence, which names the character it could not read
    expect(await error.textContent()).toBe(
      `Le texte saisi ne se lit pas comme un nombre${NBSP}: le caractère «${NBSP}t${NBSP}» n’a pas de sens ici (caractère 1).`,
    );
    expect(await field.getAttribute('aria-invalid')).toBe('true');
    expect(await fig(id).locator('.widget-readouts').textContent(), 'the readouts did not change').toBe(before);
    expect(await field.inputValue(), 'the entry stays, to be corrected').toBe('trente degrés');
    await field.fill('30');
    await field.press('Enter');
    await expect.poll(() => field.getAttribute('aria-invalid')).not.toBe('true');
  });
});

describe('two windows', () => {
  it('two pages of one context keep their own choice, each in its own URL, and restore it', async () => {
    const id = 'euler-conventions';
    await link(`#${id}?h=30&p=45&b=60&systeme=unity&ordre=YXZ`);
    const other = await context.newPage();
    const errors: string[] = [];
    other.on('pageerror', (e) => errors.push(e.message));
    other.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    await other.goto(`${site.url}${URL_}#${id}?h=30&p=45&b=60&systeme=glam&ordre=XYZ`, { waitUntil: 'networkidle' });
    await waitLive(other, id);
    const otherFig = other.locator(`figure[data-instance="${id}"]`);
    // a choice in each window
    await fig(id).locator('input[data-field="systeme"]:checked').focus();
    await page.keyboard.press('ArrowRight');
    await otherFig.locator('input[data-field="systeme"]:checked').focus();
    await other.keyboard.press('ArrowLeft');
    await expect.poll(() => new URL(page.url()).hash).toContain('systeme=blender');
    await expect.poll(() => new URL(other.url()).hash).toContain('systeme=threejs');
    expect(await fig(id).locator('input[value="blender"]').isChecked(), 'the first window kept its own choice').toBe(true);
    expect(await readout(id, 'choisie').textContent()).toMatch(/^Blender/);
    await other.reload({ waitUntil: 'networkidle' });
    // XYZ first: threejs is the default, checked in the page before its hash is read
    await expect.poll(() => otherFig.locator('input[value="XYZ"]').isChecked()).toBe(true);
    expect(await otherFig.locator('input[value="threejs"]').isChecked()).toBe(true);
    expect(await fig(id).locator('input[value="blender"]').isChecked(), 'a reload of the other window leaves this one').toBe(true);
    expect(errors).toEqual([]);
    await other.close();
  });
});

describe('the URL hash', () => {
  it('restores the convention, the order and the angles', async () => {
    const id = 'euler-conventions';
    await link(`#${id}?h=0&p=90&b=0&systeme=unity&ordre=XYZ`);
    expect(await fig(id).locator('input[value="unity"]').isChecked()).toBe(true);
    expect(await fig(id).locator('input[value="XYZ"]').isChecked()).toBe(true);
    const [z, x, y] = angles([0, 90, 0], 10, 0).map((a) => core.degrees(a));
    await expect
      .poll(() => readout(id, 'code').textContent())
      .toBe(`Quaternion.Euler(${x.toFixed(4)}f, ${y.toFixed(4)}f, ${z.toFixed(4)}f);`);
  });
});

describe('the page', () => {
  it('logged no console error and asked no other origin', () => {
    expect(w.errors).toEqual([]);
    expect(w.external).toEqual([]);
  });

  it('has no axe violation in its figures, in the light and the dark theme', async () => {
    await expectFiguresAccessible(page);
  });
});
