// A lesson's HTML as a part of the whole course on one page (web/lib/course-print.mjs): ids
// prefixed by the lesson's, with every reference to them; links to lessons made links within
// the page; headings two levels down; notes, controls, status and quiz left out. And the links
// to the PDF the build writes (scripts/course-pdf.mjs), with its facts or taken out.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { linkCoursePdf, pdfFacts } from '../../scripts/course-pdf.mjs';
import { courseHref, courseId, printedLesson } from '../../web/lib/course-print.mjs';

const slugs = new Set(['chapitre-1/polaires-plan', 'chapitre-2/slerp']);

describe('the whole course: a lesson’s links', () => {
  it.each([
    ['#au-delà-de-0-1', '/', '#chapitre-2-slerp--au-delà-de-0-1'],
    ['#au-del%C3%A0-de-0-1', '/', '#chapitre-2-slerp--au-delà-de-0-1'],
    ['/chapitre-1/polaires-plan/', '/', '#chapitre-1-polaires-plan'],
    ['/chapitre-1/polaires-plan/#polaire-2d', '/', '#chapitre-1-polaires-plan--polaire-2d'],
    ['/cours/chapitre-1/polaires-plan/#polaire-2d', '/cours/', '#chapitre-1-polaires-plan--polaire-2d'],
    // not a lesson of the course: kept as it is
    ['/chapitre-1/auto-evaluation/', '/', '/chapitre-1/auto-evaluation/'],
    ['/chapitre-2/slerp/diapos/', '/', '/chapitre-2/slerp/diapos/'],
    ['/chapitre-9/inconnue/', '/', '/chapitre-9/inconnue/'],
    ['/chapitre-1/polaires-plan/', '/cours/', '/chapitre-1/polaires-plan/'],
  ])('%s (base %s) → %s', (href, base, expected) => {
    expect(courseHref(href, 'chapitre-2/slerp', slugs, base)).toBe(expected);
  });
});

describe('the whole course: a lesson’s HTML', () => {
  const html = [
    '<h2 id="slerp">Slerp</h2>',
    '<aside class="notes-orateur" hidden><p>Dire ceci.</p></aside>',
    '<p>Voir <a href="/chapitre-1/polaires-plan/#polaire-2d">la leçon 1</a> et <a href="#suite">la suite</a>.</p>',
    '<figure class="widget" data-widget="slerp" id="widget-slerp" aria-labelledby="widget-slerp-legende">',
    '<figcaption id="widget-slerp-legende">Légende</figcaption>',
    '<div class="widget-controls"><label for="slerp-t">t</label><input id="slerp-t"></div>',
    '<dl class="widget-readouts"><div class="readout"><dt>t</dt><dd data-key="t">0,35</dd></div></dl>',
    '<p class="widget-status" role="status"></p><noscript><p>Activez JavaScript</p></noscript></figure>',
    '<h3 id="suite">Suite</h3><p>Texte.</p>',
    '<section class="quiz" aria-labelledby="testez-vous"><h2 id="testez-vous">Testez-vous</h2></section>',
  ].join('');
  const out = printedLesson(html, 'chapitre-2/slerp', slugs, '/');

  it('prefixes every id and every reference to one', () => {
    const ids = [...out.matchAll(/ id="([^"]+)"/g)].map((m) => m[1]);
    expect(ids).toEqual([
      'chapitre-2-slerp--slerp',
      'chapitre-2-slerp--widget-slerp',
      'chapitre-2-slerp--widget-slerp-legende',
      'chapitre-2-slerp--suite',
    ]);
    expect(out).toContain(`aria-labelledby="${courseId('chapitre-2/slerp', 'widget-slerp-legende')}"`);
    expect(out).toContain('href="#chapitre-1-polaires-plan--polaire-2d"');
    expect(out).toContain('href="#chapitre-2-slerp--suite"');
  });

  it('moves headings two levels down, keeps the readouts, in their sections', () => {
    expect(out).toContain('<h4 id="chapitre-2-slerp--slerp">Slerp</h4>');
    expect(out).toContain('<h5 id="chapitre-2-slerp--suite">Suite</h5>');
    expect(out).toContain('<dd data-key="t">0,35</dd>');
    expect(out.match(/<section class="lesson-section"/g)?.length).toBe(2);
  });

  it('leaves out the speaker notes, the controls, the status line, <noscript> and the quiz', () => {
    for (const gone of [
      'notes-orateur',
      'Dire ceci',
      'widget-controls',
      'slerp-t',
      'widget-status',
      'noscript',
      'Testez-vous',
      'class="quiz"',
    ]) {
      expect(out, gone).not.toContain(gone);
    }
  });
});

describe('the links to the course’s PDF, after the build', () => {
  const home = (dir: string) => fs.readFileSync(path.join(dir, 'index.html'), 'utf8');
  const site = () => {
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'maths3d-pdf-link-'));
    fs.writeFileSync(
      path.join(dir, 'index.html'),
      '<p>Avant.</p><p data-course-pdf>\n<a href="/maths3d-cours.pdf">Télécharger le cours complet (PDF<span data-pdf-facts></span>)</a> : hors ligne, non.\n</p><p>Après.</p>',
    );
    return dir;
  };

  it('say the pages and the size (10⁶ bytes a Mo, decimal comma) once it is written', () => {
    const dir = site();
    linkCoursePdf(dir, { pages: 185, bytes: 1_940_000 });
    expect(home(dir)).toContain('(PDF<span data-pdf-facts>, 185\u00a0pages, 1,9\u00a0Mo</span>)');
    expect(pdfFacts(3, 12_345_678)).toBe('3\u00a0pages, 12,3\u00a0Mo');
    fs.rmSync(dir, { recursive: true });
  });

  it('are taken out, with their paragraph, when no PDF was written (a test build, no Chromium)', () => {
    const dir = site();
    linkCoursePdf(dir, null);
    expect(home(dir)).toBe('<p>Avant.</p><p>Après.</p>');
    fs.rmSync(dir, { recursive: true });
  });
});
