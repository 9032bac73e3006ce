// The pages and the widgets in Gecko: Debian's firefox-esr, driven by puppeteer-core over
// WebDriver BiDi, headful on the run's Xvfb (headless, without a display, it has no WebGL
// here), with Mesa's software rasterizer. Page errors and console messages come from BiDi;
// requests to other origins from request interception (aborted) and from probe.js.
import puppeteer, { type Page } from 'puppeteer-core';
import { engineSuite, readProbe, type Engine, type EnginePage } from './suite';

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
      return { errors: [...errors], external: [...new Set([...intercepted, ...probe.external])] };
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
