// @ts-check
// From Pagefind's page results to the list the search field shows: one entry per lesson section
// (Pagefind's sub-results, one per heading with an id), each opening the page at its anchor.
// Pagefind ranks pages; a page's sub-results come in page order, each with the weighted places
// where the query matched (`balanced_score` ≈ 512 × weight²: 1 for prose, 6 for a section's
// heading, 7 for the lesson's title, 10 for the section's other names, web/search-terms.mjs).
// A section's score sums its places, a repeated word and prose saturated (a long section that
// mentions a word forty times does not outrank the one named after it): a name beats a heading,
// a heading beats prose.

/**
 * @typedef {{ weight: number, balanced_score: number, location: number }} WeightedLocation
 * @typedef {{ title: string, url: string, excerpt: string, weighted_locations?: WeightedLocation[] }} PagefindSubResult
 * @typedef {{ url: string, excerpt: string, content?: string, meta: { title?: string }, sub_results?: PagefindSubResult[] }} PagefindData
 * @typedef {{ url: string, section: string, lesson: string, excerpt: string, score: number }} SectionResult
 */

/** What prose matches can add to a section, at most: about eight plain mentions. */
const PROSE_CAP = 8 * 512;
/** What a repeat counts for, in one kind of place, beyond the first hit of each word. */
const REPEAT = 0.1;

/** A word as a key: lower case, no accent, letters and digits only, no plural mark. */
export const wordKey = (/** @type {string} */ w) =>
  w
    .normalize('NFD')
    .replace(/[\u0300-\u036f]/g, '')
    .toLowerCase()
    .replace(/[^\p{L}\p{N}]/gu, '')
    .replace(/[sx]$/, '');

/**
 * The tokens of a page's word, as Pagefind also splits it: at punctuation and inside camelCase
 * (`Math.atan2(y,` → `math`, `atan2`, `y`; `MathUtils` → `math`, `util`).
 */
const tokens = (/** @type {string} */ w) =>
  w
    .split(/[^\p{L}\p{N}]+|(?<=\p{Ll})(?=\p{Lu})/u)
    .map(wordKey)
    .filter(Boolean);

/**
 * True for a match Pagefind makes on a short word that merely begins a word of the query (`t`
 * for « trampoline », `Math` for « mathbf »): noise, not counted. A word that the query begins
 * (`slerp` for « sl ») or that covers three quarters of it (`quaternion` for « quaternions »)
 * counts, and so does a word that Pagefind matched otherwise (its stemming).
 * @param {string} word the page's word at the match (`Math.cos`)
 * @param {string[]} query the query's words (`wordKey`)
 */
export function weakMatch(word, query) {
  const strong = (/** @type {string} */ t) => query.some((q) => t.startsWith(q) || (q.startsWith(t) && t.length >= 0.75 * q.length));
  const related = tokens(word).filter((t) => query.some((q) => t.startsWith(q) || q.startsWith(t)));
  return related.length > 0 && !related.some(strong);
}

/**
 * A section's score. In each kind of place above prose (names, title, headings), each word
 * matched counts in full once and a tenth for each repeat (three names that all hold
 * « quaternion » do not outweigh the section named « quaternion »; names that hold two words of
 * the query outweigh names that repeat one); prose hits are saturated.
 * @param {PagefindSubResult} sub
 * @param {string[]} [words] the page's words, by location (Pagefind's `content`, split on spaces)
 * @param {string[]} [query] the query's words (`wordKey`); without them, every match counts
 */
export function sectionScore(sub, words = [], query = []) {
  const seen = new Set();
  let prose = 0;
  let strong = 0;
  const locations = [...(sub.weighted_locations ?? [])].sort((x, y) => y.balanced_score - x.balanced_score);
  for (const l of locations) {
    const word = words[l.location] ?? '';
    if (query.length && weakMatch(word, query)) continue;
    if (l.weight <= 1) {
      prose += l.balanced_score;
      continue;
    }
    const key = `${l.weight} ${wordKey(word)}`;
    strong += seen.has(key) ? REPEAT * l.balanced_score : l.balanced_score;
    seen.add(key);
  }
  return strong + PROSE_CAP * (1 - Math.exp(-prose / PROSE_CAP));
}

/** What the text before a page's first section (its title, its summary) adds to that section. */
const INTRO = 0.5;

/**
 * The sections of some pages' results, best first, at most `limit`, each scored by its matches
 * (`sectionScore`). A page's text before its first section (the lesson's title, its summary)
 * counts half for its first section, which introduces the lesson's notion (a page without
 * sections is one result).
 * @param {PagefindData[]} pages Pagefind's results' data, in its order
 * @param {{ limit?: number, query?: string }} [options] `query`: what was typed, to leave out weak matches
 * @returns {SectionResult[]}
 */
export function rankSections(pages, { limit = 8, query = '' } = {}) {
  /** @type {SectionResult[]} */
  const out = [];
  // split as the page's words are: « demi-angle » is « demi » and « angle » there too
  const keys = query.split(/[\s'’]+/).flatMap(tokens);
  for (const page of pages) {
    const lesson = page.meta.title ?? '';
    const words = (page.content ?? '').split(/\s+/);
    const subs = page.sub_results ?? [];
    const anchored = subs.filter((s) => s.url.includes('#'));
    const intro = subs.filter((s) => !s.url.includes('#')).reduce((n, s) => n + sectionScore(s, words, keys), 0);
    if (!anchored.length) {
      out.push({ url: page.url, section: lesson, lesson, excerpt: page.excerpt, score: intro });
      continue;
    }
    anchored.forEach((s, i) => {
      const score = sectionScore(s, words, keys) + (i === 0 ? INTRO * intro : 0);
      out.push({ url: s.url, section: s.title, lesson, excerpt: s.excerpt, score });
    });
  }
  return out
    .filter((r) => r.score > 0)
    .sort((a, b) => b.score - a.score)
    .slice(0, limit);
}
