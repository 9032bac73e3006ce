// The progress in localStorage: recorded per generator, mastered by the stated rule, and
// never silently lost: corrupt or old data is set aside (and exported), a bad import changes
// nothing, a good one sets the previous progress aside.
import { describe, expect, it } from 'vitest';
import {
  ASIDE_PREFIX,
  KEY,
  asideEntries,
  empty,
  exportText,
  importText,
  load,
  mastered,
  record,
  SEEDS_KEPT,
  status,
  UNSAVED,
} from '../../web/exercises/progress.mjs';

/** A Storage over a Map, as localStorage behaves. */
function store(init: Record<string, string> = {}) {
  const m = new Map(Object.entries(init));
  return {
    getItem: (k: string) => m.get(k) ?? null,
    setItem: (k: string, v: string) => void m.set(k, String(v)),
    removeItem: (k: string) => void m.delete(k),
    key: (i: number) => [...m.keys()][i] ?? null,
    get length() {
      return m.size;
    },
    map: m,
  };
}

describe('progress', () => {
  it('records attempts and successes per generator, and saves them under the versioned key', () => {
    const s = store();
    let p = load(s).progress;
    p = record(s, p, 'slerp-en-t', 11, true).progress;
    p = record(s, p, 'slerp-en-t', 12, false).progress;
    expect(p.generators['slerp-en-t']).toEqual({ attempts: 2, successes: 1, last: [true, false], seeds: [11, 12] });
    expect(JSON.parse(s.getItem(KEY)!)).toEqual(p);
    expect(load(s)).toEqual({ progress: p, notice: '', aside: null });
  });

  it('calls a type mastered after 3 successes among the last 4 attempts, not before', () => {
    const s = store();
    let p = empty();
    let seed = 0;
    for (const r of [true, false, true]) p = record(s, p, 'g', seed++, r).progress;
    expect(mastered(p.generators.g)).toBe(false);
    p = record(s, p, 'g', seed++, true).progress;
    expect(mastered(p.generators.g)).toBe(true);
    expect(status(p.generators.g)).toBe('maîtrisé (3 réussites sur 4 essais)');
    for (const r of [false, false]) p = record(s, p, 'g', seed++, r).progress;
    expect(p.generators.g.last).toEqual([true, true, false, false]);
    expect(mastered(p.generators.g)).toBe(false);
    expect(status(undefined)).toBe('pas encore essayé');
  });

  it('counts an exercise once, at its first graded answer: answering the same seed again is practice', () => {
    const s = store();
    let r = record(s, empty(), 'g', 7, false);
    expect(r.counted).toBe(true);
    r = record(s, r.progress, 'g', 7, true);
    expect({ counted: r.counted, entry: r.progress.generators.g }).toEqual({
      counted: false,
      entry: { attempts: 1, successes: 0, last: [false], seeds: [7] },
    });
    // only the last SEEDS_KEPT seeds are kept
    let p = r.progress;
    for (let k = 100; k < 100 + SEEDS_KEPT + 5; k++) p = record(s, p, 'g', k, true).progress;
    expect(p.generators.g.seeds?.length).toBe(SEEDS_KEPT);
    expect(p.generators.g.attempts).toBe(1 + SEEDS_KEPT + 5);
  });

  it('two tabs add up: a write re-reads what the other tab saved instead of overwriting it', () => {
    const s = store();
    const tabA = load(s).progress;
    const tabB = load(s).progress;
    const a = record(s, tabA, 'a', 1, true);
    // tab B still holds the progress it loaded (empty), and answers another type
    const b = record(s, tabB, 'b', 1, false);
    expect(Object.keys(b.progress.generators).sort()).toEqual(['a', 'b']);
    expect(JSON.parse(s.getItem(KEY)!)).toEqual(b.progress);
    // and a seed counted in tab A is not counted again in tab B
    expect(record(s, tabB, 'a', 1, true).counted).toBe(false);
    expect(a.progress.generators.a.attempts).toBe(1);
  });

  it('reads old entries without seeds, and refuses seeds that are not counts', () => {
    const old = { version: 1, generators: { g: { attempts: 2, successes: 1, last: [true, false] } } };
    expect(load(store({ [KEY]: JSON.stringify(old) })).progress).toEqual(old);
    const bad = { version: 1, generators: { g: { attempts: 1, successes: 1, last: [true], seeds: ['x'] } } };
    expect(load(store({ [KEY]: JSON.stringify(bad) })).notice).toContain('illisible');
  });

  it('refuses counts too large to be counts (1e308 attempts would be shown as « 1e+308 »)', () => {
    const huge = { version: 1, generators: { g: { attempts: 1e308, successes: 1, last: [true] } } };
    expect(load(store({ [KEY]: JSON.stringify(huge) })).notice).toContain('illisible');
  });

  it('a full storage: unreadable data that cannot be set aside stays untouched, and saving says it failed', () => {
    const s = store({ [KEY]: '{bad' });
    const full = {
      ...s,
      setItem: () => {
        throw new DOMException('quota', 'QuotaExceededError');
      },
    };
    const r = load(full);
    expect({ readOnly: r.readOnly, kept: s.getItem(KEY) }).toEqual({ readOnly: true, kept: '{bad' });
    expect(r.notice).toContain('n’a pas pu être mise de côté');
    const after = record(full, r.progress, 'g', 1, true);
    expect({ counted: after.counted, kept: s.getItem(KEY) }).toEqual({ counted: true, kept: '{bad' });
    // readable data, full storage: the answer lives in the page, and a notice says so
    const t = store();
    const fullT = {
      ...t,
      setItem: () => {
        throw new DOMException('quota', 'QuotaExceededError');
      },
    };
    expect(record(fullT, empty(), 'g', 1, true).notice).toBe(UNSAVED);
    // an import that does not fit changes nothing
    t.setItem(KEY, JSON.stringify(record(t, empty(), 'a', 1, true).progress));
    const before = t.getItem(KEY);
    let writes = 0;
    const tight = {
      ...t,
      setItem: (k: string, v: string) => {
        if (++writes > 1) throw new DOMException('quota', 'QuotaExceededError');
        t.setItem(k, v);
      },
    };
    const file = exportText(store(), record(store(), empty(), 'b', 2, false).progress);
    expect(importText(tight, file)).toEqual({ error: expect.stringContaining('rien n’a changé') });
    expect({ current: t.getItem(KEY), asides: Object.keys(asideEntries(t)) }).toEqual({ current: before, asides: [] });
  });

  it.each([
    ['corrupt JSON', '{"version":1,"generators":{', 'illisible'],
    ['a wrong shape', '{"version":1,"generators":{"g":{"attempts":-1,"successes":0,"last":[]}}}', 'illisible'],
    ['another version', '{"version":0,"generators":{}}', 'une autre version'],
  ])('sets %s aside, intact, says so in French, and starts afresh', (_what, raw, words) => {
    const s = store({ [KEY]: raw });
    const r = load(s);
    expect(r.progress).toEqual(empty());
    expect(r.notice).toContain(words);
    expect(r.notice).toContain('mise de côté');
    expect(r.aside?.startsWith(ASIDE_PREFIX)).toBe(true);
    expect(s.getItem(r.aside!)).toBe(raw);
    expect(s.getItem(KEY)).toBeNull();
    // the set-aside data is in the export
    expect(JSON.parse(exportText(s, r.progress)).ecarte).toEqual({ [r.aside!]: raw });
  });

  it('imports an export, setting the current progress aside; refuses a bad file and changes nothing', () => {
    const s = store();
    let p = record(s, empty(), 'a', 1, true).progress;
    const file = exportText(s, record(store(), empty(), 'b', 2, false).progress);
    expect(importText(s, 'pas du JSON')).toEqual({ error: expect.stringContaining('rien n’a changé') });
    expect(importText(s, '{"format":"maths3d-progres","progres":{"version":2}}')).toEqual({
      error: expect.stringContaining('rien n’a changé'),
    });
    expect(JSON.parse(s.getItem(KEY)!)).toEqual(p);
    const r = importText(s, file);
    expect('progress' in r && r.progress.generators).toEqual({ b: { attempts: 1, successes: 0, last: [false], seeds: [2] } });
    p = load(s).progress;
    expect(Object.keys(p.generators)).toEqual(['b']);
    expect(Object.values(asideEntries(s)).map((v) => JSON.parse(v).generators)).toEqual([
      { a: { attempts: 1, successes: 1, last: [true], seeds: [1] } },
    ]);
  });
});
