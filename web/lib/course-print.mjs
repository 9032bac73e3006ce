// @ts-check
// A lesson's rendered HTML made into one part of the whole course on one page (/cours-complet/,
// printed to dist/maths3d-cours.pdf by scripts/course-pdf.mjs): the lesson page's own HTML, in
// its sections (sections.mjs), with
// - every id prefixed by the lesson's (`chapitre-2-slerp--au-dela-de-0-1`): two lessons share
//   heading ids (« À retenir ») and widget ids (a widget shown again in a later lesson), and the
//   references to them (`href="#…"`, `for`, `aria-labelledby`, `aria-describedby`, `headers`)
//   follow;
// - links to another lesson (`/chapitre-2/slerp/#slerp`) turned into links within the page;
// - headings two levels down (the page's h1, a chapter's h2, a lesson's h3 come first);
// - what paper cannot hold left out: speaker notes, the widgets' controls and status line, the
//   quiz (generated and graded on the spot: the self-test pages hold them), `<noscript>`.
import { fromHtml } from 'hast-util-from-html';
import { toHtml } from 'hast-util-to-html';
import { sectionize } from './sections.mjs';

/** @typedef {import('hast').Element} Element */
/** @typedef {import('hast').ElementContent} Node */

/** Classes of what the printed course leaves out. */
const DROPPED = ['notes-orateur', 'widget-controls', 'widget-status', 'quiz'];
/** Properties (hast names) that hold one or more ids. */
const ID_REFS = ['htmlFor', 'ariaLabelledBy', 'ariaDescribedBy', 'ariaControls', 'headers'];

const classes = (/** @type {Element} */ n) => [n.properties?.className ?? []].flat().map(String);

/** The prefix of a lesson's ids on the course page: `chapitre-2/slerp` → `chapitre-2-slerp`. */
export const lessonAnchor = (/** @type {string} */ slug) => slug.replace(/\//g, '-');

/** An id of a lesson's page as the course page names it. */
export const courseId = (/** @type {string} */ slug, /** @type {string} */ id) => `${lessonAnchor(slug)}--${id}`;

/**
 * The href of a link on the course page: `#x` in the lesson, or a link to any lesson
 * (`<base>chapitre-n/slug/`, with or without `#x`), becomes a link within the page; any other
 * link is kept.
 * @param {string} href
 * @param {string} slug  the lesson the link is in
 * @param {Set<string>} slugs  every lesson's slug
 * @param {string} base  the site's base path, with its final slash
 */
export function courseHref(href, slug, slugs, base) {
  if (href.startsWith('#')) return `#${courseId(slug, decodeURIComponent(href.slice(1)))}`;
  if (!href.startsWith(base)) return href;
  const m = href.slice(base.length).match(/^(chapitre-\d+\/[^/#?]+)\/(?:#(.+))?$/);
  if (!m || !slugs.has(m[1])) return href;
  return `#${m[2] ? courseId(m[1], decodeURIComponent(m[2])) : lessonAnchor(m[1])}`;
}

/**
 * Rewrites a tree in place: drops, prefixes ids, rewrites links, moves headings down.
 * @param {Element | import('hast').Root} parent
 * @param {(id: string) => string} rename
 * @param {(href: string) => string} relink
 */
function rewrite(parent, rename, relink) {
  parent.children = /** @type {Node[]} */ (parent.children).filter(
    (n) => n.type !== 'element' || (n.tagName !== 'noscript' && !classes(n).some((c) => DROPPED.includes(c))),
  );
  for (const n of parent.children) {
    if (n.type !== 'element') continue;
    const p = n.properties;
    if (typeof p.id === 'string') p.id = rename(p.id);
    for (const key of ID_REFS) {
      const v = p[key];
      if (Array.isArray(v)) p[key] = v.map((id) => rename(String(id)));
      else if (typeof v === 'string') p[key] = v.split(/\s+/).map(rename).join(' ');
    }
    if (n.tagName === 'a' && typeof p.href === 'string') p.href = relink(p.href);
    const level = /^h([2-4])$/.exec(n.tagName);
    if (level) n.tagName = `h${Number(level[1]) + 2}`;
    rewrite(n, rename, relink);
  }
}

/**
 * The lesson's HTML as a part of the course page (see the header).
 * @param {string} html  the lesson's rendered HTML (`lesson.rendered.html`)
 * @param {string} slug  the lesson's slug (`chapitre-2/slerp`)
 * @param {Set<string>} slugs  every lesson's slug
 * @param {string} base  the site's base path, with its final slash
 */
export function printedLesson(html, slug, slugs, base) {
  const tree = fromHtml(sectionize(html), { fragment: true });
  rewrite(
    tree,
    (id) => courseId(slug, id),
    (href) => courseHref(href, slug, slugs, base),
  );
  return toHtml(tree);
}
