// The prose of a built page, as the French checkers (hunspell, grammalecte) should read it:
// one paragraph per block element (the Piège, Exemple… blocks and the speaker notes included),
// each formula (and each passage marked as another language) replaced by a neutral token, no code, no figures, no widget internals (its
// caption stays), no navigation.
import fs from 'node:fs';
import path from 'node:path';
import { fromHtml } from 'hast-util-from-html';
import type { Element, Nodes, Root } from 'hast';
import { dist } from './lessons';

/** What a formula becomes in the prose: a word the checkers accept in any grammatical role. */
export const FORMULA = 'x';

const BLOCKS = new Set([
  'p',
  'li',
  'h1',
  'h2',
  'h3',
  'h4',
  'h5',
  'h6',
  'td',
  'th',
  'figcaption',
  'summary',
  'dt',
  'dd',
  'blockquote',
  'caption',
]);
const SKIPPED = new Set([
  'script',
  'style',
  'svg',
  'math',
  'code',
  'pre',
  'nav',
  'template',
  'noscript',
  'button',
  'input',
  'select',
  'output',
]);
// `search-terms`: a section's other names for the search, hidden, a list of words (English among them), not prose
const SKIPPED_CLASSES = ['search-terms', 'widget-body', 'widget-status', 'widget-note', 'toc', 'breadcrumbs', 'lesson-nav', 'skip-link'];

function classes(e: Element): string[] {
  const c = e.properties?.className;
  return Array.isArray(c) ? c.map(String) : [];
}

function walk(node: Nodes, out: string[], current: { text: string }): void {
  if (node.type === 'text') {
    current.text += node.value;
    return;
  }
  if (node.type !== 'element' && node.type !== 'root') return;
  if (node.type === 'element') {
    const cls = classes(node);
    if (cls.includes('katex-display')) {
      flush(out, current);
      out.push(FORMULA);
      return;
    }
    if (cls.includes('katex')) {
      current.text += FORMULA;
      return;
    }
    if (SKIPPED.has(node.tagName) || cls.some((c) => SKIPPED_CLASSES.includes(c))) return;
    // text marked as another language (the glossary's English names) is not French prose:
    // the checkers see the neutral token in its place
    const lang = node.properties?.lang;
    if (typeof lang === 'string' && !lang.startsWith('fr')) {
      current.text += FORMULA;
      return;
    }
    if (node.tagName === 'br') current.text += ' ';
  }
  const block = node.type === 'element' && BLOCKS.has(node.tagName);
  if (block) flush(out, current);
  for (const child of node.children) walk(child as Nodes, out, current);
  if (block) flush(out, current);
}

function flush(out: string[], current: { text: string }): void {
  const t = current.text.replace(/[ \t\n\r]+/g, ' ').trim();
  if (t) out.push(t);
  current.text = '';
}

function find(node: Nodes, test: (e: Element) => boolean): Element | undefined {
  if (node.type === 'element' && test(node)) return node;
  if (node.type !== 'element' && node.type !== 'root') return undefined;
  for (const c of node.children) {
    const f = find(c as Nodes, test);
    if (f) return f;
  }
  return undefined;
}

/** The paragraphs of a page's main text (the lesson's article, else `<main>`). */
export function pageParagraphs(html: string): string[] {
  const tree: Root = fromHtml(html);
  const article = find(tree, (e) => e.tagName === 'article') ?? find(tree, (e) => e.tagName === 'main') ?? tree;
  const out: string[] = [];
  const current = { text: '' };
  walk(article, out, current);
  flush(out, current);
  return out;
}

/** The paragraphs of a built page, by its path inside dist/. */
export function builtPageParagraphs(page: string): string[] {
  return pageParagraphs(fs.readFileSync(path.join(dist, page), 'utf8'));
}
