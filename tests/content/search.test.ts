// The search's data, without a browser: the other names of each section (web/search-terms.mjs)
// name real sections and name each section alone, the glossary plugs into them, the ranking
// of sections (web/lib/search-results.mjs) puts a section's name above a heading above prose,
// and the built site carries what Pagefind needs (the lesson marked, the names after their
// heading, the index in dist/pagefind/ and in the worker's precache).
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { rankSections, weakMatch, wordKey } from '../../web/lib/search-results.mjs';
import { SEARCH_TERMS, sectionTerms, termsSentence } from '../../web/search-terms.mjs';
import { dist, lessonFiles, readLesson, root } from '../helpers/lessons';

/** `chapitre-2/07-blocage-cardan.md` → `chapitre-2/blocage-cardan`, and its `{#id}` sections */
const lessons = new Map(
  lessonFiles().map((f) => {
    const rel = path.relative(path.join(root, 'content'), f).replace(/\.md$/, '');
    const slug = rel
      .split('/')
      .map((p) => p.replace(/^\d+-/, ''))
      .join('/');
    return [slug, [...readLesson(f).body.matchAll(/^##+ .*\{#([\w-]+)\}\s*$/gm)].map((m) => m[1])];
  }),
);

describe('other names of the sections', () => {
  it('every key names a lesson and one of its sections', () => {
    const unknown = Object.keys(SEARCH_TERMS).filter((k) => {
      const [slug, id] = k.split('#');
      return !lessons.get(slug)?.includes(id);
    });
    expect(unknown).toEqual([]);
  });

  it('a name is given to one section only (it says where the notion is taught)', () => {
    const owners = new Map<string, string[]>();
    for (const [key, t] of Object.entries(SEARCH_TERMS))
      for (const name of new Set([...(t.en ?? []), ...(t.fr ?? [])].map((n) => n.toLowerCase())))
        owners.set(name, [...(owners.get(name) ?? []), key]);
    expect([...owners].filter(([, keys]) => keys.length > 1)).toEqual([]);
  });

  it('the glossary adds its terms to the sections it lists, each name once', () => {
    const glossary = [
      {
        term: 'blocage de cardan',
        english: ['gimbal lock', 'gimbal lock (aviation)'],
        sections: ['chapitre-2/blocage-cardan#blocage-cardan'],
      },
      {
        term: 'anneau',
        english: ['ring'],
        sections: ['chapitre-2/blocage-cardan#blocage-cardan', 'chapitre-2/angles-euler#euler-conventions'],
      },
      { term: 'pôle', english: ['pole'], sections: ['chapitre-1/polaires-plan#polaire-2d'] },
    ];
    const t = sectionTerms('chapitre-2/blocage-cardan#blocage-cardan', glossary);
    expect(t.en).toEqual(['gimbal lock', 'gimbal', 'gimbals', 'gimbal lock (aviation)', 'ring']);
    // the glossary's French terms are in the sections' own text: only their English names are added
    expect(t.fr).toEqual(['blocage de cardan', 'anneaux de cardan']);
    expect(sectionTerms('chapitre-9/absente#rien', glossary)).toEqual({ en: [], fr: [] });
    // a term names only the section it lists first, the one that teaches it
    expect(sectionTerms('chapitre-2/angles-euler#euler-conventions', glossary).en, 'a section that only uses « anneau »').not.toContain(
      'ring',
    );
  });

  it('the hidden line is French, with its no-break spaces', () => {
    expect(termsSentence({ fr: ['lacet'], en: ['yaw', 'roll'] })).toBe('Autres noms\u00a0: lacet\u00a0; en anglais\u00a0: yaw, roll.');
    expect(termsSentence({ fr: [], en: ['slerp'] })).toBe('en anglais\u00a0: slerp.');
    expect(termsSentence({ fr: [], en: [] })).toBe('');
  });
});

describe('ranking of sections', () => {
  // a page as Pagefind returns it: its words (`content`), and its sections' matches, each a
  // word of the page (its location) in a kind of place (its weight: 1 prose, 6 heading, 10 name)
  type Hit = [word: string, weight: number];
  const page = (url: string, title: string, sections: [anchor: string, hits: Hit[]][]) => {
    const words: string[] = [];
    const sub_results = sections.map(([anchor, hits]) => ({
      url: anchor ? `${url}#${anchor}` : url,
      title: anchor || title,
      excerpt: anchor,
      weighted_locations: hits.map(([word, weight]) => {
        words.push(word);
        return { weight, balanced_score: 512 * weight * weight, location: words.length - 1 };
      }),
    }));
    return { url, excerpt: '', content: words.join(' '), meta: { title }, sub_results };
  };
  const times = (n: number, hit: Hit): Hit[] => Array.from({ length: n }, () => hit);

  it('a section named for the query beats one whose heading holds it, which beats prose', () => {
    const ranked = rankSections([
      page('/a/', 'A', [
        ['prose', times(40, ['cardan', 1])],
        ['titre', [['cardan', 6]]],
      ]),
      page('/b/', 'B', [['nom', [['cardan', 10]]]]),
    ]);
    expect(ranked.map((r) => r.url)).toEqual(['/b/#nom', '/a/#titre', '/a/#prose']);
    expect(ranked[0]).toMatchObject({ section: 'nom', lesson: 'B' });
  });

  it('in one kind of place a repeated word counts little, each word of the query in full', () => {
    // « quaternion » in three names, against one name « quaternion » and a heading
    const one = rankSections([
      page('/a/', 'A', [
        ['trois', times(3, ['quaternion', 10])],
        [
          'un',
          [
            ['Quaternions,', 10],
            ['quaternion', 6],
          ],
        ],
      ]),
    ]);
    expect(one.map((r) => r.url)).toEqual(['/a/#un', '/a/#trois']);
    // « blocage de cardan »: both words in names beats one word repeated in names
    const two = rankSections([
      page('/a/', 'A', [
        ['un-mot', times(4, ['cardan', 10])],
        [
          'deux-mots',
          [
            ['blocage', 10],
            ['cardan', 10],
          ],
        ],
      ]),
    ]);
    expect(two.map((r) => r.url)).toEqual(['/a/#deux-mots', '/a/#un-mot']);
  });

  it('the text before the first section (the lesson’s title, its summary) counts half for that section', () => {
    const ranked = rankSections([
      page('/a/', 'A', [
        ['', [['slerp', 7]]],
        ['un', [['slerp', 1]]],
        ['deux', [['slerp', 6]]],
      ]),
      page('/b/', 'B', [
        ['', [['slerp', 7]]],
        ['x', []],
      ]),
      page('/c/', 'C', [['', [['slerp', 1]]]]),
    ]);
    expect(ranked.map((r) => r.url)).toEqual(['/a/#deux', '/a/#un', '/b/#x', '/c/']);
    const prose = (n: number) => 8 * 512 * (1 - Math.exp(-n / 8));
    expect(ranked.map((r) => Math.round(r.score))).toEqual([
      36 * 512,
      Math.round(prose(1) + 0.5 * 49 * 512),
      0.5 * 49 * 512,
      Math.round(prose(1)),
    ]);
    expect(ranked[3]).toMatchObject({ section: 'C', lesson: 'C' });
  });

  it('a short word that merely begins a word of the query is noise; prefixes typed, plurals and accents are not', () => {
    const weak = (word: string, query: string) => weakMatch(word, query.split(/[\s'’]+/).map(wordKey));
    expect(
      ['t', 'Math.cos', 'MathUtils.degToRad', 'XYZ', 'Or,'].map((w, i) =>
        weak(w, ['trampoline', 'mathbf', 'mathbf', 'xyzzyqwf', 'ornithorynque'][i]),
      ),
    ).toEqual([true, true, true, true, true]);
    const kept: [string, string][] = [
      ['slerp', 'sl'],
      ['quaternion,', 'Quaternions'],
      ['Repère', 'repere'],
      ['(Math.atan2(y,', 'atan2'],
      ['d’Euler', 'angle d’euler'],
      ['rotations', 'rotation'],
    ];
    expect(kept.filter(([w, q]) => weak(w, q))).toEqual([]);
    // the ranking leaves them out: « trampoline » finds nothing though Pagefind matched `t`
    const noise = page('/a/', 'A', [
      [
        'un',
        [
          ['t', 1],
          ['t.', 1],
        ],
      ],
    ]);
    expect(rankSections([noise], { query: 'trampoline' })).toEqual([]);
    expect(rankSections([noise], { query: 't' })).toHaveLength(1);
  });

  it('sections without a match are left out, and at most `limit` are kept', () => {
    const hit: Hit[] = [['lerp', 1]];
    const ranked = rankSections(
      [
        page('/a/', 'A', [
          ['un', hit],
          ['vide', []],
          ['deux', hit],
          ['trois', hit],
        ]),
      ],
      { limit: 2 },
    );
    expect(ranked).toHaveLength(2);
    expect(ranked.map((r) => r.url)).not.toContain('/a/#vide');
  });
});

describe('the built site (dist/)', () => {
  it('a lesson marks its article for Pagefind and puts each section’s names, hidden, after its heading', () => {
    const html = fs.readFileSync(path.join(dist, 'chapitre-2/angles-euler/index.html'), 'utf8');
    expect(html).toMatch(/<article class="lesson"[^>]* data-pagefind-body/);
    const m = html.match(/<h2 id="euler-conventions">[\s\S]*?<\/h2>(<p[^>]*>)([^<]*)<\/p>/);
    expect(m?.[1]).toContain('class="search-terms"');
    expect(m?.[1]).toContain('hidden');
    expect(m?.[1]).toContain('data-pagefind-weight="10"');
    expect(m?.[2]).toContain('yaw');
  });

  it('only the lessons are indexed, and the index is in the worker’s precache', () => {
    const entry = JSON.parse(fs.readFileSync(path.join(dist, 'pagefind/pagefind-entry.json'), 'utf8'));
    expect(Object.keys(entry.languages)).toEqual(['fr']);
    expect(entry.languages.fr.page_count).toBe(lessons.size);
    const sw = fs.readFileSync(path.join(dist, 'sw.js'), 'utf8');
    for (const f of ['pagefind/pagefind.js', 'pagefind/pagefind-worker.js', 'pagefind/wasm.fr.pagefind', 'pagefind/pagefind-entry.json'])
      expect(sw, f).toContain(`"${f}"`);
    expect(fs.readdirSync(path.join(dist, 'pagefind')).filter((f) => /ui|unknown/.test(f))).toEqual([]);
  });
});
