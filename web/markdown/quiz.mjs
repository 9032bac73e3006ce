// @ts-check
// `::quiz{generateurs="placer-point polaire-en-cartesien"}` (or `topics="slerp nlerp"`) ends a
// lesson with a short quiz, 2 to 4 exercises of the bank (web/exercises/), written at build
// time for a fixed seed per generator (the browser draws new ones). It runs before
// remarkWidgets: its comparison figures are numbered after the lesson's own widgets.
import katex from 'katex';
import { visit } from 'unist-util-visit';
import { core } from '../core/node.mjs';
import { buildSeed, select } from '../exercises/engine.mjs';
import { quizHtml } from '../exercises/render.mjs';

/** @typedef {{ name: string, attributes?: Record<string, string>, position?: { start?: { line?: number } } }} Directive */

/** The ids of a list attribute: `a b`, `a,b` or `a, b`. */
const list = (/** @type {string | undefined} */ s) => (s ?? '').split(/[\s,]+/).filter(Boolean);

/** A page's widget counter: the n-th figure of a widget gets its instance number n. */
export function widgetCounter(/** @type {import('unist').Node} */ tree) {
  /** @type {Map<string, number>} */
  const seen = new Map();
  visit(tree, 'leafDirective', (/** @type {any} */ node) => {
    const id = node.name === 'widget' ? node.attributes?.id : undefined;
    if (id) seen.set(id, (seen.get(id) ?? 0) + 1);
  });
  return (/** @type {string} */ id) => {
    const n = (seen.get(id) ?? 0) + 1;
    seen.set(id, n);
    return n;
  };
}

export function remarkQuiz() {
  return (/** @type {import('unist').Node} */ tree, /** @type {{ path: string }} */ vfile) => {
    const number = widgetCounter(tree);
    visit(tree, 'leafDirective', (/** @type {any} */ raw, /** @type {number} */ index, /** @type {any} */ parent) => {
      const node = /** @type {Directive} */ (raw);
      if (node.name !== 'quiz') return;
      const where = `${vfile.path}:${node.position?.start?.line ?? '?'}`;
      const ids = list(node.attributes?.generateurs);
      const topics = list(node.attributes?.topics);
      let gens;
      try {
        gens = select({ ids, topics });
      } catch (e) {
        throw new Error(`${where} : ${/** @type {Error} */ (e).message}`);
      }
      if (gens.length < 2 || gens.length > 4) {
        throw new Error(
          `${where} : un quiz de fin de leçon compte de 2 à 4 exercices (ici ${gens.length}) ; écrivez ::quiz{generateurs="id1 id2"}`,
        );
      }
      const html = quizHtml(gens, {
        core,
        katex,
        title: 'Testez-vous',
        intro:
          'Des exercices tirés au hasard, corrigés selon le sens de la réponse ; « Un autre exercice du même type » en tire un nouveau.',
        headingId: 'testez-vous',
        seedOf: (g) => buildSeed(g.id),
        number,
      });
      parent.children.splice(index, 1, { type: 'html', value: html });
    });
  };
}
