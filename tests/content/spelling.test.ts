// The lessons' French text passes hunspell (fr_FR) with the project's word list; the French
// typography (no-break spaces) is in place, in the sources and in the built pages.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { fixMarkdown } from '../../scripts/typo-fr.mjs';
import { builtPages, dist, lessonFiles, readLesson, root } from '../helpers/lessons';

/** The prose of a lesson: no math, code, computed values, directive syntax, table rulers or URLs. */
function prose(l: { body: string; front: Record<string, unknown> }): string {
  return (
    [l.front.title, l.front.summary, l.body]
      .join('\n')
      .replace(/\$\$[\s\S]*?\$\$/g, ' ')
      .replace(/\$[^$\n]*\$/g, ' ')
      .replace(/`[^`]*`/g, ' ')
      .replace(/\[\[=[\s\S]*?\]\]/g, ' ')
      .replace(/\{[^}]*\}/g, ' ')
      .replace(/:::?[a-z-]+/g, ' ')
      .replace(/\]\([^)]*\)/g, ']')
      .replace(/https?:\/\/\S+/g, ' ')
      // a table's delimiter row (| ---: | :---: |)
      .replace(/^\|?(?:\s*:?-{3,}:?\s*\|)+\s*:?-*:?\s*$/gm, ' ')
  );
}

describe('spelling', () => {
  it.each(lessonFiles().map((f) => [path.relative(root, f), f]))('%s passes hunspell -d fr_FR', (_, file) => {
    const text = prose(readLesson(file));
    const r = spawnSync('hunspell', ['-d', 'fr_FR', '-p', path.join(root, 'tests/content/mots.txt'), '-l'], {
      input: text,
      encoding: 'utf8',
    });
    expect(r.error, 'hunspell is installed (npm test installs it)').toBeUndefined();
    const unknown = [...new Set(r.stdout.split('\n').filter(Boolean))];
    expect(unknown, `mots inconnus de hunspell (à corriger, ou à ajouter à tests/content/mots.txt) : ${unknown.join(', ')}`).toEqual([]);
  });
});

describe('French typography', () => {
  it.each(lessonFiles().map((f) => [path.relative(root, f), f]))(
    '%s has its no-break spaces (node scripts/typo-fr.mjs fixes it)',
    (_, file) => {
      const src = fs.readFileSync(file, 'utf8');
      expect(fixMarkdown(src) === src, `${path.relative(root, file)} : lancez node scripts/typo-fr.mjs`).toBe(true);
    },
  );

  it.each(builtPages().map((p) => [p]))('built page %s: no plain space before : ; ? ! outside math and code', (page) => {
    const html = fs.readFileSync(path.join(dist, page), 'utf8');
    const text = html
      .replace(/<(script|style|svg|math|code|pre)[\s\S]*?<\/\1>/g, ' ')
      .replace(/<span class="katex[\s\S]*?<\/span><\/span><\/span>/g, ' ')
      .replace(/<[^>]+>/g, ' ')
      .replace(/&nbsp;/g, '\u00a0');
    const bad = [...text.matchAll(/\S ([:;?!])(?=\s)/g)].map((m) => text.slice(Math.max(0, m.index! - 25), m.index! + 3));
    expect(bad, `espace ordinaire avant une ponctuation double dans ${page}`).toEqual([]);
    const quotes = [...text.matchAll(/«(?!\u00a0)|(?<!\u00a0)»/g)].map((m) => text.slice(Math.max(0, m.index! - 20), m.index! + 20));
    expect(quotes, `guillemets sans espace insécable dans ${page}`).toEqual([]);
  });
});
