// After one visit, the site works offline: the service worker has precached every page and
// asset, the wasm core and three.js included.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { newPage, openSite, stagePixels, waitLive, type Site } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

describe('offline', () => {
  it('a page never visited opens offline, and its widget draws', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(`${site.url}/`, { waitUntil: 'networkidle' });
    await page.evaluate(async () => {
      const reg = await navigator.serviceWorker.ready;
      // wait until the precache is complete and the worker controls the page
      if (!navigator.serviceWorker.controller) await new Promise((r) => navigator.serviceWorker.addEventListener('controllerchange', r));
      return reg.active?.state;
    });
    await context.setOffline(true);
    await page.goto(`${site.url}/chapitre-2/slerp/`, { waitUntil: 'load' });
    expect(await page.locator('h1').textContent()).toContain('Slerp');
    await waitLive(page, 'slerp');
    const { ink } = await stagePixels(page, 'slerp');
    expect(ink).toBeGreaterThan(0.01);
    await page.goto(`${site.url}/chapitre-1/polaires-plan/`, { waitUntil: 'load' });
    expect(await page.locator('h1').textContent()).toContain('Coordonnées polaires');
    expect(w.external).toEqual([]);
    await context.close();
  });
});
