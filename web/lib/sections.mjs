// @ts-check
// A lesson page's text in sections: each `##` or `###` heading opens a <section> that runs to
// the next one (a quiz's own <section> stands alone). The browser then lays out and paints only
// the sections near the screen (global.css: content-visibility), which keeps a long lesson light
// on a phone. The slides cut the same rendered HTML without these sections (web/slides/split.mjs).
import { fromHtml } from 'hast-util-from-html';
import { toHtml } from 'hast-util-to-html';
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
function measure(nodes, m = { chars: 0, displays: 0, figures: 0, blocks: 0, rows: 0 }) {
  for (const n of nodes) {
    if (n.type === 'text') m.chars += n.value.replace(/\s+/g, ' ').length;
    if (n.type !== 'element' || hasClass(n, 'notes-orateur')) continue;
    if (hasClass(n, 'katex-display')) m.displays++;
    else if (n.tagName === 'figure') {
      m.figures++;
      m.rows += tableRows(n.children);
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
 * figures that stack a plot under their stage (nlerp: 4 252 px for 4 200), and 60 more a row of
 * their readout tables (lesson 16's comparison table: 3 308 px for 3 185); checked in
 * tests/e2e/pages.test.ts.
 * @param {Node[]} nodes
 */
export function heightEstimate(nodes) {
  const m = measure(nodes);
  const fit = 0.47 * m.chars + 80 * m.displays + 1100 * m.figures + 60 * m.rows + 45 * m.blocks;
  return Math.max(500, Math.ceil((1.5 * fit) / 100) * 100);
}

/**
 * A section carries its estimate as `--cv-h` (px, phone), which global.css turns into its
 * `contain-intrinsic-size` (× 0,65 on a wide screen, where the text runs about half as tall).
 * A quiz, whose forms and keys weigh less than prose of the same length, takes 0,6 of it.
 * @param {import('hast').Element} section
 */
const sized = (section) => {
  const quiz = hasClass(section, 'quiz');
  const h = heightEstimate(section.children);
  section.properties.style = `--cv-h: ${quiz ? Math.ceil((0.6 * h) / 100) * 100 : h}`;
  return section;
};

const opens = (/** @type {Node} */ n) => n.type === 'element' && (n.tagName === 'h2' || n.tagName === 'h3');
const standsAlone = (/** @type {Node} */ n) => n.type === 'element' && n.tagName === 'section';

/**
 * The section's other names for the search (web/search-terms.mjs), after its heading: a hidden
 * paragraph (not shown, not read aloud) that Pagefind indexes with its highest weight, above the
 * headings (7 for the title, 6 for a section's heading, 1 for prose): a name given there says
 * where the notion is taught, so `yaw` finds « Trois rotations, dans un ordre ». Null when the
 * section has none.
 * @param {string} lesson the lesson's slug, `chapitre-2/blocage-cardan`
 * @param {Node} heading
 * @returns {import('hast').Element | null}
 */
function searchTerms(lesson, heading) {
  const id = heading.type === 'element' ? heading.properties?.id : undefined;
  // with the glossary (task G, web/glossary.mjs): sectionTerms(key, GLOSSARY)
  const text = id ? termsSentence(sectionTerms(`${lesson}#${id}`)) : '';
  if (!text) return null;
  return {
    type: 'element',
    tagName: 'p',
    properties: { className: ['search-terms'], hidden: true, dataPagefindWeight: '10' },
    children: [{ type: 'text', value: text }],
  };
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
    sized(node);
    const terms = lesson && opens(node.children[0]) ? searchTerms(lesson, node.children[0]) : null;
    if (terms) node.children.splice(1, 0, terms);
  }
  return toHtml({ type: 'root', children: out });
}
