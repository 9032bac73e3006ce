// A lesson with a bad front matter, an unknown topic, an unknown widget or an unknown section id
// fails the build, with a message that names the file.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { buildEnv, root, testOutDir } from '../helpers/lessons';

const GOOD_FRONT = 'title: "Essai"\nchapter: 1\norder: 1\ntopics: [polaire-2d]\nsummary: "Une leçon d’essai, pour le test."';

function buildWith(name: string, lesson: string) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'maths3d-contenu-'));
  fs.mkdirSync(path.join(dir, 'chapitre-1'));
  fs.writeFileSync(path.join(dir, 'chapitre-1', name), lesson);
  const out = testOutDir('dist-');
  const r = spawnSync('npx', ['astro', 'build', '--outDir', out], {
    cwd: root,
    encoding: 'utf8',
    env: buildEnv({ MATHS3D_CONTENT: dir }),
    timeout: 120_000,
  });
  fs.rmSync(dir, { recursive: true, force: true });
  fs.rmSync(out, { recursive: true, force: true });
  return { status: r.status, output: `${r.stdout}\n${r.stderr}` };
}

describe('the build refuses a broken lesson and names the file', () => {
  it.each([
    ['chapter is not 1 or 2', 'mauvais-chapitre.md', `---\n${GOOD_FRONT.replace('chapter: 1', 'chapter: 3')}\n---\n## A {#polaire-2d}\n`],
    ['an unknown topic id', 'sujet-inconnu.md', `---\n${GOOD_FRONT.replace('[polaire-2d]', '[polaire-3d]')}\n---\n## A {#polaire-2d}\n`],
    ['an unknown widget id', 'widget-inconnu.md', `---\n${GOOD_FRONT}\n---\n## A {#polaire-2d}\n\n::widget{#horloge}\n`],
    ['an unknown section id', 'section-inconnue.md', `---\n${GOOD_FRONT}\n---\n## A {#polaire-3d}\n`],
    [
      'a self-check without its question',
      'verifiez-sans-question.md',
      `---\n${GOOD_FRONT}\n---\n## A {#polaire-2d}\n\n:::verifiez\nLa réponse.\n:::\n`,
    ],
    [
      'a self-check without its answer',
      'verifiez-sans-reponse.md',
      `---\n${GOOD_FRONT}\n---\n## A {#polaire-2d}\n\n:::verifiez[Combien vaut 1 rad en degrés ?]\n:::\n`,
    ],
    ['raw HTML', 'html-brut.md', `---\n${GOOD_FRONT}\n---\n## A {#polaire-2d}\n\n<script>alert(1)</script>\n`],
  ])('%s', (_, name, lesson) => {
    const r = buildWith(name, lesson);
    expect(r.status, r.output.slice(-2000)).not.toBe(0);
    expect(r.output, r.output.slice(-2000)).toContain(name.replace(/\.md$/, ''));
  });
});
