// The exercises in a real page: a student answers right, wrong (a typical mistake, named) and
// malformed (a French message pointing at the character; the text kept); the answer and the
// expected one are drawn side by side; the orientation exercise is done with the keyboard only;
// the progress survives a reload; a corrupt localStorage entry gives a notice and a fresh start,
// the old data kept and exported.
import fs from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { core } from '../helpers/core';
import { exercise, generator } from '../../web/exercises/engine.mjs';
import { KEY } from '../../web/exercises/progress.mjs';
import { newPage, openSite, type Site } from './browser';

let site: Site;
beforeAll(async () => {
  site = await openSite();
});
afterAll(async () => site?.close());

const made = (id: string, seed: number) => exercise(generator(id)!, seed, core as never);
const card = (page: Page, id: string) => page.locator(`#exercice-${id}`);
const feedback = (page: Page, id: string) => card(page, id).locator('.exercise-feedback');

async function answer(page: Page, id: string, text: string) {
  const input = card(page, id).locator('.exercise-input');
  await input.fill(text);
  await card(page, id).locator('.exercise-check').click();
}

async function ready(page: Page) {
  await page.waitForFunction(() => document.documentElement.dataset.quiz === 'pret', null, { timeout: 30_000 });
}

describe('exercises', () => {
  it('grades a right, a wrong and a malformed answer, and draws the answer beside the expected one', async () => {
    const { context, page, w } = await newPage(site);
    const ex = made('polaire-en-cartesien', 5);
    await page.goto(`${site.url}/chapitre-1/polaires-plan/#polaire-en-cartesien?graine=5`, { waitUntil: 'networkidle' });
    await ready(page);
    // the seed of the link, not the build's: its statement
    await expect.poll(() => card(page, ex.id).getAttribute('data-graine')).toBe('5');
    expect(w.errors).toEqual([]);

    await answer(page, ex.id, ex.answer);
    await expect.poll(() => feedback(page, ex.id).getAttribute('data-result')).toBe('juste');
    // the 3D comparison comes under the card, both figures live
    const pair = card(page, ex.id).locator('.exercise-compare');
    await expect.poll(() => pair.isVisible()).toBe(true);
    await page.mouse.wheel(0, 10);
    await page.waitForFunction(
      (sel) => [...document.querySelectorAll(sel)].every((f) => f.classList.contains('is-live')),
      `#exercice-${ex.id} .exercise-compare figure`,
      {
        timeout: 30_000,
      },
    );

    const mistake = ex.checks.mistakes.find((m) => m.reason === 'cos-sin')!;
    await answer(page, ex.id, mistake.text);
    await expect.poll(() => feedback(page, ex.id).getAttribute('data-result')).toBe('faux');
    expect(await feedback(page, ex.id).getAttribute('data-reason')).toBe('cos-sin');
    expect(await feedback(page, ex.id).textContent()).toContain('cosinus');

    const bad = '(1,2 ; 3x)';
    await answer(page, ex.id, bad);
    await expect.poll(() => feedback(page, ex.id).getAttribute('data-result')).toBe('illisible');
    const echo = card(page, ex.id).locator('.exercise-echo');
    await expect.poll(() => echo.getAttribute('data-state')).toBe('erreur');
    expect(await echo.locator('mark').textContent()).toBe('x');
    // said once, under the field; the verdict only points there
    expect(await feedback(page, ex.id).textContent()).toBe('Réponse illisible, non comptée (la raison est indiquée sous le champ).');
    expect((await echo.textContent())?.match(/ne se lit pas/g)?.length).toBe(1);
    // the typed answer is kept, to be corrected
    expect(await card(page, ex.id).locator('.exercise-input').inputValue()).toBe(bad);
    expect(w.errors).toEqual([]);
    expect(w.external).toEqual([]);
    await context.close();
  });

  it('completes the orientation exercise with the keyboard only', async () => {
    const { context, page, w } = await newPage(site);
    const ex = made('orienter-avion', 3);
    await page.goto(`${site.url}/chapitre-2/angles-euler/#orienter-avion?graine=3`, { waitUntil: 'networkidle' });
    await ready(page);
    const target = ex.answer.replace(/[()°]/g, '').split(' ; ');
    const text = (k: string) => card(page, ex.id).locator(`.exercise-interactive input[type="text"][data-field="${k}"]`);
    await expect.poll(() => text('h').isEnabled(), { timeout: 30_000 }).toBe(true);
    await text('h').focus();
    for (const [i, v] of target.entries()) {
      await page.keyboard.press('Control+A');
      await page.keyboard.type(v);
      await page.keyboard.press('Enter');
      // Tab: from the text field to the next slider, then to its text field
      if (i < 2) {
        await page.keyboard.press('Tab');
        await page.keyboard.press('Tab');
      }
    }
    await card(page, ex.id).locator('.exercise-check').focus();
    await page.keyboard.press('Enter');
    await expect.poll(() => feedback(page, ex.id).getAttribute('data-result')).toBe('juste');
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('draws another exercise of the same kind; keeps the progress across a reload, and shows it on the self-test', async () => {
    const { context, page, w } = await newPage(site);
    const ex = made('slerp-en-t', 9);
    await page.goto(`${site.url}/chapitre-2/slerp/#slerp-en-t?graine=9`, { waitUntil: 'networkidle' });
    await ready(page);
    await answer(page, ex.id, ex.answer);
    await expect.poll(() => feedback(page, ex.id).getAttribute('data-result')).toBe('juste');
    // another exercise of the same kind: a new seed in the URL, its statement typeset by KaTeX in the browser
    const before = await card(page, ex.id).locator('.exercise-statement').innerHTML();
    await card(page, ex.id).locator('.exercise-next').click();
    await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/^#slerp-en-t\?graine=\d+$/);
    const seed = Number(await card(page, ex.id).getAttribute('data-graine'));
    expect(page.url()).toContain(`graine=${seed}`);
    const next = made(ex.id, seed);
    await expect.poll(() => card(page, ex.id).locator('.exercise-statement .katex').count()).toBeGreaterThan(0);
    expect(await card(page, ex.id).locator('.exercise-statement').innerHTML()).not.toBe(before);
    expect(await card(page, ex.id).locator('.exercise-input').inputValue()).toBe('');
    await answer(page, ex.id, next.answer);
    await expect.poll(() => feedback(page, ex.id).getAttribute('data-result')).toBe('juste');
    await page.goto(`${site.url}/chapitre-2/auto-evaluation/`, { waitUntil: 'networkidle' });
    await page.reload({ waitUntil: 'networkidle' });
    await ready(page);
    const status = page.locator(`[data-progress] li[data-generateur="${ex.id}"] .progress-status`);
    await expect.poll(() => status.textContent()).toBe('en cours (2 réussites sur 2 essais)');
    // the home page's path: the slerp lesson's step says its quiz was tried, in words
    await page.goto(`${site.url}/`, { waitUntil: 'networkidle' });
    const step = page.locator('.path li', { has: page.locator('a[href$="/chapitre-2/slerp/"]') });
    await expect.poll(() => step.locator('[data-lesson-progress]').textContent()).toBe('Quiz\u00a0: aucun maîtrisé sur 1, 1 essayé.');
    expect(await step.getAttribute('data-status')).toBe('en-cours');
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('counts an exercise once (a second answer is practice, and says so); a second tab adds up instead of overwriting', async () => {
    const { context, page, w } = await newPage(site);
    const ex = made('slerp-en-t', 9);
    const other = made('canonique-euler', 4);
    // tab B: the self-test, open before tab A answers
    const tabB = await context.newPage();
    await tabB.goto(`${site.url}/chapitre-2/auto-evaluation/#canonique-euler?graine=4`, { waitUntil: 'networkidle' });
    await ready(tabB);
    await page.goto(`${site.url}/chapitre-2/slerp/#slerp-en-t?graine=9`, { waitUntil: 'networkidle' });
    await ready(page);
    await answer(page, ex.id, ex.checks.rejected[0]);
    await expect.poll(() => feedback(page, ex.id).getAttribute('data-result')).toBe('faux');
    expect(await feedback(page, ex.id).textContent()).not.toContain('déjà compté');
    await answer(page, ex.id, ex.answer);
    await expect.poll(() => feedback(page, ex.id).getAttribute('data-result')).toBe('juste');
    expect(await feedback(page, ex.id).textContent()).toContain('déjà compté dans votre progression');
    const stored = async (p: Page) => JSON.parse((await p.evaluate((k) => localStorage.getItem(k), KEY)) ?? '{}').generators;
    expect((await stored(page))[ex.id]).toMatchObject({ attempts: 1, successes: 0 });
    // tab B shows tab A's answer without a reload, then records its own: both are kept
    const statusB = (id: string) => tabB.locator(`[data-progress] li[data-generateur="${id}"] .progress-status`);
    await expect.poll(() => statusB(ex.id).textContent()).toBe('en cours (0 réussite sur 1 essai)');
    await answer(tabB, other.id, other.answer);
    await expect.poll(() => feedback(tabB, other.id).getAttribute('data-result')).toBe('juste');
    expect(Object.keys(await stored(tabB)).sort()).toEqual([other.id, ex.id].sort());
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('takes a matrix on three lines in a text area; Ctrl+Entrée checks it', async () => {
    const { context, page, w } = await newPage(site);
    const ex = made('euler-en-matrice', 4);
    await page.goto(`${site.url}/chapitre-2/angles-euler/#euler-en-matrice?graine=4`, { waitUntil: 'networkidle' });
    await ready(page);
    const field = card(page, ex.id).locator('textarea.exercise-input');
    await field.focus();
    const rows = ex.answer.split(' | ');
    for (const [i, row] of rows.entries()) {
      await page.keyboard.type(row);
      if (i < rows.length - 1) await page.keyboard.press('Enter');
    }
    expect(await field.inputValue()).toBe(rows.join('\n'));
    await page.keyboard.press('Control+Enter');
    await expect.poll(() => feedback(page, ex.id).getAttribute('data-result')).toBe('juste');
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('says in French when a link’s seed is not one, or names an exercise that is not on the page', async () => {
    const { context, page, w } = await newPage(site);
    const ex = made('slerp-en-t', 9);
    await page.goto(`${site.url}/chapitre-2/slerp/#slerp-en-t?graine=abc`, { waitUntil: 'networkidle' });
    await ready(page);
    const notice = card(page, ex.id).locator('.exercise-notice');
    await expect.poll(() => notice.isVisible()).toBe(true);
    expect(await notice.textContent()).toBe(
      'Le lien donne la graine «\u00a0abc\u00a0», qui n’est pas un entier de 0 à 4\u202f294\u202f967\u202f295\u00a0: l’exercice affiché est gardé.',
    );
    // the card still works
    const seed = Number(await card(page, ex.id).getAttribute('data-graine'));
    await answer(page, ex.id, made(ex.id, seed).answer);
    await expect.poll(() => feedback(page, ex.id).getAttribute('data-result')).toBe('juste');
    // a good link afterwards clears the notice
    await page.evaluate(() => (location.hash = '#slerp-en-t?graine=12'));
    await expect.poll(() => card(page, ex.id).getAttribute('data-graine')).toBe('12');
    expect(await notice.isHidden()).toBe(true);
    await page.evaluate(() => (location.hash = '#inconnu?graine=3'));
    const pageNotice = page.locator('.page-notice');
    await expect
      .poll(() => pageNotice.textContent())
      .toBe('Le lien vise un exercice «\u00a0inconnu\u00a0» qui n’est pas sur cette page\u00a0: la page garde ses exercices.');
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('sets a corrupt progress aside with a French notice, starts afresh, and exports the old data', async () => {
    const { context, page, w } = await newPage(site, { acceptDownloads: true });
    await page.goto(`${site.url}/chapitre-1/auto-evaluation/`, { waitUntil: 'networkidle' });
    await page.evaluate((k) => localStorage.setItem(k, '{"version":1,"generators":{"placer-point":'), KEY);
    await page.reload({ waitUntil: 'networkidle' });
    await ready(page);
    const notice = page.locator('.progress-notice');
    await expect.poll(() => notice.isVisible()).toBe(true);
    expect(await notice.textContent()).toContain('illisible');
    expect(await page.locator('[data-progress] li[data-generateur="placer-point"] .progress-status').textContent()).toBe(
      'pas encore essayé',
    );
    const stored = await page.evaluate(() => Object.fromEntries(Object.entries(localStorage)));
    expect(Object.values(stored)).toContain('{"version":1,"generators":{"placer-point":');
    const [download] = await Promise.all([page.waitForEvent('download'), page.locator('[data-progress-action="exporter"]').click()]);
    const file = JSON.parse(fs.readFileSync((await download.path())!, 'utf8'));
    expect(Object.values(file.ecarte)).toEqual(['{"version":1,"generators":{"placer-point":']);
    expect(w.errors).toEqual([]);
    await context.close();
  });

  it('a lesson’s quiz loads when it nears the screen, when a link names one of its exercises, or at the first Tab', async () => {
    const { context, page, w } = await newPage(site);
    const quizRequests: string[] = [];
    page.on('request', (r) => /\/quiz\.[\w-]+\.js$/.test(r.url()) && quizRequests.push(r.url()));
    await page.goto(`${site.url}/chapitre-1/polaires-plan/`, { waitUntil: 'networkidle' });
    await page.waitForTimeout(500);
    const state = () => page.evaluate(() => document.documentElement.dataset.quiz ?? 'absent');
    expect(await state(), 'at the top of the lesson, the quiz waits').toBe('absent');
    expect(quizRequests, 'its module is not fetched').toEqual([]);
    // the cards read without it
    expect(await page.locator('article.exercise[data-generateur] .exercise-statement').first().textContent()).not.toBe('');
    await page.locator('.lesson > .quiz').scrollIntoViewIfNeeded();
    await ready(page);
    expect(quizRequests.length).toBe(1);
    // a link to an exercise of the page, followed from the top: the quiz comes and shows it
    const second = await context.newPage();
    await second.goto(`${site.url}/chapitre-1/polaires-plan/`, { waitUntil: 'networkidle' });
    const id = await second.locator('article.exercise[data-generateur]').first().getAttribute('data-generateur');
    await second.evaluate((g) => (location.hash = `#${g}?graine=7`), id);
    await ready(second);
    await expect.poll(() => second.locator(`#exercice-${id}`).getAttribute('data-graine')).toBe('7');
    // a keyboard reader: the first Tab brings the cards alive
    const third = await context.newPage();
    await third.goto(`${site.url}/chapitre-1/polaires-plan/`, { waitUntil: 'networkidle' });
    await third.keyboard.press('Tab');
    await ready(third);
    expect(w.errors).toEqual([]);
    await context.close();
  });
});
