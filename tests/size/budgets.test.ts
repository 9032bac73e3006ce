// The budgets of ARCHITECTURE.md, measured on the built site, printed and enforced:
// .wasm ≤ 32 KiB gzipped (ARCHITECTURE.md); a text-only page ≤ 30 KiB of JavaScript gzipped; a lesson page with
// widgets ≤ 180 KiB gzipped before the first widget loads its 3D code (three.js and the
// widget modules are loaded on demand); CSS gzipped per page, printed (budget 40 KiB).
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { describe, expect, it } from 'vitest';
import { builtPages, dist } from '../helpers/lessons';

const KIB = 1024;
const gz = (file: string) => zlib.gzipSync(fs.readFileSync(file), { level: 9 }).length;
const asset = (href: string) => path.join(dist, href.replace(/^\//, '').replace(/^(\.\.\/)+/, ''));

/** A chunk and everything it imports statically (`import … from "./x.js"`, `import "./x.js"`). */
function staticGraph(file: string, seen = new Set<string>()): Set<string> {
  if (seen.has(file)) return seen;
  seen.add(file);
  const src = fs.readFileSync(file, 'utf8');
  for (const m of src.matchAll(/(?:^|[;}\s])import\s*(?:[\w$*{},\s]+from\s*)?["']([^"']+\.js)["']/g)) {
    staticGraph(path.resolve(path.dirname(file), m[1]), seen);
  }
  return seen;
}

const dynamicImports = (file: string) =>
  [...fs.readFileSync(file, 'utf8').matchAll(/import\(\s*["']([^"']+\.js)["']\s*\)/g)].map((m) => path.resolve(path.dirname(file), m[1]));

function pageBudget(page: string) {
  const html = fs.readFileSync(path.join(dist, page), 'utf8');
  const entries = [...html.matchAll(/<script[^>]*type="module"[^>]*src="([^"]+)"/g)].map((m) => asset(m[1]));
  const classic = [...html.matchAll(/<script(?![^>]*type="module")[^>]*src="([^"]+)"/g)].map((m) => asset(m[1]));
  const js = new Set<string>(classic);
  for (const e of entries) staticGraph(e, js);
  const hasWidgets = /class="widget[ "]/.test(html);
  if (hasWidgets) {
    // the runtime comes at once on a page with widgets; the widgets' modules and three.js
    // come only when a widget nears the viewport
    for (const e of [...js]) for (const d of dynamicImports(e)) staticGraph(d, js);
  }
  const css = [...html.matchAll(/<link[^>]*rel="stylesheet"[^>]*href="([^"]+)"/g)].map((m) => asset(m[1]));
  const bytes = (files: Iterable<string>) => [...files].reduce((s, f) => s + gz(f), 0);
  const threeLoaded = [...js].some((f) => fs.readFileSync(f, 'utf8').includes('WebGLRenderer'));
  return { hasWidgets, js: bytes(js), css: bytes(css), files: [...js].map((f) => path.basename(f)), threeLoaded };
}

describe('budgets', () => {
  it('the .wasm is at most 32 KiB gzipped', () => {
    const wasm = fs.readdirSync(path.join(dist, 'assets')).filter((f) => f.endsWith('.wasm'));
    expect(wasm.length).toBe(1);
    const size = gz(path.join(dist, 'assets', wasm[0]));
    const raw = fs.statSync(path.join(dist, 'assets', wasm[0])).size;
    console.log(`.wasm : ${raw} octets, ${size} octets gzip (${(size / KIB).toFixed(1)} Kio ; budget 32 Kio)`);
    expect(size).toBeLessThanOrEqual(32 * KIB);
  });

  it.each(builtPages().map((p) => [p]))('%s: JavaScript and CSS within budget', (page) => {
    const b = pageBudget(page);
    const limit = b.hasWidgets ? 180 * KIB : 30 * KIB;
    console.log(
      `${page} : JS ${(b.js / KIB).toFixed(1)} Kio gzip (budget ${limit / KIB}) · CSS ${(b.css / KIB).toFixed(1)} Kio gzip · ${b.files.join(', ')}`,
    );
    expect(b.threeLoaded, `${page}: three.js must not load before a widget nears the viewport`).toBe(false);
    expect(b.js).toBeLessThanOrEqual(limit);
    expect(b.css).toBeLessThanOrEqual(40 * KIB);
  });
});
