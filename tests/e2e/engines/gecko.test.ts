// The pages and the widgets in Gecko: Debian's firefox-esr, driven by puppeteer-core over
// WebDriver BiDi, headful on the run's Xvfb (headless, without a display, it has no WebGL
// here), with Mesa's software rasterizer. Page errors and console messages come from BiDi;
// requests to other origins from request interception (aborted) and from probe.js.
import puppeteer, { type Page } from 'puppeteer-core';
import { engineSuite, readProbe, type Engine, type EnginePage } from './suite';

/** MathML elements with a fixed number of children, and that number. */
const ARITY: Record<string, number> = { msub: 2, msup: 2, msubsup: 3, mfrac: 2, mroot: 2, munder: 2, mover: 2, munderover: 3 };

/**
 * The page's errors, less Gecko's « Invalid markup » MathML reports when the document's MathML
 * is valid once loaded: Gecko lays out a large page while it is still parsing it, and reports an
 * <msub> whose second child has not arrived yet (seen once in CI on the chapter-2 self-test,
 * never reproduced here; the 34 000 formulas of the bank, rendered alone, raise none). If an
 * element of the final DOM has the wrong number of children, the reports stay, with that element.
 */
async function withoutTransientMathml(page: Page, errors: string[]): Promise<string[]> {
  if (!errors.some((e) => e.includes('Invalid markup'))) return [...errors];
  const invalid = await page.evaluate((arity: Record<string, number>) => {
    const bad: string[] = [];
    for (const [tag, n] of Object.entries(arity))
      for (const el of document.getElementsByTagName(tag))
        if (el.children.length !== n) bad.push(`<${tag}> à ${el.children.length} enfants : ${el.outerHTML.slice(0, 200)}`);
    return bad;
  }, ARITY);
  return invalid.length ? [...errors, ...invalid] : errors.filter((e) => !e.includes('Invalid markup'));
}

async function geckoPage(page: Page, origin: string): Promise<EnginePage> {
  const errors: string[] = [];
  const intercepted: string[] = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${(e as Error).message ?? e}`));
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warn') errors.push(`${m.type()}: ${m.text()}`);
  });
  await page.setRequestInterception(true);
  page.on('request', (r) => {
    const u = r.url();
    if (u.startsWith(`${origin}/`) || u.startsWith('data:') || u.startsWith('blob:')) return void r.continue();
    intercepted.push(u);
    void r.abort();
  });
  await page.setViewport({ width: 1280, height: 900 });
  const self: EnginePage = {
    async goto(url) {
      await page.goto(url, { waitUntil: 'load' });
    },
    evaluate: (fn, ...args) => page.evaluate(fn as never, ...args) as never,
    async screenshot(selector) {
      const el = await page.waitForSelector(selector);
      await el!.evaluate((e) => e.scrollIntoView({ block: 'center' }));
      return Buffer.from(await el!.screenshot());
    },
    async press(selector, key) {
      await page.focus(selector);
      await page.keyboard.press(key);
    },
    async problems() {
      const probe = await readProbe(self);
      return { errors: await withoutTransientMathml(page, errors), external: [...new Set([...intercepted, ...probe.external])] };
    },
    moveMouse: (to) => page.mouse.move(...to),
    async drag(from, to) {
      await page.mouse.move(...from);
      await page.mouse.down();
      await page.mouse.move(...to, { steps: 4 });
      await page.mouse.up();
    },
    close: () => page.close(),
  };
  return self;
}

engineSuite({
  name: 'Gecko',
  async launch(display): Promise<Engine> {
    const browser = await puppeteer.launch({
      browser: 'firefox',
      executablePath: '/usr/bin/firefox-esr',
      protocol: 'webDriverBiDi',
      headless: false,
      env: { ...process.env, DISPLAY: display, LIBGL_ALWAYS_SOFTWARE: '1', MOZ_CRASHREPORTER_DISABLE: '1' },
    });
    const version = await browser.version();
    return {
      version,
      newPage: async (origin) => geckoPage(await browser.newPage(), origin),
      close: () => browser.close(),
    };
  },
});
