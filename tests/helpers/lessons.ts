// The lessons as files: front matter, body, and the built pages in dist/.
import fs from 'node:fs';
import path from 'node:path';
import yaml from 'js-yaml';

export const root = path.resolve(import.meta.dirname, '../..');
export const dist = path.join(root, 'dist');

export interface LessonFile {
  file: string;
  front: Record<string, unknown>;
  body: string;
}

export function lessonFiles(dir = path.join(root, 'content')): string[] {
  return fs
    .readdirSync(dir, { withFileTypes: true })
    .flatMap((e) => (e.isDirectory() ? lessonFiles(path.join(dir, e.name)) : e.name.endsWith('.md') ? [path.join(dir, e.name)] : []));
}

export function readLesson(file: string): LessonFile {
  const src = fs.readFileSync(file, 'utf8');
  const m = src.match(/^---\n([\s\S]*?)\n---\n/);
  if (!m) throw new Error(`${file}: pas d’en-tête (front matter)`);
  return { file: path.relative(root, file), front: yaml.load(m[1]) as Record<string, unknown>, body: src.slice(m[0].length) };
}

/** The lessons in reading order (chapter, then order), from their front matter, with their page's path (`chapitre-2/slerp`). */
export function lessonsInOrder(): { title: string; chapter: number; order: number; slug: string }[] {
  return lessonFiles()
    .map(readLesson)
    .map((l) => ({
      ...(l.front as { title: string; chapter: number; order: number }),
      slug: l.file
        .replace(/^content\//, '')
        .replace(/\/\d+-/, '/')
        .replace(/\.md$/, ''),
    }))
    .sort((a, b) => a.chapter - b.chapter || a.order - b.order);
}

export function builtPages(dir = dist, prefix = ''): string[] {
  return fs
    .readdirSync(dir, { withFileTypes: true })
    .flatMap((e) =>
      e.isDirectory() ? builtPages(path.join(dir, e.name), `${prefix}${e.name}/`) : e.name.endsWith('.html') ? [`${prefix}${e.name}`] : [],
    );
}

/** Page file → its URL path (`chapitre-1/x/index.html` → `/chapitre-1/x/`). */
export function pageUrl(file: string): string {
  return `/${file.replace(/index\.html$/, '')}`;
}

/**
 * The environment for a child build: without what vitest adds to process.env (BASE_URL,
 * MODE, NODE_ENV=test…), which Astro would read as its own.
 */
export function buildEnv(extra: Record<string, string>): NodeJS.ProcessEnv {
  const env = { ...process.env };
  for (const k of Object.keys(env)) if (/^(BASE_URL|MODE|DEV|PROD|SSR|NODE_ENV|VITEST.*|TEST)$/.test(k)) delete env[k];
  return { ...env, ASTRO_TELEMETRY_DISABLED: '1', ...extra };
}

/**
 * A fresh output folder for a test build, inside the checkout (.cache/test-builds, ignored by
 * git). Inside, not in the system's temporary folder: for an outDir outside the working
 * directory, Astro writes its prerendering bundle to the shared `./.astro/`, and two test builds
 * running at once (two vitest workers) then rendered each other's lessons.
 */
export function testOutDir(prefix: string): string {
  const parent = path.join(root, '.cache', 'test-builds');
  fs.mkdirSync(parent, { recursive: true });
  return fs.mkdtempSync(path.join(parent, prefix));
}

/** The aide-mémoire's formula groups, in order (web/revision/aide-memoire.md's `##` headings). */
export const AIDE_MEMOIRE_GROUPS = ['Coordonnées', 'Matrices', 'Angles d’Euler', 'Quaternions', 'Conversions', 'Interpolation'];
