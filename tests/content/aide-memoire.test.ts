// The built aide-mémoire (dist/aide-memoire/): the six groups of formulas, each formula named by a
// link to the lesson section that teaches it (which exists), each with a worked example typeset
// by KaTeX. The example's numbers come from the core through the lessons' `[[= … ]]` mechanism
// (tests/content/computed.test.ts tests it; scripts/check-built-text.mjs fails the build on any
// value left uncomputed), so no number of the page is typed by hand.
import fs from 'node:fs';
import path from 'node:path';
import { fromHtml } from 'hast-util-from-html';
import { toText } from 'hast-util-to-text';
import type { Element, Nodes } from 'hast';
import { describe, expect, it } from 'vitest';
import { AIDE_MEMOIRE_GROUPS, dist, root } from '../helpers/lessons';

const page = fs.readFileSync(path.join(dist, 'aide-memoire/index.html'), 'utf8');
const source = fs.readFileSync(path.join(root, 'web/revision/aide-memoire.md'), 'utf8');

function all(node: Nodes, test: (e: Element) => boolean, out: Element[] = []): Element[] {
  if (node.type === 'element' && test(node)) out.push(node);
  if (node.type === 'element' || node.type === 'root') for (const c of node.children) all(c as Nodes, test, out);
  return out;
}
const hasClass = (e: Element, c: string) => [e.properties?.className ?? []].flat().includes(c);
const article = all(fromHtml(page), (e) => e.tagName === 'article' && hasClass(e, 'aide-memoire'))[0];

/** The groups of the page: each h2's text and the list items up to the next h2. */
function groups(): { title: string; items: Element[] }[] {
  const out: { title: string; items: Element[] }[] = [];
  for (const n of article.children) {
    if (n.type !== 'element') continue;
    if (n.tagName === 'h2') out.push({ title: toText(n), items: [] });
    else if (n.tagName === 'ul' && out.length) out[out.length - 1].items.push(...all(n, (e) => e.tagName === 'li'));
  }
  return out;
}

const ids = (file: string) => new Set([...fs.readFileSync(file, 'utf8').matchAll(/\sid="([^"]+)"/g)].map((m) => m[1]));

describe('the aide-mémoire', () => {
  it('groups the formulas by topic', () => {
    expect(groups().map((g) => g.title)).toEqual(AIDE_MEMOIRE_GROUPS);
  });

  it.each(groups().map((g) => [g.title, g]))('%s: every formula has its section’s link, its formula and a computed example', (_, g) => {
    expect(g.items.length, `formules du groupe ${g.title}`).toBeGreaterThanOrEqual(3);
    for (const li of g.items) {
      const text = toText(li);
      const link = all(li, (e) => e.tagName === 'a')[0];
      const href = String(link?.properties?.href ?? '');
      const [p, frag] = href.split('#');
      const target = path.join(dist, p, 'index.html');
      expect(
        fs.existsSync(target) && frag && ids(target).has(frag),
        `« ${text.slice(0, 50)} » renvoie à une section existante (${href})`,
      ).toBe(true);
      expect(p, `« ${text.slice(0, 50)} » renvoie à une leçon`).toMatch(/^\/chapitre-[12]\/[a-z0-9-]+\/$/);
      expect(all(li, (e) => hasClass(e, 'katex')).length, `« ${text.slice(0, 50)} » a sa formule (KaTeX)`).toBeGreaterThanOrEqual(2);
      expect(text, `« ${text.slice(0, 50)} » a son exemple`).toMatch(/Ex\.\u00a0: /);
    }
  });

  it('computes every example with the core: each list item of the source has a [[= … ]] after « Ex. »', () => {
    const items = source.split('\n').filter((l) => l.startsWith('- '));
    expect(items.length).toBeGreaterThanOrEqual(30);
    const uncomputed = items.filter((l) => !/Ex\.\u00a0:.*\[\[=/.test(l)).map((l) => l.slice(0, 60));
    expect(uncomputed, 'exemples sans valeur calculée par le cœur').toEqual([]);
  });
});
