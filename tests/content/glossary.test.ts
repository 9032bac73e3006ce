// The glossary (web/glossary.mjs) and its uses: every reference to a section resolves, every
// glossary link of the built site lands on a term of /glossaire/, each lesson links a term once at
// most, never inside a word, a heading, a link, a block's title or the speaker notes; and the
// terms a student copies from the « À retenir » blocks are all in the glossary.
import fs from 'node:fs';
import path from 'node:path';
import { fromHtml } from 'hast-util-from-html';
import { toText as hastText } from 'hast-util-to-text';
import type { Element, Nodes } from 'hast';
import { describe, expect, it } from 'vitest';
import { fixBody } from '../../scripts/typo-fr.mjs';
import { GLOSSARY } from '../../web/glossary.mjs';
import { builtPages, dist, lessonFiles, readLesson, root } from '../helpers/lessons';

const glossaryPage = path.join(dist, 'glossaire/index.html');
const html = (page: string) => fs.readFileSync(path.join(dist, page), 'utf8');
const ids = (h: string) => new Set([...h.matchAll(/\sid="([^"]+)"/g)].map((m) => m[1]));
/** `content/chapitre-2/09-quaternions.md` → `chapitre-2/quaternions`, as the site names it. */
const slugOf = (file: string) =>
  path
    .relative(path.join(root, 'content'), file)
    .replace(/\.md$/, '')
    .split(path.sep)
    .map((p) => p.replace(/^\d+-/, ''))
    .join('/');
const lessons = lessonFiles().map((f) => ({ file: path.relative(root, f), slug: slugOf(f), body: readLesson(f).body }));
const lessonPages = lessons.map((l) => `${l.slug}/index.html`);

/** Lower case, one kind of apostrophe: how a term is compared with a text. */
const norm = (s: string) => s.toLowerCase().replace(/'/g, '’').replace(/\s+/g, ' ');
/** Whether `text` holds `form` as whole words. */
const holds = (text: string, form: string) =>
  new RegExp(`(?<![\\p{L}\\p{N}_-])${norm(form).replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}(?![\\p{L}\\p{N}_-])`, 'u').test(norm(text));
/** The glossary's spellings of every term: its name and its forms. */
const spellings = GLOSSARY.flatMap((t) => [t.term, ...t.forms].map((s) => ({ id: t.id, s: norm(s) })));
const inGlossary = (word: string) => spellings.filter((x) => x.s === norm(word)).map((x) => x.id);

/** The « À retenir » blocks of a lesson's source, math and computed values left in. */
function retenirBlocks(body: string): string[] {
  return [...body.matchAll(/^\s*:::retenir[^\n]*\n([\s\S]*?)^\s*:::\s*$/gm)].map((m) => m[1]);
}

/** The `<a class="lien-glossaire">` of a built page, with their ancestors and neighbouring text. */
function glossaryLinks(page: string) {
  const tree = fromHtml(html(page));
  const out: { href: string; text: string; ancestors: Element[]; before: string; after: string }[] = [];
  const walk = (node: Nodes, ancestors: Element[]) => {
    if (node.type !== 'element' && node.type !== 'root') return;
    const kids = node.children as Nodes[];
    kids.forEach((child, i) => {
      if (child.type === 'element' && [child.properties?.className ?? []].flat().includes('lien-glossaire')) {
        const prev = kids[i - 1];
        const next = kids[i + 1];
        out.push({
          href: String(child.properties?.href),
          text: hastText(child),
          ancestors,
          before: prev?.type === 'text' ? prev.value.slice(-1) : '',
          after: next?.type === 'text' ? next.value.slice(0, 1) : '',
        });
      }
      walk(child, node.type === 'element' ? [...ancestors, node] : ancestors);
    });
  };
  walk(tree, []);
  return out;
}

// LESSONS.md's terminology table (the course's French column, « course (symbol) »), copied here:
// the repository's tests cannot read ../shared. Source: /work/shared/LESSONS.md, « Terminology ».
const TERMINOLOGY = [
  'cap',
  'tangage',
  'roulis',
  'repère main gauche',
  'repère main droite',
  'repère de l’objet',
  'repère du monde',
  'orientation de référence',
  'sens trigonométrique',
  'rotations intrinsèques',
  'rotations extrinsèques',
  'angles de Cardan',
  'angles d’Euler propres',
  'blocage de cardan',
];

// A bold span of an « À retenir » block names a notion, and must be in the glossary, unless it
// holds a number or a formula (« **2 nombres** », « **−45°** », « **$y$ d’abord** » stress a value
// or an order, not a term) or is one of these words of emphasis, each with why it is not a notion:
const EMPHASIS = new Map([['moitié', 'stresses a ratio (ω is half the rotation angle), the notion is « demi-angle »']]);

describe('the glossary data', () => {
  it('is in French alphabetical order, with unique ids and spellings', () => {
    const terms = GLOSSARY.map((t) => t.term);
    expect(terms, 'ordre alphabétique (localeCompare fr)').toEqual([...terms].sort((a, b) => a.localeCompare(b, 'fr')));
    const dupIds = GLOSSARY.map((t) => t.id).filter((id, i, all) => all.indexOf(id) !== i);
    expect(dupIds, 'identifiants en double').toEqual([]);
    const owners = new Map<string, Set<string>>();
    for (const x of spellings) owners.set(x.s, (owners.get(x.s) ?? new Set()).add(x.id));
    const dupForms = [...owners].filter(([, o]) => o.size > 1).map(([s, o]) => `${s} (${[...o].join(', ')})`);
    expect(dupForms, 'une même forme dans deux termes').toEqual([]);
  });

  it.each(GLOSSARY.map((t) => [t.id, t]))('%s has a French definition, English names and at least one section', (_, t) => {
    expect(t.definition.length, `définition de « ${t.term} »`).toBeGreaterThan(40);
    expect(t.definition, `la définition de « ${t.term} » finit par un point`).toMatch(/\.$/);
    expect(t.english.length, `noms anglais de « ${t.term} »`).toBeGreaterThan(0);
    expect(t.sections.length, `sections de « ${t.term} »`).toBeGreaterThan(0);
    // French typography (no-break spaces before : ; ? ! and inside « »), as scripts/typo-fr.mjs puts them
    expect(fixBody(t.definition), `typographie de « ${t.term} »`).toBe(t.definition);
  });

  it('covers every term of the terminology table of LESSONS.md', () => {
    const missing = TERMINOLOGY.filter((w) => inGlossary(w).length === 0);
    expect(missing, 'termes du tableau de LESSONS.md absents du glossaire').toEqual([]);
  });
});

describe('the glossary’s references', () => {
  it.each(GLOSSARY.flatMap((t) => t.sections.map((s) => [t.id, s])))('%s → %s is a section of a built lesson', (_, ref) => {
    const [slug, section] = ref.split('#');
    const page = path.join(dist, slug, 'index.html');
    expect(fs.existsSync(page), `la leçon « ${slug} » existe dans dist/`).toBe(true);
    const headings = [...fs.readFileSync(page, 'utf8').matchAll(/<h[23][^>]*\sid="([^"]+)"/g)].map((m) => m[1]);
    expect(headings, `sections de ${slug}`).toContain(section);
  });

  it('the glossary page has one entry per term, linked to its sections', () => {
    const page = fs.readFileSync(glossaryPage, 'utf8');
    const anchors = ids(page);
    const missing = GLOSSARY.filter((t) => !anchors.has(t.id)).map((t) => t.id);
    expect(missing, 'termes sans ancre sur /glossaire/').toEqual([]);
    const links = [...page.matchAll(/<a href="\/(chapitre-[^"]+)"/g)].map((m) => m[1].replace('/#', '#'));
    const wanted = GLOSSARY.flatMap((t) => t.sections);
    expect(
      wanted.filter((s) => !links.includes(s)),
      'sections citées par le glossaire mais sans lien sur la page',
    ).toEqual([]);
  });
});

describe('the lessons’ glossary links', () => {
  const anchors = fs.existsSync(glossaryPage) ? ids(fs.readFileSync(glossaryPage, 'utf8')) : new Set<string>();

  it.each(builtPages().map((p) => [p]))('%s: every glossary link lands on a term of /glossaire/', (page) => {
    const broken = [...html(page).matchAll(/href="[^"]*\/glossaire\/#([^"]+)"/g)].map((m) => m[1]).filter((id) => !anchors.has(id));
    expect(broken, `liens vers des termes absents de /glossaire/ dans ${page}`).toEqual([]);
  });

  it.each(lessonPages.map((p) => [p]))('%s links each term once at most, on a whole word, in the prose only', (page) => {
    const links = glossaryLinks(page);
    expect(links.length, `liens vers le glossaire dans ${page}`).toBeGreaterThanOrEqual(5);
    const targets = links.map((l) => l.href);
    expect(
      targets.filter((h, i) => targets.indexOf(h) !== i),
      `termes liés deux fois dans ${page}`,
    ).toEqual([]);
    const letter = /[\p{L}\p{N}_-]/u;
    const inWord = links.filter((l) => letter.test(l.before) || letter.test(l.after)).map((l) => `${l.before}[${l.text}]${l.after}`);
    expect(inWord, `liens collés à un mot dans ${page}`).toEqual([]);
    const forbidden = (e: Element) =>
      /^(a|h[1-6]|code|pre|figure|summary)$/.test(e.tagName) ||
      [e.properties?.className ?? []].flat().some((c) => ['katex', 'notes-orateur', 'bloc-titre', 'widget', 'quiz'].includes(String(c)));
    const misplaced = links
      .filter((l) => l.ancestors.some(forbidden))
      .map(
        (l) =>
          `${l.text} (dans ${l.ancestors
            .filter(forbidden)
            .map((e) => e.tagName)
            .join(', ')})`,
      );
    expect(misplaced, `liens du glossaire mal placés dans ${page}`).toEqual([]);
    // the link's text is one of the term's spellings
    const wrong = links.filter((l) => !inGlossary(l.text).includes(l.href.split('#')[1])).map((l) => `${l.text} → ${l.href}`);
    expect(wrong, `texte de lien qui n’est pas une forme du terme dans ${page}`).toEqual([]);
  });
});

describe('the « À retenir » blocks', () => {
  it.each(lessons.map((l) => [l.file, l]))('%s: the table’s terms it uses are in the glossary', (_, l) => {
    const blocks = retenirBlocks(l.body);
    expect(blocks.length, `blocs « À retenir » de ${l.file}`).toBeGreaterThan(0);
    const used = TERMINOLOGY.filter((w) => blocks.some((b) => holds(b, w)));
    expect(
      used.filter((w) => inGlossary(w).length === 0),
      `termes de LESSONS.md employés dans les blocs « À retenir » de ${l.file} et absents du glossaire`,
    ).toEqual([]);
  });

  it.each(lessons.map((l) => [l.file, l]))('%s: every bold term of its « À retenir » blocks is in the glossary', (_, l) => {
    const bold = retenirBlocks(l.body).flatMap((b) => [...b.matchAll(/\*\*([^*]+)\*\*/g)].map((m) => m[1].trim()));
    const notions = bold.filter((b) => !/[\d$]/.test(b) && !EMPHASIS.has(norm(b)));
    expect(
      notions.filter((b) => inGlossary(b).length === 0),
      `termes en gras des blocs « À retenir » de ${l.file} absents du glossaire`,
    ).toEqual([]);
  });

  it('the bold-term rule is not vacuous: some bold terms of the course are notions, and found', () => {
    const all = lessons.flatMap((l) => retenirBlocks(l.body).flatMap((b) => [...b.matchAll(/\*\*([^*]+)\*\*/g)].map((m) => m[1].trim())));
    const notions = all.filter((b) => !/[\d$]/.test(b) && !EMPHASIS.has(norm(b)));
    expect(notions.length, `termes en gras retenus (${notions.join(', ')})`).toBeGreaterThan(0);
  });
});
