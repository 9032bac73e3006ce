// The site's search (Pagefind, web/scripts/search.ts): the field in the header, `/` to reach
// it, French queries (accents or not, plurals, the English names of web/search-terms.mjs) that
// open the section that teaches the notion, the keyboard, offline after one visit, no other
// origin, axe in both themes, and the phone's screen. The expected sections were chosen by
// reading the lessons: the section that defines the notion.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { axeViolations, COLOUR_RULES, newPage, openSite, type Site } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

const LESSON = '/chapitre-1/polaires-plan/';

/** query → the section that must come first (path and anchor) */
const EXPECTED: [string, string][] = [
  // « Un axe, un angle, quatre nombres »: where the quaternion is defined
  ['quaternion', '/chapitre-2/quaternions/#quaternion-axe-angle'],
  ['Quaternions', '/chapitre-2/quaternions/#quaternion-axe-angle'],
  // « Trois rotations, dans un ordre »: the Euler angles, h, p, b, and their other names
  ['angle d’euler', '/chapitre-2/angles-euler/#euler-conventions'],
  ['euler', '/chapitre-2/angles-euler/#euler-conventions'],
  ['yaw', '/chapitre-2/angles-euler/#euler-conventions'],
  ['lacet', '/chapitre-2/angles-euler/#euler-conventions'],
  // « Trois anneaux, deux axes confondus »
  ['blocage de cardan', '/chapitre-2/blocage-cardan/#blocage-cardan'],
  ['cardan', '/chapitre-2/blocage-cardan/#blocage-cardan'],
  ['gimbal', '/chapitre-2/blocage-cardan/#blocage-cardan'],
  // « Cap et tangage : les sphériques des jeux »: where pitch is defined, and the course's frame
  // (left-handed, x right, y up, z forward) is stated
  ['tangage', '/chapitre-1/spheriques-jeu/#spheriques-jeu'],
  ['repere', '/chapitre-1/spheriques-jeu/#spheriques-jeu'],
  ['repère', '/chapitre-1/spheriques-jeu/#spheriques-jeu'],
  ['slerp', '/chapitre-2/slerp/#slerp'],
  ['atan2', '/chapitre-1/cartesiennes-atan2/#atan2'],
  ['sphériques', '/chapitre-1/polaires-3d/#spheriques'],
  ['matrice de rotation', '/chapitre-2/matrices/#matrices'],
  // a hyphenated word of the course, split as Pagefind splits the page's words
  ['demi-angle', '/chapitre-2/quaternions/#quaternion-axe-angle'],
];

const field = (page: Page) => page.locator('#recherche');
const results = (page: Page) => page.locator('#recherche-resultats a.search-result');

/** Types a query into the field and waits until the results (and the status line) answer it. */
async function search(page: Page, query: string): Promise<void> {
  await field(page).fill(query);
  await expect
    .poll(() => page.locator('#recherche-resultats').getAttribute('data-query'), { timeout: 15_000, message: `réponse à « ${query} »` })
    .toBe(query);
  await expect.poll(() => page.locator('#recherche-etat').textContent()).toMatch(/trouvées?|les plus proches|Aucun résultat/);
}

/** The results shown: path + anchor (decoded) and the section's title. */
async function shown(page: Page): Promise<{ url: string; title: string }[]> {
  return results(page).evaluateAll((as) =>
    as.map((a) => {
      const u = new URL((a as HTMLAnchorElement).href);
      return { url: decodeURIComponent(u.pathname + u.hash), title: a.querySelector('.search-result-title')?.textContent ?? '' };
    }),
  );
}

/** The path and anchor (decoded) of the focused link. */
function focusedUrl(page: Page): Promise<string> {
  return page.evaluate(() => {
    const u = new URL((document.activeElement as HTMLAnchorElement).href ?? '', location.href);
    return decodeURIComponent(u.pathname + u.hash);
  });
}

describe('search', () => {
  it('`/` focuses the field from the page, not from another field; Escape clears it', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(`${site.url}${LESSON}`);
    await page.keyboard.press('/');
    expect(await page.evaluate(() => document.activeElement?.id), 'focus after `/`').toBe('recherche');
    await search(page, 'atan2');
    await page.keyboard.press('Escape');
    expect(await field(page).inputValue(), 'field after Escape').toBe('');
    expect(await page.locator('#recherche-resultats').isHidden(), 'results after Escape').toBe(true);
    // in a widget's text field, `/` is a character (π/4), not a shortcut
    const text = page.locator('figure.widget input[type="text"]').first();
    await text.scrollIntoViewIfNeeded();
    await expect.poll(() => text.isEnabled(), { timeout: 30_000 }).toBe(true);
    await text.focus();
    await page.keyboard.press('/');
    expect(await page.evaluate(() => document.activeElement?.id), 'focus after `/` in a widget field').not.toBe('recherche');
    expect(w.external, 'requests to other origins').toEqual([]);
    await context.close();
  });

  it('each query gives the section that teaches it first, with its anchor; no other origin', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(`${site.url}${LESSON}`);
    await field(page).focus();
    const wrong: string[] = [];
    for (const [query, expected] of EXPECTED) {
      await search(page, query);
      const got = await shown(page);
      if (got[0]?.url !== expected) wrong.push(`« ${query} » : attendu ${expected}, obtenu ${got.map((r) => r.url).join(', ') || 'rien'}`);
    }
    expect(wrong).toEqual([]);
    // a word the course never uses: Pagefind matches `t`, the list says there is nothing
    await search(page, 'trampoline');
    expect(await page.locator('#recherche-etat').textContent()).toBe('Aucun résultat pour «\u00a0trampoline\u00a0».');
    expect(await shown(page)).toEqual([]);
    // formulas are not indexed: KaTeX's TeX (`\mathbf`, `\theta`) finds nothing
    for (const tex of ['mathbf', 'mathrm']) {
      await search(page, tex);
      expect(await shown(page), `results for the TeX command ${tex}`).toEqual([]);
    }
    expect(w.external, 'requests to other origins').toEqual([]);
    expect(w.errors, 'console errors').toEqual([]);
    await context.close();
  });

  it('two keystrokes after `/` find a notion: `sl`, `nl`, `qu`', async () => {
    const { context, page } = await newPage(site);
    await page.goto(`${site.url}${LESSON}`);
    const wrong: string[] = [];
    for (const [typed, expected] of [
      ['sl', '/chapitre-2/slerp/#slerp'],
      ['nl', '/chapitre-2/nlerp/#nlerp'],
      ['qu', '/chapitre-2/quaternions/#quaternion-axe-angle'],
    ]) {
      await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
      await page.keyboard.press('/');
      await page.keyboard.type(typed);
      await expect.poll(() => page.locator('#recherche-resultats').getAttribute('data-query'), { timeout: 15_000 }).toBe(typed);
      const got = (await shown(page))[0]?.url;
      if (got !== expected) wrong.push(`« ${typed} » : attendu ${expected}, obtenu ${got}`);
    }
    expect(wrong).toEqual([]);
    await context.close();
  });

  it('each result shows its section, its lesson and an excerpt with the match marked', async () => {
    const { context, page } = await newPage(site);
    await page.goto(`${site.url}${LESSON}`);
    await field(page).focus();
    await search(page, 'gimbal');
    const first = results(page).first();
    expect(await first.locator('.search-result-title').textContent()).toBe('Trois anneaux, deux axes confondus');
    expect(await first.locator('.search-result-lesson').textContent()).toBe('Le blocage de cardan');
    expect((await first.locator('.search-result-excerpt mark').allTextContents()).map((t) => t.toLowerCase())).toContain('gimbal');
    await context.close();
  });

  it('Enter opens the first result of what is typed: once it comes when typed fast, never the former query’s', async () => {
    const { context, page } = await newPage(site);
    await page.goto(`${site.url}${LESSON}`);
    await page.keyboard.press('/');
    await page.keyboard.type('gimbal');
    await page.keyboard.press('Enter');
    await page.waitForURL(/\/chapitre-2\/blocage-cardan\//, { timeout: 15_000 });
    await page.keyboard.press('/');
    await search(page, 'slerp');
    await field(page).fill('atan2');
    await page.keyboard.press('Enter');
    await page.waitForURL(/\/chapitre-1\/cartesiennes-atan2\/#atan2$/, { timeout: 15_000 });
    await context.close();
  });

  it('a pasted page of text neither widens a phone’s screen nor fills the status line; without JavaScript there is no field', async () => {
    const { context, page } = await newPage(site, { viewport: { width: 390, height: 844 } });
    await page.goto(`${site.url}${LESSON}`);
    await field(page).focus();
    await field(page).fill('x'.repeat(10_000));
    await expect.poll(() => page.locator('#recherche-etat').textContent(), { timeout: 15_000 }).toMatch(/Aucun résultat|trouvée|proches/);
    const status = (await page.locator('#recherche-etat').textContent()) ?? '';
    expect(status.length, `the status line: ${status.slice(0, 80)}`).toBeLessThan(80);
    const wide = await page.evaluate(() => ({ page: document.documentElement.scrollWidth, screen: innerWidth }));
    expect(wide.page, 'the page scrolls sideways').toBeLessThanOrEqual(wide.screen);
    await context.close();
    const off = await site.browser.newContext({ javaScriptEnabled: false });
    const plain = await off.newPage();
    await plain.goto(`${site.url}${LESSON}`);
    expect(await plain.locator('.site-search').isVisible(), 'the search field without JavaScript').toBe(false);
    await off.close();
  });

  it('Enter opens the first result at its section; arrows walk the results', async () => {
    const { context, page } = await newPage(site);
    await page.goto(`${site.url}${LESSON}`);
    await page.keyboard.press('/');
    await page.keyboard.type('slerp');
    await expect.poll(() => results(page).count(), { timeout: 15_000 }).toBeGreaterThan(1);
    const [, second] = await shown(page);
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press('ArrowDown');
    expect(await focusedUrl(page), 'focus after two ArrowDown').toBe(second.url);
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowUp');
    expect(await page.evaluate(() => document.activeElement?.id), 'ArrowUp from the first result').toBe('recherche');
    await Promise.all([page.waitForURL(/\/chapitre-2\/slerp\/#slerp$/), page.keyboard.press('Enter')]);
    // a result on the page itself (another section of this lesson): the list folds away
    await page.keyboard.press('/');
    await search(page, 'petits angles');
    const all = await shown(page);
    const i = all.findIndex((r) => r.url.startsWith('/chapitre-2/slerp/#') && r.url !== '/chapitre-2/slerp/#slerp');
    expect(i, `another section of this lesson among ${all.map((r) => r.url).join(', ')}`).toBeGreaterThanOrEqual(0);
    const onPage = results(page).nth(i);
    const here = all[i].url.slice('/chapitre-2/slerp/'.length);
    await onPage.click();
    await expect.poll(() => page.locator('#recherche-resultats').isHidden()).toBe(true);
    expect(decodeURIComponent(new URL(page.url()).hash)).toBe(here);
    // the section's heading is on the screen, at its top
    await expect
      .poll(() => page.locator('h2#slerp').evaluate((h) => Math.round(h.getBoundingClientRect().top)), { timeout: 5_000 })
      .toBeLessThan(200);
    await context.close();
  });

  it('offline after one visit, a query still answers (the index is precached)', async () => {
    const { context, page, w } = await newPage(site);
    await page.goto(`${site.url}${LESSON}`, { waitUntil: 'networkidle' });
    await page.evaluate(async () => {
      await navigator.serviceWorker.ready;
      if (!navigator.serviceWorker.controller) await new Promise((r) => navigator.serviceWorker.addEventListener('controllerchange', r));
    });
    await context.setOffline(true);
    await page.reload({ waitUntil: 'load' });
    await field(page).focus();
    await search(page, 'gimbal');
    expect((await shown(page))[0]?.url).toBe('/chapitre-2/blocage-cardan/#blocage-cardan');
    expect(w.external).toEqual([]);
    await context.close();
  });

  it('an index that does not load gives a French message in the status line, and the page goes on', async () => {
    const { context, page } = await newPage(site, { serviceWorkers: 'block' });
    await context.route('**/pagefind/**', (route) => route.abort());
    await page.goto(`${site.url}${LESSON}`);
    await page.keyboard.press('/');
    await page.keyboard.type('slerp');
    await expect
      .poll(() => page.locator('#recherche-etat').textContent(), { timeout: 15_000 })
      .toBe('La recherche n’a pas pu se charger (hors ligne avant une première visite\u00a0?)\u00a0: réessayez une fois connecté.');
    expect(await results(page).count()).toBe(0);
    expect(await page.locator('h1').textContent()).toContain('Coordonnées polaires');
    await context.close();
  });

  it('axe finds nothing with the results open, in both themes', async () => {
    const { context, page } = await newPage(site);
    await page.goto(`${site.url}${LESSON}`);
    await field(page).focus();
    await search(page, 'quaternion');
    for (const scheme of ['light', 'dark'] as const) {
      await page.emulateMedia({ colorScheme: scheme });
      await page.waitForTimeout(150);
      expect(await axeViolations(page, [], scheme === 'dark' ? COLOUR_RULES : undefined), `axe (${scheme})`).toEqual([]);
    }
    await context.close();
  });

  it('at 390 px the field and the results fit the screen', async () => {
    const { context, page } = await newPage(site, { viewport: { width: 390, height: 844 } });
    await page.goto(`${site.url}${LESSON}`);
    await field(page).focus();
    await search(page, 'quaternion');
    const boxes = await page.evaluate(() =>
      ['#recherche', '#recherche-resultats'].map((s) => {
        const r = document.querySelector(s)!.getBoundingClientRect();
        return { s, left: Math.round(r.left), right: Math.round(r.right), height: Math.round(r.height) };
      }),
    );
    for (const b of boxes) {
      expect(b.left, `${b.s} left`).toBeGreaterThanOrEqual(0);
      expect(b.right, `${b.s} right`).toBeLessThanOrEqual(390);
      expect(b.height, `${b.s} height`).toBeGreaterThan(0);
    }
    expect(await page.evaluate(() => document.documentElement.scrollWidth), 'page width').toBeLessThanOrEqual(390);
    await page.screenshot({ path: 'tests/.artifacts/search-390.png' });
    await context.close();
  });

  it('first query on a phone (CPU ×4): from the first keystroke to the first result', async () => {
    const { context, page } = await newPage(site, { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true });
    await page.goto(`${site.url}${LESSON}`, { waitUntil: 'networkidle' });
    const cdp = await context.newCDPSession(page);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: 4 });
    await page.evaluate(() => {
      const w = window as unknown as { __first?: number };
      new MutationObserver((_, o) => {
        if (document.querySelector('#recherche-resultats a')) {
          w.__first = performance.now();
          o.disconnect();
        }
      }).observe(document.querySelector('#recherche-resultats')!, { childList: true });
    });
    // the field is reached without focus first: the keystroke starts Pagefind's loading
    const start = await page.evaluate(() => performance.now());
    await field(page).pressSequentially('cardan');
    await expect.poll(() => page.evaluate(() => (window as unknown as { __first?: number }).__first), { timeout: 20_000 }).toBeTruthy();
    const ms = (await page.evaluate(() => (window as unknown as { __first: number }).__first)) - start;
    console.log(`première recherche, profil téléphone (CPU ×4) : ${Math.round(ms)} ms`);
    expect(ms, 'first query time (ms)').toBeLessThan(5000);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
    await context.close();
  });
});
