// After one visit, the site works offline: the service worker has precached every page and
// asset, the wasm core and three.js included. Offline it answers as the server would (a 404 is
// a 404, a lesson without its final slash is the lesson), it never grows per query string, and a
// new build replaces every file, un-hashed ones included, without breaking a tab already open.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import type { Server } from 'node:http';
import type { BrowserContext, Page, Worker } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PDF_NAME } from '../../scripts/course-pdf.mjs';
import { serve } from '../../scripts/serve.mjs';
import { buildEnv, dist, root } from '../helpers/lessons';
import { newPage, openSite, stagePixels, waitLive, watch, type Site } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

/** Opens `url` online and waits until the precache is complete and the worker controls the page. */
async function visitOnce(page: Page, url: string): Promise<void> {
  await page.goto(url, { waitUntil: 'networkidle' });
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    if (!navigator.serviceWorker.controller) await new Promise((r) => navigator.serviceWorker.addEventListener('controllerchange', r));
  });
}

/** Every cache of the origin, with the URLs it holds. */
function cacheContents(page: Page): Promise<Record<string, string[]>> {
  return page.evaluate(async () => {
    const out: Record<string, string[]> = {};
    for (const name of await caches.keys()) out[name] = (await (await caches.open(name)).keys()).map((r) => r.url);
    return out;
  });
}

/** Console messages of the pages and of the service worker, warnings and errors only. */
function consoleProblems(context: BrowserContext): string[] {
  const seen: string[] = [];
  context.on('console', (m) => {
    if (!m.worker() && (m.type() === 'error' || m.type() === 'warning')) seen.push(`page ${m.type()}: ${m.text()}`);
  });
  context.on('weberror', (e) => seen.push(`weberror: ${e.error().message}`));
  const inWorker = (w: Worker) =>
    w.on('console', (m) => ['error', 'warning'].includes(m.type()) && seen.push(`worker ${m.type()}: ${m.text()}`));
  context.serviceWorkers().forEach(inWorker);
  context.on('serviceworker', inWorker);
  return seen;
}

/** Counts the server's requests that `test` accepts, from now until `stop()`. */
function countRequests(
  server: Server,
  test: (pathname: string, headers: Record<string, unknown>) => boolean,
): { count: number; stop(): void } {
  const counter = {
    count: 0,
    stop: () => server.off('request', listener),
  };
  const listener = (req: { url?: string; headers: Record<string, unknown> }) => {
    if (test(new URL(req.url ?? '/', 'http://x').pathname, req.headers)) counter.count++;
  };
  server.on('request', listener);
  return counter;
}

/**
 * A copy of dist/ on its own server, that a test can "rebuild": change files, then write the
 * service worker again with the project's own build step, as `npm run build` does.
 */
async function copiedSite() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'maths3d-hors-ligne-'));
  fs.cpSync(dist, dir, { recursive: true });
  const { server, url } = (await serve({ dir, port: 0 })) as { server: Server; url: string };
  return {
    dir,
    url,
    server,
    /** Applies `change` to the files, writes sw.js again, returns the new version. */
    rebuild(change: (dir: string) => void): string {
      change(dir);
      const r = spawnSync(
        'node',
        ['-e', "import('./scripts/build.mjs').then((m) => console.log(JSON.stringify(m.writeServiceWorker('/'))))"],
        { cwd: root, encoding: 'utf8', env: buildEnv({ MATHS3D_OUT: dir }) },
      );
      expect(r.status, r.stderr).toBe(0);
      return JSON.parse(r.stdout.trim().split('\n').at(-1) ?? '{}').version;
    },
    async close() {
      server.closeAllConnections();
      await new Promise((r) => server.close(r));
      fs.rmSync(dir, { recursive: true, force: true });
    },
  };
}

/**
 * Asks for an update and waits until the worker of `version` has settled: still waiting after a
 * second (for the old worker's tabs to close), or active with the older caches gone. (A worker
 * that calls skipWaiting is "waiting" for a few milliseconds only.)
 */
async function waitInstalled(page: Page, version: string): Promise<void> {
  await page.evaluate(async (v) => {
    const reg = await navigator.serviceWorker.ready;
    await reg.update();
    let waitingSince = 0;
    for (;;) {
      const names = await caches.keys();
      if (reg.active?.state === 'activated' && reg.active.scriptURL && names.length > 0 && names.every((n) => n.includes(v))) return;
      if (reg.waiting && !reg.installing) {
        waitingSince ||= Date.now();
        if (Date.now() - waitingSince > 1000) return;
      } else waitingSince = 0;
      await new Promise((r) => setTimeout(r, 100));
    }
  }, version);
}

describe('offline', () => {
  it('a page never visited opens offline, and its widget draws', async () => {
    const { context, page, w } = await newPage(site);
    await visitOnce(page, `${site.url}/`);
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

  it('offline, an unknown address gets the 404 page with the status 404, as online', async () => {
    const { context, page } = await newPage(site);
    await visitOnce(page, `${site.url}/`);
    const online = await page.goto(`${site.url}/pas-une-page/`);
    await context.setOffline(true);
    const offline = await page.goto(`${site.url}/pas-une-page/`);
    expect({ online: online?.status(), offline: offline?.status() }, 'statuts en ligne / hors ligne').toEqual({
      online: 404,
      offline: 404,
    });
    expect(await page.locator('h1').textContent()).toBe('Page introuvable');
    await context.close();
  });

  it('offline, a lesson address without its final slash opens the lesson, as online', async () => {
    // online, from outside the browser: the server answers the address without the slash
    const online = await fetch(`${site.url}/chapitre-2/slerp`);
    const onlineTitle = (await online.text()).match(/<h1[^>]*>([^<]*)/)?.[1];
    // offline, in a browser that never asked for that address online
    const { context, page } = await newPage(site);
    await visitOnce(page, `${site.url}/`);
    await context.setOffline(true);
    const offline = await page.goto(`${site.url}/chapitre-2/slerp?t=1`);
    const offlineTitle = await page.locator('h1').textContent();
    expect({ status: online.status, title: onlineTitle }, 'en ligne').toMatchObject({
      status: 200,
      title: expect.stringContaining('Slerp'),
    });
    expect({ status: offline?.status(), title: offlineTitle }, 'hors ligne').toMatchObject({
      status: 200,
      title: expect.stringContaining('Slerp'),
    });
    expect(new URL(page.url()).pathname, 'hors ligne, l’adresse devient celle de la leçon').toBe('/chapitre-2/slerp/');
    await context.close();
  });

  it('query strings never add cache entries, and offline /?utm=… is the home page', async () => {
    const { context, page } = await newPage(site);
    await visitOnce(page, `${site.url}/`);
    const count = (c: Record<string, string[]>) => Object.values(c).reduce((n, urls) => n + urls.length, 0);
    const before = await cacheContents(page);
    for (let i = 0; i < 30; i++) await page.goto(`${site.url}/?utm=${i}`, { waitUntil: 'load' });
    await page.evaluate(() => Promise.all([1, 2, 3].map((i) => fetch(`theme.js?v=${i}`))));
    await page.waitForTimeout(300); // a cache.put after the response would land now
    const after = await cacheContents(page);
    const added = Object.values(after)
      .flat()
      .filter((u) => !Object.values(before).flat().includes(u));
    expect({ before: count(before), after: count(after), added }, 'entrées du cache avant / après 30 visites de /?utm=…').toEqual({
      before: count(before),
      after: count(before),
      added: [],
    });
    await context.setOffline(true);
    const offline = await page.goto(`${site.url}/?utm=hors-ligne`);
    expect(offline?.status()).toBe(200);
    expect(await page.locator('h1').textContent()).toContain('Coordonnées polaires');
    await context.close();
  });

  it('after a new build, the worker precaches the new theme.js, favicon.svg and manifest, and deletes the old cache', async () => {
    const copy = await copiedSite();
    // no request routing here: Playwright's routing turns the HTTP cache off, and the HTTP cache is the point
    const context = await site.browser.newContext();
    const page = await context.newPage();
    try {
      await visitOnce(page, copy.url);
      const [oldCache] = Object.keys(await cacheContents(page));
      expect(
        copy.rebuild(() => {}),
        'sans changement, la version reste la même',
      ).toBe(oldCache);
      const marker = `build-${Date.now()}`;
      const version = copy.rebuild((dir) => {
        fs.appendFileSync(path.join(dir, 'theme.js'), `\n// ${marker}\n`);
        fs.appendFileSync(path.join(dir, 'favicon.svg'), `\n<!-- ${marker} -->\n`);
        const manifest = JSON.parse(fs.readFileSync(path.join(dir, 'manifest.webmanifest'), 'utf8'));
        fs.writeFileSync(path.join(dir, 'manifest.webmanifest'), JSON.stringify({ ...manifest, description: marker }));
      });
      expect(version, 'la version du worker change avec le contenu').not.toBe(oldCache);
      await waitInstalled(page, version);
      // the new worker takes over once no tab uses the old one
      await page.close();
      const next = await context.newPage();
      await next.goto(copy.url, { waitUntil: 'load' });
      await next.waitForFunction(async (v) => {
        const names = await caches.keys();
        return names.length === 1 && names[0].includes(v);
      }, version);
      const bodies = await next.evaluate(async () => {
        const read = async (u: string) => (await caches.match(u))?.text() ?? 'absent';
        return { theme: await read('/theme.js'), favicon: await read('/favicon.svg'), manifest: await read('/manifest.webmanifest') };
      });
      const stale = Object.entries(bodies)
        .filter(([, body]) => !body.includes(marker))
        .map(([name]) => name);
      expect(stale, `fichiers précachés sans la marque de la nouvelle version (${marker})`).toEqual([]);
      expect(Object.keys(await cacheContents(next)), 'caches après activation').toEqual([expect.stringContaining(version)]);
      await context.setOffline(true);
      const offlineTheme = await next.evaluate(() => fetch('/theme.js').then((r) => r.text()));
      expect(offlineTheme.includes(marker), 'theme.js hors ligne est celui de la nouvelle version').toBe(true);
    } finally {
      await context.close();
      await copy.close();
    }
  });

  it('a tab opened before a new build still loads its lazy assets: its worker is not replaced under it', async () => {
    const copy = await copiedSite();
    const context = await site.browser.newContext({ viewport: { width: 1280, height: 500 } });
    const page = await context.newPage();
    // routing turns the HTTP cache off: as in a tab open for more than the max-age of the
    // assets (an hour), or once the browser has evicted them, only the worker's cache counts
    await watch(context, page, new URL(copy.url).origin);
    const failed: string[] = [];
    page.on('response', (r) => r.status() >= 400 && failed.push(`${r.status()} ${new URL(r.url()).pathname}`));
    try {
      // the widget sits below the fold: its module and three.js load only when it is reached
      await visitOnce(page, `${copy.url}chapitre-1/polaires-plan/`);
      const lazy = fs.readdirSync(path.join(copy.dir, 'assets')).filter((f) => /^(polaire-2d|scene)\..*\.js$/.test(f));
      const loaded = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name));
      expect(
        lazy.filter((f) => loaded.some((u) => u.endsWith(f))),
        'précondition : le module du widget n’est pas encore chargé',
      ).toEqual([]);
      // the next build has other hashes: the old lazy chunks are gone from the server
      const version = copy.rebuild((dir) => {
        for (const f of lazy) fs.rmSync(path.join(dir, 'assets', f));
        fs.appendFileSync(path.join(dir, 'theme.js'), '\n// next build\n');
      });
      await waitInstalled(page, version);
      const figure = 'figure[data-instance="polaire-2d"]';
      await page.locator(figure).scrollIntoViewIfNeeded();
      const live = await page
        .waitForFunction((sel) => document.querySelector(sel)?.classList.contains('is-live'), figure, { timeout: 15_000 })
        .then(
          () => true,
          () => false,
        );
      expect({ live, failed }, 'le widget de l’onglet ouvert avant la nouvelle version, et les requêtes en erreur').toEqual({
        live: true,
        failed: [],
      });
    } finally {
      await context.close();
      await copy.close();
    }
  });

  it('a new build downloads only its changed files: the unchanged hashed assets come from the old cache', async () => {
    const copy = await copiedSite();
    const context = await site.browser.newContext();
    const page = await context.newPage();
    // routing turns the HTTP cache off: only the worker's caches can spare a download
    await watch(context, page, new URL(copy.url).origin);
    try {
      await visitOnce(page, copy.url);
      const version = copy.rebuild((dir) => fs.appendFileSync(path.join(dir, 'theme.js'), '\n// next build\n'));
      const assets = countRequests(copy.server, (p) => p.startsWith('/assets/'));
      const others = countRequests(copy.server, (p) => !p.startsWith('/assets/') && p !== '/sw.js');
      await waitInstalled(page, version);
      assets.stop();
      others.stop();
      const named = fs
        .readdirSync(copy.dir, { recursive: true, withFileTypes: true })
        // (the course's PDF is not precached: the home page says it needs the network)
        .filter((e) => e.isFile() && !e.parentPath.includes('assets') && e.name !== 'sw.js' && e.name !== PDF_NAME);
      expect({ assets: assets.count, others: others.count }, 'requêtes au serveur pendant l’installation de la nouvelle version').toEqual({
        assets: 0,
        others: named.length,
      });
    } finally {
      await context.close();
      await copy.close();
    }
  });

  it('offline, an asset that was never precached gives a 503 in French, not a network error', async () => {
    const { context, page } = await newPage(site);
    await visitOnce(page, `${site.url}/`);
    const problems = consoleProblems(context);
    const ttf = fs.readdirSync(path.join(dist, 'assets')).find((f) => f.endsWith('.ttf'));
    expect(ttf, 'une police .ttf, servie mais jamais précachée').toBeDefined();
    await context.setOffline(true);
    const results = await page.evaluate(
      (urls) =>
        Promise.all(
          urls.map((u) =>
            fetch(u).then(
              async (r) => ({ status: r.status, text: await r.text() }),
              (e) => ({ status: 0, text: String(e) }),
            ),
          ),
        ),
      [`/assets/${ttf}`, '/assets/absent.js'],
    );
    for (const r of results) expect(r, 'réponse hors ligne').toEqual({ status: 503, text: expect.stringContaining('Hors ligne') });
    await page.waitForTimeout(300);
    expect(
      problems.filter((p) => /Uncaught|FetchEvent|ERR_FAILED|rejected/.test(p)),
      'erreurs réseau ou rejets non gérés (console de la page ou du worker)',
    ).toEqual([]);
    await context.close();
  });

  it('a hash-only change never reaches the network', async () => {
    const { context, page } = await newPage(site);
    await visitOnce(page, `${site.url}/chapitre-2/slerp/`);
    await waitLive(page, 'slerp');
    await page.waitForLoadState('networkidle');
    const documents = countRequests(site.server, (p) => !path.extname(p));
    const inPage: string[] = [];
    page.on('request', (r) => r.resourceType() === 'document' && inPage.push(r.url()));
    await page.evaluate(() => {
      location.hash = '#slerp?t=0.25';
    });
    await page.goto(`${site.url}/chapitre-2/slerp/#slerp?t=0.75`);
    await page.evaluate(() => history.back());
    await page.waitForTimeout(500);
    documents.stop();
    expect({ server: documents.count, page: inPage }, 'requêtes de document après des changements du seul fragment').toEqual({
      server: 0,
      page: [],
    });
    await context.close();
  });

  it('a navigation online is one request, and navigation preload is off (Firefox fails offline navigations with it)', async () => {
    const { context, page } = await newPage(site);
    await visitOnce(page, `${site.url}/`);
    const all = countRequests(site.server, (p) => p === '/chapitre-2/slerp/');
    const preloaded = countRequests(site.server, (p, h) => p === '/chapitre-2/slerp/' && h['service-worker-navigation-preload'] === 'true');
    await page.goto(`${site.url}/chapitre-2/slerp/`, { waitUntil: 'load' });
    all.stop();
    preloaded.stop();
    expect({ requests: all.count, preloaded: preloaded.count }, 'requêtes au serveur pour une navigation').toEqual({
      requests: 1,
      preloaded: 0,
    });
    expect(
      await page.evaluate(async () => (await navigator.serviceWorker.ready).navigationPreload.getState()),
      'préchargement',
    ).toMatchObject({ enabled: false });
    expect(await page.locator('h1').textContent()).toContain('Slerp');
    await context.close();
  });
});
