// After the site build: what every built page says must be the course, never the build's own
// syntax or a broken value. The text of dist/**/*.html (outside <script>, <style> and comments,
// KaTeX's output and its TeX annotation included, plus the alt, title, aria-label and
// aria-valuetext a reader hears) must hold no `[[=` (a computed value left as written) and no
// `NaN`, `undefined`, `Infinity` or `[object Object]`. Each problem names the page and its
// lesson file, and for a `[[=` the expression as the lesson writes it, with its line. A lesson
// with no built page (Astro drops a lesson that failed to render) fails the check too.
// Used by the Astro build (astro.config.mjs, `checkBuiltText()` integration), and by hand:
//   node scripts/check-built-text.mjs [dist] [content]
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const BROKEN = /\bNaN\b|\bundefined\b|\bInfinity\b|\[object Object\]/g;
const OPEN = '[[=';

const NAMED = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'", nbsp: '\u00a0', thinsp: '\u2009', nnbsp: '\u202f' };
/** Decodes the character references of an HTML text. */
export function decodeEntities(s) {
  return s.replace(/&(#x[0-9a-f]+|#\d+|[a-z]+);/gi, (m, e) => {
    if (e[0] === '#') return String.fromCodePoint(e[1].toLowerCase() === 'x' ? parseInt(e.slice(2), 16) : parseInt(e.slice(1), 10));
    return NAMED[e.toLowerCase()] ?? m;
  });
}

/**
 * The text of an HTML page as a reader meets it: the text nodes (script, style, template and
 * comments removed, tags removed without a separator, as `textContent` does) and the
 * attributes read aloud, each on its own line.
 */
export function pageText(html) {
  const body = html.replace(/<!--[\s\S]*?-->/g, '').replace(/<(script|style|template)\b[^>]*>[\s\S]*?<\/\1\s*>/gi, '');
  const attributes = [
    ...body.matchAll(/\s(?:alt|title|aria-label|aria-valuetext|aria-description|placeholder)\s*=\s*("([^"]*)"|'([^']*)')/gi),
  ].map((m) => decodeEntities(m[2] ?? m[3]));
  const text = decodeEntities(body.replace(/<[^>]*>/g, ''));
  return [text, ...attributes].join('\n');
}

/** `chapitre-2/angles-euler/index.html` → the lesson file it is built from, if any. */
export function lessonFor(page, contentDir) {
  const slug = page.replace(/(^|\/)index\.html$/, '').replace(/\.html$/, '');
  return markdownFiles(contentDir).find((file) => pageOf(contentDir, file) === `${slug}/index.html`);
}

function markdownFiles(dir) {
  if (!fs.existsSync(dir)) return [];
  return fs
    .readdirSync(dir, { withFileTypes: true })
    .flatMap((e) => (e.isDirectory() ? markdownFiles(path.join(dir, e.name)) : e.name.endsWith('.md') ? [path.join(dir, e.name)] : []));
}

function htmlFiles(dir, prefix = '') {
  return fs
    .readdirSync(dir, { withFileTypes: true })
    .flatMap((e) =>
      e.isDirectory() ? htmlFiles(path.join(dir, e.name), `${prefix}${e.name}/`) : e.name.endsWith('.html') ? [`${prefix}${e.name}`] : [],
    );
}

// KaTeX drops spaces and draws `|` as `∣`: compare expressions without either difference.
const squash = (s) => s.replace(/[\s\u00a0\u202f]+/g, '').replace(/\u2223/g, '|');

/** Every `[[= … ]]` of a lesson source, with its line. */
function sourceExpressions(source) {
  return [...source.matchAll(/\[\[=[\s\S]*?\]\](?:\])*/g)].map((m) => ({
    text: m[0].replace(/\s+/g, ' '),
    line: source.slice(0, m.index).split('\n').length,
  }));
}

/** A short piece of `text` around `index`, on one line. */
function around(text, index, length) {
  return text
    .slice(Math.max(0, index - 30), index + length + 30)
    .replace(/\s+/g, ' ')
    .trim();
}

/**
 * The problems of one page: `{ page, lesson, what }`; `what` quotes the expression (with the
 * lesson's line) or the broken value in its context.
 */
export function checkPage(dist, page, contentDir = path.join(root, 'content')) {
  const html = fs.readFileSync(path.join(dist, page), 'utf8');
  // no exception, not even as code: a reader cannot tell a word explained from a value gone
  // wrong; a lesson says « pas un nombre » instead
  const text = pageText(html);
  const lesson = lessonFor(page, contentDir);
  const source = lesson ? fs.readFileSync(lesson, 'utf8') : '';
  const lessonName = lesson ? path.relative(root, lesson) : undefined;
  const problems = [];
  const seen = new Set();
  const expressions = sourceExpressions(source);
  for (let at = text.indexOf(OPEN); at >= 0; at = text.indexOf(OPEN, at + 1)) {
    const close = text.indexOf(']]', at);
    const shown = close >= 0 && close - at < 400 ? text.slice(at, close + 2) : text.slice(at, at + 80);
    const match = expressions.find((e) => squash(e.text).startsWith(squash(shown)) || squash(shown).startsWith(squash(e.text)));
    const what = match ? `« ${match.text} » (ligne ${match.line})` : `« ${shown.replace(/\s+/g, ' ')} »`;
    if (seen.has(what)) continue;
    seen.add(what);
    problems.push({ page, lesson: lessonName, what: `valeur calculée laissée telle quelle : ${what}` });
  }
  for (const m of text.matchAll(BROKEN)) {
    problems.push({ page, lesson: lessonName, what: `« ${m[0]} » affiché : « ${around(text, m.index, m[0].length)} »` });
  }
  return problems;
}

/** `chapitre-2/05-angles-euler.md` → `chapitre-2/angles-euler/index.html`, as web/lib/lessons.ts names it. */
function pageOf(contentDir, file) {
  const rel = path.relative(contentDir, file).replace(/\\/g, '/').replace(/\.md$/, '');
  return `${rel
    .split('/')
    .map((p) => p.replace(/^\d+-/, ''))
    .join('/')}/index.html`;
}

/**
 * Checks every built page of `dist`, and that every lesson has its page (Astro drops a lesson
 * whose Markdown fails to render when it is the only one, and the build would pass without it).
 * Returns the problems (empty: the site reads well).
 */
export function checkBuiltText(dist, contentDir = path.join(root, 'content')) {
  const pages = htmlFiles(dist);
  const missing = markdownFiles(contentDir)
    .filter((file) => !pages.includes(pageOf(contentDir, file)))
    .map((file) => ({
      page: pageOf(contentDir, file),
      lesson: path.relative(root, file),
      what: 'la leçon n’a pas de page construite (erreur de rendu plus haut ?)',
    }));
  return [...missing, ...pages.flatMap((page) => checkPage(dist, page, contentDir))];
}

/** One French message for a list of problems. */
export function describeProblems(problems) {
  const lines = problems.map((p) => `  ${p.lesson ?? p.page} (${p.page}) : ${p.what}`);
  return `Le site construit affiche ${problems.length} erreur(s) de texte :\n${lines.join('\n')}`;
}

/** Throws when a built page shows the build's syntax or a broken value. */
export function assertBuiltText(dist, contentDir) {
  const problems = checkBuiltText(dist, contentDir);
  if (problems.length) throw new Error(describeProblems(problems));
}

/** The Astro integration: the check at the end of every `astro build`. */
export function checkBuiltTextIntegration() {
  return {
    name: 'maths3d:check-built-text',
    hooks: {
      'astro:build:done': ({ dir, logger }) => {
        const contentDir = path.resolve(root, process.env.MATHS3D_CONTENT ?? 'content');
        assertBuiltText(fileURLToPath(dir), contentDir);
        logger.info('texte des pages vérifié : aucune valeur laissée brute, aucun NaN ni undefined');
      },
    },
  };
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const dist = path.resolve(process.argv[2] ?? path.join(root, 'dist'));
  const contentDir = path.resolve(process.argv[3] ?? path.join(root, 'content'));
  const problems = checkBuiltText(dist, contentDir);
  if (problems.length) {
    console.error(describeProblems(problems));
    process.exit(1);
  }
  console.log(`${htmlFiles(dist).length} pages vérifiées : aucune valeur laissée brute, aucun NaN ni undefined.`);
}
