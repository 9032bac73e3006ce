// French typography for the lessons: a no-break space (U+00A0) before : ; ? ! and inside
// « guillemets », outside math, code, widget attributes and computed values.
// Usage: node scripts/typo-fr.mjs [--check] [files…]   (default: content/**/*.md)
import fs from 'node:fs';
import path from 'node:path';
import { root } from './lib.mjs';

const NBSP = '\u00a0';
// Spans left alone: display math, inline math, code, computed values, directive attributes.
const PROTECTED =
  /\$\$[\s\S]*?\$\$|\$[^$\n]*\$|`[^`\n]*`|\[\[=[\s\S]*?\]\]|(?<=::widget\[[^\]]*\])\{[^}]*\}|\{#[a-z0-9-]+\}|https?:\/\/\S+/g;

export function fixText(text) {
  return text
    .replace(/([^\s\u00a0])[ \t]+([:;?!])(?=\s|$)/g, `$1${NBSP}$2`)
    .replace(/([^\s\u00a0])([;?!])(?=\s|$)/g, `$1${NBSP}$2`)
    .replace(/«[ \t\u00a0]*/g, `«${NBSP}`)
    .replace(/[ \t\u00a0]*»/g, `${NBSP}»`);
}

// A protected span stands in the text as one private-use character while the text is fixed, so
// that the punctuation after it sees a word before it: `$x$ :` → `$x$\u00a0:`.
const HOLE = '\ue000';

/** `text` with the no-break spaces, protected spans (math, code, computed values…) untouched. */
export function fixBody(text) {
  if (text.includes(HOLE)) throw new Error('typo-fr : le texte contient U+E000, réservé à l’outil');
  const spans = [];
  const holed = text.replace(PROTECTED, (m) => (spans.push(m), HOLE));
  let k = 0;
  return fixText(holed).replace(/\ue000/g, () => spans[k++]);
}

export function fixMarkdown(source) {
  const fm = source.match(/^---\n[\s\S]*?\n---\n/);
  const head = fm ? fm[0] : '';
  const body = source.slice(head.length);
  const fixedHead = head.replace(/^(\s*(?:title|summary):\s*)"(.*)"$/gm, (_, k, v) => `${k}"${fixText(v)}"`);
  // list markers and headings keep their plain syntax
  return fixedHead + fixBody(body);
}

function lessonFiles(dir = path.join(root, 'content')) {
  return fs
    .readdirSync(dir, { withFileTypes: true })
    .flatMap((e) => (e.isDirectory() ? lessonFiles(path.join(dir, e.name)) : e.name.endsWith('.md') ? [path.join(dir, e.name)] : []));
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const check = process.argv.includes('--check');
  const files = process.argv.slice(2).filter((a) => !a.startsWith('--'));
  let bad = 0;
  for (const f of files.length ? files : lessonFiles()) {
    const src = fs.readFileSync(f, 'utf8');
    const fixed = fixMarkdown(src);
    if (fixed !== src) {
      bad++;
      if (check) console.log(`typographie à corriger : ${path.relative(root, f)}`);
      else fs.writeFileSync(f, fixed);
    }
  }
  if (check && bad) process.exit(1);
}
