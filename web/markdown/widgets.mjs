// @ts-check
// `::widget[Légende]{#topic-id clé=valeur …}` embeds a live widget with its starting state.
// The build renders the widget's static fallback with the core: a poster (SVG) and the
// readouts of the starting state, readable without JavaScript, WebGL or WebAssembly, and
// printed on paper. The same widget may appear more than once on a page (a lesson and its
// quiz): the n-th one is numbered n, which gives it its own instance id and DOM ids.
import { visit } from 'unist-util-visit';
import { core } from '../core/node.mjs';
import { FIGURES } from '../figures/index.mjs';
import { REGISTRY, entry } from '../widgets/registry.mjs';
import { parseState } from '../widgets/state.mjs';
import { escapeHtml } from '../html.mjs';
import { staticWidget } from '../widgets/static.mjs';

/**
 * @typedef {{ name: string, attributes?: Record<string, string>, children: { value?: string }[], position?: { start?: { line?: number } } }} Directive
 * @typedef {{ children: unknown[] }} Parent
 */

/** `::figure[Légende]{#id}`: a figure drawn by the core at build time (web/figures/). */
function figureHtml(/** @type {Directive} */ node, /** @type {string} */ where) {
  const id = node.attributes?.id ?? '';
  const fig = /** @type {Record<string, { svg(c: typeof core): string }>} */ (FIGURES)[id];
  if (!fig) throw new Error(`${where} : figure inconnue « ${id} » (figures : ${Object.keys(FIGURES).join(', ')})`);
  const caption = node.children.map((c) => c.value ?? '').join('');
  return `<figure class="figure" id="figure-${id}"><div class="figure-art">${fig.svg(core)}</div>${caption ? `<figcaption>${escapeHtml(caption)}</figcaption>` : ''}</figure>`;
}

export function remarkWidgets() {
  return (/** @type {import('unist').Node} */ tree, /** @type {{ path: string }} */ vfile) => {
    /** how many figures of each widget this page has so far */
    const seen = new Map();
    visit(tree, 'leafDirective', (/** @type {any} */ raw0, /** @type {number} */ index, /** @type {any} */ p) => {
      const node = /** @type {Directive} */ (raw0),
        parent = /** @type {Parent} */ (p);
      if (node.name === 'figure') {
        parent.children.splice(index, 1, { type: 'html', value: figureHtml(node, `${vfile.path}:${node.position?.start?.line ?? '?'}`) });
        return;
      }
      if (node.name !== 'widget') return;
      const { id, ...raw } = node.attributes ?? {};
      const where = `${vfile.path}:${node.position?.start?.line ?? '?'}`;
      if (!id) throw new Error(`${where} : ::widget sans identifiant (écrivez ::widget{#polaire-2d})`);
      const model = entry(id)?.model;
      if (!model) {
        throw new Error(`${where} : widget inconnu « ${id} » (widgets : ${REGISTRY.map((e) => e.id).join(', ')})`);
      }
      const { state, errors } = parseState(model.fields, raw);
      if (errors.length) throw new Error(`${where} : état de départ invalide pour « ${id} » : ${errors.join(' ; ')}`);
      const caption = node.children.map((c) => c.value ?? '').join('') || model.title;
      const n = (seen.get(id) ?? 0) + 1;
      seen.set(id, n);
      parent.children.splice(index, 1, {
        type: 'html',
        value: staticWidget(model, state, core, escapeHtml(caption), n),
      });
    });
  };
}
