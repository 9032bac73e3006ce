// The three reference widgets answer the keyboard (APG slider keys, French text input), and
// their readouts are the core's values; the URL hash restores a state (one widget, or several
// and a slide number); a bad hash gets a French notice and the default state, and the next good
// link clears it; a state the view cannot draw gets a notice and the widget recovers; changes
// are observable with their origin; a page may hold the same widget twice.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import type { Server } from 'node:http';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { chromium, type Browser, type Page } from 'playwright-core';
import { core } from '../helpers/core';
import { buildEnv, root } from '../helpers/lessons';
import { fr, frQuat } from '../../web/format.mjs';
import { serve } from '../../scripts/serve.mjs';
import { CHROMIUM_FLAGS, newPage, openSite, recordStatus, waitLive, watch, type Site } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

const r = (deg: number) => core.radians(deg);
const readout = (page: Page, id: string, key: string) => page.locator(`figure[data-instance="${id}"] [data-key="${key}"]`);
const matrixCells = (page: Page, id: string) => page.locator(`figure[data-instance="${id}"] table[data-key="M"] td`).allTextContents();
const slider = (page: Page, id: string, n: number) => page.locator(`figure[data-instance="${id}"] input[type="range"]`).nth(n);
const textField = (page: Page, id: string, n: number) => page.locator(`figure[data-instance="${id}"] .control input[type="text"]`).nth(n);
/** A quaternion as the slerp widget shows it: exactly 4 decimals. */
const quat4 = (q: ArrayLike<number>) => {
  const [w, x, y, z] = Array.from(q, (v) => fr(v, 4, { fixed: true }));
  return `[${w} (${x} ${y} ${z})]`;
};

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
    await expect.poll(() => readout(page, 'polaire-2d', 'x').textContent()).toBe(fr(x, 3, { fixed: true }));
    expect(await readout(page, 'polaire-2d', 'y').textContent()).toBe(fr(y, 3, { fixed: true }));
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
    expect(await readout(page, 'polaire-2d', 'x').textContent()).toBe(fr(x, 3, { fixed: true }));
    await theta.fill('1,5 rad');
    await theta.press('Enter');
    await expect.poll(() => readout(page, 'polaire-2d', 'theta').textContent()).toBe(`${fr(core.degrees(1.5), 1)}°`);
    await theta.fill('45 tours');
    await theta.press('Enter');
    const error = page.locator('figure[data-instance="polaire-2d"] .control-error').nth(1);
    await expect.poll(() => error.textContent()).toContain('ne se lit pas comme un nombre');
    expect(await theta.getAttribute('aria-invalid')).toBe('true');
    expect(await readout(page, 'polaire-2d', 'theta').textContent(), 'unchanged').toBe(`${fr(core.degrees(1.5), 1)}°`);
    expect(await theta.inputValue(), 'the entry stays, to be corrected').toBe('45 tours');
    // corrected, then set back to what the field showed before the error: both apply, and the
    // field shows them the way it writes them (a valid entry typed over an error was once skipped)
    const before = `${fr(core.degrees(1.5), 2)}°`;
    await theta.fill('--0');
    await theta.press('Enter');
    await expect.poll(() => readout(page, 'polaire-2d', 'theta').textContent()).toBe('0°');
    expect(await theta.inputValue()).toBe('0°');
    await theta.fill(before);
    await theta.press('Enter');
    await expect.poll(() => readout(page, 'polaire-2d', 'theta').textContent()).toBe(`${fr(core.degrees(1.5), 1)}°`);
    expect(await theta.getAttribute('aria-invalid')).toBe('false');
    await context.close();
  });

  it('dragging the point in the view sets r and θ (a second way)', async () => {
    const { context, page } = await open('/chapitre-1/polaires-plan/', 'polaire-2d');
    const box = (await page.locator('figure[data-instance="polaire-2d"] canvas').boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.25, box.y + box.height / 2, { steps: 4 });
    await page.mouse.up();
    // due west of the pole: θ = 180° (canonical), x < 0, y = 0
    await expect.poll(() => readout(page, 'polaire-2d', 'theta').textContent()).toBe('180°');
    expect(await readout(page, 'polaire-2d', 'y').textContent()).toBe('0,000');
    await context.close();
  });
});

describe('polaire-2d, its timeline', () => {
  it('“Tourner puis avancer” says each move, then clears its status; the state is unchanged', async () => {
    const { context, page, w } = await open('/chapitre-1/polaires-plan/', 'polaire-2d');
    const status = await recordStatus(page, 'polaire-2d');
    await page.getByRole('button', { name: 'Tourner puis avancer' }).click();
    await expect.poll(async () => (await status.read()).at(-1), { timeout: 15_000 }).toBe('');
    expect(await status.read(), 'each move said, in order, then the status cleared').toEqual([
      'D’abord tourner de θ…',
      '… ensuite avancer de r.',
      '',
    ]);
    expect(await readout(page, 'polaire-2d', 'r').textContent()).toBe('2,5');
    expect(w.errors).toEqual([]);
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
    expect(await readout(page, 'euler-conventions', 'q').textContent()).toBe(
      frQuat(core.eulerToQuaternion(r(31), r(45), r(60)), 4, { fixed: true }),
    );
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
    await expect.poll(() => readout(page, 'euler-conventions', 'q').textContent()).toBe(frQuat(q, 4, { fixed: true }));
    await context.close();
  });

  it('“Jouer les trois rotations” plays three stages and ends on the state', async () => {
    const { context, page } = await open('/chapitre-2/angles-euler/', 'euler-conventions');
    await page.getByRole('button', { name: 'Jouer les trois rotations' }).click();
    const status = page.locator('figure[data-instance="euler-conventions"] .widget-status');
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
    await expect.poll(() => readout(page, 'slerp', 'q').textContent()).toBe(quat4(core.slerp(q0, q1, 0.36)));
    expect(await readout(page, 'slerp', 't').textContent()).toBe('0,36');
    await context.close();
  });

  it('the long way gives slerpLong', async () => {
    const { context, page } = await open('/chapitre-2/slerp/', 'slerp');
    await page.locator('figure[data-instance="slerp"] input[type="radio"][value="long"]').check();
    const q0 = core.eulerToQuaternion(0, 0, 0);
    const q1 = core.eulerToQuaternion(r(150), r(-30), r(60));
    await expect.poll(() => readout(page, 'slerp', 'q').textContent()).toBe(quat4(core.slerpLong(q0, q1, 0.35)));
    await context.close();
  });

  it('shows ω beside q₀ · q₁ (cos ω = q₀ · q₁) and the rotation 2ω, with fixed decimals', async () => {
    const { context, page } = await open('/chapitre-2/slerp/', 'slerp');
    const q0 = core.eulerToQuaternion(0, 0, 0);
    const q1 = core.eulerToQuaternion(r(150), r(-30), r(60));
    const half = core.quatAngle(q0, q1) / 2;
    expect(await readout(page, 'slerp', 'dot').textContent()).toBe(fr(core.quatDot(q0, q1), 4, { fixed: true }));
    expect(await readout(page, 'slerp', 'omega').textContent()).toBe(`${fr(core.degrees(half), 2, { fixed: true })}°`);
    expect(await readout(page, 'slerp', 'angle').textContent()).toBe(`${fr(core.degrees(2 * half), 2, { fixed: true })}°`);
    const labels = await page.locator('figure[data-instance="slerp"] .widget-readouts dt').allTextContents();
    expect(
      labels.some((l) => l.includes('cos ω = ±q₀ · q₁')),
      labels.join(' | '),
    ).toBe(true);
    expect(
      labels.some((l) => l.includes('= 2ω')),
      labels.join(' | '),
    ).toBe(true);
    // the long way: ω and the rotation are those of the arc taken
    await page.locator('figure[data-instance="slerp"] input[type="radio"][value="long"]').check();
    await expect.poll(() => readout(page, 'slerp', 'omega').textContent()).toBe(`${fr(180 - core.degrees(half), 2, { fixed: true })}°`);
    expect(await readout(page, 'slerp', 'angle').textContent()).toBe(`${fr(360 - core.degrees(2 * half), 2, { fixed: true })}°`);
    await context.close();
  });

  it('two equal orientations the long way: a French notice, no NaN; the next good state draws again', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(`${site.url}/chapitre-2/slerp/#slerp?h0=0&p0=0&b0=0&h1=0&p1=0&b1=0&t=0.35&way=long`, { waitUntil: 'networkidle' });
    const status = page.locator('figure[data-instance="slerp"] .widget-status');
    await expect.poll(() => status.textContent()).toContain('le chemin le plus long n’est pas défini');
    expect(await readout(page, 'slerp', 'q').textContent()).not.toContain('NaN');
    // the 3D view comes (after a moment on screen), fails to draw this state, and says so
    await page.locator('figure[data-instance="slerp"] canvas').waitFor({ state: 'attached', timeout: 30_000 });
    await page.waitForTimeout(500);
    expect(await status.textContent()).toContain('le chemin le plus long n’est pas défini');
    // in place of the figure, a drawing that says so: never the image of another state
    expect(await page.locator('figure[data-instance="slerp"] .widget-poster svg title').textContent()).toBe(
      'Cet état ne peut pas être dessiné',
    );
    expect(await page.locator('figure[data-instance="slerp"] .widget-poster').isVisible()).toBe(true);
    await page.locator('figure[data-instance="slerp"] input[type="radio"][value="court"]').check();
    await expect.poll(() => readout(page, 'slerp', 'q').textContent()).toBe('[1,0000 (0,0000 0,0000 0,0000)]');
    expect(await status.textContent()).toBe('');
    await waitLive(page, 'slerp');
    // and it keeps drawing: a new state changes the pixels of the canvas
    const before = await page.locator('figure[data-instance="slerp"] canvas').screenshot();
    await textField(page, 'slerp', 3).fill('90');
    await textField(page, 'slerp', 3).press('Enter');
    await expect
      .poll(async () => Buffer.compare(before, await page.locator('figure[data-instance="slerp"] canvas').screenshot()))
      .not.toBe(0);
    expect(w.errors).toEqual([]);
    await context.close();
  });
});

describe('a WebGL context given back and taken again', () => {
  it('the released canvas’s late « context lost » leaves the new view live (it once hid a live view for good)', async () => {
    const { context, page, w } = await open('/chapitre-2/slerp/', 'slerp');
    const result = await page.evaluate(async () => {
      type H = { figure: HTMLElement; show3d(): Promise<void>; pool: { release(h: unknown): void } };
      const host = (globalThis as unknown as { maths3dWidgets: Map<string, H> }).maths3dWidgets.get('slerp')!;
      const old = host.figure.querySelector('canvas')!;
      host.pool.release(host);
      const released = !host.figure.classList.contains('is-live') && !old.isConnected;
      await host.show3d();
      const frames = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      await frames();
      const drawn = host.figure.classList.contains('is-live');
      // the loss the forced release queued, arriving after the new view has drawn
      old.dispatchEvent(new Event('webglcontextlost', { cancelable: true }));
      old.dispatchEvent(new Event('webglcontextrestored'));
      await frames();
      return {
        released,
        drawn,
        liveAfter: host.figure.classList.contains('is-live'),
        canvases: host.figure.querySelectorAll('canvas').length,
      };
    });
    expect(result).toEqual({ released: true, drawn: true, liveAfter: true, canvases: 1 });
    expect(w.errors).toEqual([]);
    await context.close();
  });
});

describe('observable state', () => {
  it('every change carries its origin: user, remote, reset, link, animation; only user and reset go to the URL', async () => {
    const { context, page } = await open('/chapitre-2/angles-euler/', 'euler-conventions');
    await page.evaluate(() => {
      const host = (
        window as unknown as {
          maths3dWidgets: Map<string, { subscribe(f: (c: { origin: string; action?: string; patch: object }) => void): void }>;
        }
      ).maths3dWidgets.get('euler-conventions')!;
      (window as unknown as { seen: string[] }).seen = [];
      host.subscribe((c) =>
        (window as unknown as { seen: string[] }).seen.push(`${c.origin}${c.action ? `:${c.action}` : ''} ${JSON.stringify(c.patch)}`),
      );
    });
    const seen = () => page.evaluate(() => (window as unknown as { seen: string[] }).seen);
    await slider(page, 'euler-conventions', 0).focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(seen).toEqual(['user {"h":31}']);
    // the hash is written a moment (250 ms) after the change: wait for it, however loaded the machine
    await expect.poll(() => new URL(page.url()).hash).toBe('#euler-conventions?h=31&p=45&b=60&systeme=threejs&ordre=YXZ');
    await page.evaluate(() =>
      (window as unknown as { maths3dWidgets: Map<string, { set(p: object, o: string): void }> }).maths3dWidgets
        .get('euler-conventions')!
        .set({ b: 10 }, 'remote'),
    );
    await page.waitForTimeout(400);
    expect(await seen()).toEqual(['user {"h":31}', 'remote {"b":10}']);
    expect(new URL(page.url()).hash, 'a remote change is not written to the URL').toBe(
      '#euler-conventions?h=31&p=45&b=60&systeme=threejs&ordre=YXZ',
    );
    await page.getByRole('button', { name: 'Remettre à zéro' }).click();
    await expect.poll(seen).toContain('reset:zero {"h":0,"p":0,"b":0}');
    await page.evaluate(() => (location.hash = '#euler-conventions?h=5&p=6&b=7'));
    await expect.poll(seen).toContain('link {"h":5,"p":6,"b":7}');
    await page.getByRole('button', { name: 'Jouer les trois rotations' }).click();
    await expect.poll(seen).toContain('user:jouer {}');
    await context.close();
  });

  it('an animation of the state moves t with origin « animation », and leaves the URL alone', async () => {
    const { context, page } = await open('/chapitre-2/slerp/', 'slerp');
    await page.evaluate(() => {
      const w = window as unknown as {
        seen: string[];
        maths3dWidgets: Map<string, { subscribe(f: (c: { origin: string; patch: { t?: number } }) => void): void }>;
      };
      w.seen = [];
      w.maths3dWidgets.get('slerp')!.subscribe((c) => c.patch.t !== undefined && w.seen.push(`${c.origin} ${c.patch.t}`));
    });
    await page.getByRole('button', { name: /Lancer l’animation/ }).click();
    await expect.poll(() => readout(page, 'slerp', 't').textContent(), { timeout: 15_000 }).toBe('1,00');
    const seen = await page.evaluate(() => (window as unknown as { seen: string[] }).seen);
    expect(seen.length).toBeGreaterThan(3);
    expect(
      seen.every((s) => s.startsWith('animation ')),
      seen.join(', '),
    ).toBe(true);
    expect(seen.at(-1)).toBe('animation 1');
    expect(new URL(page.url()).hash).toBe('');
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
    // the hash is written a moment (250 ms) after the change: wait for it, however loaded the machine
    await expect.poll(() => new URL(page.url()).hash).toBe('#euler-conventions?h=10&p=20&b=29&systeme=threejs&ordre=YXZ');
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
    const status = page.locator('figure[data-instance="euler-conventions"] .widget-status');
    await expect.poll(() => status.textContent()).toContain('Le lien ne décrit pas un état valide');
    expect(await status.textContent()).toContain('doit être un nombre');
    const m = core.eulerToMatrix(r(30), r(45), r(60));
    expect(await matrixCells(page, 'euler-conventions')).toEqual(Array.from(m, (v) => fr(v, 4, { fixed: true })));
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('the multi form: a slide number and some keys of a widget; the others keep the lesson’s state', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(`${site.url}/chapitre-2/angles-euler/#2&euler-conventions.h=10`, { waitUntil: 'networkidle' });
    await waitLive(page, 'euler-conventions');
    const m = core.eulerToMatrix(r(10), r(45), r(60));
    await expect.poll(() => matrixCells(page, 'euler-conventions')).toEqual(Array.from(m, (v) => fr(v, 4, { fixed: true })));
    await slider(page, 'euler-conventions', 1).focus();
    await page.keyboard.press('ArrowRight');
    // the hash is written a moment (250 ms) after the change: wait for it, however loaded the machine
    await expect
      .poll(() => new URL(page.url()).hash, 'the slide number stays')
      .toBe(
        '#2&euler-conventions.h=10&euler-conventions.p=46&euler-conventions.b=60&euler-conventions.systeme=threejs&euler-conventions.ordre=YXZ',
      );
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('after a bad link, a good link (hashchange) clears the old notices', async () => {
    const { context, page } = await newPage(site);
    await page.goto(`${site.url}/chapitre-2/angles-euler/#euler-conventions?h=abc`, { waitUntil: 'networkidle' });
    await waitLive(page, 'euler-conventions');
    const status = page.locator('figure[data-instance="euler-conventions"] .widget-status');
    await expect.poll(() => status.textContent()).toContain('Le lien ne décrit pas un état valide');
    await page.evaluate(() => (location.hash = '#euler-conventions?h=10&p=20&b=30'));
    await expect.poll(() => status.textContent()).toBe('');
    const m = core.eulerToMatrix(r(10), r(20), r(30));
    expect(await matrixCells(page, 'euler-conventions')).toEqual(Array.from(m, (v) => fr(v, 4, { fixed: true })));
    // and the page notice of a link to a missing figure goes too
    await page.evaluate(() => (location.hash = '#inconnu?x=1'));
    await expect.poll(() => page.locator('.page-notice').textContent()).toContain('n’est pas sur cette page');
    await page.evaluate(() => (location.hash = '#euler-conventions?h=11&p=20&b=30'));
    await expect.poll(() => page.locator('.page-notice').isVisible()).toBe(false);
    expect(await page.locator('.page-notice').textContent()).toBe('');
    // a reader's change whose hash is not yet written (250 ms), then a new hash whose hashchange
    // comes after that write is due (a loaded tab): the write must not put the old states back
    await page.evaluate(() => {
      const hosts = (window as unknown as { maths3dWidgets: Map<string, { set(p: object, o: string): void }> }).maths3dWidgets;
      hosts.get('euler-conventions')!.set({ h: 40 }, 'user');
      history.replaceState(history.state, '', '#euler-conventions?h=12&p=20&b=30');
      setTimeout(() => dispatchEvent(new HashChangeEvent('hashchange')), 400);
    });
    await page.waitForTimeout(300);
    expect(new URL(page.url()).hash, 'the pending write is dropped').toBe('#euler-conventions?h=12&p=20&b=30');
    await expect.poll(() => slider(page, 'euler-conventions', 0).inputValue()).toBe('12');
    expect(new URL(page.url()).hash).toBe('#euler-conventions?h=12&p=20&b=30');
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
    await expect
      .poll(() => page.locator('figure[data-instance="slerp"] .widget-status').textContent())
      .toContain('état de départ est rétabli');
    expect(w.errors).toEqual([]);
    await context.close();
  });
});

describe('the same widget twice on one page', () => {
  let server: Server;
  let browser: Browser;
  let url = '';
  let out = '';
  const LESSON = [
    '---',
    'title: "Deux fois slerp"',
    'chapter: 2',
    'order: 1',
    'topics: [slerp]',
    'summary: "Une page d’essai avec deux figures du même widget."',
    '---',
    '## Slerp {#slerp}',
    '',
    '::widget[La première figure.]{#slerp}',
    '',
    'Entre les deux figures, du texte.',
    '',
    '::widget[La seconde figure.]{#slerp t=0.8 way=long}',
    '',
  ].join('\n');
  /** The convention switcher twice, far apart (the figures start one at a time, as the reader scrolls). */
  const EULER = [
    '---',
    'title: "Deux fois les conventions"',
    'chapter: 2',
    'order: 2',
    'topics: [euler-conventions]',
    'summary: "Une page d’essai avec deux figures du sélecteur de conventions."',
    '---',
    '## Les conventions {#euler-conventions}',
    '',
    '::widget[La première figure.]{#euler-conventions h=30 p=45 b=60}',
    '',
    ...Array.from({ length: 40 }, (_, i) => `Un paragraphe entre les deux figures, le ${i + 1}ᵉ, pour les éloigner l’une de l’autre.\n`),
    '::widget[La seconde figure.]{#euler-conventions h=-40 p=10 b=0 systeme=unity ordre=XYZ}',
    '',
  ].join('\n');
  let eulerUrl = '';

  beforeAll(async () => {
    const content = fs.mkdtempSync(path.join(os.tmpdir(), 'maths3d-deux-'));
    fs.mkdirSync(path.join(content, 'chapitre-2'));
    fs.writeFileSync(path.join(content, 'chapitre-2', '01-deux-slerp.md'), LESSON);
    fs.writeFileSync(path.join(content, 'chapitre-2', '02-deux-euler.md'), EULER);
    out = fs.mkdtempSync(path.join(os.tmpdir(), 'maths3d-deux-dist-'));
    // the project's own build (site and service worker) of a second content folder
    const b = spawnSync('node', ['scripts/build.mjs'], {
      cwd: root,
      encoding: 'utf8',
      env: buildEnv({ MATHS3D_CONTENT: content, MATHS3D_OUT: out }),
      timeout: 170_000,
    });
    fs.rmSync(content, { recursive: true, force: true });
    if (b.status !== 0) throw new Error(`fixture build failed:\n${b.stdout.slice(-1500)}\n${b.stderr.slice(-1500)}`);
    // the fixture's lessons (the chapter's self-test page is built beside them)
    const lessons = fs.readdirSync(path.join(out, 'chapitre-2'));
    const page = lessons.find((d) => d.includes('slerp'));
    const euler = lessons.find((d) => d.includes('euler'));
    ({ server, url } = (await serve({ dir: out, port: 0 })) as { server: Server; url: string });
    eulerUrl = `${url.replace(/\/$/, '')}/chapitre-2/${euler}/`;
    url = `${url.replace(/\/$/, '')}/chapitre-2/${page}/`;
    browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_FLAGS });
  });
  afterAll(async () => {
    await browser?.close();
    if (server) await new Promise((r) => server.close(r));
    if (out) fs.rmSync(out, { recursive: true, force: true });
  });

  const fig = (page: Page, instance: string) => page.locator(`figure[data-instance="${instance}"]`);
  async function openTwice(hash = '') {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const page = await context.newPage();
    const w = await watch(context, page, new URL(url).origin);
    await page.goto(url + hash, { waitUntil: 'networkidle' });
    for (const i of ['slerp', 'slerp-2']) {
      await fig(page, i).scrollIntoViewIfNeeded();
      await page.waitForFunction((sel) => document.querySelector(sel)?.classList.contains('is-live'), `figure[data-instance="${i}"]`, {
        timeout: 30_000,
      });
    }
    return { context, page, w };
  }

  it('each figure has its own ids: slerp-t-range, then slerp-t-range-2; every label names its own input', async () => {
    const { context, page, w } = await openTwice();
    expect(await fig(page, 'slerp').getAttribute('id')).toBe('widget-slerp');
    expect(await fig(page, 'slerp-2').getAttribute('id')).toBe('widget-slerp-2');
    expect(await page.locator('#slerp-t-range').count()).toBe(1);
    expect(await page.locator('#slerp-t-range-2').count()).toBe(1);
    const dupes = await page.evaluate(() => {
      const ids = [...document.querySelectorAll('[id]')].map((e) => e.id);
      return ids.filter((id, i) => ids.indexOf(id) !== i);
    });
    expect(dupes, 'ids used twice').toEqual([]);
    const orphans = await page.evaluate(() =>
      [...document.querySelectorAll('label[for]')]
        .filter((l) => !document.getElementById((l as HTMLLabelElement).htmlFor))
        .map((l) => (l as HTMLLabelElement).htmlFor),
    );
    expect(orphans).toEqual([]);
    expect(await fig(page, 'slerp-2').locator('[data-key="t"]').textContent()).toBe('0,80');
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('moving one figure moves only that one; the hash holds both; a reload restores both', async () => {
    const { context, page } = await openTwice();
    await page.locator('#slerp-t-range-2').focus();
    await page.keyboard.press('ArrowLeft');
    const q0 = core.eulerToQuaternion(0, 0, 0);
    const q1 = core.eulerToQuaternion(r(150), r(-30), r(60));
    await expect.poll(() => fig(page, 'slerp-2').locator('[data-key="q"]').textContent()).toBe(quat4(core.slerpLong(q0, q1, 0.79)));
    expect(await fig(page, 'slerp').locator('[data-key="t"]').textContent(), 'the first figure did not move').toBe('0,35');
    // the hash is written a moment (250 ms) after the change: wait for it, however loaded the machine
    await expect.poll(() => new URL(page.url()).hash).toBe('#slerp-2?h0=0&p0=0&b0=0&h1=150&p1=-30&b1=60&t=0.79&way=long');
    await page.locator('#slerp-t-range').focus();
    await page.keyboard.press('ArrowRight');
    // the hash is written a moment (250 ms) after the change: wait for it, however loaded the machine
    await expect
      .poll(() => new URL(page.url()).hash)
      .toBe(
        '#slerp.h0=0&slerp.p0=0&slerp.b0=0&slerp.h1=150&slerp.p1=-30&slerp.b1=60&slerp.t=0.36&slerp.way=court' +
          '&slerp-2.h0=0&slerp-2.p0=0&slerp-2.b0=0&slerp-2.h1=150&slerp-2.p1=-30&slerp-2.b1=60&slerp-2.t=0.79&slerp-2.way=long',
      );
    await page.reload({ waitUntil: 'networkidle' });
    await expect.poll(() => fig(page, 'slerp').locator('[data-key="t"]').textContent()).toBe('0,36');
    await expect.poll(() => fig(page, 'slerp-2').locator('[data-key="t"]').textContent()).toBe('0,79');
    await context.close();
  });

  it('the convention switcher twice, far apart: each starts, draws and keeps its own choice', async () => {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    const page = await context.newPage();
    const w = await watch(context, page, new URL(eulerUrl).origin);
    await page.goto(eulerUrl, { waitUntil: 'networkidle' });
    const ids = ['euler-conventions', 'euler-conventions-2'];
    // down to the second figure, back to the first, down again: each comes live every time
    for (const id of [...ids, ...ids]) await waitLive(page, id);
    const code = (id: string) => fig(page, id).locator('[data-key="code"]').textContent();
    const M = (h: number, p: number, b: number) => core.eulerToMatrix(r(h), r(p), r(b));
    // a line of code writes no −0
    const deg4 = (x: number) =>
      core
        .degrees(x)
        .toFixed(4)
        .replace(/^-(0\.0+)$/, '$1');
    // Unity: extrinsic Z, X, Y in the course's frame (core order 10, frame 0), written x, y, z
    const [uz, ux, uy] = core.matrixToEulerOrder(M(-40, 10, 0), 10, 0);
    expect(await code('euler-conventions-2')).toBe(`Quaternion.Euler(${deg4(ux)}f, ${deg4(uy)}f, ${deg4(uz)}f);`);
    await fig(page, 'euler-conventions-2').locator('input[value="blender"]').check();
    // Blender, mode 'XYZ', extrinsic, z up (core order 6, frame 2)
    const [bx, by, bz] = Array.from(core.matrixToEulerOrder(M(-40, 10, 0), 6, 2), (x) => x.toFixed(6).replace(/^-(0\.0+)$/, '$1'));
    await expect.poll(() => code('euler-conventions-2')).toBe(`obj.rotation_mode = 'XYZ'; obj.rotation_euler = (${bx}, ${by}, ${bz})`);
    // the first figure kept its lesson state: three.js, 'YXZ'
    expect(await fig(page, 'euler-conventions').locator('input[value="threejs"]').isChecked()).toBe(true);
    expect(await code('euler-conventions')).toMatch(/^new THREE\.Euler\(/);
    await expect.poll(() => new URL(page.url()).hash).toBe('#euler-conventions-2?h=-40&p=10&b=0&systeme=blender&ordre=XYZ');
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('a link to the second figure sets it alone', async () => {
    const { context, page, w } = await openTwice('#slerp-2.t=0.1');
    await expect.poll(() => fig(page, 'slerp-2').locator('[data-key="t"]').textContent()).toBe('0,10');
    expect(await fig(page, 'slerp-2').locator('input[value="long"]').isChecked(), 'its other keys keep its lesson state').toBe(true);
    expect(await fig(page, 'slerp').locator('[data-key="t"]').textContent()).toBe('0,35');
    expect(w.errors).toEqual([]);
    await context.close();
  });
});

describe('keyboard alone', () => {
  it.each([
    ['/chapitre-1/polaires-plan/', 'polaire-2d-r-range'],
    ['/chapitre-2/angles-euler/', 'euler-conventions-h-range'],
    ['/chapitre-2/slerp/', 'slerp-t-range'],
  ])('%s: Tab from the top of the page reaches %s, live (disabled controls would be skipped)', async (url, id) => {
    const { context, page } = await newPage(site);
    await page.goto(site.url + url, { waitUntil: 'networkidle' });
    let reached = false;
    for (let i = 0; i < 80 && !reached; i++) {
      await page.keyboard.press('Tab');
      await page.waitForTimeout(60);
      reached = await page.evaluate((want) => document.activeElement?.id === want, id);
    }
    expect(reached, `#${id} never had the focus after 80 Tab presses`).toBe(true);
    await page.keyboard.press('ArrowRight');
    expect(await page.locator(`#${id}`).isDisabled()).toBe(false);
    await context.close();
  });
});

describe('on a phone (390×844)', () => {
  it.each([
    ['/chapitre-2/slerp/', 'slerp', 'slerp-t-range'],
    ['/chapitre-2/angles-euler/', 'euler-conventions', 'euler-conventions-b-range'],
    ['/chapitre-1/polaires-plan/', 'polaire-2d', 'polaire-2d-theta-range'],
  ])('%s: the figure stays on screen while its control %s is at the bottom of the screen', async (url, id, control) => {
    const { context, page } = await newPage(site, { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
    await page.goto(site.url + url, { waitUntil: 'networkidle' });
    await waitLive(page, id);
    // scroll so that the control sits 100 px above the bottom edge, as a thumb would reach it
    await page.evaluate((c) => {
      const r = document.getElementById(c)!.getBoundingClientRect();
      scrollBy(0, r.bottom - (innerHeight - 100));
    }, control);
    await page.waitForTimeout(200);
    const stage = await page.locator(`figure[data-instance="${id}"] .widget-stage`).boundingBox();
    const slider = await page.locator(`#${control}`).boundingBox();
    expect(slider!.y + slider!.height, 'the control is near the bottom of the screen').toBeGreaterThan(844 - 160);
    expect(stage!.y, `top of the figure on screen (stage ${JSON.stringify(stage)})`).toBeGreaterThanOrEqual(0);
    expect(stage!.y + stage!.height, 'bottom of the figure above the control').toBeLessThanOrEqual(slider!.y);
    await page.screenshot({ path: path.join(root, 'tests/.artifacts', `phone-${id}.png`) });
    await context.close();
  });
});

describe('a link for several figures, one of them on another page', () => {
  it('applies the part for this page and says only the other part is ignored', async () => {
    const { context, page } = await newPage(site);
    await page.goto(`${site.url}/chapitre-2/slerp/#slerp.t=0.5&slerp.h1=-170&euler-conventions.h=45`, { waitUntil: 'networkidle' });
    await waitLive(page, 'slerp');
    await expect.poll(() => page.locator('#slerp-t-range').inputValue()).toBe('0.5');
    const notice = await page.locator('.page-notice').textContent();
    expect(notice).toContain('«\u00a0euler-conventions\u00a0»');
    expect(notice).toContain('cette partie du lien est ignorée, le reste s’applique');
    expect(notice).not.toContain('gardent leur état de départ');
    await context.close();
  });
});

describe('text fields show their whole value', () => {
  it.each([
    [1280, 900],
    [390, 844],
  ])('at %i px: θ in radians (« −2,3562 rad ») fits its field', async (width, height) => {
    const { context, page } = await newPage(site, { viewport: { width, height } });
    await page.goto(`${site.url}/chapitre-1/polaires-plan/#polaire-2d?r=4&theta=-135&unit=rad`, { waitUntil: 'networkidle' });
    await waitLive(page, 'polaire-2d');
    const field = page.locator('#polaire-2d-theta-text');
    await expect.poll(() => field.inputValue()).toBe('−2,3562\u00a0rad');
    const { scroll, client } = await field.evaluate((e) => ({ scroll: e.scrollWidth, client: e.clientWidth }));
    expect(scroll, `the value needs ${scroll} px, the field shows ${client} px`).toBeLessThanOrEqual(client);
    await context.close();
  });
});

describe('polaire-2d under a finger', () => {
  it('a tap away from P leaves it; a finger that starts on P drags it', async () => {
    const { context, page } = await newPage(site, { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
    await page.goto(`${site.url}/chapitre-1/polaires-plan/#polaire-2d?r=2&theta=0`, { waitUntil: 'networkidle' });
    await waitLive(page, 'polaire-2d');
    const canvas = page.locator('figure[data-instance="polaire-2d"] canvas');
    await canvas.scrollIntoViewIfNeeded();
    const box = (await canvas.boundingBox())!;
    const cdp = await context.newCDPSession(page);
    const touch = async (points: [number, number][]) => {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: points[0][0], y: points[0][1] }] });
      for (const [x, y] of points.slice(1)) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y }] });
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    };
    const r = () => readout(page, 'polaire-2d', 'r').textContent();
    // a corner of the figure, far from P = (2 ; 0°)
    await touch([[box.x + 12, box.y + 12]]);
    await page.waitForTimeout(300);
    expect(await r(), 'a tap in a corner does not move P').toBe('2');
    const cx = box.x + box.width / 2,
      cy = box.y + box.height / 2;
    // P = (2 ; 0°) lies right of the pole on its row: a finger put down on it (scanning outward) drags it
    let grabbed = false;
    for (let f = 0.15; f <= 0.45 && !grabbed; f += 0.02) {
      const x = cx + box.width * f;
      await touch([
        [x, cy],
        [x + 10, cy - 20],
        [x + 20, cy - 40],
      ]);
      await page.waitForTimeout(150);
      grabbed = (await r()) !== '2';
    }
    expect(grabbed, 'a finger that starts on P drags it').toBe(true);
    await context.close();
  });
});
