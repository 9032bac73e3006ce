// @ts-check
// A lesson page's text in sections: each `##` or `###` heading opens a <section> that runs to
// the next one (a quiz's own <section> stands alone). The browser then lays out and paints only
// the sections near the screen (global.css: content-visibility), which keeps a long lesson light
// on a phone. The slides cut the same rendered HTML without these sections (web/slides/split.mjs).
import { fromHtml } from 'hast-util-from-html';
import { toHtml } from 'hast-util-to-html';
import { GLOSSARY } from '../glossary.mjs';
import { sectionTerms, termsSentence } from '../search-terms.mjs';

/** @typedef {import('hast').ElementContent} Node */

const BLOCKS = new Set(['p', 'li', 'h2', 'h3', 'h4', 'summary', 'tr']);
const hasClass = (/** @type {Node} */ n, /** @type {string} */ c) =>
  n.type === 'element' && [n.properties?.className ?? []].flat().includes(c);

/** The table rows under some nodes (a figure's readout tables, which run tall in a narrow column). */
function tableRows(/** @type {Node[]} */ nodes) {
  let k = 0;
  for (const n of nodes) if (n.type === 'element') k += (n.tagName === 'tr' ? 1 : 0) + tableRows(n.children);
  return k;
}

/**
 * What a run of nodes holds, for its height: characters of prose, display formulas, figures and
 * blocks (paragraphs, items, headings, rows); speaker notes (hidden on the page) left out.
 * @param {Node[]} nodes
 */
function measure(nodes, m = { chars: 0, displays: 0, figures: 0, blocks: 0, rows: 0, figureChars: 0 }) {
  for (const n of nodes) {
    if (n.type === 'text') m.chars += n.value.replace(/\s+/g, ' ').length;
    if (n.type !== 'element' || hasClass(n, 'notes-orateur')) continue;
    if (hasClass(n, 'katex-display')) m.displays++;
    else if (n.tagName === 'figure') {
      m.figures++;
      m.rows += tableRows(n.children);
      // its controls and readouts too: a figure with many runs taller on a phone
      const inner = measure(n.children);
      m.figureChars += inner.chars + inner.figureChars;
    } else {
      if (BLOCKS.has(n.tagName)) m.blocks++;
      measure(n.children, m);
    }
  }
  return m;
}

/**
 * The height a section is given before it is laid out (CSS `contain-intrinsic-size`), in px: an
 * over-estimate of its height on a 390 px phone, so that a section not yet laid out never lies
 * over the next one for a tool that measures the page whole (axe, Lighthouse). Fitted on the
 * lessons of both chapters at 390 px (height ≈ 0,47 px a character + 80 a display formula + 1 000
 * a figure + 45 a block, within −33 %/+23 %), then × 1,5; a figure now counts 1 100, for the phone
 * figures that stack a plot under their stage (nlerp: 4 252 px for 4 200), 60 more a row of
 * their readout tables (lesson 16's comparison table: 3 308 px for 3 185) and 0,5 a character of
 * its controls and readouts, plus 100 px: a short run of text around one figure is mostly that
 * figure (angles-euler: 2 517 px at 360 px for 2 100 from the figure count alone); checked in
 * tests/e2e/pages.test.ts at 360, 412 and 1 280 px.
 * @param {Node[]} nodes
 */
export function heightEstimate(nodes) {
  const m = measure(nodes);
  const fit = 0.47 * m.chars + 80 * m.displays + 1100 * m.figures + 0.5 * m.figureChars + 60 * m.rows + 45 * m.blocks;
  return Math.max(500, Math.ceil((1.5 * fit + 100) / 100) * 100);
}

/**
 * The same over-estimate on a wide screen (px): the prose runs about 0,65 as tall as on a
 * phone, a figure and its readout tables no less (a wide figure beside its panel keeps its
 * height: a run of the slerp lesson, 1 545 px at 1 280 px for 1 495 from 0,65 × the phone's).
 * @param {Node[]} nodes
 */
export function wideHeightEstimate(nodes) {
  const m = measure(nodes);
  const prose = 0.47 * m.chars + 80 * m.displays + 45 * m.blocks;
  const fit = 0.65 * prose + 1100 * m.figures + 0.5 * m.figureChars + 60 * m.rows;
  return Math.max(400, Math.ceil((1.5 * fit) / 100) * 100);
}

/**
 * A section carries its estimates as `--cv-h` (px, phone) and `--cv-w` (px, wide screen),
 * which global.css turns into its `contain-intrinsic-size`.
 * A quiz, whose forms and keys weigh less than prose of the same length, takes 0,6 of it.
 * @param {import('hast').Element} section
 */
const sized = (section) => {
  const quiz = hasClass(section, 'quiz');
  const h = heightEstimate(section.children);
  section.properties.style = quiz
    ? `--cv-h: ${Math.ceil((0.6 * h) / 100) * 100}`
    : `--cv-h: ${h}; --cv-w: ${wideHeightEstimate(section.children)}`;
  return section;
};

const opens = (/** @type {Node} */ n) => n.type === 'element' && (n.tagName === 'h2' || n.tagName === 'h3');
const standsAlone = (/** @type {Node} */ n) => n.type === 'element' && n.tagName === 'section';

/**
 * The section's other names for the search (web/search-terms.mjs), after its heading: a hidden
 * paragraph (not shown, not read aloud) that Pagefind indexes with its highest weight, above the
 * headings (7 for the title, 6 for a section's heading, 1 for prose): a name given there says
 * where the notion is taught, so `yaw` finds « Trois rotations, dans un ordre »; then, weighed
 * less, the English names of the glossary's terms it teaches. None when the section has none.
 * @param {string} lesson the lesson's slug, `chapitre-2/blocage-cardan`
 * @param {Node} heading
 * @returns {import('hast').Element[]}
 */
function searchTerms(lesson, heading) {
  const id = heading.type === 'element' ? heading.properties?.id : undefined;
  if (!id) return [];
  const key = `${lesson}#${id}`;
  const own = sectionTerms(key);
  // the English names of the glossary's terms taught here, at a lower weight: « quaternion
  // logarithm » would otherwise put its section first for « quaternion »
  const all = sectionTerms(key, GLOSSARY);
  const more = { en: all.en.filter((t) => !own.en.includes(t)), fr: [] };
  /** @type {import('hast').Element[]} */
  const out = [];
  for (const [terms, weight] of /** @type {const} */ ([
    [own, '10'],
    [more, '2'],
  ])) {
    const text = termsSentence(terms);
    if (text)
      out.push({
        type: 'element',
        tagName: 'p',
        properties: { className: ['search-terms'], hidden: true, dataPagefindWeight: weight },
        children: [{ type: 'text', value: text }],
      });
  }
  return out;
}

/**
 * The lesson's HTML with its heading-led runs wrapped in `<section class="lesson-section">`;
 * what comes before the first heading stays as it is. With the lesson's slug, each section
 * also carries its other names for the search, after its heading.
 * @param {string} html
 * @param {string} [lesson]
 */
export function sectionize(html, lesson) {
  const tree = fromHtml(html, { fragment: true });
  /** @type {import('hast').RootContent[]} */
  const out = [];
  /** @type {import('hast').Element | null} */
  let current = null;
  for (const node of /** @type {Node[]} */ (tree.children)) {
    if (opens(node)) {
      current = { type: 'element', tagName: 'section', properties: { className: ['lesson-section'] }, children: [] };
      out.push(current);
    } else if (standsAlone(node)) current = null;
    if (current && !standsAlone(node)) current.children.push(node);
    else out.push(node);
  }
  for (const node of out) {
    if (node.type !== 'element' || node.tagName !== 'section') continue;
    if (lesson && opens(node.children[0])) node.children.splice(1, 0, ...searchTerms(lesson, node.children[0]));
    sized(node);
  }
  return toHtml({ type: 'root', children: out });
}
