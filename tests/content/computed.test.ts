// Computed values ([[= … ]]) through the real build: every documented form (in text, in inline
// math, in display math, in a table cell; each format; arrays, indexing, nested calls, deg(…))
// is rendered by `astro build` from a lesson of its own, read back from the built page (the
// text, or KaTeX's MathML output) and compared with the value the core gives for the same call.
// A bad expression, and a page that shows NaN, undefined, Infinity or [object Object], fail
// the build with the lesson file in the message.
import { spawnSync } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { checkPage, pageText } from '../../scripts/check-built-text.mjs';
import { core } from '../helpers/core';
import { buildEnv, root, testOutDir } from '../helpers/lessons';

const FRONT =
  '---\ntitle: "Essai"\nchapter: 1\norder: 1\ntopics: [polaire-2d]\nsummary: "Une leçon d’essai, pour le test."\n---\n## A {#polaire-2d}\n\n';

interface Built {
  status: number | null;
  output: string;
  html?: string;
}

/** Builds a one-lesson site (content/chapitre-1/<name>) and returns the build's output and the lesson's page. */
function buildLesson(name: string, body: string): Built {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'maths3d-calculs-'));
  fs.mkdirSync(path.join(dir, 'chapitre-1'));
  // Astro reuses a lesson's rendering when its text is unchanged (node_modules/.astro), even
  // across a change of the remark plugins: a unique line makes every build render afresh.
  fs.writeFileSync(path.join(dir, 'chapitre-1', name), `${FRONT}Jeton ${crypto.randomUUID()}.\n\n${body}`);
  const out = testOutDir('dist-');
  try {
    const r = spawnSync('npx', ['astro', 'build', '--outDir', out], {
      cwd: root,
      encoding: 'utf8',
      env: buildEnv({ MATHS3D_CONTENT: dir }),
      timeout: 150_000,
    });
    const page = path.join(out, 'chapitre-1', name.replace(/^\d+-/, '').replace(/\.md$/, ''), 'index.html');
    return { status: r.status, output: `${r.stdout}\n${r.stderr}`, html: fs.existsSync(page) ? fs.readFileSync(page, 'utf8') : undefined };
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
    fs.rmSync(out, { recursive: true, force: true });
  }
}

const rad = (deg: number) => core.radians(deg);
const f64 = (...xs: number[]) => new Float64Array(xs);

interface Value {
  /** what the lesson writes between `[[=` and `]]` */
  src: string;
  /** the same value from the core, called here directly */
  expected: () => ArrayLike<number> | number;
  digits: number;
  fixed?: boolean;
  /** the shape of the rendered value: text as shown, or KaTeX source */
  shape: RegExp;
}

interface Case {
  name: string;
  /** in a paragraph, in $…$, in $$…$$, or in a table cell (as text or as $…$) */
  where: 'text' | 'inline' | 'display' | 'cell' | 'cell-math';
  /** the text or TeX around the values, `{0}`, `{1}`… for them; no digits (they are read back) */
  template: string;
  values: Value[];
}

const NUM_TEXT = /^−?\d+(,\d+)?$/;
const CASES: Case[] = [
  {
    name: 'text, num: a call on an array literal and a nested call',
    where: 'text',
    template: 'le produit scalaire vaut {0}, donc',
    values: [
      {
        src: 'quatDot([1, 0, 0, 0], eulerToQuaternion(90°, 0, 0)) | 4',
        expected: () => core.quatDot(f64(1, 0, 0, 0), core.eulerToQuaternion(rad(90), 0, 0)),
        digits: 4,
        shape: NUM_TEXT,
      },
    ],
  },
  {
    name: 'text, no format: num with 4 decimals',
    where: 'text',
    template: 'ramené dans l’intervalle, {0} radian',
    values: [{ src: 'wrapPi(4)', expected: () => core.wrapPi(4), digits: 4, shape: NUM_TEXT }],
  },
  {
    name: 'text, fixed decimals (3f)',
    where: 'text',
    template: 'sa norme vaut {0} exactement',
    values: [
      {
        src: 'quatNorm([0.6, 0.8, 0, 0]) | 3f',
        expected: () => core.quatNorm(f64(0.6, 0.8, 0, 0)),
        digits: 3,
        fixed: true,
        shape: /^\d,\d{3}$/,
      },
    ],
  },
  {
    name: 'text, negative angles and a negative result',
    where: 'text',
    template: 'un produit scalaire négatif, {0}.',
    values: [
      {
        src: 'quatDot(eulerToQuaternion(170°, 0, 0), eulerToQuaternion(-170°, 0, 0)) | 4',
        expected: () => core.quatDot(core.eulerToQuaternion(rad(170), 0, 0), core.eulerToQuaternion(rad(-170), 0, 0)),
        digits: 4,
        shape: /^−\d,\d+$/,
      },
    ],
  },
  {
    name: 'text, indexing a call: three entries of a row',
    where: 'text',
    template: 'la troisième ligne, {0}, {1}, {2}, est le nez',
    values: [6, 7, 8].map((k) => ({
      src: `eulerToMatrix(30°, 45°, 60°)[${k}] | 4`,
      expected: () => core.eulerToMatrix(rad(30), rad(45), rad(60))[k],
      digits: 4,
      shape: NUM_TEXT,
    })),
  },
  {
    name: 'text, deg: an angle in radians from the core, indexed, shown in degrees',
    where: 'text',
    template: 'le cap vaut {0} ici',
    values: [
      {
        src: 'quaternionToEuler([0.5, 0.5, 0.5, 0.5])[0] | deg 1',
        expected: () => core.degrees(core.quaternionToEuler(f64(0.5, 0.5, 0.5, 0.5))[0]),
        digits: 1,
        shape: /^−?\d+(,\d)?°$/,
      },
    ],
  },
  {
    name: 'text, tuple of deg(…) of a call',
    where: 'text',
    template: 'la forme canonique est {0} en degrés',
    values: [
      {
        src: 'deg(canonicalEuler(30°, 100°, 20°)) | tuple 0',
        expected: () => Array.from(core.canonicalEuler(rad(30), rad(100), rad(20)), (x) => core.degrees(x)),
        digits: 0,
        shape: /^\(−?\d+\u00a0; −?\d+\u00a0; −?\d+\)$/,
      },
    ],
  },
  {
    name: 'text, tuple: nested call with an array argument',
    where: 'text',
    template: 'le nez regarde vers {0} après le tangage',
    values: [
      {
        src: 'quatRotateVector(eulerToQuaternion(0, 90°, 0), [0, 0, 1]) | tuple 0',
        expected: () => core.quatRotateVector(core.eulerToQuaternion(0, rad(90), 0), f64(0, 0, 1)),
        digits: 0,
        shape: /^\(−?\d+\u00a0; −?\d+\u00a0; −?\d+\)$/,
      },
    ],
  },
  {
    name: 'text, quat',
    where: 'text',
    template: 'le quaternion {0} de cette orientation',
    values: [
      {
        src: 'eulerToQuaternion(30°, 45°, 60°) | quat 4',
        expected: () => core.eulerToQuaternion(rad(30), rad(45), rad(60)),
        digits: 4,
        shape: /^\[\S+ \(\S+ \S+ \S+\)\]$/,
      },
    ],
  },
  {
    name: 'inline math, mat',
    where: 'inline',
    template: 'M = {0}',
    values: [
      {
        src: 'eulerToMatrix(90°, 0, 0) | mat 0',
        expected: () => core.eulerToMatrix(rad(90), 0, 0),
        digits: 0,
        shape: /^\\begin\{bmatrix\}.*\\end\{bmatrix\}$/,
      },
    ],
  },
  {
    name: 'inline math, num of a nested call on an array',
    where: 'inline',
    template: '\\cos\\omega = {0}',
    values: [
      {
        src: 'quatDot([1, 0, 0, 0], eulerToQuaternion(90°, 0, 0)) | 4',
        expected: () => core.quatDot(f64(1, 0, 0, 0), core.eulerToQuaternion(rad(90), 0, 0)),
        digits: 4,
        shape: /^-?\d+(\{,\}\d+)?$/,
      },
    ],
  },
  {
    name: 'inline math, deg of an indexed call',
    where: 'inline',
    template: 'h = {0}',
    values: [
      {
        src: 'quaternionToEuler(eulerToQuaternion(30°, 45°, 60°))[0] | deg 2',
        expected: () => core.degrees(core.quaternionToEuler(core.eulerToQuaternion(rad(30), rad(45), rad(60)))[0]),
        digits: 2,
        shape: /^-?\d+(\{,\}\d+)?\^\\circ$/,
      },
    ],
  },
  {
    name: 'inline math, tuple',
    where: 'inline',
    template: 'P = {0}',
    values: [
      {
        src: 'polarToCartesian(3, 135°) | tuple 3',
        expected: () => core.polarToCartesian(3, rad(135)),
        digits: 3,
        shape: /^\(.*;\\ .*\)$/,
      },
    ],
  },
  {
    name: 'display math, mat',
    where: 'display',
    template: 'M = {0}',
    values: [
      {
        src: 'eulerToMatrix(30°, 45°, 60°) | mat 4',
        expected: () => core.eulerToMatrix(rad(30), rad(45), rad(60)),
        digits: 4,
        shape: /^\\begin\{bmatrix\}.*\\end\{bmatrix\}$/,
      },
    ],
  },
  {
    name: 'display math, quat of slerp on an array and a nested call',
    where: 'display',
    template: '\\operatorname{slerp}\\left(\\mathbf{q}_a, \\mathbf{q}_b, t\\right) = {0},',
    values: [
      {
        src: 'slerp([1, 0, 0, 0], eulerToQuaternion(90°, 0, 0), 0.5) | quat 7',
        expected: () => core.slerp(f64(1, 0, 0, 0), core.eulerToQuaternion(rad(90), 0, 0), 0.5),
        digits: 7,
        shape: /^\[.*\\ \(.*\)\]$/,
      },
    ],
  },
  {
    name: 'display math, two indexed values with fixed decimals',
    where: 'display',
    template: 'a = {0},\\quad b = {1}',
    values: [6, 7].map((k) => ({
      src: `eulerToMatrix(30°, 45°, 60°)[${k}] | 4f`,
      expected: () => core.eulerToMatrix(rad(30), rad(45), rad(60))[k],
      digits: 4,
      fixed: true,
      shape: /^-?\d\{,\}\d{4}$/,
    })),
  },
  {
    name: 'table cell, text: the separator written \\|',
    where: 'cell',
    template: 'le nez pique de {0}',
    values: [
      {
        src: 'quaternionToEuler(eulerToQuaternion(30°, 45°, 60°))[1] | deg 0',
        expected: () => core.degrees(core.quaternionToEuler(core.eulerToQuaternion(rad(30), rad(45), rad(60)))[1]),
        digits: 0,
        shape: /^−?\d+°$/,
      },
    ],
  },
  {
    name: 'table cell, inline math: the separator written \\|',
    where: 'cell-math',
    template: '\\mathbf{q} = {0}',
    values: [
      {
        src: 'eulerToQuaternion(30°, 45°, 60°) | quat 4',
        expected: () => core.eulerToQuaternion(rad(30), rad(45), rad(60)),
        digits: 4,
        shape: /^\[.*\\ \(.*\)\]$/,
      },
    ],
  },
];

/** The case's Markdown: its template with each value written `[[= src ]]` (`\|` in a table). */
const fill = (c: Case) =>
  c.template.replace(/\{(\d+)\}/g, (_, i) => {
    const src = c.values[Number(i)].src;
    return `[[= ${c.where.startsWith('cell') ? src.replace('|', '\\|') : src} ]]`;
  });

/** The lesson: each case between the markers CAS<i> and FIN<i>. */
function lessonBody(): string {
  return CASES.map((c, i) => {
    if (c.where === 'text') return `CAS${i} ${fill(c)} FIN${i}\n`;
    if (c.where === 'inline') return `CAS${i} $${fill(c)}$ FIN${i}\n`;
    if (c.where === 'cell') return `| cas | valeur |\n|---|---|\n| un | CAS${i} ${fill(c)} FIN${i} |\n`;
    if (c.where === 'cell-math') return `| cas | valeur |\n|---|---|\n| un | CAS${i} $${fill(c)}$ FIN${i} |\n`;
    return `CAS${i}\n\n$$\n${fill(c)}\n$$\n\nFIN${i}\n`;
  }).join('\n');
}

const decode = (s: string) =>
  s
    .replace(/&#x([0-9a-f]+);/gi, (_, h) => String.fromCodePoint(parseInt(h, 16)))
    .replace(/&#(\d+);/g, (_, d) => String.fromCodePoint(Number(d)))
    .replace(/&nbsp;/g, '\u00a0')
    .replace(/&lt;/g, '<')
    .replace(/&gt;/g, '>')
    .replace(/&quot;/g, '"')
    .replace(/&amp;/g, '&');

const escapeRe = (s: string) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

/** The pieces of `rendered` that stand where the template has {0}, {1}…, in order. */
function slots(template: string, rendered: string): string[] | null {
  const norm = (s: string) => s.replace(/[ \t\r\n]+/g, ' ').trim();
  const re = new RegExp(
    `^${norm(template)
      .split(/\{\d+\}/)
      .map(escapeRe)
      .join('(.+?)')}$`,
  );
  const m = norm(rendered).match(re);
  return m ? m.slice(1) : null;
}

/** French numbers in text: `−0,7071`, `1 000,5` (narrow no-break space). */
function textNumbers(s: string): string[] {
  return [...s.matchAll(/[−-]?\d+(?:\u202f\d{3})*(?:,\d+)?/g)].map((m) => m[0]);
}
const parseFr = (s: string) =>
  Number(
    s
      .replace('−', '-')
      .replace(/\u202f/g, '')
      .replace(',', '.'),
  );

/** The numbers KaTeX wrote in its MathML output, with their signs: `<mo>−</mo><mn>0,7071</mn>`. */
function mathmlNumbers(html: string): string[] {
  const math = html.match(/<math[\s\S]*?<\/math>/)?.[0] ?? '';
  const body = math.replace(/<annotation[\s\S]*?<\/annotation>/, '');
  return [...body.matchAll(/(<mo>[−-]<\/mo>\s*)?<mn>([^<]*)<\/mn>/g)].map((m) => `${m[1] ? '−' : ''}${decode(m[2])}`);
}

function expectNumbers(label: string, shown: string[], expected: number[], digits: number, fixed: boolean) {
  const tolerance = 0.5 * 10 ** -digits + 1e-12;
  const actual = shown.map(parseFr);
  const diff = actual.length === expected.length ? Math.max(0, ...actual.map((a, k) => Math.abs(a - expected[k]))) : Infinity;
  const decimals = shown.map((s) => s.split(',')[1]?.length ?? 0);
  const badDecimals = decimals.filter((d) => (fixed ? d !== digits : d > digits));
  if (!(diff <= tolerance) || badDecimals.length) {
    throw new Error(
      `${label}:\n  expected (core) ${JSON.stringify(expected)} with ${fixed ? 'exactly' : 'at most'} ${digits} decimals\n` +
        `  shown           ${JSON.stringify(shown)}\n  difference ${diff} (tolerance ${tolerance}), decimals ${JSON.stringify(decimals)}`,
    );
  }
}

describe('computed values in the built page equal the core’s', () => {
  let built: Built;
  beforeAll(() => {
    for (const c of CASES) expect(/\d/.test(c.template.replace(/\{\d+\}/g, '')), `template without digits: ${c.template}`).toBe(false);
    built = buildLesson('01-calculs.md', lessonBody());
  }, 170_000);

  it('the lesson builds', () => {
    expect(built.status, built.output.slice(-3000)).toBe(0);
    expect(built.html, 'the lesson’s page is in the output').toBeDefined();
  });

  it.each(CASES.map((c, i) => [c.name, c, i] as const))('%s', (_, c, i) => {
    const html = built.html ?? '';
    const start = html.indexOf(`CAS${i}`);
    const end = html.indexOf(`FIN${i}`, start);
    expect(start >= 0 && end > start, `markers CAS${i}…FIN${i} in the page`).toBe(true);
    const chunk = html.slice(start + `CAS${i}`.length, end);
    const expected = c.values.map((v) => {
      const e = v.expected();
      return typeof e === 'number' ? [e] : Array.from(e);
    });
    if (c.where === 'text' || c.where === 'cell') {
      const text = decode(chunk.replace(/<[^>]*>/g, ''));
      const pieces = slots(c.template, text);
      expect(pieces, `the text around the values is the lesson’s: ${JSON.stringify(text)}`).not.toBeNull();
      pieces!.forEach((piece, k) => {
        expect(piece, `value ${k} shaped like ${c.values[k].shape}`).toMatch(c.values[k].shape);
        expectNumbers(
          `${c.name}, value ${k} « ${piece} »`,
          textNumbers(piece),
          expected[k],
          c.values[k].digits,
          c.values[k].fixed ?? false,
        );
      });
      return;
    }
    // math: KaTeX rendered it (display math in a katex-display block), from TeX with the values in
    // place, and its MathML output carries the core's numbers
    expect(chunk, 'rendered by KaTeX').toContain('class="katex"');
    if (c.where === 'display') expect(chunk, 'display math').toContain('class="katex-display"');
    expect(chunk, 'no [[= left').not.toContain('[[=');
    const tex = decode(chunk.match(/<annotation encoding="application\/x-tex">([\s\S]*?)<\/annotation>/)?.[1] ?? '');
    const pieces = slots(c.template, tex);
    expect(pieces, `the TeX around the values is the lesson’s: ${JSON.stringify(tex)}`).not.toBeNull();
    pieces!.forEach((piece, k) => expect(piece, `value ${k} in TeX shaped like ${c.values[k].shape}`).toMatch(c.values[k].shape));
    const shown = mathmlNumbers(chunk);
    const fixed = c.values.every((v) => v.fixed);
    expectNumbers(`${c.name} (KaTeX MathML)`, shown, expected.flat(), Math.min(...c.values.map((v) => v.digits)), fixed);
  });
});

describe('a bad computed value fails the build, with the lesson file and the expression', () => {
  it.each([
    ['an unknown function', '01-fonction-inconnue.md', 'Le cap vaut [[= fooBar(30°) | 4 ]] ici.\n', 'fooBar(30°)'],
    [
      'a missing argument (the core’s error)',
      '01-argument-manquant.md',
      '$$\nM = [[= eulerToMatrix(30°, 45°) | mat 4 ]]\n$$\n',
      'eulerToMatrix(30°, 45°)',
    ],
    [
      'a matrix where a number is expected',
      '01-matrice-en-nombre.md',
      'La matrice vaut [[= eulerToMatrix(30°, 45°, 60°) | 4 ]] ici.\n',
      'eulerToMatrix(30°, 45°, 60°)',
    ],
    [
      'an index out of range',
      '01-indice-hors-limites.md',
      'La dixième case vaut $[[= eulerToMatrix(0, 0, 0)[9] | 4 ]]$ ici.\n',
      'eulerToMatrix(0, 0, 0)[9]',
    ],
    [
      'a [[= without its ]]',
      '01-non-ferme.md',
      'Le quaternion [[= eulerToQuaternion(90°, 0, 0) | quat 4 reste ouvert.\n',
      'eulerToQuaternion(90°, 0, 0)',
    ],
  ])('%s', (_, name, body, expression) => {
    const r = buildLesson(name, body);
    const tail = r.output.slice(-3000);
    expect(r.status, tail).not.toBe(0);
    expect(r.output, tail).toContain(name);
    expect(r.output, tail).toContain(expression);
  });
});

describe('the post-build check refuses a page that shows NaN, undefined, Infinity or [object Object]', () => {
  it('fails the build and names the lesson file and each broken value', () => {
    const name = '01-valeurs-cassees.md';
    const r = buildLesson(name, 'Le résultat vaut NaN ici, puis undefined, puis Infinity et enfin [object Object].\n');
    const tail = r.output.slice(-3000);
    expect(r.status, tail).not.toBe(0);
    expect(r.output, tail).toContain(`chapitre-1/${name}`);
    for (const broken of ['« NaN »', '« undefined »', '« Infinity »', '« [object Object] »']) expect(r.output, tail).toContain(broken);
  });
});

describe('the post-build check reads what a reader sees', () => {
  let dir: string;
  beforeAll(() => {
    dir = fs.mkdtempSync(path.join(os.tmpdir(), 'maths3d-texte-'));
  });
  afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));
  const check = (html: string) => {
    fs.writeFileSync(path.join(dir, 'page.html'), html);
    return checkPage(dir, 'page.html', path.join(dir, 'aucun-contenu')).map((p: { what: string }) => p.what);
  };

  it('refuses NaN, undefined and Infinity in prose and as code alike (a reader cannot tell them apart)', () => {
    expect(check('<p>Le résultat n’est pas un nombre (<code>NaN</code>), ni <code>Infinity</code>.</p>').length, 'as code').toBe(2);
    expect(check('<p>Le résultat vaut NaN.</p>').length, 'NaN in prose').toBe(1);
    expect(check('<p>Le résultat vaut <code>NaN + 1</code>.</p>').length, 'NaN inside a longer piece of code').toBe(1);
  });

  it('finds NaN spelled out by KaTeX one letter per span', () => {
    const html = '<p><span class="katex-html"><span class="mord">N</span><span class="mord">a</span><span class="mord">N</span></span></p>';
    expect(check(html)).toEqual([expect.stringContaining('« NaN »')]);
  });

  it('finds a [[= left in KaTeX’s output, whose spaces KaTeX dropped', () => {
    const html = '<p><span class="katex-html"><span>[[=</span><span>eulerToMatrix(30°,45°,60°)∣mat4]]</span></span></p>';
    expect(check(html)).toEqual([expect.stringContaining('[[=eulerToMatrix(30°,45°,60°)∣mat4]]')]);
  });

  it('finds undefined in a value read aloud (aria-valuetext)', () => {
    expect(check('<input type="range" aria-valuetext="undefined degrés">')).toEqual([expect.stringContaining('« undefined »')]);
  });

  it('ignores scripts, styles and comments, and words that only contain the names', () => {
    const html =
      '<script>let a = undefined; if (Number.isNaN(a)) a = Infinity;</script><style>/* NaN */</style><!-- [[= x ]] --><p>NaNa, Infinityx, undefinedness.</p>';
    expect(check(html)).toEqual([]);
    expect(pageText(html)).not.toContain('let a');
  });
});
