// `::widget[Légende]{#topic-id clé=valeur …}` embeds a live widget with its starting state.
// The build renders the widget's static fallback with the core: a poster (SVG) and the
// readouts of the starting state, readable without JavaScript, WebGL or WebAssembly, and
// printed on paper.
import { visit } from 'unist-util-visit';
import { core } from '../core/node.mjs';
import { FIGURES } from '../figures/index.mjs';
import { MODELS } from '../widgets/models.mjs';
import { WIDGET_IDS } from '../widgets/ids.mjs';
import { escapeHtml } from '../html.mjs';
import { staticWidget } from '../widgets/static.mjs';

/** `::figure[Légende]{#id}`: a figure drawn by the core at build time (web/figures/). */
function figureHtml(node, where) {
  const id = node.attributes?.id;
  const fig = FIGURES[id];
  if (!fig) throw new Error(`${where} : figure inconnue « ${id} » (figures : ${Object.keys(FIGURES).join(', ')})`);
  const caption = node.children.map((c) => c.value ?? '').join('');
  return `<figure class="figure" id="figure-${id}"><div class="figure-art">${fig.svg(core)}</div>${caption ? `<figcaption>${escapeHtml(caption)}</figcaption>` : ''}</figure>`;
}

export function remarkWidgets() {
  return (tree, vfile) => {
    visit(tree, 'leafDirective', (node, index, parent) => {
      if (node.name === 'figure') {
        parent.children.splice(index, 1, { type: 'html', value: figureHtml(node, `${vfile.path}:${node.position?.start?.line ?? '?'}`) });
        return;
      }
      if (node.name !== 'widget') return;
      const { id, ...raw } = node.attributes ?? {};
      const where = `${vfile.path}:${node.position?.start?.line ?? '?'}`;
      if (!id) throw new Error(`${where} : ::widget sans identifiant (écrivez ::widget{#polaire-2d})`);
      if (!WIDGET_IDS.includes(id) || !MODELS[id]) {
        throw new Error(`${where} : widget inconnu « ${id} » (widgets : ${WIDGET_IDS.join(', ')})`);
      }
      const model = MODELS[id];
      const { state, errors } = model.parse(raw);
      if (errors.length) throw new Error(`${where} : état de départ invalide pour « ${id} » : ${errors.join(' ; ')}`);
      const caption = node.children.map((c) => c.value ?? '').join('') || model.title;
      parent.children.splice(index, 1, {
        type: 'html',
        value: staticWidget(model, state, core, escapeHtml(caption)),
      });
    });
  };
}
