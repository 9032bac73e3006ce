// One registry entry per widget: every widget id has a model, a loader of its view and a lesson
// that embeds it; every widget a lesson embeds is registered.
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { lessonFiles, root } from '../helpers/lessons';
import { REGISTRY } from '../../web/widgets/registry.mjs';

const embedded = new Map<string, string[]>();
for (const file of lessonFiles()) {
  for (const m of fs.readFileSync(file, 'utf8').matchAll(/::widget(?:\[[^\]]*\])?\{#([a-z0-9-]+)/g)) {
    embedded.set(m[1], [...(embedded.get(m[1]) ?? []), path.relative(root, file)]);
  }
}

describe('the widget registry', () => {
  it('has one entry per id', () => {
    const ids = REGISTRY.map((e) => e.id);
    expect(ids.length).toBeGreaterThan(0);
    expect(new Set(ids).size, ids.join(', ')).toBe(ids.length);
  });

  it.each(REGISTRY.map((e) => [e.id, e]))('%s: a model with its id, a view loader, a view file, a lesson', async (id, e) => {
    expect(e.model.id).toBe(id);
    const view = await e.load();
    expect(typeof view.default.createView, `${id}: load() gives its view module`).toBe('function');
    expect(fs.existsSync(path.join(root, 'web/widgets', `${id}.ts`)), `web/widgets/${id}.ts`).toBe(true);
    expect(fs.existsSync(path.join(root, 'web/widgets', `${id}.model.mjs`)), `web/widgets/${id}.model.mjs`).toBe(true);
    expect(embedded.get(id as string), `no lesson of content/ embeds ::widget{#${id}}`).toBeDefined();
  });

  it('every widget a lesson embeds is registered', () => {
    const ids = new Set(REGISTRY.map((e) => e.id));
    for (const [id, files] of embedded) expect(ids.has(id), `${files.join(', ')}: ::widget{#${id}}`).toBe(true);
  });

  it('no model imports another model (shared drawing lives in plane.mjs and svg.mjs)', () => {
    for (const e of REGISTRY) {
      const src = fs.readFileSync(path.join(root, 'web/widgets', `${e.id}.model.mjs`), 'utf8');
      expect(src, `${e.id}.model.mjs`).not.toMatch(/from '\.\/[^']+\.model\.mjs'/);
      expect(src.split('\n')[0], `${e.id}.model.mjs starts with // @ts-check`).toBe('// @ts-check');
      expect(src, `${e.id}.model.mjs: @type {…Model}`).toMatch(/@type \{import\('\.\/types'\)\.Model(<[^\n]*>)?\}/);
    }
  });
});
