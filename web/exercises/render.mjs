// @ts-check
// The markup of the exercises, written at build time (and rewritten in the browser for a new
// seed, with the same functions): French text with `$…$` TeX rendered by KaTeX (passed in: the
// build imports it, the browser loads it on demand), the exercise card, a quiz section with its
// 3D comparison figures, and the progress panel.
import { escapeHtml } from '../html.mjs';
import { entry } from '../widgets/registry.mjs';
import { staticWidget } from '../widgets/static.mjs';
import { exercise, toleranceText } from './engine.mjs';

/**
 * @typedef {import('./engine.mjs').Exercise} Exercise
 * @typedef {import('./engine.mjs').Generator} Generator
 * @typedef {import('./engine.mjs').Core} Core
 * @typedef {{ renderToString(tex: string, options: Record<string, unknown>): string }} Katex
 */

const NBSP = '\u00a0';

/**
 * French typography of plain text (the rule of scripts/typo-fr.mjs): a no-break space before
 * : ; ? ! and inside « guillemets ».
 * @param {string} text
 */
export function typo(text) {
  return text
    .replace(/[ \t]+([:;?!])/g, `${NBSP}$1`)
    .replace(/([^\s\u00a0(])([;?!])(?=\s|$)/g, `$1${NBSP}$2`)
    .replace(/«[ \t\u00a0]*/g, `«${NBSP}`)
    .replace(/[ \t\u00a0]*»/g, `${NBSP}»`);
}

/** KaTeX's options: errors throw (no raw TeX ever reaches the page). */
export const KATEX_OPTIONS = { throwOnError: true, strict: 'error', output: 'htmlAndMathml' };

/**
 * French text with inline `$…$` math → HTML: the text escaped and typeset, the math by KaTeX.
 * A `$` left open throws (a bank's bug, caught by the tests).
 * @param {string} source
 * @param {Katex} katex
 */
export function richText(source, katex) {
  const parts = source.split('$');
  if (parts.length % 2 === 0) throw new Error(`texte d’exercice mal formé (un « $ » sans son pendant) : ${source.slice(0, 80)}`);
  // a space before punctuation that follows math is a no-break one too
  return parts
    .map((p, i) => (i % 2 ? katex.renderToString(p, KATEX_OPTIONS) : escapeHtml(typo(p))))
    .join('')
    .replace(/<\/span>[ ]([:;?!])/g, `</span>${NBSP}$1`);
}

/** The DOM ids of a card. */
export const cardIds = (/** @type {string} */ id) => ({
  card: `exercice-${id}`,
  title: `exercice-${id}-titre`,
  input: `exercice-${id}-reponse`,
  format: `exercice-${id}-format`,
  echo: `exercice-${id}-lecture`,
});

/** The keys of the on-screen key row: what each inserts, and its name for screen readers. */
export const KEYS = [
  ['π', 'pi'],
  ['√', 'racine carrée'],
  ['°', 'degré'],
  [';', 'point-virgule'],
  ['−', 'moins'],
  ['(', 'parenthèse ouvrante'],
  [')', 'parenthèse fermante'],
];

/**
 * The parts of a card that change with the seed: statement, format, tolerance, hints, solution.
 * @param {Exercise} ex
 * @param {Core} core
 * @param {Katex} katex
 */
export function cardParts(ex, core, katex) {
  return {
    statement: `<p>${richText(ex.statement, katex)}</p>`,
    format: escapeHtml(typo(`Format : ${ex.format}.`)),
    tolerance: escapeHtml(typo(toleranceText(ex, core))),
    hints: ex.hints
      .map((h, i) => `<details class="exercise-hint"><summary>Indice ${i + 1}</summary><p>${richText(h, katex)}</p></details>`)
      .join(''),
    solution: `<p>${richText(ex.solution, katex)}</p>`,
    choices: (ex.choices ?? [])
      .map(
        (c, i) =>
          `<label class="exercise-choice"><input type="radio" name="${cardIds(ex.id).input}" value="${escapeHtml(c.value)}" id="${cardIds(ex.id).input}-${i}" disabled> ${escapeHtml(c.label)}</label>`,
      )
      .join(''),
  };
}

/**
 * One widget figure for a quiz: the lesson's static markup, kept out of the URL (`data-hash="off"`).
 * @param {string} id  widget id
 * @param {Record<string, unknown>} state
 * @param {Core} core
 * @param {string} caption
 * @param {number} n  instance number on the page
 */
function quizFigure(id, state, core, caption, n) {
  const model = /** @type {import('../widgets/types').Model} */ (entry(id)?.model);
  return staticWidget(model, /** @type {import('../widgets/types').State} */ (state), core, escapeHtml(caption), n).replace(
    '<figure class="widget',
    '<figure data-hash="off" class="widget exercise-widget',
  );
}

/**
 * The answer's text field: a one-line input, or for a matrix a three-line text area (a row per
 * line; Ctrl+Entrée checks it, as Entrée checks a one-line answer).
 * @param {Exercise} ex
 * @param {ReturnType<typeof cardIds>} ids
 */
function answerField(ex, ids) {
  const common = `class="exercise-input" id="${ids.input}" aria-describedby="${ids.format} ${ids.echo}" autocomplete="off" autocapitalize="off" spellcheck="false" disabled`;
  return ex.kind === 'orientation' && ex.options.form === 'matrix'
    ? `<textarea ${common} rows="3" data-multiline></textarea>`
    : `<input type="text" ${common}>`;
}

/**
 * A whole card, as the build writes it.
 * @param {Exercise} ex
 * @param {{ core: Core, katex: Katex, heading?: number, number: (widget: string) => number, lessonUrl?: string | null, topicTitle?: string }} c
 */
export function cardHtml(ex, c) {
  const ids = cardIds(ex.id);
  const parts = cardParts(ex, c.core, c.katex);
  const h = `h${c.heading ?? 3}`;
  const topic = c.topicTitle
    ? `<p class="exercise-topic">Notion${NBSP}: ${c.lessonUrl ? `<a href="${escapeHtml(c.lessonUrl)}">${escapeHtml(typo(c.topicTitle))}</a>` : `${escapeHtml(typo(c.topicTitle))} (leçon à venir)`}</p>`
    : '';
  const interactive = ex.interactive
    ? `<div class="exercise-interactive">${quizFigure(ex.interactive.widget, ex.interactive.initial, c.core, 'Votre réponse, à régler sur la figure', c.number(ex.interactive.widget))}</div>`
    : '';
  const field =
    ex.kind === 'choice'
      ? `<fieldset class="exercise-choices" data-slot="choices"><legend>Votre réponse</legend>${parts.choices}</fieldset>`
      : ex.interactive
        ? `<p class="exercise-format" id="${ids.format}" data-slot="format">${parts.format}</p><p class="exercise-echo" id="${ids.echo}" aria-live="polite"></p>`
        : `<label class="exercise-label" for="${ids.input}">Votre réponse</label>` +
          `<p class="exercise-format" id="${ids.format}" data-slot="format">${parts.format}</p>` +
          answerField(ex, ids) +
          `<div class="exercise-keys" role="group" aria-label="Symboles à insérer dans la réponse">${KEYS.map(([k, name]) => `<button type="button" data-insert="${k}" aria-label="Insérer ${name}" disabled>${k}</button>`).join('')}</div>` +
          `<p class="exercise-echo" id="${ids.echo}" aria-live="polite"></p>`;
  return (
    `<article class="exercise" id="${ids.card}" data-generateur="${ex.id}" data-graine="${ex.seed}" data-kind="${ex.kind}" aria-labelledby="${ids.title}">` +
    `<${h} class="exercise-title" id="${ids.title}">${escapeHtml(typo(ex.title))}</${h}>` +
    topic +
    `<div class="exercise-statement" data-slot="statement">${parts.statement}</div>` +
    interactive +
    `<form class="exercise-form" novalidate>${field}` +
    `<p class="exercise-tolerance" data-slot="tolerance">${parts.tolerance}</p>` +
    `<div class="exercise-actions"><button type="submit" class="exercise-check" disabled>Vérifier</button>` +
    `<button type="button" class="exercise-next" disabled>Un autre exercice du même type</button></div></form>` +
    `<div class="exercise-feedback" role="status" aria-live="polite"></div>` +
    `<div class="exercise-compare-slot"></div>` +
    `<div class="exercise-hints" data-slot="hints">${parts.hints}</div>` +
    `<details class="exercise-solution"><summary>Solution détaillée</summary><div data-slot="solution">${parts.solution}</div></details>` +
    `<noscript><p class="exercise-note">Activez JavaScript pour répondre et être corrigé${NBSP}; l’énoncé, les indices et la solution restent lisibles.</p></noscript>` +
    `</article>`
  );
}

/**
 * The 3D comparison of a quiz: for each widget its exercises use, two figures side by side
 * (the student's answer, the expected one), hidden until an answer; the browser moves the pair
 * under the card just answered.
 * @param {Exercise[]} list
 * @param {Core} core
 * @param {(widget: string) => number} number
 */
export function compareHtml(list, core, number) {
  const widgets = [...new Set(list.flatMap((ex) => (ex.compare ? [ex.compare.widget] : [])))];
  return widgets
    .map((w) => {
      const ex = /** @type {Exercise} */ (list.find((e) => e.compare?.widget === w));
      const state = ex.compare?.of(ex.expected) ?? {};
      return (
        `<div class="exercise-compare" data-compare="${w}" hidden>` +
        `<p class="exercise-compare-title">Votre réponse et la réponse attendue, côte à côte</p>` +
        `<p class="exercise-compare-note" hidden></p>` +
        `<div class="exercise-compare-pair">${quizFigure(w, state, core, 'Votre réponse', number(w))}${quizFigure(w, state, core, 'Réponse attendue', number(w))}</div></div>`
      );
    })
    .join('');
}

/** How many cards of a long quiz are laid out at once (the first group). */
const QUIZ_GROUP = 4;

/**
 * A quiz: its heading, one card per generator (seeded by `seedOf`), the 3D comparison.
 * @param {Generator[]} gens
 * @param {{ core: Core, katex: Katex, title: string, intro?: string, headingId: string, heading?: number, seedOf: (g: Generator) => number, number: (widget: string) => number, lessonUrl?: (topic: string) => string | null, topicTitle?: (topic: string) => string }} c
 */
export function quizHtml(gens, c) {
  const list = gens.map((g) => exercise(g, c.seedOf(g), c.core));
  const h = c.heading ?? 2;
  const cardsOf = (/** @type {Exercise[]} */ part) =>
    part
      .map((ex) =>
        cardHtml(ex, {
          core: c.core,
          katex: c.katex,
          heading: h + 1,
          number: c.number,
          lessonUrl: c.lessonUrl?.(ex.topic),
          topicTitle: c.topicTitle?.(ex.topic),
        }),
      )
      .join('');
  // a long quiz (a self-test) in two groups: the first cards, laid out at once, and the rest,
  // laid out only near the screen (exercises.css). Not more: when the cards come alive, the
  // browser lays the page out once per group (seven groups of four cost six layouts, 0,5 s of
  // blocked main thread on a slow phone)
  const cards =
    list.length <= QUIZ_GROUP
      ? cardsOf(list)
      : [list.slice(0, QUIZ_GROUP), list.slice(QUIZ_GROUP)].map((part) => `<div class="quiz-group">${cardsOf(part)}</div>`).join('');
  return (
    `<section class="quiz" aria-labelledby="${c.headingId}">` +
    `<h${h} id="${c.headingId}">${escapeHtml(typo(c.title))}</h${h}>` +
    (c.intro ? `<p class="quiz-intro">${escapeHtml(typo(c.intro))}</p>` : '') +
    `<p class="quiz-notice" role="status" hidden></p>` +
    cards +
    compareHtml(list, c.core, c.number) +
    `</section>`
  );
}

/**
 * The progress panel of a chapter's self-test: the mastery rule, each exercise type and its
 * status (filled in by the browser), export and import.
 * @param {Generator[]} gens
 * @param {string} rule
 */
export function progressHtml(gens, rule) {
  const items = gens
    .map(
      (g) =>
        `<li data-generateur="${g.id}"><a href="#exercice-${g.id}">${escapeHtml(typo(g.title))}</a>${NBSP}: <span class="progress-status">pas encore essayé</span></li>`,
    )
    .join('');
  return (
    `<section class="progress" data-progress aria-labelledby="progression">` +
    `<h2 id="progression">Votre progression</h2>` +
    `<p class="progress-rule">${escapeHtml(typo(rule))} Elle est enregistrée dans ce navigateur seulement.</p>` +
    `<p class="progress-notice" role="status" hidden></p>` +
    `<ul class="progress-list">${items}</ul>` +
    `<div class="progress-actions"><button type="button" data-progress-action="exporter" disabled>Exporter la progression (fichier JSON)</button>` +
    `<label class="progress-import">Importer une progression <input type="file" accept="application/json,.json" disabled></label></div>` +
    `<noscript><p>La progression s’enregistre avec JavaScript activé.</p></noscript>` +
    `</section>`
  );
}
