// The site's security rules, checked on the built pages and the sources: one CSP per page
// (no inline script, no eval; 'wasm-unsafe-eval' for the core), no inline script anywhere,
// no innerHTML in the site's code.
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { builtPages, dist, root } from '../helpers/lessons';

function sources(dir: string): string[] {
  return fs
    .readdirSync(dir, { withFileTypes: true })
    .flatMap((e) =>
      e.isDirectory() ? sources(path.join(dir, e.name)) : /\.(ts|mjs|js|astro)$/.test(e.name) ? [path.join(dir, e.name)] : [],
    );
}

describe('security', () => {
  it.each(builtPages().map((p) => [p]))('%s: a strict CSP, and no inline script', (page) => {
    const html = fs.readFileSync(path.join(dist, page), 'utf8');
    const csp = html.match(/<meta http-equiv="Content-Security-Policy" content="([^"]+)"/)?.[1] ?? '';
    expect(csp).toContain("default-src 'self'");
    expect(csp).toContain("script-src 'self' 'wasm-unsafe-eval'");
    expect(csp).not.toContain("'unsafe-eval'");
    expect(csp).not.toMatch(/script-src[^;]*'unsafe-inline'/);
    const inline = [...html.matchAll(/<script(?![^>]*\ssrc=)[^>]*>([\s\S]*?)<\/script>/g)].filter((m) => m[1].trim());
    expect(
      inline.map((m) => m[0].slice(0, 80)),
      `script en ligne dans ${page}`,
    ).toEqual([]);
    expect(html, 'no event handler attribute').not.toMatch(/\son(click|load|error|input)=/);
  });

  it('the site’s code never writes innerHTML or outerHTML, nor calls eval', () => {
    const offenders = sources(path.join(root, 'web')).filter((f) =>
      /\.(inner|outer)HTML\s*=|insertAdjacentHTML|\beval\(|new Function\(/.test(fs.readFileSync(f, 'utf8')),
    );
    expect(offenders.map((f) => path.relative(root, f))).toEqual([]);
  });
});
