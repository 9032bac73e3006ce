// @ts-check
// A lesson page's text in sections: each `##` or `###` heading opens a <section> that runs to
// the next one (a quiz's own <section> stands alone). The browser then lays out and paints only
// the sections near the screen (global.css: content-visibility), which keeps a long lesson light
// on a phone. The slides cut the same rendered HTML without these sections (web/slides/split.mjs).
import { fromHtml } from 'hast-util-from-html';
import { toHtml } from 'hast-util-to-html';

/** @typedef {import('hast').ElementContent} Node */

const opens = (/** @type {Node} */ n) => n.type === 'element' && (n.tagName === 'h2' || n.tagName === 'h3');
const standsAlone = (/** @type {Node} */ n) => n.type === 'element' && n.tagName === 'section';

/**
 * The lesson's HTML with its heading-led runs wrapped in `<section class="lesson-section">`;
 * what comes before the first heading stays as it is.
 * @param {string} html
 */
export function sectionize(html) {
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
  return toHtml({ type: 'root', children: out });
}
