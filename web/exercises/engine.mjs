// @ts-check
// The exercise engine: the registry of generators (the banks), an exercise made from a
// generator and a seed, and its grading. Runs at build time in Node (web/core/node.mjs) and in
// the browser (web/core/index.ts), with the same core: the same seed gives the same exercise.
//
// A generator is `{ id, topic, chapter, title, kind, make(seed, core) }`; `make` returns the
// statement (French, `$…$` for TeX), the expected answer, the grader's options, hints, a worked
// solution, the expected answer written out, and the typical mistakes (a value the same grader
// recognizes, with its reason and French message). `checks` are for the tests: equivalent
// answers written out, answers beyond the tolerance, and the mistakes written out.
import * as answers from './answers.mjs';
import { CHAPITRE_1 } from './bank-chapitre-1.mjs';
import { CHAPITRE_2 } from './bank-chapitre-2.mjs';

/**
 * @typedef {import('../widgets/types').Core} Core
 * @typedef {'number' | 'angle' | 'polar' | 'spherical' | 'vector' | 'orientation' | 'choice'} Kind
 * @typedef {{ value: any, reason: string, message: string }} Mistake
 * @typedef {{ widget: string, of(value: any): Record<string, number | string>, note?: string }} Compare
 * @typedef {{ widget: string, initial: Record<string, number | string>, text(state: Record<string, number>): string }} Interactive
 * @typedef {{
 *   statement: string, expected: any, options: Record<string, any>, format: string, answer: string,
 *   hints: string[], solution: string, mistakes: Mistake[],
 *   choices?: { value: string, label: string }[], compare?: Compare, interactive?: Interactive,
 *   checks: { accepted: string[], rejected: string[], mistakes: { text: string, reason: string }[] }
 * }} Made
 * @typedef {{ id: string, topic: string, chapter: 1 | 2, title: string, kind: Kind, make(seed: number, core: Core): Made }} Generator
 * @typedef {Made & { id: string, seed: number, kind: Kind, title: string, topic: string, chapter: 1 | 2 }} Exercise
 * @typedef {{ correct: boolean, reason: string, message: string, [k: string]: unknown }} Result
 */

/** Every generator of the course, chapter 1 then chapter 2. */
export const GENERATORS = /** @type {Generator[]} */ ([...CHAPITRE_1, ...CHAPITRE_2]);

/** The generator of an id, or undefined. */
export const generator = (/** @type {string} */ id) => GENERATORS.find((g) => g.id === id);

/** The generators of a chapter. */
export const ofChapter = (/** @type {number} */ n) => GENERATORS.filter((g) => g.chapter === n);

/**
 * The exercise a generator makes from a seed.
 * @param {Generator} gen
 * @param {number} seed
 * @param {Core} core
 * @returns {Exercise}
 */
export function exercise(gen, seed, core) {
  const made = gen.make(seed >>> 0, core);
  // a mistake that lands on the right answer for this seed (q* = −q for a half-turn, a symmetric
  // matrix's row and column…) is no mistake here: it is left out, and so is its check
  const same = made.mistakes.filter((m) => !apart(gen.kind, m.value, made.expected, made.options, core)).map((m) => m.reason);
  const mistakes = made.mistakes.filter((m) => !same.includes(m.reason));
  const checks = { ...made.checks, mistakes: made.checks.mistakes.filter((m) => !same.includes(m.reason)) };
  return {
    ...made,
    mistakes,
    checks,
    id: gen.id,
    seed: seed >>> 0,
    kind: gen.kind,
    title: gen.title,
    topic: gen.topic,
    chapter: gen.chapter,
  };
}

/**
 * Whether two values of a kind are clearly apart: more than three times the tolerance (the
 * orientations by the angle between them, points by their Cartesian distance, from the core).
 * @param {Kind} kind
 * @param {any} a
 * @param {any} b
 * @param {Record<string, any>} o  the grader's options
 * @param {Core} core
 */
export function apart(kind, a, b, o, core) {
  const far = (/** @type {number[]} */ u, /** @type {number[]} */ v, /** @type {number} */ tol) =>
    u.length !== v.length || u.some((x, i) => Math.abs(x - v[i]) > 3 * tol);
  switch (kind) {
    case 'orientation':
      return core.quatAngle(a, b) > 3 * o.tolRad;
    case 'angle':
      return Math.abs(o.modulo ? core.wrapPi(a - b) : a - b) > 3 * o.tolRad;
    case 'polar':
      return far(Array.from(core.polarToCartesian(a[0], a[1])), Array.from(core.polarToCartesian(b[0], b[1])), o.tol ?? 1e-3);
    case 'spherical':
      return far(
        Array.from(core.sphericalHpToCartesian(a[0], a[1], a[2])),
        Array.from(core.sphericalHpToCartesian(b[0], b[1], b[2])),
        0.01,
      );
    case 'vector':
    case 'number':
      return far([a].flat(), [b].flat(), o.tol);
    default:
      return a !== b;
  }
}

/** The grader of each kind of answer (web/exercises/answers.mjs). */
const GRADERS = /** @type {Record<Exclude<Kind, 'choice'>, (expected: any, text: string, options: any, core: Core) => Result>} */ ({
  number: answers.gradeNumber,
  angle: answers.gradeAngle,
  polar: answers.gradePolar,
  spherical: answers.gradeSpherical,
  vector: answers.gradeVector,
  orientation: answers.gradeOrientation,
});

/** What a typical mistake of the exercise never overrides: an answer that does not read, or the right one in another form. */
const FINAL = new Set(['syntaxe', 'forme', 'norme', 'non-canonique']);

/**
 * Grades a student's text: the kind's grader (web/exercises/answers.mjs); then, for a wrong
 * answer that reads, the exercise's own typical mistakes, each graded by the same grader
 * against the mistaken value: the first that matches names the reason (it knows the exercise,
 * where the grader's 'signe' or 'faux' only knows the answer's kind).
 * @param {Exercise} ex
 * @param {string} text
 * @param {Core} core
 * @returns {Result}
 */
export function grade(ex, text, core) {
  if (ex.kind === 'choice') return gradeChoice(ex, text);
  const grader = GRADERS[ex.kind];
  const result = grader(ex.expected, text, ex.options, core);
  if (result.correct || FINAL.has(result.reason)) return result;
  for (const m of ex.mistakes) {
    if (grader(m.value, text, { ...ex.options, canonical: false }, core).correct)
      return { ...result, reason: m.reason, message: m.message };
  }
  return result;
}

/** A choice question: the value of the option chosen. */
function gradeChoice(/** @type {Exercise} */ ex, /** @type {string} */ text) {
  const chosen = ex.choices?.find((c) => c.value === text.trim());
  if (!chosen) return { correct: false, reason: 'syntaxe', message: 'Choisissez une des réponses proposées.' };
  if (chosen.value === ex.expected) return { correct: true, reason: 'juste', message: 'C’est la bonne représentation.' };
  return { correct: false, reason: 'choix', message: `Pas ${chosen.label} : relisez la solution.` };
}

/**
 * The tolerance, in French, as the page states it: the grader's own words (it gives them with
 * every verdict, an empty answer's included).
 * @param {Exercise} ex
 * @param {Core} core
 */
export function toleranceText(ex, core) {
  if (ex.kind === 'choice') return '';
  const { tolerance } = GRADERS[ex.kind](ex.expected, '', ex.options, core);
  return `Tolérance : ${tolerance}${ex.options.canonical ? ' ; la forme canonique est exigée' : ''}.`;
}

/**
 * The generators a quiz draws from: those listed by id, else those of the topics.
 * @param {{ ids?: string[], topics?: string[] }} which
 * @returns {Generator[]}
 */
export function select({ ids, topics }) {
  if (ids?.length) {
    return ids.map((id) => {
      const g = generator(id);
      if (!g) throw new Error(`générateur d’exercices inconnu « ${id} » (générateurs : ${GENERATORS.map((x) => x.id).join(', ')})`);
      return g;
    });
  }
  return GENERATORS.filter((g) => topics?.includes(g.topic));
}

/** The seed the build uses for a generator: a hash of its id (FNV-1a), the same every build. */
export function buildSeed(/** @type {string} */ id) {
  let h = 0x811c9dc5;
  for (const c of id) h = Math.imul(h ^ (c.codePointAt(0) ?? 0), 0x01000193) >>> 0;
  return h;
}
