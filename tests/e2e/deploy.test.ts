// Deployable anywhere: the site built for a sub-path works under it, and the zip for a
// lecture-hall machine unpacks and serves with one command.
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { chromium, type Browser } from 'playwright-core';
import { unzipSync } from 'fflate';
import type { Server } from 'node:http';
import { serve } from '../../scripts/serve.mjs';
import { buildEnv, root, testOutDir } from '../helpers/lessons';
import { CHROMIUM_FLAGS, scrollThrough, watch } from './browser';

let browser: Browser;
beforeAll(async () => {
  browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_FLAGS });
});
afterAll(async () => browser?.close());

describe('deployment', () => {
  it('built for /sous/chemin/, every page, link, asset and widget works there', async () => {
    const out = testOutDir('sous-chemin-');
    const r = spawnSync('node', ['-e', "import('./scripts/build.mjs').then((m) => m.buildSite())"], {
      cwd: root,
      encoding: 'utf8',
      env: buildEnv({ BASE_PATH: '/sous/chemin/', MATHS3D_OUT: out }),
      timeout: 180_000,
    });
    expect(r.status, r.stderr.slice(-2000)).toBe(0);
    const { server, url } = (await serve({ dir: out, port: 0, base: '/sous/chemin/' })) as { server: Server; url: string };
    const context = await browser.newContext();
    const page = await context.newPage();
    const w = await watch(context, page, new URL(url).origin);
    const failed: string[] = [];
    page.on('response', (res) => res.status() >= 400 && failed.push(`${res.status()} ${res.url()}`));
    await page.goto(url, { waitUntil: 'networkidle' });
    const lesson = page.locator('.lesson-list a').first();
    await Promise.all([page.waitForURL(/\/chapitre-/), lesson.click()]);
    await page.waitForLoadState('networkidle');
    expect(new URL(page.url()).pathname, 'the lesson link keeps the sub-path').toMatch(/^\/sous\/chemin\/chapitre-/);
    await scrollThrough(page);
    await page.locator('figure.widget').first().scrollIntoViewIfNeeded();
    await page.waitForFunction(() => document.querySelector('figure.widget')?.classList.contains('is-live'), null, { timeout: 30_000 });
    await Promise.all([page.waitForURL(/\/sous\/chemin\/$/), page.locator('.breadcrumbs a').first().click()]);
    await page.waitForLoadState('networkidle');
    expect(new URL(page.url()).pathname).toBe('/sous/chemin/');
    // the search loads its index from the sub-path and opens its results there
    await page.keyboard.press('/');
    await page.keyboard.type('gimbal');
    await page.locator('#recherche-resultats[data-query="gimbal"] a').first().waitFor({ timeout: 15_000 });
    await Promise.all([page.waitForURL(/#blocage-cardan$/), page.keyboard.press('Enter')]);
    expect(new URL(page.url()).pathname, 'a search result keeps the sub-path').toBe('/sous/chemin/chapitre-2/blocage-cardan/');
    expect(failed, 'requêtes en erreur sous le sous-chemin').toEqual([]);
    expect(w.errors).toEqual([]);
    await context.close();
    server.close();
    fs.rmSync(out, { recursive: true, force: true });
    // a whole second build (up to 180 s on a loaded machine, the spawn's own limit), then the pages
  }, 300_000);

  it('the zip unpacks, and « node serveur.mjs » serves the course', async () => {
    const zip = path.join(root, 'dist-zip/maths3d-cours.zip');
    expect(fs.existsSync(zip), 'npm run build writes the zip').toBe(true);
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'maths3d-zip-'));
    for (const [name, bytes] of Object.entries(unzipSync(fs.readFileSync(zip)))) {
      const f = path.join(dir, name);
      fs.mkdirSync(path.dirname(f), { recursive: true });
      if (!name.endsWith('/')) fs.writeFileSync(f, bytes);
    }
    expect(fs.readFileSync(path.join(dir, 'maths3d-cours/LISEZMOI.txt'), 'utf8')).toContain('node serveur.mjs');
    const child = spawn('node', ['serveur.mjs', '--port', '0'], { cwd: path.join(dir, 'maths3d-cours') });
    const address = await new Promise<string>((resolve, reject) => {
      let out = '';
      child.stdout.on('data', (d) => {
        out += d;
        const m = out.match(/http:\/\/[^\s]+/);
        if (m) resolve(m[0]);
      });
      child.on('exit', (code) => reject(new Error(`serveur.mjs a quitté (${code}) : ${out}`)));
    });
    try {
      const home = await fetch(address);
      expect(home.status).toBe(200);
      expect(await home.text()).toContain('Coordonnées polaires, rotations et orientation en 3D');
      const wasmName = fs.readdirSync(path.join(dir, 'maths3d-cours/site/assets')).find((f) => f.endsWith('.wasm'))!;
      const wasm = await fetch(`${address}assets/${wasmName}`);
      expect(wasm.headers.get('content-type')).toBe('application/wasm');
    } finally {
      child.kill();
      fs.rmSync(dir, { recursive: true, force: true });
    }
  });
});
