// The French of the built pages, as students read it, checked by tools: grammalecte-cli for
// grammar and typography, hunspell (fr_FR + the project's word list) for spelling. Formulas are
// replaced by a neutral token (tests/helpers/page-text.ts). A false positive is accepted only
// through tests/content/grammaire-exceptions.txt, one rule and one context per line, with why.
// Off: majuscule_début_paragraphe (list items begin in lower case, as a French enumeration does).
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { builtPages, root } from '../helpers/lessons';
import { builtPageParagraphs } from '../helpers/page-text';

interface GrammarError {
  sRuleId: string;
  sMessage: string;
  sBefore?: string;
  sUnderlined?: string;
  sAfter?: string;
  aSuggestions?: string[];
}

/** `rule<TAB>underlined text<TAB>why` lines; `#` starts a comment. */
function exceptions(): { rule: string; text: string }[] {
  const file = path.join(root, 'tests/content/grammaire-exceptions.txt');
  return fs
    .readFileSync(file, 'utf8')
    .split('\n')
    .filter((l) => l.trim() && !l.startsWith('#'))
    .map((l) => {
      const [rule, text] = l.split('\t');
      return { rule, text };
    });
}

function grammalecte(paragraphs: string[]): GrammarError[] {
  const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'grammalecte-')), 'page.txt');
  fs.writeFileSync(file, `${paragraphs.join('\n\n')}\n`);
  const r = spawnSync('grammalecte-cli', ['-f', file, '-j', '-ctx', '-owe', '-roff', 'majuscule_début_paragraphe'], {
    encoding: 'utf8',
    maxBuffer: 64 << 20,
  });
  fs.rmSync(path.dirname(file), { recursive: true });
  expect(r.error, 'grammalecte-cli is installed (npm test installs it)').toBeUndefined();
  const data = JSON.parse(r.stdout).data as { lGrammarErrors: GrammarError[] }[];
  return data.flatMap((p) => p.lGrammarErrors);
}

const pages = builtPages().filter((p) => !p.endsWith('diapos/index.html'));

describe('the French of the built pages', () => {
  const allowed = exceptions();

  it.each(pages.map((p) => [p]))('%s: grammalecte finds no grammar or typography error', (page) => {
    const errors = grammalecte(builtPageParagraphs(page)).filter(
      (e) => !allowed.some((a) => a.rule === e.sRuleId && a.text === e.sUnderlined),
    );
    const report = errors.map(
      (e) =>
        `${e.sRuleId}: ${e.sMessage} « …${e.sBefore ?? ''}[${e.sUnderlined ?? ''}]${e.sAfter ?? ''}… » → ${(e.aSuggestions ?? []).join(' | ')}`,
    );
    expect(report, `grammalecte sur ${page} (le texte de la page construite)`).toEqual([]);
  });

  it.each(pages.map((p) => [p]))('%s: hunspell knows every word of the page', (page) => {
    const r = spawnSync('hunspell', ['-d', 'fr_FR', '-p', path.join(root, 'tests/content/mots.txt'), '-l'], {
      input: builtPageParagraphs(page).join('\n'),
      encoding: 'utf8',
    });
    expect(r.error, 'hunspell is installed (npm test installs it)').toBeUndefined();
    const unknown = [...new Set(r.stdout.split('\n').filter(Boolean))];
    expect(unknown, `mots inconnus de hunspell sur ${page} (à corriger, ou à ajouter à tests/content/mots.txt)`).toEqual([]);
  });
});
