// Every internal link of the built site resolves: the page exists, and so does the anchor.
import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { builtPages, dist, pageUrl } from '../helpers/lessons';

const ids = (html: string) => new Set([...html.matchAll(/\sid="([^"]+)"/g)].map((m) => m[1]));

function target(url: string): string | null {
  const p = url.replace(/^\//, '');
  for (const candidate of [p, path.join(p, 'index.html')]) {
    const f = path.join(dist, candidate);
    if (fs.existsSync(f) && fs.statSync(f).isFile()) return f;
  }
  return null;
}

describe('internal links', () => {
  it.each(builtPages().map((p) => [p]))('%s: every link and anchor resolves', (page) => {
    const html = fs.readFileSync(path.join(dist, page), 'utf8');
    const here = pageUrl(page);
    const broken: string[] = [];
    for (const m of html.matchAll(/<a\s[^>]*href="([^"]+)"/g)) {
      const href = m[1].replace(/&amp;/g, '&');
      if (/^(https?:|mailto:)/.test(href)) {
        broken.push(`${href} (lien externe : le site n’en a pas)`);
        continue;
      }
      const [p, frag] = href.split('#');
      const url = p === '' ? here : new URL(p, `http://x${here}`).pathname;
      const file = target(url);
      if (!file) {
        broken.push(`${href} (page introuvable)`);
        continue;
      }
      if (frag && !ids(fs.readFileSync(file, 'utf8')).has(decodeURIComponent(frag))) broken.push(`${href} (ancre introuvable)`);
    }
    expect(broken, `liens cassés dans ${page}`).toEqual([]);
  });
});
