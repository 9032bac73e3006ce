// When something is missing, the reader gets a clear French message and loses nothing: no
// WebGL, a wasm that fails to load, no JavaScript at all, a corrupt saved setting; reduced
// motion; the printed page.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { core } from '../helpers/core';
import { fr } from '../../web/format.mjs';
import { newPage, openSite, waitLive, type Site } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

const NO_WEBGL = `
  const original = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
    if (/webgl/i.test(type)) return null;
    return original.call(this, type, ...rest);
  };`;

describe('fallbacks', () => {
  it('without WebGL: a French notice, the poster stays, the controls and readouts still work', async () => {
    const { context, page, w } = await newPage(site);
    await context.addInitScript(NO_WEBGL);
    await page.goto(`${site.url}/chapitre-1/polaires-plan/`, { waitUntil: 'networkidle' });
    const fig = page.locator('figure[data-instance="polaire-2d"]');
    await fig.scrollIntoViewIfNeeded();
    await expect.poll(() => fig.locator('.widget-status').textContent(), { timeout: 20_000 }).toContain('La vue 3D n’est pas disponible');
    expect(await fig.locator('.widget-poster svg').isVisible()).toBe(true);
    await fig.locator('input[type="range"]').first().focus();
    await page.keyboard.press('ArrowRight');
    const [x] = core.polarToCartesian(2.6, core.radians(40));
    await expect.poll(() => fig.locator('[data-key="x"]').textContent()).toBe(fr(x, 3, { fixed: true }));
    expect(w.errors.filter((e) => !/WebGL/i.test(e))).toEqual([]);
    await context.close();
  });

  it('without WebGL, the model’s actions still run: a reset patch, and a timeline of the state', async () => {
    const { context, page, w } = await newPage(site);
    await context.addInitScript(NO_WEBGL);
    await page.goto(`${site.url}/chapitre-2/slerp/`, { waitUntil: 'networkidle' });
    const fig = page.locator('figure[data-instance="slerp"]');
    await fig.scrollIntoViewIfNeeded();
    await expect.poll(() => fig.locator('.widget-status').textContent(), { timeout: 20_000 }).toContain('La vue 3D n’est pas disponible');
    await page.getByRole('button', { name: /Lancer l’animation/ }).click();
    await expect.poll(() => fig.locator('[data-key="t"]').textContent(), { timeout: 15_000 }).toBe('1,00');
    // the drawing followed: the poster shows the final t
    await expect.poll(() => fig.locator('.widget-poster svg title').textContent()).toContain('t = 1 ');
    await page.goto(`${site.url}/chapitre-2/angles-euler/`, { waitUntil: 'networkidle' });
    const euler = page.locator('figure[data-instance="euler-conventions"]');
    await euler.scrollIntoViewIfNeeded();
    await expect.poll(() => euler.locator('.widget-status').textContent(), { timeout: 20_000 }).toContain('La vue 3D n’est pas disponible');
    await page.getByRole('button', { name: 'Remettre à zéro' }).click();
    await expect.poll(() => euler.locator('[data-key="angles"]').textContent()).toBe('(0°\u00a0; 0°\u00a0; 0°)');
    expect(w.errors.filter((e) => !/WebGL/i.test(e))).toEqual([]);
    await context.close();
  });

  it('when the wasm cannot be fetched: a French notice, the build-time values stay', async () => {
    const { context, page, w } = await newPage(site);
    await context.route('**/*.wasm', (route) => route.abort());
    await page.goto(`${site.url}/chapitre-2/angles-euler/`, { waitUntil: 'networkidle' });
    const fig = page.locator('figure[data-instance="euler-conventions"]');
    await fig.scrollIntoViewIfNeeded();
    await expect
      .poll(() => fig.locator('.widget-status').textContent(), { timeout: 20_000 })
      .toContain('Le moteur de calcul n’a pas pu se charger');
    const m = core.eulerToMatrix(core.radians(30), core.radians(45), core.radians(60));
    expect(await fig.locator('table[data-key="M"] td').allTextContents()).toEqual(Array.from(m, (v) => fr(v, 4, { fixed: true })));
    expect(await fig.locator('.widget-poster svg').isVisible()).toBe(true);
    expect(w.errors.filter((e) => !/wasm|Failed to load resource|net::ERR/i.test(e))).toEqual([]);
    await context.close();
  });

  it('without JavaScript: the lesson reads, the figure shows its poster and its values', async () => {
    const { context, page } = await newPage(site, { javaScriptEnabled: false });
    await page.goto(`${site.url}/chapitre-2/slerp/`, { waitUntil: 'networkidle' });
    expect(await page.locator('h1').textContent()).toContain('Slerp');
    const fig = page.locator('figure[data-instance="slerp"]');
    expect(await fig.locator('.widget-poster svg').isVisible()).toBe(true);
    expect(await fig.locator('[data-key="q"]').textContent()).toMatch(/^\[0,\d+ \(/);
    expect(await page.locator('.katex').count()).toBeGreaterThan(5);
    await context.close();
  });

  it('a corrupt saved theme is ignored; the toggle still works and is remembered', async () => {
    const { context, page, w } = await newPage(site);
    await context.addInitScript(() => {
      if (!sessionStorage.getItem('seeded')) {
        localStorage.setItem('maths3d:theme', '{"corrompu');
        sessionStorage.setItem('seeded', '1');
      }
    });
    await page.goto(`${site.url}/`, { waitUntil: 'networkidle' });
    expect(await page.evaluate(() => document.documentElement.dataset.theme ?? null)).toBe(null);
    await page.getByRole('button', { name: 'Thème sombre' }).click();
    expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe('sombre');
    await page.reload({ waitUntil: 'networkidle' });
    expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe('sombre');
    expect(await page.getByRole('button', { name: 'Thème sombre' }).getAttribute('aria-pressed')).toBe('true');
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('with reduced motion, the three rotations still play, as still steps', async () => {
    const { context, page } = await newPage(site, { reducedMotion: 'reduce' });
    await page.goto(`${site.url}/chapitre-2/angles-euler/`, { waitUntil: 'networkidle' });
    await waitLive(page, 'euler-conventions');
    await page.getByRole('button', { name: 'Jouer les trois rotations' }).click();
    const status = page.locator('figure[data-instance="euler-conventions"] .widget-status');
    await expect.poll(() => status.textContent()).toContain('Étape 1 sur 3');
    await expect.poll(() => status.textContent(), { timeout: 15_000 }).toContain('Les trois rotations sont faites');
    await context.close();
  });

  it('printed: the controls go, the figure keeps an image and its values', async () => {
    const { context, page } = await newPage(site);
    await page.goto(`${site.url}/chapitre-2/angles-euler/`, { waitUntil: 'networkidle' });
    await waitLive(page, 'euler-conventions');
    await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
    await page.emulateMedia({ media: 'print' });
    const fig = page.locator('figure[data-instance="euler-conventions"]');
    expect(await fig.locator('.widget-controls').isVisible()).toBe(false);
    expect(await fig.locator('.widget-snapshot img').isVisible()).toBe(true);
    expect(await fig.locator('table[data-key="M"]').isVisible()).toBe(true);
    const pdf = await page.pdf({ format: 'A4' });
    expect(pdf.length).toBeGreaterThan(20_000);
    await context.close();
  });
});
