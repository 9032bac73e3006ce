// @ts-check
// A lesson's slides, cut from the lesson's own rendered HTML (one source for reading and for
// projecting). The rules, in order:
// - slide 1 is the title slide (the lesson's title, chapter and summary);
// - a new slide starts at every `##` and `###` heading, and at a `::diapo` marker;
// - a widget is always alone on its slide (with its caption): a slide holds at most one;
// - a `:::verifiez` question gets its own slide (a question put to the room);
// - a slide whose estimated height would pass the stage's goes on in a continuation slide
//   (« titre (suite) »): the estimate is deliberately coarse, the slide view shrinks the type
//   of a slide that still overflows, so nothing is ever cut off;
// - `:::notes` blocks leave the slide's body and become the notes of the slide they are on.
// The cut depends only on the lesson's text, so slide numbers (the `#<n>` of a link) are the
// same on every machine.
import { fromHtml } from 'hast-util-from-html';
import { toHtml } from 'hast-util-to-html';
import { toText } from 'hast-util-to-text';

/**
 * @typedef {import('hast').Element} Element
 * @typedef {import('hast').ElementContent} Node
 * @typedef {'titre' | 'contenu' | 'figure' | 'question'} SlideKind
 * @typedef {{
 *   n: number,
 *   kind: SlideKind,
 *   title: string,
 *   kicker: string,
 *   anchor: string | null,
 *   continued: boolean,
 *   html: string,
 *   notesHtml: string,
 *   widget: string | null,
 *   widgetId: string | null,
 * }} Slide
 */

/** The stage's text budget, in lines of body text (24 px type on a 1280 × 720 stage). */
export const LINES_PER_SLIDE = 12;
/** Characters of body text per line across the full stage. */
const CHARS_PER_LINE = 92;

const classes = (/** @type {Node} */ n) => (n.type === 'element' ? /** @type {string[]} */ (n.properties?.className ?? []) : []);
const isEl = (/** @type {Node} */ n, /** @type {string} */ tag) => n.type === 'element' && n.tagName === tag;
const hasClass = (/** @type {Node} */ n, /** @type {string} */ c) => classes(n).includes(c);

/**
 * The text a reader sees in a node: KaTeX counted by its TeX source, shortened.
 * @param {Node} node
 * @returns {number}
 */
function visibleLength(node) {
  if (node.type === 'text') return node.value.replace(/\s+/g, ' ').length;
  if (node.type !== 'element') return 0;
  if (hasClass(node, 'katex')) {
    const tex = toText(node).length;
    return Math.ceil(tex * 0.35);
  }
  return node.children.reduce((s, c) => s + visibleLength(/** @type {Node} */ (c)), 0);
}

/** Lines of a run of text across a given share of the stage's width. */
const textLines = (/** @type {number} */ chars, width = 1) => Math.max(1, Math.ceil(chars / (CHARS_PER_LINE * width)));

/**
 * The estimated height of a block, in body lines.
 * @param {Node} node
 * @returns {number}
 */
export function blockLines(node) {
  if (node.type === 'text') return node.value.trim() ? textLines(node.value.length) : 0;
  if (node.type !== 'element') return 0;
  if (hasClass(node, 'katex-display')) {
    const tex = toText(node);
    const tall = /\\frac|\\begin|\\sum|\\int|\\left|\\big/.test(tex);
    const rows = (tex.match(/\\\\/g) ?? []).length;
    return (tall ? 3 : 2) + rows * 1.4;
  }
  switch (node.tagName) {
    case 'p':
      return textLines(visibleLength(node)) + 0.5;
    case 'ul':
    case 'ol':
      return node.children.filter((c) => isEl(c, 'li')).reduce((s, li) => s + textLines(visibleLength(li), 0.94) + 0.25, 0.5);
    case 'table':
      return 1.6 * toHtml(node).split('<tr').length;
    case 'figure':
      return 10;
    case 'aside':
    case 'div':
    case 'details':
    case 'blockquote':
      return 1.8 + node.children.reduce((s, c) => s + blockLines(c) * 1.05, 0);
    case 'summary':
      return 1.2;
    default:
      return textLines(visibleLength(node));
  }
}

/** Calls `fn` on every element under `node`, in document order. */
function visitElements(/** @type {Element} */ node, /** @type {(el: Element) => void} */ fn) {
  for (const c of node.children) {
    if (c.type !== 'element') continue;
    fn(c);
    visitElements(c, fn);
  }
}

/** The first element under `node` with the class `name`, or undefined. */
function findClass(/** @type {Element} */ node, /** @type {string} */ name) {
  /** @type {Element | undefined} */
  let found;
  visitElements(node, (el) => {
    if (!found && hasClass(el, name)) found = el;
  });
  return found;
}

/** A block of running text (not a heading, a marker, notes, a widget or a question). */
const isText = (/** @type {Node} */ n) =>
  !(
    (n.type === 'element' && (n.tagName === 'h2' || n.tagName === 'h3')) ||
    hasClass(n, 'saut-diapo') ||
    hasClass(n, 'notes-orateur') ||
    (isEl(n, 'figure') && hasClass(n, 'widget')) ||
    hasClass(n, 'bloc-verifiez')
  );

/**
 * Whether `b` must stay on the slide of `a`, just before it: a paragraph that announces what
 * follows (ends with « : » or a comma, or with no final point), a formula after a paragraph, a
 * sentence that goes on (starts in lower case: « où… », « et… »).
 * @param {Node} a
 * @param {Node} b
 */
function bound(a, b) {
  if (!isText(a) || !isText(b)) return false;
  const end = a.type === 'element' && !hasClass(a, 'katex-display') ? toText(a).trim() : '';
  if (end && !/[.!?…»)\]]$/.test(end)) return true;
  if (hasClass(b, 'katex-display') && isEl(a, 'p')) return true;
  return isEl(b, 'p') && /^[a-zà-ÿœ]/.test(toText(/** @type {Element} */ (b)).trim());
}

/** The height of block i and of the blocks bound to it, in body lines. */
function groupLines(/** @type {Node[]} */ blocks, /** @type {number} */ i) {
  let lines = blockLines(blocks[i]);
  for (let j = i; j + 1 < blocks.length && bound(blocks[j], blocks[j + 1]); j++) lines += blockLines(blocks[j + 1]);
  return lines;
}

/** A highlighted block without its title paragraph. */
function withoutTitle(/** @type {Element} */ block) {
  return { ...block, children: block.children.filter((c) => !hasClass(/** @type {Node} */ (c), 'bloc-titre')) };
}

/** The title of a highlighted block (its `.bloc-titre` paragraph), or null. */
function blockLabel(/** @type {Node} */ node) {
  if (node.type !== 'element') return null;
  const t = node.children.find((c) => hasClass(/** @type {Node} */ (c), 'bloc-titre'));
  return t ? toText(/** @type {Element} */ (t)).trim() : null;
}

/**
 * A block too tall for one slide, cut where it can be: a list between its items (a numbered
 * list goes on at the right number), a highlighted block between its paragraphs (each part
 * keeps the block's frame and title, « (suite) » after the first). Other blocks stay whole.
 * @param {Node} node
 * @returns {Node[]}
 */
function pieces(node) {
  if (node.type !== 'element' || blockLines(node) <= LINES_PER_SLIDE) return [node];
  if (node.tagName === 'ul' || node.tagName === 'ol') {
    const items = node.children.filter((c) => isEl(/** @type {Node} */ (c), 'li'));
    const start = Number(node.properties?.start ?? 1);
    let done = 0;
    return chunks(items, LINES_PER_SLIDE - 0.5).map((part) => {
      const el = { ...node, children: part, properties: { ...node.properties } };
      if (node.tagName === 'ol' && done > 0) el.properties.start = start + done;
      done += part.length;
      return el;
    });
  }
  if (node.tagName === 'aside' && hasClass(node, 'bloc') && !hasClass(node, 'bloc-verifiez')) {
    const [title, ...rest] = node.children;
    if (!hasClass(/** @type {Node} */ (title), 'bloc-titre')) return [node];
    const label = toText(/** @type {Element} */ (title)).trim();
    const body = rest.filter((c) => c.type === 'element');
    return chunks(body, LINES_PER_SLIDE - 1.8).map((part, i) => ({
      ...node,
      children: [i === 0 ? title : { .../** @type {Element} */ (title), children: [{ type: 'text', value: `${label} (suite)` }] }, ...part],
    }));
  }
  return [node];
}

/**
 * Consecutive runs of nodes whose estimated heights stay within `budget` lines, packed by
 * groups of bound nodes (a lead-in with its formula, see `bound`); a group taller than the
 * budget is packed node by node, and a node taller than it is a run of its own.
 * @param {import('hast').ElementContent[]} nodes
 * @param {number} budget
 */
function chunks(nodes, budget) {
  /** @type {import('hast').ElementContent[][]} */
  const groups = [];
  for (const [k, n] of nodes.entries()) {
    if (k > 0 && bound(/** @type {Node} */ (nodes[k - 1]), /** @type {Node} */ (n))) groups[groups.length - 1].push(n);
    else groups.push([n]);
  }
  const height = (/** @type {import('hast').ElementContent[]} */ g) => g.reduce((s, n) => s + blockLines(/** @type {Node} */ (n)), 0);
  /** @type {import('hast').ElementContent[][]} */
  const out = [];
  let run = /** @type {import('hast').ElementContent[]} */ ([]);
  let used = 0;
  const push = (/** @type {import('hast').ElementContent} */ n, /** @type {number} */ h) => {
    if (run.length && used + h > budget) {
      out.push(run);
      run = [];
      used = 0;
    }
    run.push(n);
    used += h;
  };
  for (const g of groups) {
    const h = height(g);
    if (h <= budget && run.length && used + h > budget) {
      out.push(run);
      run = [];
      used = 0;
    }
    for (const n of g) push(n, blockLines(/** @type {Node} */ (n)));
  }
  if (run.length) out.push(run);
  return out;
}

/** Ids must stay unique in a page that shows slides twice (the presenter's preview): none here are touched. */
function htmlOf(/** @type {Node[]} */ nodes) {
  return toHtml({ type: 'root', children: nodes });
}

/**
 * Cuts a lesson into slides.
 * @param {{ html: string, title: string, summary: string, chapter: string, lessonHref?: string }} lesson
 *   html: the lesson's rendered HTML (`lesson.rendered.html`); chapter: « Chapitre 2 : … »;
 *   lessonHref: the lesson page's URL (the quiz slide links to its exercises there)
 * @returns {Slide[]}
 */
export function splitLesson({ html, title, summary, chapter, lessonHref = '../' }) {
  const root = fromHtml(html, { fragment: true });
  const blocks = /** @type {Node[]} */ (root.children).filter((n) => n.type === 'element' || (n.type === 'text' && n.value.trim()));

  /** @type {Slide[]} */
  const slides = [];
  /** @type {{ kind: SlideKind, title: string, kicker: string, anchor: string | null, continued: boolean, body: Node[], notes: Node[], lines: number, widget: string | null, widgetId: string | null }} */
  let cur = {
    kind: 'titre',
    title,
    kicker: chapter,
    anchor: null,
    continued: false,
    body: [],
    notes: [],
    lines: 0,
    widget: null,
    widgetId: null,
  };
  if (summary)
    cur.body.push({
      type: 'element',
      tagName: 'p',
      properties: { className: ['slide-summary'] },
      children: [{ type: 'text', value: summary }],
    });
  let section = { title, kicker: '', anchor: /** @type {string | null} */ (null) };
  /** the title of the current `##` (the kicker of its `###` slides) */
  let h2 = '';

  const flush = () => {
    if (cur.kind !== 'titre' && cur.body.length === 0) {
      // notes with no body of their own (right after a heading, before a figure) stay on the slide they follow
      if (cur.notes.length) {
        if (slides.length) slides[slides.length - 1].notesHtml += htmlOf(cur.notes);
        else pendingNotes.push(...cur.notes);
      }
      return;
    }
    slides.push({
      n: slides.length + 1,
      kind: cur.kind,
      title: cur.title,
      kicker: cur.kicker,
      anchor: cur.anchor,
      continued: cur.continued,
      html: htmlOf(cur.body),
      notesHtml: htmlOf(cur.notes),
      widget: cur.widget,
      widgetId: cur.widgetId,
    });
  };
  /** @type {Node[]} notes met before any slide could take them */
  const pendingNotes = [];
  /** starts a new slide under the current section; `continued` when it goes on from the last one */
  const open = (/** @type {SlideKind} */ kind, continued = false) => {
    flush();
    cur = {
      kind,
      title: section.title,
      kicker: section.kicker,
      anchor: continued ? null : section.anchor,
      continued,
      body: [],
      notes: [],
      lines: 0,
      widget: null,
      widgetId: null,
    };
  };

  /** A « Testez-vous » slide: the quiz's exercises by title, each linked to the lesson's page. */
  const flushQuiz = (/** @type {Element} */ quiz) => {
    const h2 = quiz.children.find((c) => isEl(/** @type {Node} */ (c), 'h2'));
    section = {
      title: h2 ? toText(/** @type {Element} */ (h2)).trim() : 'Testez-vous',
      kicker: '',
      anchor: /** @type {string | undefined} */ (/** @type {Element | undefined} */ (h2)?.properties?.id) ?? null,
    };
    open('question');
    /** @type {import('hast').ElementContent[]} */
    const items = [];
    visitElements(quiz, (el) => {
      if (el.tagName !== 'article' || !hasClass(el, 'exercise')) return;
      const title = el.children.find((c) => hasClass(/** @type {Node} */ (c), 'exercise-title')) ?? findClass(el, 'exercise-title');
      const text = title ? toText(/** @type {Element} */ (title)).trim() : '';
      if (!text) return;
      items.push({
        type: 'element',
        tagName: 'li',
        properties: {},
        children: [
          {
            type: 'element',
            tagName: 'a',
            properties: { href: `${lessonHref}#${el.properties.id}` },
            children: [{ type: 'text', value: text }],
          },
        ],
      });
    });
    cur.body.push(
      {
        type: 'element',
        tagName: 'p',
        properties: {},
        children: [{ type: 'text', value: 'Chacun les fait sur la page de la leçon, à son rythme\u00a0:' }],
      },
      { type: 'element', tagName: 'ul', properties: {}, children: items },
    );
    cur.lines = Infinity;
  };

  for (let i = 0; i < blocks.length; i++) {
    const node = blocks[i];
    if (node.type === 'element' && (node.tagName === 'h2' || node.tagName === 'h3')) {
      const text = toText(node).trim();
      if (node.tagName === 'h2') h2 = text;
      section = {
        title: text,
        kicker: node.tagName === 'h3' ? h2 : '',
        anchor: /** @type {string | undefined} */ (node.properties?.id) ?? null,
      };
      open('contenu');
      continue;
    }
    if (hasClass(node, 'saut-diapo')) {
      open('contenu', cur.body.length > 0);
      continue;
    }
    if (hasClass(node, 'notes-orateur')) {
      cur.notes.push(node);
      continue;
    }
    if (isEl(node, 'figure') && hasClass(node, 'widget')) {
      if (cur.body.length || cur.kind === 'titre') open('figure', cur.kind !== 'titre' && cur.body.length > 0);
      else cur.kind = 'figure';
      cur.body.push(node);
      const props = /** @type {Element} */ (node).properties;
      cur.widget = /** @type {string} */ (props.dataInstance ?? null);
      cur.widgetId = /** @type {string} */ (props.dataWidget ?? null);
      cur.lines = Infinity; // whatever follows goes on the next slide
      continue;
    }
    if (isEl(node, 'section') && hasClass(node, 'quiz')) {
      // the lesson's quiz is answered on the lesson's page, by each student: the slide lists it
      flushQuiz(/** @type {Element} */ (node));
      continue;
    }
    if (hasClass(node, 'bloc-verifiez')) {
      open('question');
      cur.title = 'Vérifiez-vous';
      cur.anchor = null;
      cur.body.push(node);
      cur.lines = Infinity;
      continue;
    }
    // a lead-in, its formula and the sentence that explains it go on one slide when they fit
    if (cur.body.length > 0 && cur.kind === 'contenu' && !(i > 0 && bound(blocks[i - 1], node))) {
      const together = groupLines(blocks, i);
      if (together <= LINES_PER_SLIDE && cur.lines + together > LINES_PER_SLIDE) open('contenu', true);
    }
    for (const piece of pieces(node)) {
      const lines = blockLines(piece);
      if (cur.kind === 'titre' || cur.kind === 'question' || (cur.body.length > 0 && cur.lines + lines > LINES_PER_SLIDE)) {
        open('contenu', cur.kind !== 'titre');
      }
      // a highlighted block that opens a slide names it (« À retenir », « Piège »), under its section
      const label = cur.body.length === 0 && hasClass(piece, 'bloc') ? blockLabel(piece) : null;
      if (label) {
        cur.kicker = section.title;
        cur.title = label;
        cur.continued = false;
        cur.anchor = section.anchor;
      }
      // the slide's title says the block's: the block keeps its frame, not a second title
      cur.body.push(label ? withoutTitle(/** @type {Element} */ (piece)) : piece);
      cur.lines += lines;
    }
  }
  flush();
  if (pendingNotes.length && slides.length) slides[0].notesHtml = htmlOf(pendingNotes) + slides[0].notesHtml;
  return slides;
}
