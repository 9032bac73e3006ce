// The browser side of the e2e tests: the built site served on localhost by the test itself,
// Debian's Chromium driven by playwright-core, and a few probes (console errors, requests to
// other origins, pixels of a widget).
import { chromium, type Browser, type BrowserContext, type BrowserContextOptions, type Page } from 'playwright-core';
import fs from 'node:fs';
import type { Server } from 'node:http';
import { createRequire } from 'node:module';
import { CHROMIUM_FLAGS } from '../../scripts/chromium.mjs';
import { serve } from '../../scripts/serve.mjs';

export { CHROMIUM_FLAGS } from '../../scripts/chromium.mjs';

export interface Site {
  server: Server;
  url: string;
  browser: Browser;
  close(): Promise<void>;
}

export async function openSite(): Promise<Site> {
  const { server, url } = (await serve({ port: 0 })) as { server: Server; url: string };
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_FLAGS });
  return {
    server,
    url: url.replace(/\/$/, ''),
    browser,
    async close() {
      await browser.close();
      await new Promise((r) => server.close(r));
    },
  };
}

export interface Watch {
  errors: string[];
  external: string[];
}

/** Records console errors, page errors and every request to another origin (aborted). */
export async function watch(context: BrowserContext, page: Page, origin: string): Promise<Watch> {
  const w: Watch = { errors: [], external: [] };
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') w.errors.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => w.errors.push(`pageerror: ${e.message}`));
  await context.route('**/*', (route) => {
    const u = route.request().url();
    if (u.startsWith(origin) || u.startsWith('data:') || u.startsWith('blob:')) return route.continue();
    w.external.push(u);
    return route.abort();
  });
  return w;
}

export async function newPage(site: Site, options: BrowserContextOptions = {}): Promise<{ context: BrowserContext; page: Page; w: Watch }> {
  const context = await site.browser.newContext({ viewport: { width: 1280, height: 900 }, ...options });
  const page = await context.newPage();
  const w = await watch(context, page, new URL(site.url).origin);
  return { context, page, w };
}

/**
 * Scrolls to the bottom most of a screen at a time, 100 ms at each stop (the intersection
 * observers run, each widget nears the viewport once), to the page's height as it grows (a
 * section laid out as it comes near changes it). A timer, not animation frames: a frame of a
 * page with live 3D figures takes long in a software renderer.
 */
export async function scrollThrough(page: Page): Promise<void> {
  await page.evaluate(async () => {
    for (let y = 0; y <= document.body.scrollHeight; y += Math.max(300, innerHeight - 100)) {
      window.scrollTo(0, y);
      await new Promise((r) => setTimeout(r, 100));
    }
  });
}

/** Waits until the widget draws with WebGL. */
export async function waitLive(page: Page, id: string): Promise<void> {
  const fig = page.locator(`figure[data-instance="${id}"]`);
  await fig.scrollIntoViewIfNeeded();
  await fig.locator('canvas').waitFor({ state: 'attached', timeout: 30_000 });
  await page.waitForFunction((sel) => document.querySelector(sel)?.classList.contains('is-live'), `figure[data-instance="${id}"]`, {
    timeout: 30_000,
  });
  await page.waitForTimeout(400);
}

/** Statistics of a screenshot of the widget's stage: share of pixels unlike the background, colours. */
export async function stagePixels(page: Page, id: string): Promise<{ ink: number; colors: number }> {
  const png = await page.locator(`figure[data-instance="${id}"] .widget-stage`).screenshot();
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d')!;
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    const bg = [d[4 * (c.width * 5 + 5)], d[4 * (c.width * 5 + 5) + 1], d[4 * (c.width * 5 + 5) + 2]];
    let ink = 0;
    const colors = new Set<number>();
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 30) ink++;
      colors.add((d[i] >> 3) * 1024 + (d[i + 1] >> 3) * 32 + (d[i + 2] >> 3));
    }
    return { ink: ink / (d.length / 4), colors: colors.size };
  }, png.toString('base64'));
}

export const PAGES = [
  '/',
  '/chapitre-1/polaires-plan/',
  '/chapitre-1/alias-polaires/',
  '/chapitre-1/cartesiennes-atan2/',
  '/chapitre-1/polaires-3d/',
  '/chapitre-1/spheriques-jeu/',
  '/chapitre-2/orientation/',
  '/chapitre-2/angles-euler/',
  '/chapitre-2/limites-euler/',
  '/chapitre-2/slerp/',
  '/chapitre-2/matrices/',
  '/chapitre-2/blocage-cardan/',
  '/chapitre-2/interpolation-euler/',
  '/chapitre-2/quaternions/',
  '/chapitre-2/produit-quaternions/',
  '/chapitre-2/log-exp-puissance/',
  '/chapitre-2/nlerp/',
  '/chapitre-2/avantages-comparaison/',
  '/chapitre-2/euler-matrice/',
  '/chapitre-2/difference-produit-scalaire/',
  '/chapitre-2/quaternion-matrice/',
  '/chapitre-2/euler-quaternion/',
  '/chapitre-2/convertisseur/',
];

const axeSource = fs.readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

/** Pages of a PDF, counted from its bytes: its `/Type /Page` objects (not `/Pages`). */
export const pdfPages = (pdf: Buffer): number => (pdf.toString('latin1').match(/\/Type\s*\/Page(?![A-Za-z])/g) ?? []).length;

/** The axe rules (of the default set) whose result depends on the colours: all a second theme needs checked again. */
export const COLOUR_RULES = ['color-contrast', 'link-in-text-block'];

/**
 * axe-core's violations on the page, one line each (`rule: help → up to 3 targets`); `exclude`
 * lists selectors left out (hidden slides), `rules` the only rules to run; `include` limits the
 * run to some elements, `off` lists rules of the default set not to run. The page is left with
 * axe injected.
 */
export async function axeViolations(
  page: Page,
  exclude: string[] = [],
  rules?: string[],
  { include, off = [] }: { include?: string[]; off?: string[] } = {},
): Promise<string[]> {
  const injected = await page.evaluate(() => 'axe' in window);
  if (!injected) await page.addScriptTag({ content: axeSource }).catch(() => page.evaluate(axeSource));
  return page.evaluate(
    async ({ ex, rules, inc, off }) => {
      const context = inc
        ? { include: inc.map((s) => [s]), exclude: ex.map((s) => [s]) }
        : ex.length
          ? { exclude: ex.map((s) => [s]) }
          : document;
      // @ts-expect-error axe is global once injected
      const r = await axe.run(context, {
        resultTypes: ['violations'],
        ...(rules ? { runOnly: { type: 'rule', values: rules } } : {}),
        ...(off.length ? { rules: Object.fromEntries(off.map((id) => [id, { enabled: false }])) } : {}),
      });
      return r.violations.map(
        (v: { id: string; help: string; nodes: { target: string[] }[] }) =>
          `${v.id}: ${v.help} → ${v.nodes
            .map((n) => n.target.join(' '))
            .slice(0, 3)
            .join(' | ')}`,
      );
    },
    { ex: exclude, rules, inc: include, off },
  );
}

/**
 * Records every text the figure's status line shows from now on (a timeline's stages can pass
 * faster than a poll on a loaded machine); `read()` gives them in order, repeats merged.
 */
export async function recordStatus(page: Page, id: string): Promise<{ read(): Promise<string[]> }> {
  const key = `__status_${id.replace(/\W/g, '_')}`;
  await page.evaluate(
    ({ sel, key }) => {
      const el = document.querySelector(sel)!;
      const log: string[] = [];
      (window as unknown as Record<string, string[]>)[key] = log;
      new MutationObserver(() => {
        const t = el.textContent ?? '';
        if (log.at(-1) !== t) log.push(t);
      }).observe(el, { childList: true, characterData: true, subtree: true });
    },
    { sel: `figure[data-instance="${id}"] .widget-status`, key },
  );
  return { read: () => page.evaluate((k) => [...(window as unknown as Record<string, string[]>)[k]], key) };
}
