// The pages and the widgets in WebKit: WebKitGTK's MiniBrowser (what Safari is built on),
// driven by selenium-webdriver through Debian's WebKitWebDriver, headful on the run's Xvfb
// with Mesa's software rasterizer. WebKitWebDriver speaks classic WebDriver only (no BiDi, no
// log endpoint): page errors and the requests to other origins come from probe.js.
import { Builder, By, Capabilities, Key, Origin, type WebDriver } from 'selenium-webdriver';
import remote from 'selenium-webdriver/remote/index.js';
import { MINIBROWSER } from '../../../scripts/setup.mjs';
import { engineSuite, readProbe, type Engine, type EnginePage } from './suite';

const KEYS = { ArrowRight: Key.ARROW_RIGHT, End: Key.END, Enter: Key.ENTER };

/** A viewport point for WebDriver classic actions, which move the pointer to whole pixels. */
const at = ([x, y]: [number, number]) => ({ origin: Origin.VIEWPORT, x: Math.round(x), y: Math.round(y) });

/** The one window of the session, as a page (WebDriver classic drives one tab at a time). */
function webkitPage(driver: WebDriver): EnginePage {
  const self: EnginePage = {
    async goto(url) {
      await driver.get(url);
    },
    evaluate: (fn, ...args) => driver.executeScript(fn as never, ...args),
    async screenshot(selector) {
      const el = await driver.findElement(By.css(selector));
      await driver.executeScript('arguments[0].scrollIntoView({ block: "center" })', el);
      await driver.executeScript('return new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))');
      return Buffer.from(await el.takeScreenshot(), 'base64');
    },
    async press(selector, key) {
      const el = await driver.findElement(By.css(selector));
      await driver.executeScript('arguments[0].focus()', el);
      await driver.actions().sendKeys(KEYS[key]).perform();
    },
    async moveMouse(to) {
      await driver.actions().move(at(to)).perform();
    },
    async drag(from, to) {
      await driver
        .actions()
        .move(at(from))
        .press()
        .move({ ...at(to), duration: 100 })
        .release()
        .perform();
    },
    problems: () => readProbe(self),
    async close() {
      await driver.get('about:blank');
    },
  };
  return self;
}

engineSuite({
  name: 'WebKit',
  async launch(display): Promise<Engine> {
    const service = new remote.DriverService.Builder('/usr/bin/WebKitWebDriver')
      .setLoopback(true)
      .setEnvironment({ ...process.env, DISPLAY: display, LIBGL_ALWAYS_SOFTWARE: '1' } as Record<string, string>)
      .build();
    const url = await service.start();
    const caps = new Capabilities()
      .set('browserName', 'MiniBrowser')
      .set('webkitgtk:browserOptions', { binary: MINIBROWSER, args: ['--automation'] });
    const driver = await new Builder().usingServer(url).withCapabilities(caps).build();
    await driver.manage().window().setRect({ width: 1280, height: 900 });
    const version = String((await driver.getCapabilities()).get('browserVersion'));
    return {
      version: `WebKitGTK ${version}`,
      newPage: async () => webkitPage(driver),
      async close() {
        await driver.quit();
        await service.kill();
      },
    };
  },
});
