// The embeds: every widget of the registry alone at /figure/<id>/, a page made for another
// site's <iframe>. It loads with no error and draws; it asks only for its own widget's 3D code;
// it fills its frame (side by side when wide, stacked when narrow); its state comes from the
// hash; it comes alive inside an <iframe> of a page served on another local port (another
// site: `localhost` framing `127.0.0.1`), and a lesson page may not be framed that way; the
// « Copier le code d’intégration » button of a lesson's widget copies the <iframe> code of its
// current state, and that code, pasted into the other site's page, shows that state.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { BrowserContext, BrowserContextOptions, Frame, Page } from 'playwright-core';
import { core } from '../helpers/core';
import { dist } from '../helpers/lessons';
import { fr } from '../../web/format.mjs';
import { REGISTRY } from '../../web/widgets/registry.mjs';
import { axeViolations, COLOUR_RULES, openSite, stagePixels, type Site } from './browser';
import { visibleTextProblems } from './visible-text';

let site: Site;
/** The other site: a tiny server on another port, serving the host pages the tests write. */
let host: { server: http.Server; url: string };
const hostPages = new Map<string, string>();

beforeAll(async () => {
  site = await openSite();
  const server = http.createServer((req, res) => {
    const body = hostPages.get(new URL(req.url ?? '/', 'http://x').pathname);
    res.writeHead(body ? 200 : 404, { 'Content-Type': 'text/html; charset=utf-8' });
    res.end(body ?? 'introuvable');
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const port = (server.address() as { port: number }).port;
  // `localhost`, not 127.0.0.1: another origin, and another site, as Moodle would be
  host = { server, url: `http://localhost:${port}` };
});
afterAll(async () => {
  await site?.close();
  if (host) await new Promise((r) => host.server.close(r));
});

/** A host page of the other site holding `html` (an <iframe>), with room above and below it. */
function hostPage(name: string, html: string): string {
  hostPages.set(
    `/${name}`,
    `<!doctype html><html lang="fr"><title>Hôte</title><div style="height:300px">Avant</div>${html}<div style="height:3000px">Après</div></html>`,
  );
  return `${host.url}/${name}`;
}

interface Watched {
  context: BrowserContext;
  page: Page;
  errors: string[];
  /** requests to neither the course nor the host site (aborted) */
  external: string[];
  /** every URL the page (not the service worker's precache) asked of the course */
  asked: string[];
}

/** A page whose console errors (every frame's) and requests are recorded; only the course and the host site answer. */
async function open(options: BrowserContextOptions = {}): Promise<Watched> {
  const context = await site.browser.newContext({ viewport: { width: 1280, height: 800 }, ...options });
  const page = await context.newPage();
  const w: Watched = { context, page, errors: [], external: [], asked: [] };
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') w.errors.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => w.errors.push(`pageerror: ${e.message}`));
  const origin = new URL(site.url).origin;
  await context.route('**/*', (route) => {
    const u = route.request().url();
    if (u.startsWith(origin)) {
      if (!route.request().serviceWorker()) w.asked.push(u);
      return route.continue();
    }
    if (u.startsWith(host.url) || u.startsWith('data:') || u.startsWith('blob:')) return route.continue();
    w.external.push(u);
    return route.abort();
  });
  return w;
}

/** Waits until the frame's (or page's) widget draws with WebGL. */
async function waitLive(target: Page | Frame, id: string): Promise<void> {
  await target.waitForFunction((sel) => document.querySelector(sel)?.classList.contains('is-live'), `figure[data-widget="${id}"]`, {
    timeout: 30_000,
  });
}

/** The frame of the host page whose URL is a figure page. */
async function figureFrame(page: Page): Promise<Frame> {
  const handle = await page.waitForSelector('iframe');
  const frame = await handle.contentFrame();
  if (!frame) throw new Error('the <iframe> has no frame');
  await frame.waitForLoadState('load');
  return frame;
}

const readout = (target: Page | Frame, id: string, key: string) => target.locator(`figure[data-widget="${id}"] [data-key="${key}"]`);
const r = (deg: number) => core.radians(deg);
const quat4 = (q: ArrayLike<number>) => {
  const [w, x, y, z] = Array.from(q, (v) => fr(v, 4, { fixed: true }));
  return `[${w} (${x} ${y} ${z})]`;
};

/** The frames a figure page is tried in: side by side when wide, stacked when narrow. */
const SIZES: [number, number, 'side' | 'stacked', boolean][] = [
  [1280, 800, 'side', true],
  [960, 600, 'side', true],
  [800, 500, 'side', true],
  [390, 844, 'stacked', false],
  [320, 400, 'stacked', false],
];

/** The figure page resized through SIZES: where the panel goes, room for the figure, no stray scroll. */
async function frameProblems(page: Page, id: string): Promise<string[]> {
  const out: string[] = [];
  for (const [width, height, layout, noScroll] of SIZES) {
    await page.setViewportSize({ width, height });
    const box = await page.evaluate(async () => {
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      const rect = (s: string) => document.querySelector(s)!.getBoundingClientRect();
      const stage = rect('.widget-stage');
      const panel = rect('.widget-panel');
      return {
        stage: [stage.left, stage.right, stage.top, stage.bottom],
        panel: [panel.left, panel.top],
        scroll: [document.documentElement.scrollWidth, document.documentElement.scrollHeight],
      };
    });
    const where = `${id} at ${width} × ${height}: ${JSON.stringify(box)}`;
    if (layout === 'side' && box.stage[1] > box.panel[0]) out.push(`${where}: the panel is not beside the figure`);
    if (layout === 'stacked' && box.stage[3] > box.panel[1] + 1) out.push(`${where}: the panel is not below the figure`);
    if (box.stage[1] - box.stage[0] <= width * 0.4) out.push(`${where}: the figure has no room`);
    if (box.scroll[0] > width) out.push(`${where}: sideways scroll`);
    if (noScroll && box.scroll[1] > height) out.push(`${where}: page scroll`);
  }
  return out;
}

describe('every widget alone at /figure/<id>/', () => {
  it.each(REGISTRY.map((e) => [e.id]))(
    '%s: French, no error, no other origin, no raw value, draws, links to its lesson section, loads its own view module and no other widget’s, fills its frame at every size; no axe violation',
    async (id) => {
      // without the service worker, whose precache asks for every file of the site
      const w = await open({ serviceWorkers: 'block' });
      const { page } = w;
      await page.goto(`${site.url}/figure/${id}/`, { waitUntil: 'networkidle' });
      expect(await page.getAttribute('html', 'lang')).toBe('fr');
      expect(await page.title(), 'the <title> names the widget, in French').toBe(
        `${REGISTRY.find((e) => e.id === id)!.model.title} · Figure interactive · Maths 3D`,
      );
      expect(await page.locator('.site-header, .toc, .site-footer').count(), 'no header, table of contents or footer').toBe(0);
      await page.mouse.move(10, 10);
      await page.keyboard.press('Shift'); // the reader engages: the 3D view comes
      await waitLive(page, id);
      await page.waitForTimeout(400);
      const { ink, colors } = await stagePixels(page, id);
      expect(ink, `${id}: share of drawn pixels`).toBeGreaterThan(0.01);
      expect(ink, `${id}: share of drawn pixels (a black or uniform canvas fails)`).toBeLessThan(0.9);
      expect(colors, `${id}: distinct colours`).toBeGreaterThan(12);
      // « Ouvrir dans le cours »: the section of the lesson whose topics list this widget
      const href = await page.getByRole('link', { name: /Ouvrir dans le cours/ }).getAttribute('href');
      expect(href, 'the link to the lesson').toMatch(new RegExp(`^/chapitre-\\d/[a-z0-9-]+/#${id}$`));
      const lesson = fs.readFileSync(path.join(dist, href!.replace(/#.*$/, ''), 'index.html'), 'utf8');
      expect(lesson, `${href}: the lesson has the section`).toContain(`id="${id}"`);
      expect(lesson, `${href}: the lesson has the widget`).toContain(`data-widget="${id}"`);
      // (the service worker is blocked here on purpose: Playwright says so)
      const errors = w.errors.filter((e) => !e.includes('Service Worker registration blocked by Playwright'));
      expect(errors, `console errors on /figure/${id}/`).toEqual([]);
      expect(w.external, `requests to other origins on /figure/${id}/`).toEqual([]);
      const chunk = (other: string) => new RegExp(`/assets/${other}\\.[\\w-]{8}\\.js$`);
      expect(
        w.asked.some((u) => chunk(id).test(u)),
        `its view module is asked for; asked: ${w.asked.join(', ')}`,
      ).toBe(true);
      for (const other of REGISTRY.map((e) => e.id).filter((o) => o !== id)) {
        expect(
          w.asked.filter((u) => chunk(other).test(u)),
          `the view module of ${other} on /figure/${id}/`,
        ).toEqual([]);
      }
      expect(await visibleTextProblems(page), `/figure/${id}/ : ce que lit l’étudiant`).toEqual([]);
      expect(await frameProblems(page, id)).toEqual([]);
      await page.setViewportSize({ width: 1280, height: 800 });
      // last: axe is evaluated once the page's CSP refuses its script tag (an error, logged after the checks above)
      for (const scheme of ['light', 'dark'] as const) {
        await page.emulateMedia({ colorScheme: scheme });
        await page.waitForTimeout(150);
        // every rule in the light theme; in the dark one, the rules that read colours
        expect(await axeViolations(page, [], scheme === 'dark' ? COLOUR_RULES : undefined), `axe (${scheme}) sur /figure/${id}/`).toEqual(
          [],
        );
      }
      await w.context.close();
    },
  );

  it('is precached by the service worker, like every page', () => {
    const sw = fs.readFileSync(path.join(dist, 'sw.js'), 'utf8');
    const files: string[] = JSON.parse(sw.match(/^const FILES = (.*);$/m)![1]);
    for (const { id } of REGISTRY) expect(files, `figure/${id}/ in the precache`).toContain(`figure/${id}/`);
  });
});

describe('the state from the hash', () => {
  it('/figure/slerp/#slerp?t=0.25 shows t = 0,25 and the core’s slerp at 0,25; the other keys keep their start', async () => {
    const w = await open();
    await w.page.goto(`${site.url}/figure/slerp/#slerp?t=0.25`, { waitUntil: 'networkidle' });
    const q0 = core.eulerToQuaternion(0, 0, 0);
    const q1 = core.eulerToQuaternion(r(150), r(-30), r(60));
    await expect.poll(() => readout(w.page, 'slerp', 't').textContent()).toBe('0,25');
    expect(await readout(w.page, 'slerp', 'q').textContent()).toBe(quat4(core.slerp(q0, q1, 0.25)));
    expect(await w.page.locator('#slerp-t-range').inputValue()).toBe('0.25');
    expect(w.errors).toEqual([]);
    await w.context.close();
  });
});

describe('inside an <iframe> of another site', () => {
  it('the figure comes alive, its readout follows a key on its slider, and the host page does not scroll to it', async () => {
    const w = await open();
    const url = hostPage(
      'figure.html',
      `<iframe src="${site.url}/figure/polaire-2d/#polaire-2d?r=2&amp;theta=30" title="Figure" width="800" height="500" style="border:0"></iframe>`,
    );
    await w.page.goto(url, { waitUntil: 'networkidle' });
    const frame = await figureFrame(w.page);
    await waitLive(frame, 'polaire-2d');
    await frame.locator('#polaire-2d-r-range').focus();
    expect(await readout(frame, 'polaire-2d', 'r').textContent(), 'the state of the iframe’s hash').toBe('2');
    await w.page.keyboard.press('ArrowRight');
    const [x, y] = core.polarToCartesian(2.1, r(30));
    await expect.poll(() => readout(frame, 'polaire-2d', 'r').textContent()).toBe('2,1');
    expect(await readout(frame, 'polaire-2d', 'x').textContent()).toBe(fr(x, 3, { fixed: true }));
    expect(await readout(frame, 'polaire-2d', 'y').textContent()).toBe(fr(y, 3, { fixed: true }));
    expect(await w.page.evaluate(() => scrollY), 'the host page stays where it was').toBe(0);
    expect(w.errors, 'console errors in the host page or its frame').toEqual([]);
    expect(w.external).toEqual([]);
    await w.context.close();
  });

  it('a lesson page may not be framed by another site (frame-ancestors self)', async () => {
    const w = await open();
    await w.page.goto(
      hostPage('lecon.html', `<iframe src="${site.url}/chapitre-2/slerp/" title="Leçon" width="800" height="500"></iframe>`),
      {
        waitUntil: 'networkidle',
      },
    );
    const frame = await (await w.page.waitForSelector('iframe')).contentFrame();
    const shown = await frame!.evaluate(() => document.querySelectorAll('figure.widget').length).catch(() => 0);
    expect(shown, 'the lesson does not show in the frame').toBe(0);
    await w.context.close();
  });
});

describe('« Copier le code d’intégration »', () => {
  const expected = (t: string) =>
    `<iframe src="${site.url}/figure/slerp/#slerp?h0=0&amp;p0=0&amp;b0=0&amp;h1=150&amp;p1=-30&amp;b1=60&amp;t=${t}&amp;way=court" title="Slerp entre deux orientations" width="960" height="760" loading="lazy" style="border:0;max-width:100%"></iframe>`;

  it('on a lesson page copies the <iframe> of the current state; pasted into another site’s page, it shows that state', async () => {
    const w = await open();
    await w.context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(site.url).origin });
    await w.page.goto(`${site.url}/chapitre-2/slerp/`, { waitUntil: 'networkidle' });
    const slider = w.page.locator('#slerp-t-range');
    await slider.scrollIntoViewIfNeeded();
    await expect.poll(() => slider.isEnabled()).toBe(true);
    await slider.focus();
    for (let i = 0; i < 5; i++) await w.page.keyboard.press('ArrowRight');
    await expect.poll(() => readout(w.page, 'slerp', 't').textContent()).toBe('0,40');
    await w.page.locator('figure[data-widget="slerp"]').getByRole('button', { name: 'Copier le code d’intégration' }).click();
    const status = w.page.locator('figure[data-widget="slerp"] .widget-status');
    await expect.poll(() => status.textContent()).toMatch(/^Code d’intégration copié\u00a0: /);
    const code = await w.page.evaluate(() => navigator.clipboard.readText());
    expect(code).toBe(expected('0.4'));

    await w.page.goto(hostPage('collage.html', code), { waitUntil: 'networkidle' });
    const frame = await figureFrame(w.page);
    const q0 = core.eulerToQuaternion(0, 0, 0);
    const q1 = core.eulerToQuaternion(r(150), r(-30), r(60));
    await expect.poll(() => readout(frame, 'slerp', 't').textContent()).toBe('0,40');
    expect(await readout(frame, 'slerp', 'q').textContent()).toBe(quat4(core.slerp(q0, q1, 0.4)));
    expect(await w.page.locator('iframe').evaluate((f) => [f.getAttribute('width'), f.getAttribute('title')])).toEqual([
      '960',
      'Slerp entre deux orientations',
    ]);
    expect(w.errors).toEqual([]);
    await w.context.close();
  });

  it('without clipboard access, the status line shows the code to copy (inside a frame of another site too)', async () => {
    const w = await open();
    // the embedding site did not delegate clipboard access to the frame: writeText is refused
    await w.page.goto(
      hostPage(
        'refus.html',
        `<iframe src="${site.url}/figure/slerp/#slerp?t=0.8" title="Figure" width="960" height="600" style="border:0"></iframe>`,
      ),
      { waitUntil: 'networkidle' },
    );
    const frame = await figureFrame(w.page);
    await frame.evaluate(() => {
      navigator.clipboard.writeText = () => Promise.reject(new DOMException('refusé', 'NotAllowedError'));
    });
    const button = frame.getByRole('button', { name: 'Copier le code d’intégration' });
    await expect.poll(() => button.isEnabled()).toBe(true);
    await button.click();
    const status = frame.locator('figure[data-widget="slerp"] .widget-status');
    await expect
      .poll(() => status.textContent())
      .toBe(`Copiez ce code pour intégrer la figure dans cet état à une autre page\u00a0: ${expected('0.8')}`);
    expect(w.errors).toEqual([]);
    await w.context.close();
  });
});
