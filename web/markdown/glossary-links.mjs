// @ts-check
// rehype step: in each lesson, the first occurrence of every glossary term (web/glossary.mjs,
// its `forms`) in the prose becomes a discreet link to /glossaire/#<id>. Whole words only, the
// first letter in either case (a sentence may begin with the term), the longest form first
// (« produit scalaire » before « produit »…). Never inside a heading, a link, code, math, a
// block's title (« À retenir »…), the speaker notes, a figure or widget (raw HTML at this stage:
// widgets, figures and the quiz are written by remark plugins as raw HTML, which this step never
// enters). Runs before KaTeX: math is still `code.language-math` here, skipped as code.
import { GLOSSARY } from '../glossary.mjs';

/**
 * @typedef {import('hast').Root} Root
 * @typedef {import('hast').Element} Element
 * @typedef {import('hast').ElementContent} Content
 * @typedef {import('hast').Text} Text
 * @typedef {{ id: string, forms: string[], not?: string[] }} Term
 */

const SKIPPED_TAGS = new Set([
  'a',
  'h1',
  'h2',
  'h3',
  'h4',
  'h5',
  'h6',
  'code',
  'pre',
  'script',
  'style',
  'svg',
  'math',
  'kbd',
  'abbr',
  'sup',
  'sub',
  'button',
  'figure',
]);
const SKIPPED_CLASSES = [
  'katex',
  'katex-display',
  'math',
  'math-inline',
  'math-display',
  'notes-orateur',
  'bloc-titre',
  'widget',
  'quiz',
  'saut-diapo',
];

/** A letter, digit or joiner: what may not touch a matched word on either side. */
const WORD = '[\\p{L}\\p{N}_\\-]';

const escapeRegex = (/** @type {string} */ s) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

/** A form as a pattern: its first letter in either case, apostrophes ’ or '. */
function formPattern(/** @type {string} */ form) {
  const first = form[0];
  const head = first.toLowerCase() !== first.toUpperCase() ? `[${first.toLowerCase()}${first.toUpperCase()}]` : escapeRegex(first);
  return head + escapeRegex(form.slice(1)).replace(/[’']/g, "[’']");
}

/**
 * The matcher of the terms not yet linked: one regex, longest phrases first, each alternative a
 * named group, `t<index>_<k>` for a form of the term at that index, `x<index>_<k>` for one of its
 * exclusions (`not`: a phrase that holds a form in another sense, « degrés de liberté »), which
 * is matched only to be passed over.
 * @param {Term[]} terms
 */
export function termMatcher(terms) {
  const phrases = terms
    .flatMap((t, i) => [...t.forms.map((f) => ({ f, g: `t${i}` })), ...(t.not ?? []).map((f) => ({ f, g: `x${i}` }))])
    .sort((a, b) => b.f.length - a.f.length);
  if (!phrases.length) return null;
  const alts = phrases.map(({ f, g }, k) => `(?<${g}_${k}>${formPattern(f)})`);
  return new RegExp(`(?<!${WORD})(?:${alts.join('|')})(?!${WORD})`, 'u');
}

/** What a match of termMatcher found: the term's index in its list, and whether to link it. */
function matched(/** @type {RegExpExecArray} */ m) {
  const name = Object.entries(m.groups ?? {}).find(([, v]) => v !== undefined)?.[0] ?? '';
  return { index: Number(name.slice(1).split('_')[0]), link: name.startsWith('t') };
}

const classesOf = (/** @type {Element} */ e) => [e.properties?.className ?? []].flat().map(String);
const skipped = (/** @type {Element} */ e) => SKIPPED_TAGS.has(e.tagName) || classesOf(e).some((c) => SKIPPED_CLASSES.includes(c));

/**
 * Links, in `tree`, the first occurrence of each term to `${href}#<id>`; returns the ids linked,
 * in order.
 * @param {Root | Element} tree
 * @param {Term[]} terms
 * @param {string} href the glossary page's URL, base path included
 */
export function linkFirstUses(tree, terms, href) {
  /** @type {string[]} */
  const linked = [];
  let remaining = [...terms];
  let matcher = termMatcher(remaining);

  /** @param {Text} node @returns {Content[]} */
  function split(node) {
    /** @type {Content[]} */
    const out = [];
    let text = node.value;
    let kept = '';
    for (let m = matcher?.exec(text); m; m = matcher?.exec(text)) {
      const { index, link } = matched(m);
      if (!link) {
        // an excluded phrase: kept as text, the search goes on after it
        kept += text.slice(0, m.index + m[0].length);
        text = text.slice(m.index + m[0].length);
        continue;
      }
      const term = remaining[index];
      if (kept || m.index > 0) out.push({ type: 'text', value: kept + text.slice(0, m.index) });
      kept = '';
      out.push({
        type: 'element',
        tagName: 'a',
        properties: { href: `${href}#${term.id}`, className: ['lien-glossaire'] },
        children: [{ type: 'text', value: m[0] }],
      });
      text = text.slice(m.index + m[0].length);
      linked.push(term.id);
      remaining = remaining.filter((t) => t !== term);
      matcher = termMatcher(remaining);
    }
    if (kept || text) out.push({ type: 'text', value: kept + text });
    return out;
  }

  /** @param {Root | Element} parent */
  function walk(parent) {
    /** @type {Content[]} */
    const children = [];
    for (const child of /** @type {Content[]} */ (parent.children)) {
      if (child.type === 'text' && matcher) children.push(...split(child));
      else {
        if (child.type === 'element' && !skipped(child)) walk(child);
        children.push(child);
      }
    }
    parent.children = children;
  }

  walk(tree);
  return linked;
}

/**
 * The rehype plugin: links the first use of each glossary term in a lesson (a Markdown file of
 * the lessons' folder; the site's own Markdown pages under web/ are left alone).
 * @param {{ base?: string }} [options]
 */
export function rehypeGlossaryLinks({ base = '/' } = {}) {
  const href = `${base.endsWith('/') ? base : `${base}/`}glossaire/`;
  return (/** @type {Root} */ tree, /** @type {{ path?: string }} */ vfile) => {
    if (vfile.path?.split(/[\\/]/).includes('web')) return;
    linkFirstUses(tree, GLOSSARY, href);
  };
}
