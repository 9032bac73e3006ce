// The slide view and the presenter window, against the built site: the keyboard moves through
// the slides and the URL follows (`#n`, `#n?state`); two windows of one browser stay in step
// (a slider both ways, a slide change, an animation, a window opened late) within 500 ms; a
// slide link reopens the same slide and state, a bad one gets a French notice; the overview
// lists every slide, blackout hides everything, a focused slider keeps its arrows, the
// single-key switch works and is remembered; axe-core finds nothing in either window; every
// slide of every lesson fits its stage at 1024×768 and 1920×1080.
import fs from 'node:fs';
import path from 'node:path';
import type { BrowserContext, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { builtPages, dist, pageUrl } from '../helpers/lessons';
import { newPage, openSite, type Site, type Watch, axeViolations } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

const DECK = '/chapitre-2/slerp/diapos/';
const PRESENTER = `${DECK}presentateur/`;
/** The slerp widget's slide in its lesson's deck (read from the built page). */
const slerpSlide = Number(
  fs
    .readFileSync(path.join(dist, 'chapitre-2/slerp/diapos/index.html'), 'utf8')
    .match(/<section[^>]*data-n="(\d+)"[^>]*data-instance="slerp"/)?.[1],
);

const shown = (page: Page) =>
  page.evaluate(() => Number(document.querySelector<HTMLElement>('.deck-viewport > .deck-stage > .slide:not([hidden])')?.dataset.n));
const hashOf = (page: Page) => page.evaluate(() => location.hash);
const readT = (page: Page) =>
  page.locator('.deck-viewport > .deck-stage > .slide:not([hidden]) figure.widget [data-key="t"]').textContent();

/** Waits until the page's widgets run and the slerp slide's controls are enabled. */
async function widgetsReady(page: Page): Promise<void> {
  await page.waitForFunction(() => !!(window as { maths3dWidgets?: Map<string, unknown> }).maths3dWidgets?.get('slerp'));
  await page.locator('#slerp-t-range:not([disabled])').waitFor({ state: 'attached', timeout: 20_000 });
}

/** Listens to a second page of the same context (console errors, page errors). */
function listen(page: Page, w: Watch): void {
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') w.errors.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => w.errors.push(`pageerror: ${e.message}`));
}

/**
 * Records in a page every change of slide and of widget state, with its origin and the time
 * (one clock for every page of the browser), so that the sync's own delay is measured, not the
 * test's round trips.
 */
async function record(page: Page): Promise<void> {
  await page.evaluate(() => {
    const w = window as unknown as {
      __log: { kind: string; origin: string; t: number }[];
      maths3dDeck: { onChange(fn: (n: number, origin: string) => void): void };
      maths3dWidgets: Map<string, { subscribe(fn: (c: { origin: string }) => void): void }>;
    };
    w.__log = [];
    const now = () => performance.timeOrigin + performance.now();
    w.maths3dDeck.onChange((_n, origin) => w.__log.push({ kind: 'slide', origin, t: now() }));
    for (const h of w.maths3dWidgets.values()) h.subscribe((c) => w.__log.push({ kind: 'widget', origin: c.origin, t: now() }));
  });
}

const clearLog = (...pages: Page[]) =>
  Promise.all(pages.map((p) => p.evaluate(() => ((window as unknown as { __log: unknown[] }).__log.length = 0))));

/** Milliseconds between the first change by the reader in `from` and the first one applied in `to`. */
async function lag(from: Page, to: Page, kind: 'slide' | 'widget'): Promise<number> {
  type Log = { kind: string; origin: string; t: number }[];
  const first = (page: Page, origins: string[]) =>
    page.evaluate(
      ([k, o]) =>
        (window as unknown as { __log: Log }).__log.find((e) => e.kind === k && (o as string[]).includes(e.origin))?.t ?? Number.NaN,
      [kind, origins] as const,
    );
  return (await first(to, ['remote'])) - (await first(from, ['user', 'reset']));
}

/** Pixels of the shown widget's stage, to tell that its drawing changed. */
const stageShot = (page: Page) => page.locator('.deck-viewport > .deck-stage > .slide:not([hidden]) .widget-stage').screenshot();

describe('slide view', () => {
  it('the keyboard moves through the slides (arrows, Space, PageDown, Home/End, number + Enter) and the URL says #n', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(site.url + DECK, { waitUntil: 'load' });
    const total = await page.evaluate(() => Number(document.querySelector<HTMLElement>('.deck-stage')!.dataset.total));
    expect(await page.evaluate(() => document.querySelector<HTMLElement>('.slide[data-instance="slerp"]')?.dataset.n)).toBe(
      String(slerpSlide),
    );
    expect(total).toBeGreaterThan(5);
    const steps: [string, number][] = [
      ['ArrowRight', 2],
      ['Space', 3],
      ['PageDown', 4],
      ['ArrowDown', 5],
      ['Shift+Space', 4],
      ['ArrowLeft', 3],
      ['PageUp', 2],
      ['ArrowUp', 1],
      ['End', total],
      ['Home', 1],
      ['n', 2],
      ['p', 1],
    ];
    for (const [key, n] of steps) {
      await page.keyboard.press(key);
      await expect
        .poll(async () => ({ key, shown: await shown(page), hash: await hashOf(page) }))
        .toEqual({ key, shown: n, hash: `#${n}` });
    }
    await page.keyboard.type('12');
    await page.keyboard.press('Enter');
    expect(await hashOf(page)).toBe('#12');
    expect(await page.locator('.deck-announce').textContent()).toMatch(/^Diapositive 12 sur \d+\u00a0: /);
    // the toolbar's buttons, by keyboard too
    await page.locator('[data-deck="next"]').focus();
    await page.keyboard.press('Enter');
    expect(await shown(page)).toBe(13);
    expect(w.errors).toEqual([]);
    expect(w.external).toEqual([]);
    await context.close();
  });

  it('a horizontal swipe with a finger moves to the next and previous slides; a swipe on the widget moves the widget, not the slide', async () => {
    const { context, page, w } = await newPage(site, { hasTouch: true, isMobile: true, viewport: { width: 844, height: 390 } });
    await page.goto(`${site.url + DECK}#${slerpSlide - 1}`, { waitUntil: 'load' });
    const cdp = await context.newCDPSession(page);
    const swipe = async (from: [number, number], to: [number, number]) => {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from[0], y: from[1] }] });
      for (let i = 1; i <= 5; i++) {
        const x = from[0] + ((to[0] - from[0]) * i) / 5;
        const y = from[1] + ((to[1] - from[1]) * i) / 5;
        await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y }] });
      }
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    };
    await expect.poll(() => shown(page)).toBe(slerpSlide - 1);
    await swipe([600, 30], [250, 36]);
    await expect.poll(() => shown(page), 'a swipe to the left: the next slide').toBe(slerpSlide);
    await swipe([250, 30], [600, 34]);
    await expect.poll(() => shown(page), 'a swipe to the right: the previous slide').toBe(slerpSlide - 1);
    await swipe([600, 30], [250, 36]);
    await expect.poll(() => shown(page)).toBe(slerpSlide);
    // hidden, the toolbar lets a finger through; a tap on the slide brings it
    const toolbarShown = () => page.evaluate(() => getComputedStyle(document.querySelector('.deck-toolbar')!).pointerEvents !== 'none');
    expect(await toolbarShown(), 'the toolbar starts hidden and lets touches through').toBe(false);
    await page.touchscreen.tap(420, 30);
    await expect.poll(toolbarShown, 'a tap shows the toolbar').toBe(true);
    await page.touchscreen.tap(420, 30);
    await expect.poll(toolbarShown, 'a second tap hides it').toBe(false);
    // a swipe that starts on the widget's view is the widget's gesture
    const box = (await page.locator('.slide:not([hidden]) .widget-stage').boundingBox())!;
    await swipe([box.x + box.width * 0.7, box.y + box.height / 2], [box.x + box.width * 0.2, box.y + box.height / 2]);
    await page.waitForTimeout(300);
    expect(await shown(page), 'a swipe on the widget leaves the slide').toBe(slerpSlide);
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('a remote’s PageDown moves the slides after a figure’s button or slider was used; the slider keeps its arrows, and no letter fires from it', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(`${site.url + DECK}#${slerpSlide}`, { waitUntil: 'load' });
    await widgetsReady(page);
    await page.locator('.slide:not([hidden]) figure.widget button[data-action]').first().focus();
    await page.keyboard.press('PageDown');
    await expect.poll(() => shown(page), 'PageDown with a figure’s button focused: the next slide').toBe(slerpSlide + 1);
    await page.keyboard.press('PageUp');
    await expect.poll(() => shown(page)).toBe(slerpSlide);
    await page.locator('#slerp-t-range').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => readT(page), 'the slider keeps its arrows').toBe('0,36');
    expect(await shown(page)).toBe(slerpSlide);
    await page.keyboard.press('b');
    await page.waitForTimeout(200);
    expect(await page.locator('.deck-blackout').isVisible(), 'no letter shortcut while a widget control has focus').toBe(false);
    await page.keyboard.press('PageDown');
    await expect.poll(() => shown(page), 'PageDown with the slider focused: the next slide').toBe(slerpSlide + 1);
    await page.keyboard.press('PageUp');
    await expect.poll(() => readT(page), 'the slider did not take PageDown').toBe('0,36');
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('the overview moves by arrows between thumbnails; a link to a figure not in the lesson opens slide 1', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(`${site.url + DECK}#3`, { waitUntil: 'load' });
    await page.keyboard.press('o');
    const focused = () =>
      page.evaluate(() => document.activeElement?.querySelector('.deck-thumb-label')?.textContent?.match(/^(\d+)\./)?.[1]);
    await expect.poll(focused).toBe('3');
    await page.keyboard.press('ArrowRight');
    await expect.poll(focused, 'ArrowRight: the next thumbnail').toBe('4');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    await expect.poll(focused).toBe('2');
    await page.keyboard.press('End');
    await page.keyboard.press('Enter');
    const total = await page.evaluate(() => Number(document.querySelector<HTMLElement>('.deck-stage')!.dataset.total));
    await expect.poll(() => shown(page), 'Enter on the last thumbnail').toBe(total);
    // a link opened afresh (not a change of hash in the open deck)
    await page.goto('about:blank');
    await page.goto(`${site.url + DECK}#absente?t=0.5`, { waitUntil: 'load' });
    await expect.poll(() => shown(page)).toBe(1);
    expect(await page.locator('[data-deck="previous"]').first().isDisabled(), 'on slide 1, « Précédente » is off').toBe(true);
    await expect.poll(() => page.locator('.deck-notice').textContent()).toContain('absente');
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => shown(page), 'the first ArrowRight goes to slide 2').toBe(2);
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('a slide link #n?… reopens that slide in that state; a bad state or slide number gets a French notice', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(`${site.url}${DECK}#${slerpSlide}?t=0.5`, { waitUntil: 'load' });
    await widgetsReady(page);
    expect(await shown(page)).toBe(slerpSlide);
    await expect.poll(() => readT(page)).toBe('0,50');
    // the reader's change goes to the URL; a reload gives the same slide and state
    await page.locator('#slerp-t-range').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => hashOf(page)).toMatch(new RegExp(`^#${slerpSlide}\\?.*t=0\\.51`));
    await page.reload({ waitUntil: 'load' });
    await widgetsReady(page);
    expect(await shown(page)).toBe(slerpSlide);
    await expect.poll(() => readT(page)).toBe('0,51');
    // a bad state: the notice, and the lesson's state
    await page.evaluate((h) => (location.hash = h), `#${slerpSlide}?t=abc`);
    await expect.poll(() => hashOf(page)).toBe(`#${slerpSlide}`);
    expect(await shown(page)).toBe(slerpSlide);
    await expect.poll(() => readT(page)).toBe('0,35');
    expect(await page.locator('.slide:not([hidden]) .widget-status').textContent()).toMatch(/^Le lien ne décrit pas un état valide/);
    // bad slide numbers: slide 1 and a notice
    for (const bad of ['0', '99', 'texte']) {
      await page.evaluate((h) => (location.hash = h), `#${bad}`);
      await expect.poll(() => shown(page)).toBe(1);
      expect(await page.locator('.deck-notice').textContent(), bad).toBe(
        `Il n’y a pas de diapositive «\u00a0${bad}\u00a0» dans cette leçon (diapositives 1 à ${await page.locator('.deck-stage').getAttribute('data-total')})\u00a0: voici la première.`,
      );
    }
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('the overview lists every slide and opens one; blackout hides everything; a focused slider keeps its arrows; a slide left gives its WebGL context back', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(`${site.url}${DECK}#${slerpSlide}`, { waitUntil: 'load' });
    await widgetsReady(page);
    const total = Number(await page.locator('.deck-stage').getAttribute('data-total'));
    await page.keyboard.press('o');
    const items = page.locator('.deck-overview[open] .deck-thumb');
    expect(await items.count()).toBe(total);
    expect(await items.nth(slerpSlide - 1).getAttribute('aria-current')).toBe('true');
    const labels = await page.locator('.deck-thumb-label').allTextContents();
    expect(labels[0]).toMatch(/^1\. /);
    await page.keyboard.press('Escape');
    expect(await page.locator('.deck-overview[open]').count()).toBe(0);
    await page.keyboard.press('o');
    await items.nth(2).focus();
    await page.keyboard.press('Enter');
    expect({ shown: await shown(page), open: await page.locator('dialog[open]').count() }).toEqual({ shown: 3, open: 0 });

    // blackout: every point of the window is the black veil; a key brings the slide back
    await page.keyboard.press('b');
    const vp = page.viewportSize()!;
    const covered = await page.evaluate(
      ([wd, ht]) =>
        [
          [1, 1],
          [wd / 2, ht / 2],
          [wd - 2, ht - 2],
          [wd / 2, ht - 20],
        ].map(([x, y]) => document.elementFromPoint(x, y)?.className),
      [vp.width, vp.height],
    );
    expect(covered).toEqual(['deck-blackout', 'deck-blackout', 'deck-blackout', 'deck-blackout']);
    await page.keyboard.press('ArrowRight');
    expect({ veil: await page.locator('.deck-blackout').isHidden(), shown: await shown(page) }).toEqual({ veil: true, shown: 3 });
    await page.keyboard.press('.');
    await page.mouse.click(vp.width / 2, vp.height / 2);
    expect(await page.locator('.deck-blackout').isHidden()).toBe(true);

    // a focused slider keeps its arrows: the value moves, the slide does not
    await page.keyboard.press('Home');
    await page.evaluate((n) => (location.hash = `#${n}`), slerpSlide);
    await expect.poll(() => shown(page)).toBe(slerpSlide);
    await page.locator('#slerp-t-range').focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('n');
    await expect.poll(() => readT(page)).toBe('0,37');
    expect(await shown(page)).toBe(slerpSlide);

    // leaving the slide gives its WebGL context back (a still image stays); coming back brings
    // the view back live, in the state it had
    const live = page.locator('.deck-viewport > .deck-stage > .slide:not([hidden]) figure.widget.is-live canvas');
    await live.waitFor({ timeout: 30_000 });
    await page.locator('main').focus();
    await page.keyboard.press('ArrowRight');
    const canvases = () => page.evaluate(() => document.querySelectorAll('figure[data-widget="slerp"] canvas').length);
    await expect.poll(canvases, { timeout: 5000 }).toBe(0);
    expect(await page.locator('figure[data-widget="slerp"]').getAttribute('class')).toContain('has-snapshot');
    await page.keyboard.press('ArrowLeft');
    await live.waitFor({ timeout: 30_000 });
    expect(await readT(page)).toBe('0,37');
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('the switch turns single-key shortcuts off, remembered; corrupt storage is ignored', async () => {
    const { context, page } = await newPage(site);
    await page.goto(`${site.url}${DECK}#2`, { waitUntil: 'load' });
    await page.keyboard.press('?');
    const toggle = page.locator('.deck-help[open] #deck-letters');
    expect(await toggle.isChecked()).toBe(true);
    await toggle.uncheck();
    await page.keyboard.press('Escape');
    for (const key of ['n', 'o', 'b', '?', '5']) await page.keyboard.press(key);
    await page.keyboard.press('Enter');
    expect({
      shown: await shown(page),
      dialogs: await page.locator('dialog[open]').count(),
      veil: await page.locator('.deck-blackout').isHidden(),
    }).toEqual({
      shown: 2,
      dialogs: 0,
      veil: true,
    });
    // the arrows still work, and the choice survives a reload
    await page.keyboard.press('ArrowRight');
    expect(await shown(page)).toBe(3);
    await page.reload({ waitUntil: 'load' });
    await page.keyboard.press('n');
    expect(await shown(page)).toBe(3);
    await page.evaluate(() => localStorage.setItem('maths3d:diapos-raccourcis', '{corrompu'));
    await page.reload({ waitUntil: 'load' });
    await page.keyboard.press('n');
    expect(await shown(page)).toBe(4);
    await context.close();
  });
});

describe('presenter and audience windows', () => {
  let context: BrowserContext;
  let audience: Page;
  let presenter: Page;
  let w: Watch;

  beforeAll(async () => {
    ({ context, page: audience, w } = await newPage(site));
    await audience.goto(`${site.url}${DECK}#${slerpSlide}`, { waitUntil: 'load' });
    await widgetsReady(audience);
    // opened late, on slide 1: it takes the audience's slide and widget states
    presenter = await context.newPage();
    listen(presenter, w);
    await presenter.goto(`${site.url}${PRESENTER}#1`, { waitUntil: 'load' });
    await widgetsReady(presenter);
  });
  afterAll(async () => context?.close());

  it('a window opened late gets the current slide; the next slide is a still, id-free preview; the notes follow', async () => {
    await expect.poll(() => shown(presenter)).toBe(slerpSlide);
    expect(await hashOf(presenter)).toBe(`#${slerpSlide}`);
    const preview = await presenter.evaluate(() => {
      const p = document.querySelector('.presenter-preview')!;
      return {
        ids: p.querySelectorAll('[id]').length,
        canvases: p.querySelectorAll('canvas').length,
        hidden: p.querySelector('.deck-still')?.getAttribute('aria-hidden'),
        inert: (p.querySelector('.deck-still') as HTMLElement | null)?.inert,
        n: (p.querySelector('.slide') as HTMLElement | null)?.dataset.n,
      };
    });
    expect(preview).toEqual({ ids: 0, canvases: 0, hidden: 'true', inert: true, n: String(slerpSlide + 1) });
    expect(await presenter.locator(`.presenter-note[data-n="${slerpSlide}"]`).isVisible()).toBe(true);
    expect(await presenter.locator('.presenter-note:visible').count()).toBe(1);
    expect(await presenter.locator('.presenter-clock').textContent()).toMatch(/^\d{1,2}\u00a0h\u00a0\d{2}$/);
  });

  it('a slider moved by keyboard in either window moves the other’s readout and drawing within 500 ms', async () => {
    await audience.locator('.slide:not([hidden]) figure.widget.is-live canvas').waitFor({ timeout: 30_000 });
    await presenter.locator('.slide:not([hidden]) figure.widget.is-live canvas').waitFor({ timeout: 30_000 });
    await audience.waitForTimeout(300);
    const before = await stageShot(audience);
    await record(audience);
    await record(presenter);
    await presenter.locator('#slerp-t-range').focus();
    for (let i = 0; i < 10; i++) await presenter.keyboard.press('ArrowRight');
    await expect.poll(() => readT(audience)).toBe('0,45');
    const t1 = await lag(presenter, audience, 'widget');
    await audience.waitForTimeout(100);
    expect(Buffer.compare(before, await stageShot(audience)), 'the audience’s drawing changed').not.toBe(0);
    const beforeP = await stageShot(presenter);
    await clearLog(audience, presenter);
    await audience.locator('#slerp-t-range').focus();
    await audience.keyboard.press('End');
    await expect.poll(() => readT(presenter)).toBe('1,00');
    const t2 = await lag(audience, presenter, 'widget');
    await presenter.waitForTimeout(100);
    expect(Buffer.compare(beforeP, await stageShot(presenter)), 'the presenter’s drawing changed').not.toBe(0);
    console.log(`sync d’un curseur : ${t1.toFixed(1)} ms puis ${t2.toFixed(1)} ms`);
    expect(t1, 'délai audience ← présentateur (ms)').toBeLessThan(500);
    expect(t2, 'délai présentateur ← audience (ms)').toBeLessThan(500);
    // the state is the same on both sides, and neither echoed the other
    const stateOf = (p: Page) =>
      p.evaluate(() =>
        JSON.stringify((window as { maths3dWidgets?: Map<string, { state: unknown }> }).maths3dWidgets!.get('slerp')!.state),
      );
    expect(await stateOf(presenter)).toBe(await stateOf(audience));
  });

  it('a change of slide in either window follows in the other within 500 ms', async () => {
    await clearLog(audience, presenter);
    await presenter.locator('main').focus();
    await presenter.keyboard.press('ArrowRight');
    await expect.poll(() => shown(audience)).toBe(slerpSlide + 1);
    expect(await hashOf(audience)).toBe(`#${slerpSlide + 1}`);
    const t1 = await lag(presenter, audience, 'slide');
    await clearLog(audience, presenter);
    await audience.locator('main').focus();
    await audience.keyboard.press('ArrowLeft');
    await expect.poll(() => shown(presenter)).toBe(slerpSlide);
    const t2 = await lag(audience, presenter, 'slide');
    console.log(`sync d’un changement de diapositive : ${t1.toFixed(1)} ms puis ${t2.toFixed(1)} ms`);
    expect(t1, 'délai audience ← présentateur (ms)').toBeLessThan(500);
    expect(t2, 'délai présentateur ← audience (ms)').toBeLessThan(500);
    // the widget kept its state while its slide was away
    expect(await readT(presenter)).toBe('1,00');
  });

  it('an animation started in one window plays in the other', async () => {
    // every t the audience's widget takes, as it takes it (a poll can miss a short animation on a
    // loaded machine)
    await audience.evaluate(() => {
      const w = window as unknown as {
        maths3dWidgets: Map<string, { subscribe(fn: (c: { patch: { t?: number } }) => void): void }>;
        __t: number[];
      };
      w.__t = [];
      w.maths3dWidgets.get('slerp')!.subscribe((c) => {
        if (typeof c.patch.t === 'number') w.__t.push(c.patch.t);
      });
    });
    await presenter.locator('.deck-viewport .slide:not([hidden]) button[data-action="animer"]').click();
    const seen = () => audience.evaluate(() => (window as unknown as { __t: number[] }).__t);
    // the animation runs t from 0 to 1: the audience's t ends at 1 after values in between, growing
    // (a frame advances it by 100 ms at most, so that a stalled page does not jump: on a loaded
    // machine, frames a second apart make the animation last tens of seconds)
    await expect.poll(async () => (await seen()).at(-1), { timeout: 60_000 }).toBe(1);
    const ts = await seen();
    const inside = ts.filter((t) => t > 0 && t < 1);
    expect(inside.length, `values of t strictly between 0 and 1 in ${JSON.stringify(ts)}`).toBeGreaterThan(1);
    const drops = ts.slice(1).filter((t, i) => t < ts[i] && ts[i] !== 1);
    expect(drops, `t only grows after its start, in ${JSON.stringify(ts)}`).toEqual([]);
    expect(w.errors).toEqual([]);
    expect(w.external).toEqual([]);
  });

  it('a window opened on a link with a state (#n?t=…) keeps that state, and the other window follows it', async () => {
    await audience.evaluate(() => (window as unknown as { maths3dDeck: { go(n: number): void } }).maths3dDeck.go(1));
    // the presenter's window closed, then opened again on a link that gives a state
    await presenter.close();
    presenter = await context.newPage();
    listen(presenter, w);
    await presenter.goto(`${site.url}${PRESENTER}#${slerpSlide}?t=0.8`, { waitUntil: 'load' });
    await widgetsReady(presenter);
    await expect.poll(() => readT(presenter), 'the link’s state in the window opened on it').toBe('0,80');
    await expect.poll(() => shown(audience), 'the other window goes to the link’s slide').toBe(slerpSlide);
    await expect.poll(() => readT(audience), 'and takes its state').toBe('0,80');
  });

  it('a flood of 20,000 messages on the channel costs a handful of updates, not one each: the windows answer at once and end in the last state', async () => {
    const third = await context.newPage();
    listen(third, w);
    await third.goto(`${site.url}/`, { waitUntil: 'load' });
    // what the audience applies: each slide change and each change of its widget from the channel
    await audience.evaluate(() => {
      const w = window as unknown as {
        maths3dDeck: { onChange(fn: (n: number, origin: string) => void): void };
        maths3dWidgets: Map<string, { subscribe(fn: (c: { origin: string }) => void): void }>;
        __applied: { slides: number; widget: number };
      };
      w.__applied = { slides: 0, widget: 0 };
      w.maths3dDeck.onChange((_n, origin) => {
        if (origin === 'remote') w.__applied.slides++;
      });
      w.maths3dWidgets.get('slerp')!.subscribe((c) => {
        if (c.origin === 'remote') w.__applied.widget++;
      });
    });
    const started = Date.now();
    await third.evaluate((slide) => {
      const c = new BroadcastChannel('maths3d-diapos:chapitre-2/slerp');
      for (let i = 0; i < 10_000; i++) c.postMessage({ type: 'slide', n: 1 + (i % 20) });
      for (let i = 0; i < 10_000; i++) c.postMessage({ type: 'widget', id: 'slerp', patch: { t: (i % 100) / 100, way: ['long'] } });
      c.postMessage({ type: 'slide', n: slide });
    }, slerpSlide);
    await expect.poll(() => shown(audience), 'the last slide of the flood').toBe(slerpSlide);
    await expect.poll(() => readT(audience), 'the last state of the flood').toBe('0,99');
    const took = Date.now() - started;
    // 20,001 messages, a handful of updates: one a burst the channel delivers between two tasks
    // (1 on an idle machine, 6 on a loaded one), never one a message;
    // the time is only a bound against a hang: it depends on the machine's load
    const applied = await audience.evaluate(() => (window as unknown as { __applied: { slides: number; widget: number } }).__applied);
    expect(applied.slides + applied.widget, `updates applied for 20,001 messages: ${JSON.stringify(applied)}`).toBeLessThan(100);
    expect(took, `the flood was applied in ${took} ms`).toBeLessThan(15_000);
    expect(await audience.locator('.slide:not([hidden]) input[value="long"]').isChecked(), 'a list is not a choice: way stays').toBe(false);
    await third.close();
  });

  it('axe-core finds no violation in either window', async () => {
    for (const [name, page] of [
      ['audience', audience],
      ['présentateur', presenter],
    ] as const) {
      // a slide's entrance (a fade) finished: axe measures the colours at rest
      await page.waitForFunction(() => document.getAnimations().every((a) => a.playState !== 'running'));
      // hidden slides and notes are out of every reader's way (display: none): axe skips them
      const violations = await axeViolations(page, ['.slide[hidden]', '.presenter-note[hidden]']);
      expect(violations, `axe sur la fenêtre ${name}`).toEqual([]);
    }
  });
});

describe('every slide fits its stage', () => {
  const decks = builtPages()
    .filter((p) => p.endsWith('/diapos/index.html'))
    .map(pageUrl);

  it.each(decks)('%s: at 1024×768 and 1920×1080, nothing of any slide lies outside the stage, nothing scrolls', async (url) => {
    const { context, page, w } = await newPage(site, { viewport: { width: 1024, height: 768 } });
    await page.goto(site.url + url, { waitUntil: 'load' });
    // every slide shown once, so that every font it uses has arrived before measuring
    await page.evaluate(async () => {
      const deck = (window as { maths3dDeck?: { go(n: number): void; total: number } }).maths3dDeck!;
      for (let n = 1; n <= deck.total; n++) deck.go(n);
      await document.fonts.ready;
    });
    for (const viewport of [
      { width: 1024, height: 768 },
      { width: 1920, height: 1080 },
    ]) {
      await page.setViewportSize(viewport);
      const problems = await page.evaluate(async () => {
        // the stage is scaled on the next frame after a resize
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        const deck = (window as { maths3dDeck?: { go(n: number): void; total: number } }).maths3dDeck!;
        const stage = document.querySelector<HTMLElement>('.deck-viewport > .deck-stage')!;
        const out: string[] = [];
        const box = stage.getBoundingClientRect();
        if (box.left < -0.5 || box.top < -0.5 || box.right > innerWidth + 0.5 || box.bottom > innerHeight + 0.5)
          out.push(`la scène (${box.width}×${box.height}) dépasse la fenêtre`);
        for (let n = 1; n <= deck.total; n++) {
          deck.go(n);
          const slide = stage.querySelector<HTMLElement>(`:scope > .slide[data-n="${n}"]`)!;
          const body = slide.querySelector<HTMLElement>('.slide-body')!;
          const b = body.getBoundingClientRect();
          if (body.scrollHeight > body.clientHeight + 1 || body.scrollWidth > body.clientWidth + 1)
            out.push(`${n}: le corps défile (${body.scrollWidth}×${body.scrollHeight} pour ${body.clientWidth}×${body.clientHeight})`);
          for (const el of slide.querySelectorAll<HTMLElement>('*')) {
            // a formula and a drawing are measured whole (KaTeX's struts and an SVG's shapes go beyond on purpose)
            if (el.parentElement?.closest('.katex, svg')) continue;
            const r = el.getBoundingClientRect();
            if (!r.width && !r.height) continue;
            const inBody = body.contains(el);
            const frame = inBody ? b : box;
            if (r.left < frame.left - 1 || r.top < frame.top - 1 || r.right > frame.right + 1 || r.bottom > frame.bottom + 1)
              out.push(
                `${n}: <${el.tagName.toLowerCase()} class="${el.getAttribute('class')}"> hors ${inBody ? 'du corps' : 'de la scène'}`,
              );
          }
          for (const el of body.querySelectorAll<HTMLElement>('.katex-display, table, pre')) {
            if (el.scrollWidth > el.clientWidth + 1)
              out.push(`${n}: <${el.tagName.toLowerCase()} class="${el.getAttribute('class')}"> défile`);
          }
        }
        return out.slice(0, 12);
      });
      expect(problems, `${url} à ${viewport.width}×${viewport.height}`).toEqual([]);
    }
    expect(w.errors).toEqual([]);
    await context.close();
  });
});
