// Every generator of the bank, over 1,000 seeds: the statement, hints and solution render with
// KaTeX (errors thrown, no TeX left in the text around the math); the expected answer written
// out is accepted, and so are its equivalent forms (an alias, −q, radians for degrees); an
// answer beyond the tolerance is rejected; each typical mistake gets its reason; the same seed
// gives the same exercise. Plus the bank's coverage of the list.
import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { core } from '../../web/core/node.mjs';
import { GENERATORS, exercise, grade, ofChapter, type Exercise } from '../../web/exercises/engine.mjs';
import { richText } from '../../web/exercises/render.mjs';
import { REASONS } from '../../web/exercises/answers.mjs';
import { MISTAKES } from '../../web/exercises/mistakes.mjs';
import { REGISTRY } from '../../web/widgets/registry.mjs';
import { TOPICS } from '../../web/topics.mjs';

const SEEDS = 1000;

/** The French text around the math, checked for TeX left outside `$…$`. */
function rawTex(source: string): string | null {
  const text = source
    .split('$')
    .filter((_, i) => i % 2 === 0)
    .join(' ');
  const m = text.match(/\\[a-zA-Z]+|\^|_\{|\{,\}/);
  return m ? m[0] : null;
}

/**
 * The French math typography of a text's TeX: a negative factor or argument in parentheses
 * (3 × (−0,342), cos(−60°), not 3 × −0,342 or cos −60°), and an interval with a semicolon (]−180° ; 180°], not ]−180°, 180°]: with
 * decimal commas, the comma would read as one). Returns the offending piece, or null.
 */
const BOUND = String.raw`-?(?:\d+(?:\{,\}\d+)?|\\pi|\\frac\{[^}]*\}\{[^}]*\})(?:\^\\circ|\^\{\\circ\})?`;
const INTERVAL = new RegExp(String.raw`[\[\]]\s*${BOUND}\s*,\s*${BOUND}\s*[\[\]]`);
function badMathTypography(source: string): string | null {
  const math = source.split('$').filter((_, i) => i % 2 === 1);
  for (const m of math) {
    const product = m.match(/\\(?:times|cdot|cos|sin|tan)\s*-/);
    if (product) return product[0];
    const interval = m.match(INTERVAL);
    if (interval) return interval[0];
  }
  return null;
}

/** Runs `check` for every seed; the failures, the first five written out. */
function overSeeds(check: (ex: Exercise, seed: number) => string[]) {
  const failures: string[] = [];
  for (let seed = 0; seed < SEEDS; seed++) failures.push(...check(exercise(gen0, seed, core as never), seed));
  return failures;
}
let gen0 = GENERATORS[0];

describe.each(GENERATORS.map((g) => [g.id, g] as const))('%s', (_id, gen) => {
  it(`renders its statement, hints and solution for ${SEEDS} seeds, with no raw TeX and French math typography`, () => {
    gen0 = gen;
    const failures = overSeeds((ex, seed) => {
      const out: string[] = [];
      for (const [part, text] of [['énoncé', ex.statement], ['solution', ex.solution], ...ex.hints.map((h, i) => [`indice ${i + 1}`, h])]) {
        try {
          richText(text, katex);
        } catch (e) {
          out.push(`graine ${seed}, ${part} : ${(e as Error).message.slice(0, 160)}`);
        }
        const raw = rawTex(text);
        if (raw) out.push(`graine ${seed}, ${part} : TeX hors des $ (${raw}) dans ${text.slice(0, 100)}`);
        const typo = badMathTypography(text);
        if (typo) out.push(`graine ${seed}, ${part} : typographie (${typo}) dans ${text.slice(0, 120)}`);
      }
      return out;
    });
    expect(failures.slice(0, 5), `${failures.length} échecs`).toEqual([]);
  });

  it(`accepts the expected answer written out and its equivalents, rejects answers beyond the tolerance (${SEEDS} seeds)`, () => {
    gen0 = gen;
    const failures = overSeeds((ex, seed) => {
      const out: string[] = [];
      for (const text of [ex.answer === undefined ? '' : ex.kind === 'choice' ? ex.expected : ex.answer, ...ex.checks.accepted]) {
        const r = grade(ex, text, core as never);
        if (!r.correct) out.push(`graine ${seed} : « ${text} » refusé (attendu : accepté) → ${r.reason} ${r.message}`);
      }
      for (const text of ex.checks.rejected) {
        const r = grade(ex, text, core as never);
        if (r.correct) out.push(`graine ${seed} : « ${text} » accepté (attendu : refusé ; réponse « ${ex.answer} »)`);
      }
      return out;
    });
    expect(failures.slice(0, 5), `${failures.length} échecs`).toEqual([]);
  });

  it(`names each typical mistake by its reason (${SEEDS} seeds)`, () => {
    gen0 = gen;
    const failures = overSeeds((ex, seed) =>
      ex.checks.mistakes.flatMap(({ text, reason }) => {
        const r = grade(ex, text, core as never);
        return r.correct || r.reason !== reason
          ? [`graine ${seed} : « ${text} » → ${r.correct ? 'accepté' : r.reason} (attendu : ${reason}) ; réponse « ${ex.answer} »`]
          : [];
      }),
    );
    expect(failures.slice(0, 5), `${failures.length} échecs`).toEqual([]);
    // the feedback names it: « (erreur reconnue : …) »
    const unnamed = overSeeds((ex) => ex.checks.mistakes.map(({ reason }) => reason).filter((r) => !(r in MISTAKES) && !(r in REASONS)));
    expect([...new Set(unnamed)], 'raisons sans nom français (web/exercises/mistakes.mjs)').toEqual([]);
  });

  it('gives the same exercise for the same seed, and different ones across seeds', () => {
    const strip = (ex: Exercise) => JSON.stringify({ ...ex, compare: undefined, interactive: undefined });
    for (const seed of [0, 1, 12345, 2 ** 32 - 1])
      expect(strip(exercise(gen, seed, core as never))).toBe(strip(exercise(gen, seed, core as never)));
    const statements = new Set(Array.from({ length: 50 }, (_, s) => exercise(gen, s, core as never).statement));
    expect(statements.size, `${gen.id} : 50 graines, ${statements.size} énoncés différents`).toBeGreaterThan(1);
  });
});

describe('the bank', () => {
  it('has at least 5 generators for chapter 1 and 12 for chapter 2', () => {
    expect(ofChapter(1).length).toBeGreaterThanOrEqual(5);
    expect(ofChapter(2).length).toBeGreaterThanOrEqual(12);
  });

  it('gives each generator a unique id that is neither a topic nor a widget (the URL hash names it)', () => {
    const ids = GENERATORS.map((g) => g.id);
    expect(new Set(ids).size).toBe(ids.length);
    const taken = new Set([...TOPICS.map((t) => t.id), ...REGISTRY.map((r) => r.id)]);
    expect(ids.filter((id) => taken.has(id))).toEqual([]);
  });

  it('files every generator under a topic of its chapter', () => {
    for (const g of GENERATORS) expect(TOPICS.find((t) => t.id === g.topic)?.chapter, g.id).toBe(g.chapter);
  });

  it('covers the issue’s list of notions', () => {
    const topics = new Set(GENERATORS.map((g) => g.topic));
    const wanted = [
      'polaire-vers-cartesien',
      'forme-canonique-polaire',
      'atan2',
      'cylindriques',
      'spheriques',
      'spheriques-jeu',
      'alias-spheriques',
      'alias-euler',
      'euler-vers-matrice',
      'matrice-vers-euler',
      'quaternion-axe-angle',
      'quaternion-produit',
      'quaternion-norme-conjugue',
      'quaternion-rotation-vecteur',
      'quaternion-difference',
      'quaternion-produit-scalaire',
      'quaternion-log-exp-puissance',
      'slerp',
      'nlerp',
      'comparaison',
      'euler-vers-quaternion',
      'quaternion-vers-euler',
      'quaternion-vers-matrice',
      'matrice-vers-quaternion',
    ];
    expect(wanted.filter((t) => !topics.has(t))).toEqual([]);
  });
});
