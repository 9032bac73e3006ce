// The whole course on one page (/cours-complet/), on screen: what pages.test.ts checks of every
// page, for a page of 240 000 px that holds every lesson again. Its figures are posters (no
// widget code, no WebGL, no core); every lesson is there in order under its title, after a table
// of contents whose links lead to them; axe finds nothing, every rule on the whole page, and the
// colour rules of both themes on the page's own parts (its head, its table, the first lesson of
// each chapter: the lessons' content has the colours of their own pages, axed there).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { lessonsInOrder } from '../helpers/lessons';
import { axeViolations, COLOUR_RULES, newPage, openSite, type Site } from './browser';
import { visibleTextProblems } from './visible-text';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

const titles = lessonsInOrder().map((l) => l.title);
/** What the colour rules read: the page's head, its table, and the first lesson of each chapter. */
const OWN_PARTS = ['.course-head', '.course-toc', '.course-chapter-title', '.course-chapter > .course-lesson:first-of-type'];

describe('the whole course on one page', () => {
  it('holds every lesson in order after its table, figures as posters (no widget code, no WebGL), no error, no axe violation in either theme', async () => {
    const { context, page, w } = await newPage(site);
    const response = await page.goto(`${site.url}/cours-complet/`, { waitUntil: 'networkidle' });
    expect(response?.status(), 'HTTP status of /cours-complet/').toBe(200);
    const shown = await page.$$eval('.course-lesson-title', (hs) => hs.map((h) => h.textContent?.trim()));
    expect(shown, 'the lessons, in reading order').toEqual(titles);
    // every link of the table leads to an element of the page
    const broken = await page.$$eval('.course-toc a', (as) =>
      as.map((a) => a.getAttribute('href') ?? '').filter((h) => !document.getElementById(decodeURIComponent(h.slice(1)))),
    );
    expect(broken, 'links of the table that lead nowhere').toEqual([]);
    await page.mouse.wheel(0, 60_000);
    await page.waitForTimeout(500);
    const figures = await page.evaluate(() => ({
      figures: document.querySelectorAll('figure.widget').length,
      posters: document.querySelectorAll('figure.widget .widget-poster svg').length,
      live: document.querySelectorAll('figure.widget.is-live').length,
      canvases: document.querySelectorAll('canvas').length,
      scripts: performance
        .getEntriesByType('resource')
        .map((r) => r.name.split('/').pop() ?? '')
        .filter((n) => /\.wasm$|runtime|three/i.test(n)),
    }));
    expect(figures.figures, 'figures on the page').toBeGreaterThan(30);
    expect(figures, 'every figure a poster, none live, no canvas, no widget code or core loaded').toEqual({
      ...figures,
      posters: figures.figures,
      live: 0,
      canvases: 0,
      scripts: [],
    });
    expect(w.errors, 'erreurs de console').toEqual([]);
    expect(w.external, 'requêtes vers d’autres origines').toEqual([]);
    expect(await visibleTextProblems(page), 'ce que lit l’étudiant').toEqual([]);
    await page.setViewportSize({ width: 390, height: 844 });
    const wide = await page.evaluate(() => ({ page: document.documentElement.scrollWidth, screen: innerWidth }));
    expect(wide.page, 'the page scrolls sideways at 390 px').toBeLessThanOrEqual(wide.screen);
    await page.setViewportSize({ width: 1280, height: 900 });
    expect(await axeViolations(page, [], undefined, { off: COLOUR_RULES }), 'axe, every rule but the colours’, whole page').toEqual([]);
    for (const scheme of ['light', 'dark'] as const) {
      await page.emulateMedia({ colorScheme: scheme });
      await page.waitForTimeout(150);
      expect(await axeViolations(page, [], COLOUR_RULES, { include: OWN_PARTS }), `axe, colour rules (${scheme})`).toEqual([]);
    }
    await context.close();
  }, 300_000);
});
