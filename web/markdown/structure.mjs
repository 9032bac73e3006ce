// @ts-check
// remark plugins for the structure of a lesson:
// - `## Titre {#topic-id}` gives a heading a stable id (the topic's), checked against the list;
// - `:::piege`, `:::retenir`, `:::exemple[Titre]`, `:::definition`, `:::erratum` make the
//   course's highlighted blocks;
// - `:::notes` holds the instructor's speaker notes: hidden in reading mode, listed in the
//   presenter window of the slides (web/slides/); `::diapo` forces a new slide there;
// - `:::verifiez[Question]` is a self-check: the question shown, the answer (the block's body)
//   folded in a <details> that the reader opens, and that prints open;
// - punctuation right after inline math (« $x$, ») stays on the math's line;
// - root-relative links `/chapitre-2/…` get the site's base path;
// - raw HTML written in a lesson is refused, but for a few inline tags.
import { visit } from 'unist-util-visit';
import { TOPIC_IDS } from '../topics.mjs';

/**
 * @typedef {import('mdast').Root} Root
 * @typedef {import('mdast').Paragraph} Paragraph
 * @typedef {import('mdast-util-directive').ContainerDirective} ContainerDirective
 * @typedef {import('mdast-util-math').InlineMath} InlineMath  (also registers remark-math's nodes)
 * @typedef {import('vfile').VFile} VFile
 * @typedef {(tree: Root, vfile: VFile) => void} Transformer
 * @typedef {{ type: string, data?: import('mdast').Data, children: import('unist').Node[] }} Custom  a node of this module's own type (mathGlue, selfCheckAnswer), rendered through data.hName
 * @typedef {{ children: (import('mdast').RootContent | Custom)[] }} Rewritten  a parent given such nodes
 * @typedef {{ type: string, value?: string }} Inline  a phrasing node, read for its text (`value`: literals only)
 */

// :::figure is handled apart (a figure with a caption, not a highlighted block)
/** @type {Record<string, string>} */
const BLOCKS = {
  piege: 'Piège',
  retenir: 'À retenir',
  exemple: 'Exemple',
  definition: 'Définition',
  erratum: 'Erratum du diaporama',
};

const ALLOWED_HTML = /^<\/?(kbd|sup|sub|br|abbr(\s+title="[^"<>]*")?)\s*\/?>$/i;

/**
 * @param {VFile} vfile
 * @param {import('unist').Node} node
 * @param {string} message
 * @returns {never}
 */
function fail(vfile, node, message) {
  const line = node.position?.start?.line;
  throw new Error(`${vfile.path}${line ? `:${line}` : ''} : ${message}`);
}

/**
 * `{#id}` at the end of a heading: its id, which must be a topic id.
 * @returns {Transformer}
 */
export function remarkHeadingIds() {
  return (tree, vfile) => {
    visit(tree, 'heading', (node) => {
      const last = node.children[node.children.length - 1];
      if (last?.type !== 'text') return;
      const m = last.value.match(/\s*\{#([a-z0-9-]+)\}\s*$/);
      if (!m) return;
      if (!TOPIC_IDS.includes(m[1])) fail(vfile, node, `identifiant de section inconnu « ${m[1]} » (voir web/topics.mjs)`);
      last.value = last.value.slice(0, m.index);
      node.data = { ...node.data, hProperties: { ...node.data?.hProperties, id: m[1] } };
    });
  };
}

/**
 * The course's blocks, from container directives.
 * @returns {Transformer}
 */
export function remarkBlocks() {
  return (tree, vfile) => {
    visit(tree, 'containerDirective', (node) => {
      if (node.name === 'figure') {
        // :::figure[Légende] around an image: a figure with its caption
        const label = /** @type {Paragraph | undefined} */ (node.children[0])?.data?.directiveLabel
          ? /** @type {Paragraph} */ (node.children.shift())
          : null;
        node.data = { hName: 'figure', hProperties: { className: ['figure'] } };
        if (label) node.children.push({ type: 'paragraph', data: { hName: 'figcaption' }, children: label.children });
        return;
      }
      if (node.name === 'verifiez') return selfCheck(vfile, node);
      if (node.name === 'notes') return speakerNotes(vfile, node);
      const title = BLOCKS[node.name];
      if (!title) fail(vfile, node, `bloc inconnu « :::${node.name} » (blocs : ${Object.keys(BLOCKS).join(', ')})`);
      let label = title;
      if (/** @type {Paragraph | undefined} */ (node.children[0])?.data?.directiveLabel) {
        const l = /** @type {Paragraph} */ (node.children.shift());
        label = `${title}${'\u00a0'}: ${l.children.map((/** @type {Inline} */ c) => c.value ?? '').join('')}`;
      }
      node.data = { hName: 'aside', hProperties: { className: ['bloc', `bloc-${node.name}`] } };
      node.children.unshift({
        type: 'paragraph',
        data: { hProperties: { className: ['bloc-titre'] } },
        children: [{ type: 'text', value: label }],
      });
    });
    bindMathPunctuation(tree);
    visit(tree, 'leafDirective', (node) => {
      if (node.name !== 'diapo') return;
      if (node.children.length || Object.keys(node.attributes ?? {}).length)
        fail(vfile, node, '« ::diapo » s’écrit seul sur sa ligne, sans texte ni attribut');
      node.data = { hName: 'div', hProperties: { className: ['saut-diapo'], hidden: true } };
    });
    visit(tree, 'textDirective', (node, index, parent) => {
      // a stray `:mot` in French text (« Note:x ») is text, not a directive
      const text = `:${node.name}${node.children.length ? `[${node.children.map((/** @type {Inline} */ c) => c.value ?? '').join('')}]` : ''}`;
      // a text directive is never the root: it has a parent and an index
      /** @type {import('mdast').Parent} */ (parent).children.splice(/** @type {number} */ (index), 1, { type: 'text', value: text });
    });
  };
}

// KaTeX draws inline math as inline blocks, and Chromium breaks the line after one even before
// a comma or a no-break space (a word joiner does not stop it). The math and the punctuation or
// no-break-spaced unit glued to it go in one unbreakable span. Only short formulas: a long one
// (or a computed value, whose width is unknown here) must keep its own break points.
const GLUED = /^(?:\u00a0\S+|[,.;:!?)\]»…]+)/;
const GLUE_MAX_TEX = 40;

/**
 * `$x$, …` → <span class="nobr">$x$,</span> …
 * @param {Root} tree
 */
function bindMathPunctuation(tree) {
  visit(tree, 'inlineMath', (node, index, parent) => {
    const next = parent?.children[/** @type {number} */ (index) + 1];
    if (node.value.length > GLUE_MAX_TEX || node.value.includes('[[=')) return;
    const glued = next?.type === 'text' ? next.value.match(GLUED) : null;
    if (!glued) return;
    const nextText = /** @type {import('mdast').Text} */ (next); // glued: the next node is a text
    nextText.value = nextText.value.slice(glued[0].length);
    const span = {
      type: 'mathGlue',
      data: { hName: 'span', hProperties: { className: ['nobr'] } },
      children: [node, { type: 'text', value: glued[0] }],
    };
    /** @type {Rewritten} */ (parent).children.splice(/** @type {number} */ (index), nextText.value ? 1 : 2, span);
    return /** @type {number} */ (index) + 1;
  });
}

/**
 * `:::verifiez[Question]` → an aside titled « Vérifiez-vous », the question, then the answer
 * folded: <details><summary>Voir la réponse</summary>…</details>. The question is required.
 * @param {VFile} vfile
 * @param {ContainerDirective} node
 */
function selfCheck(vfile, node) {
  const label = /** @type {Paragraph | undefined} */ (node.children[0])?.data?.directiveLabel
    ? /** @type {Paragraph} */ (node.children.shift())
    : null;
  if (!label || label.children.length === 0)
    fail(vfile, node, 'un bloc « :::verifiez » demande sa question entre crochets : « :::verifiez[Question ?] »');
  if (node.children.length === 0) fail(vfile, node, 'un bloc « :::verifiez » demande sa réponse dans son corps');
  const answer = {
    type: 'selfCheckAnswer',
    data: { hName: 'details', hProperties: { className: ['verifiez-reponse'] } },
    children: [{ type: 'paragraph', data: { hName: 'summary' }, children: [{ type: 'text', value: 'Voir la réponse' }] }, ...node.children],
  };
  node.data = { hName: 'aside', hProperties: { className: ['bloc', 'bloc-verifiez'] } };
  /** @type {Rewritten} */ (node).children = [
    { type: 'paragraph', data: { hProperties: { className: ['bloc-titre'] } }, children: [{ type: 'text', value: 'Vérifiez-vous' }] },
    { type: 'paragraph', data: { hProperties: { className: ['verifiez-question'] } }, children: label.children },
    answer,
  ];
}

/**
 * `:::notes` → <aside class="notes-orateur" hidden>, titled « Notes pour l’enseignant »: the
 * lesson page hides it (and does not print it); the slides give it to the presenter window.
 * @param {VFile} vfile
 * @param {ContainerDirective} node
 */
function speakerNotes(vfile, node) {
  if (/** @type {Paragraph | undefined} */ (node.children[0])?.data?.directiveLabel)
    fail(vfile, node, '« :::notes » n’a pas de titre entre crochets');
  if (node.children.length === 0) fail(vfile, node, 'un bloc « :::notes » est vide');
  node.data = { hName: 'aside', hProperties: { className: ['notes-orateur'], hidden: true } };
  node.children.unshift({
    type: 'paragraph',
    data: { hProperties: { className: ['bloc-titre'] } },
    children: [{ type: 'text', value: 'Notes pour l’enseignant' }],
  });
}

/**
 * Refuses raw HTML but for a few inline tags.
 * @returns {Transformer}
 */
export function remarkRestrictHtml() {
  return (tree, vfile) => {
    visit(tree, 'html', (node) => {
      if (!ALLOWED_HTML.test(node.value.trim())) {
        fail(vfile, node, `HTML brut refusé « ${node.value.slice(0, 60)} » : utilisez la syntaxe Markdown ou une directive`);
      }
    });
  };
}

/**
 * Root-relative links get the base path (the site may be served under a sub-path).
 * @param {{ base?: string }} [options]
 * @returns {(tree: Root) => void}
 */
export function remarkBaseLinks({ base = '/' } = {}) {
  const prefix = base.replace(/\/$/, '');
  return (tree) => {
    visit(tree, /** @type {const} */ (['link', 'definition', 'image']), (node) => {
      if (node.url.startsWith('/') && !node.url.startsWith('//') && prefix) node.url = prefix + node.url;
    });
  };
}
