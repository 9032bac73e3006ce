// The rules of web/slides/split.mjs, on small lessons written here: the title slide, a slide per
// heading (with its kicker and anchor), a widget alone on its slide, the notes on the slide they
// belong to, `::diapo` breaks, long sections continued, questions on their own, numbers stable.
import { describe, expect, it } from 'vitest';
import { LINES_PER_SLIDE, splitLesson } from '../../web/slides/split.mjs';

const lesson = (html: string) => ({ html, title: 'Leçon', summary: 'Le résumé de la leçon.', chapter: 'Chapitre 2\u00a0: Rotations' });
const widget = (id: string, n = 1) =>
  `<figure class="widget" data-widget="${id}" data-instance="${n > 1 ? `${id}-${n}` : id}"><figcaption>Légende</figcaption><div class="widget-body"></div></figure>`;
const notes = (text: string) =>
  `<aside class="notes-orateur" hidden><p class="bloc-titre">Notes pour l’enseignant</p><p>${text}</p></aside>`;
const para = (text: string) => `<p>${text}</p>`;
const summary = (s: ReturnType<typeof splitLesson>) => s.map((x) => [x.n, x.kind, x.title, x.continued]);

describe('splitLesson', () => {
  it('slide 1 is the title slide: the lesson’s title, its chapter as kicker, its summary', () => {
    const [first] = splitLesson(lesson('<h2 id="a">A</h2><p>texte</p>'));
    expect({ n: first.n, kind: first.kind, title: first.title, kicker: first.kicker, anchor: first.anchor }).toEqual({
      n: 1,
      kind: 'titre',
      title: 'Leçon',
      kicker: 'Chapitre 2\u00a0: Rotations',
      anchor: null,
    });
    expect(first.html).toContain('Le résumé de la leçon.');
  });

  it('every ## and ### starts a slide; a ### has its ## as kicker, and each its anchor', () => {
    const s = splitLesson(lesson('<h2 id="deux">Deux</h2><p>a</p><h3 id="trois">Trois</h3><p>b</p><h2 id="autre">Autre</h2><p>c</p>'));
    expect(s.slice(1).map((x) => [x.title, x.kicker, x.anchor, x.html])).toEqual([
      ['Deux', '', 'deux', '<p>a</p>'],
      ['Trois', 'Deux', 'trois', '<p>b</p>'],
      ['Autre', '', 'autre', '<p>c</p>'],
    ]);
  });

  it('a widget is alone on its slide: the text before and after goes to other slides, two widgets make two slides', () => {
    const s = splitLesson(lesson(`<h2 id="s">S</h2>${para('avant')}${widget('slerp')}${widget('slerp', 2)}${para('après')}`));
    expect(summary(s)).toEqual([
      [1, 'titre', 'Leçon', false],
      [2, 'contenu', 'S', false],
      [3, 'figure', 'S', true],
      [4, 'figure', 'S', true],
      [5, 'contenu', 'S', true],
    ]);
    expect(s.map((x) => x.widget)).toEqual([null, null, 'slerp', 'slerp-2', null]);
    expect(s[2].widgetId).toBe('slerp');
    for (const x of s) expect((x.html.match(/class="widget"/g) ?? []).length, `slide ${x.n}`).toBeLessThanOrEqual(1);
  });

  it('a widget right after its heading takes that slide, with the heading’s anchor', () => {
    const s = splitLesson(lesson(`<h2 id="fig">Figure</h2>${widget('polaire-2d')}`));
    expect(s.slice(1).map((x) => [x.kind, x.anchor, x.continued, x.widget])).toEqual([['figure', 'fig', false, 'polaire-2d']]);
  });

  it('notes leave the slide’s body and become the notes of the slide they are on', () => {
    const s = splitLesson(
      lesson(
        `<h2 id="a">A</h2>${notes('dire ceci')}${para('corps A')}<h2 id="b">B</h2>${para('corps B')}${notes('puis cela')}<h2 id="c">C</h2>${notes('sans corps')}`,
      ),
    );
    expect(
      s.slice(1).map((x) => [
        x.title,
        x.html.includes('notes-orateur'),
        x.notesHtml
          .replace(/<[^>]+>/g, ' ')
          .replace(/\s+/g, ' ')
          .trim(),
      ]),
    ).toEqual([
      ['A', false, 'Notes pour l’enseignant dire ceci'],
      // a heading with notes and nothing else makes no slide: its notes go to the slide before
      ['B', false, 'Notes pour l’enseignant puis cela Notes pour l’enseignant sans corps'],
    ]);
  });

  it('« ::diapo » forces a break: the next slide goes on under the same title, « (suite) », without an anchor', () => {
    const s = splitLesson(lesson(`<h2 id="a">A</h2>${para('un')}<div class="saut-diapo" hidden></div>${para('deux')}`));
    expect(s.slice(1).map((x) => [x.title, x.continued, x.anchor, x.html])).toEqual([
      ['A', false, 'a', '<p>un</p>'],
      ['A', true, null, '<p>deux</p>'],
    ]);
  });

  it('a section longer than the stage goes on in continued slides, each within the line budget', () => {
    const long = para('mot '.repeat(180)); // about 8 lines of the stage
    const s = splitLesson(lesson(`<h2 id="a">A</h2>${long}${long}${long}${long}`));
    expect(s.length).toBeGreaterThan(2);
    expect(s.slice(2).every((x) => x.continued && x.title === 'A')).toBe(true);
    expect(LINES_PER_SLIDE).toBeGreaterThan(8);
  });

  it('a « Vérifiez-vous » question gets its own slide; what follows goes on under its section’s title', () => {
    const s = splitLesson(
      lesson(`<h2 id="a">A</h2>${para('texte')}<aside class="bloc bloc-verifiez"><p>Question ?</p></aside>${para('suite')}`),
    );
    expect(summary(s).slice(1)).toEqual([
      [2, 'contenu', 'A', false],
      [3, 'question', 'Vérifiez-vous', false],
      [4, 'contenu', 'A', true],
    ]);
  });

  it('numbers run 1…n and the same lesson always gives the same slides (links stay valid)', () => {
    const html = `<h2 id="a">A</h2>${para('x '.repeat(600))}${widget('slerp')}<h3 id="b">B</h3>${notes('n')}${para('y')}`;
    const a = splitLesson(lesson(html));
    expect(a.map((x) => x.n)).toEqual(a.map((_, i) => i + 1));
    expect(splitLesson(lesson(html))).toEqual(a);
  });

  it('a lead-in ending with « : » stays with its formula on the next slide rather than end a slide', () => {
    const filler = para(`${'x'.repeat(92 * (LINES_PER_SLIDE - 3))}.`);
    const lead = para('Le produit vaut\u00a0:');
    const formula = '<span class="katex-display"><span class="katex">M = HPB</span></span>';
    const s = splitLesson(lesson(`<h2 id="a">A</h2>${filler}${lead}${formula}<p>où H tourne autour de y.</p>`));
    const withLead = s.find((x) => x.html.includes('Le produit vaut'))!;
    expect(withLead.html, 'the lead-in, its formula and the « où… » sentence on one slide').toContain('M = HPB');
    expect(withLead.html).toContain('où H tourne');
    expect(withLead.html, 'the filler stayed behind').not.toContain('xxxx');
  });

  it('the lesson’s quiz becomes one « Testez-vous » slide listing its exercises, linked to the lesson, with no figure', () => {
    const quiz = `<section class="quiz"><h2 id="testez-vous">Testez-vous</h2><article class="exercise" id="exercice-a"><h3 class="exercise-title">Slerp en t</h3>${widget('slerp')}</article><article class="exercise" id="exercice-b"><div><h3 class="exercise-title">Nlerp contre slerp</h3></div></article></section>`;
    const s = splitLesson(lesson(`<h2 id="a">A</h2><p>texte</p>${quiz}`));
    const last = s[s.length - 1];
    expect([last.kind, last.title, last.anchor, last.widget]).toEqual(['question', 'Testez-vous', 'testez-vous', null]);
    expect(last.html).toContain('<a href="../#exercice-a">Slerp en t</a>');
    expect(last.html).toContain('<a href="../#exercice-b">Nlerp contre slerp</a>');
    expect(last.html).not.toContain('<figure');
  });
});
