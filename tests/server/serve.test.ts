// scripts/serve.mjs in this process, on a small site in a temporary folder: what a hostile or
// merely unusual client sends (malformed targets, other methods, half-closed sockets, files
// that vanish mid-request) gets an answer and never ends the server; and what any static
// server does (security headers on every response, no way out of the site, base path, folder
// redirects, ETag / Last-Modified, byte ranges, HEAD).
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import type { Server } from 'node:http';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { builtPages, dist, pageUrl } from '../helpers/lessons';
import {
  expectStatus,
  startServer,
  stopServer,
  MALFORMED,
  makeSite,
  rawRequest,
  requestText,
  type Fixture,
  type RawResponse,
} from './http';

const SECURITY = ['content-security-policy', 'x-content-type-options', 'referrer-policy', 'x-frame-options'];
const securityOf = (r: RawResponse) => Object.fromEntries(SECURITY.map((h) => [h, r.headers[h]]));

const start = startServer;
const stop = stopServer;

let fx: Fixture;
let server: Server;
let port: number;
const get = (target: string, headers: Record<string, string> = {}, method = 'GET') =>
  rawRequest(port, requestText(target, { method, headers }));

beforeAll(async () => {
  fx = makeSite();
  ({ server, port } = await start({ dir: fx.site }));
});
afterAll(async () => {
  if (server) await stop(server);
  fx?.remove();
});

describe('serve(): nothing a client sends ends the server', () => {
  // `//[` is a path that decodes (to a file named `[` that does not exist): 404, not 400
  const expected = (target: string) => (target === '//[' ? 404 : 400);

  it.each(MALFORMED.map((t): [string] => [t]))(
    'the target %s gets its 4xx, and the server answers the next request',
    async (target: string) => {
      const r = await get(target);
      expectStatus(r, expected(target), `GET ${target}`);
      expect(r.headers['content-security-policy'], `GET ${target}: the security headers`).toBeTruthy();
      expectStatus(await get('/'), 200, `GET / after GET ${target}`);
    },
  );

  it('a file deleted while its request is being handled gets a 404 (or its whole body), and the server goes on', async () => {
    const file = path.join(fx.site, 'assets/volatile.css');
    const content = 'p { color: teal; }\n'.repeat(300);
    const moments: Array<[string, (f: () => void) => void]> = [
      ['synchronously after the handler', (f) => f()],
      ['on the next tick', (f) => process.nextTick(f)],
      ['on setImmediate', (f) => setImmediate(f)],
      ['after 1 ms', (f) => setTimeout(f, 1)],
    ];
    const wrong: string[] = [];
    for (const [when, schedule] of moments) {
      for (const encoding of ['identity', 'gzip']) {
        fs.writeFileSync(file, content);
        const remove = (req: { url?: string }) => req.url === '/assets/volatile.css' && schedule(() => fs.rmSync(file, { force: true }));
        server.on('request', remove);
        const r = await get('/assets/volatile.css', { 'Accept-Encoding': encoding });
        server.off('request', remove);
        const body = r.headers['content-encoding'] === 'gzip' && r.status === 200 ? zlib.gunzipSync(r.body).toString() : r.body.toString();
        const ok = (r.status === 200 && body === content) || (r.status === 404 && body.includes('Page introuvable'));
        if (!ok)
          wrong.push(
            `deleted ${when} (${encoding}): status ${r.status}, ${body.length} bytes (expected 200 with ${content.length} bytes, or 404); ${JSON.stringify(r.head)}`,
          );
      }
    }
    expect(wrong, 'responses neither a whole 200 nor a 404').toEqual([]);
    expectStatus(await get('/'), 200, 'GET / afterwards');
  });

  it('a client that half-closes after its request still gets the whole response', async () => {
    const cases: Array<[string, Record<string, string>, Buffer]> = [
      ['/assets/big.bin', {}, fx.big],
      ['/', {}, fs.readFileSync(path.join(fx.site, 'index.html'))],
      ['/assets/style.css', { 'Accept-Encoding': 'gzip' }, Buffer.from(fx.css)],
    ];
    for (const [target, headers, expected] of cases) {
      const extra = Object.entries(headers)
        .map(([k, v]) => `${k}: ${v}\r\n`)
        .join('');
      const r = await rawRequest(port, `GET ${target} HTTP/1.1\r\nHost: 127.0.0.1\r\n${extra}\r\n`, { halfClose: true });
      expectStatus(r, 200, `GET ${target}, then end()`);
      const body = r.headers['content-encoding'] === 'gzip' ? zlib.gunzipSync(r.body) : r.body;
      expect(body.length, `GET ${target}, then end(): bytes received (expected ${expected.length})`).toBe(expected.length);
      expect(body.equals(expected), `GET ${target}, then end(): the body is the file`).toBe(true);
    }
  });
});

describe('serve(): what any static server does', () => {
  it('POST, PUT, DELETE, PATCH and OPTIONS get 405 with Allow: GET, HEAD', async () => {
    for (const method of ['POST', 'PUT', 'DELETE', 'PATCH', 'OPTIONS']) {
      const r = await rawRequest(port, requestText('/', { method, body: method === 'OPTIONS' ? '' : 'x=1' }));
      expectStatus(r, 405, `${method} /`);
      expect(r.headers.allow, `${method} /: Allow`).toBe('GET, HEAD');
      expect(r.body.toString(), `${method} /: not the page`).not.toContain('Accueil du cours');
    }
    expectStatus(await get('/'), 200, 'GET / afterwards');
  });

  it('a 404, a 400, a 405 and a 301 carry the same security headers as a 200, CSP included', async () => {
    const ok = await get('/');
    expectStatus(ok, 200, 'GET /');
    expect(ok.headers['content-security-policy'] ?? '', 'the 200 has a CSP').toContain("default-src 'self'");
    const others: Array<[string, RawResponse]> = [
      ['404', await get('/nulle-part')],
      ['400', await get('/%')],
      ['405', await get('/', {}, 'DELETE')],
      ['301', await get('/chapitre-2/slerp')],
      ['200 (a stylesheet)', await get('/assets/style.css')],
    ];
    for (const [what, r] of others) expect(securityOf(r), `the security headers of a ${what}`).toEqual(securityOf(ok));
    expect(others[0][1].body.toString(), 'the 404 is the site’s 404.html').toContain('Page introuvable (404)');
  });

  it('nothing outside the site is served: symlinks out, `..`, `%2e%2e` (a symlink inside is followed)', async () => {
    for (const target of [
      '/fuite/secret.txt',
      '/fuite.txt',
      '/fuite/',
      '/../outside/secret.txt',
      '/%2e%2e/outside/secret.txt',
      '/assets/..%2f..%2foutside%2fsecret.txt',
    ]) {
      const r = await get(target);
      expectStatus(r, 404, `GET ${target}`);
      expect(r.body.toString(), `GET ${target}`).not.toContain(fx.secret);
    }
    const alias = await get('/alias.html');
    expectStatus(alias, 200, 'GET /alias.html (a symlink to index.html)');
    expect(alias.body.toString()).toBe(fs.readFileSync(path.join(fx.site, 'index.html'), 'utf8'));
  });

  it('a folder named without its slash redirects to the slash form, keeping the query, never to another host', async () => {
    const cases: Array<[string, string]> = [
      ['/chapitre-2/slerp?t=0.5&h0=10', '/chapitre-2/slerp/?t=0.5&h0=10'],
      ['/chapitre-2/slerp', '/chapitre-2/slerp/'],
      ['/chapitre-2', '/chapitre-2/'],
      ['//chapitre-2//slerp', '/chapitre-2/slerp/'],
    ];
    for (const [target, location] of cases) {
      const r = await get(target);
      expect([301, 308], `GET ${target}: a permanent redirect (got ${r.status})`).toContain(r.status);
      expect(r.headers.location, `GET ${target}: Location`).toBe(location);
    }
    const lesson = await get('/chapitre-2/slerp/?t=0.5');
    expectStatus(lesson, 200, 'GET /chapitre-2/slerp/?t=0.5');
    expect(lesson.body.toString()).toContain('Leçon slerp');
    expectStatus(await get('/index.html/'), 404, 'GET /index.html/ (a file named as a folder)');
  });

  it('ETag and Last-Modified: 304 for If-None-Match and If-Modified-Since, 200 again once the file changes', async () => {
    const file = path.join(fx.site, 'assets/etag.css');
    fs.writeFileSync(file, 'a { color: red; }\n');
    fs.utimesSync(file, new Date('2026-01-01T00:00:00Z'), new Date('2026-01-01T00:00:00Z'));
    const first = await get('/assets/etag.css');
    expectStatus(first, 200, 'GET');
    const { etag, 'last-modified': lastModified } = first.headers;
    expect(etag, 'an ETag').toMatch(/^(W\/)?"[^"]+"$/);
    expect(lastModified, 'Last-Modified').toBe('Thu, 01 Jan 2026 00:00:00 GMT');
    const revalidations: Array<[string, Record<string, string>, number]> = [
      ['If-None-Match: its ETag', { 'If-None-Match': etag }, 304],
      ['If-None-Match: W/ + its ETag, among others', { 'If-None-Match': `"autre", W/${etag.replace(/^W\//, '')}` }, 304],
      ['If-None-Match: *', { 'If-None-Match': '*' }, 304],
      ['If-None-Match: another tag', { 'If-None-Match': '"autre"' }, 200],
      ['If-Modified-Since: its Last-Modified', { 'If-Modified-Since': lastModified }, 304],
      ['If-Modified-Since: a day later', { 'If-Modified-Since': 'Fri, 02 Jan 2026 00:00:00 GMT' }, 304],
      ['If-Modified-Since: a day earlier', { 'If-Modified-Since': 'Wed, 31 Dec 2025 00:00:00 GMT' }, 200],
      ['If-Modified-Since: not a date', { 'If-Modified-Since': 'hier' }, 200],
      ['If-None-Match wins over If-Modified-Since', { 'If-None-Match': '"autre"', 'If-Modified-Since': lastModified }, 200],
    ];
    for (const [what, headers, status] of revalidations) {
      const r = await get('/assets/etag.css', headers);
      expectStatus(r, status, what);
      if (status === 304) expect(r.body.length, `${what}: a 304 has no body`).toBe(0);
    }
    const gz = await get('/assets/etag.css', { 'Accept-Encoding': 'gzip', 'If-None-Match': etag });
    expectStatus(gz, 304, 'If-None-Match with the identity ETag, gzip accepted');
    fs.writeFileSync(file, 'a { color: blue; }\n');
    fs.utimesSync(file, new Date('2026-02-01T00:00:00Z'), new Date('2026-02-01T00:00:00Z'));
    const changed = await get('/assets/etag.css', { 'If-None-Match': etag });
    expectStatus(changed, 200, 'If-None-Match with the old ETag, after the file changed');
    expect(changed.body.toString()).toBe('a { color: blue; }\n');
    expect(changed.headers.etag, 'a new ETag').not.toBe(etag);
  });

  it('Range: 206 with the exact bytes, 416 past the end, ignored when it cannot apply; Accept-Ranges: bytes', async () => {
    const size = fx.big.length;
    const full = await get('/assets/big.bin');
    expect(full.headers['accept-ranges'], 'Accept-Ranges on a 200').toBe('bytes');
    const satisfiable: Array<[string, number, number]> = [
      ['bytes=0-99', 0, 99],
      ['bytes=1000-1999', 1000, 1999],
      ['bytes=-500', size - 500, size - 1],
      [`bytes=${size - 10}-`, size - 10, size - 1],
      [`bytes=${size - 10}-${size + 1000}`, size - 10, size - 1],
      [`bytes=0-${size - 1}`, 0, size - 1],
    ];
    for (const [range, start, end] of satisfiable) {
      const r = await get('/assets/big.bin', { Range: range });
      expectStatus(r, 206, range);
      expect(r.headers['content-range'], `${range}: Content-Range`).toBe(`bytes ${start}-${end}/${size}`);
      expect(r.body.length, `${range}: bytes received (expected ${end - start + 1})`).toBe(end - start + 1);
      expect(r.body.equals(fx.big.subarray(start, end + 1)), `${range}: the bytes ${start}–${end} of the file`).toBe(true);
    }
    for (const range of [`bytes=${size}-`, `bytes=${size + 5}-${size + 9}`, 'bytes=-0']) {
      const r = await get('/assets/big.bin', { Range: range });
      expectStatus(r, 416, range);
      expect(r.headers['content-range'], `${range}: Content-Range`).toBe(`bytes */${size}`);
    }
    for (const range of ['bytes=5-3', 'octets=0-5', 'bytes=0-1,5-6', 'bytes=abc']) {
      const r = await get('/assets/big.bin', { Range: range });
      expectStatus(r, 200, `${range} (ignored)`);
      expect(r.body.length, `${range}: the whole file`).toBe(size);
    }
    const etag = full.headers.etag;
    expectStatus(await get('/assets/big.bin', { Range: 'bytes=0-9', 'If-Range': etag }), 206, 'If-Range: the current ETag');
    expectStatus(await get('/assets/big.bin', { Range: 'bytes=0-9', 'If-Range': '"ancien"' }), 200, 'If-Range: a stale ETag');
    const css = await get('/assets/style.css', { Range: 'bytes=0-19', 'Accept-Encoding': 'gzip' });
    expectStatus(css, 206, 'a range of a compressible file, gzip accepted');
    expect(css.headers['content-encoding'], 'a range is of the identity bytes').toBeUndefined();
    expect(css.body.toString()).toBe(fx.css.slice(0, 20));
    expectStatus(await get('/assets/empty.txt', { Range: 'bytes=0-0' }), 416, 'a range of an empty file');
    expectStatus(await get('/assets/empty.txt'), 200, 'an empty file');
  });

  it('gzip only when accepted (not for gzip;q=0), Vary: Accept-Encoding either way', async () => {
    const cases: Array<[string, boolean]> = [
      ['gzip', true],
      ['br, gzip;q=0.5', true],
      ['*', true],
      ['gzip;q=0', false],
      ['identity', false],
      ['', false],
    ];
    for (const [accept, gzipped] of cases) {
      const r = await get('/assets/style.css', accept ? { 'Accept-Encoding': accept } : {});
      expectStatus(r, 200, `Accept-Encoding: ${accept}`);
      expect(r.headers['content-encoding'], `Accept-Encoding: ${accept}: Content-Encoding`).toBe(gzipped ? 'gzip' : undefined);
      expect(r.headers.vary, `Accept-Encoding: ${accept}: Vary`).toBe('Accept-Encoding');
      expect((gzipped ? zlib.gunzipSync(r.body) : r.body).toString() === fx.css, `Accept-Encoding: ${accept}: the stylesheet`).toBe(true);
    }
  });

  it('HEAD: the status and headers of GET, no body', async () => {
    for (const [target, headers] of [
      ['/', {}],
      ['/assets/big.bin', {}],
      ['/assets/style.css', { 'Accept-Encoding': 'gzip' }],
      ['/nulle-part', {}],
    ] as const) {
      const g = await get(target, headers);
      const h = await get(target, headers, 'HEAD');
      expectStatus(h, g.status!, `HEAD ${target}`);
      expect(h.body.length, `HEAD ${target}: no body`).toBe(0);
      expect(h.headers['content-length'], `HEAD ${target}: Content-Length (GET sent ${g.body.length} bytes)`).toBe(String(g.body.length));
      for (const name of ['content-type', 'etag', 'content-encoding', 'content-security-policy']) {
        expect(h.headers[name], `HEAD ${target}: ${name}`).toBe(g.headers[name]);
      }
    }
  });
});

describe('serve(): the base path', () => {
  it.each([['cours'], ['/cours'], ['cours/'], ['//cours//']])('base %s is normalized to /cours/', async (base) => {
    const s = await start({ dir: fx.site, base });
    try {
      expect(new URL(s.url).pathname, 'the URL serve() resolves with').toBe('/cours/');
      const home = await rawRequest(s.port, requestText('/cours/'));
      expectStatus(home, 200, 'GET /cours/');
      expect(home.body.toString()).toContain('Accueil du cours');
      const bare = await rawRequest(s.port, requestText('/cours?x=1'));
      expect(bare.headers.location, 'GET /cours?x=1: Location').toBe('/cours/?x=1');
      const lesson = await rawRequest(s.port, requestText('/cours/chapitre-2/slerp'));
      expect(lesson.headers.location, 'GET /cours/chapitre-2/slerp: Location').toBe('/cours/chapitre-2/slerp/');
      expectStatus(await rawRequest(s.port, requestText('/')), 404, 'GET / (outside the base)');
      expectStatus(await rawRequest(s.port, requestText('/coursx/')), 404, 'GET /coursx/');
      expectStatus(await rawRequest(s.port, requestText('/cours/../index.html')), 404, 'GET /cours/../index.html');
    } finally {
      await stop(s.server);
    }
  });
});

describe('serve() on the built site (dist/)', () => {
  let site: { server: Server; url: string; port: number };
  beforeAll(async () => {
    site = await start({ dir: dist });
  });
  afterAll(async () => site && stop(site.server));

  const directives = (csp: string) =>
    new Set(
      csp
        .split(';')
        .map((d) => d.trim().replace(/\s+/g, ' '))
        .filter(Boolean),
    );

  it('every page’s CSP header is its <meta> CSP plus frame-ancestors (* for figure pages), and a 404 has it too', async () => {
    const pages = builtPages();
    expect(pages.length, 'built pages in dist/').toBeGreaterThan(3);
    for (const file of pages) {
      const target = file === '404.html' ? '/nulle-part/' : pageUrl(file);
      const r = await rawRequest(site.port, requestText(target));
      expectStatus(r, file === '404.html' ? 404 : 200, `GET ${target}`);
      const meta = fs
        .readFileSync(path.join(dist, file), 'utf8')
        .match(/<meta http-equiv="Content-Security-Policy" content="([^"]+)"/)?.[1];
      expect(meta, `${file}: its <meta> CSP`).toBeTruthy();
      // the figure pages are made to be framed by any site (tests/server/frames.test.ts)
      const ancestors = file.startsWith('figure/') ? 'frame-ancestors *' : "frame-ancestors 'self'";
      const expected = [...directives(meta!), ancestors].sort();
      expect([...directives(r.headers['content-security-policy'] ?? '')].sort(), `GET ${target}: the CSP header`).toEqual(expected);
    }
  });

  it('the .wasm: application/wasm, gzipped to the same bytes, and a range of its exact bytes', async () => {
    const name = fs.readdirSync(path.join(dist, 'assets')).find((f) => f.endsWith('.wasm'));
    expect(name, 'a .wasm in dist/assets').toBeTruthy();
    const bytes = fs.readFileSync(path.join(dist, 'assets', name!));
    const gz = await rawRequest(site.port, requestText(`/assets/${name}`, { headers: { 'Accept-Encoding': 'gzip, br' } }));
    expectStatus(gz, 200, 'GET the wasm');
    expect(gz.headers['content-type']).toBe('application/wasm');
    expect(gz.headers['content-encoding']).toBe('gzip');
    expect(zlib.gunzipSync(gz.body).equals(bytes), 'the gzip inflates to the file').toBe(true);
    const part = await rawRequest(site.port, requestText(`/assets/${name}`, { headers: { Range: 'bytes=8-1031' } }));
    expectStatus(part, 206, 'bytes=8-1031 of the wasm');
    expect(part.body.equals(bytes.subarray(8, 1032)), 'the bytes 8–1031 of the wasm').toBe(true);
  });

  it('/chapitre-2/slerp redirects to /chapitre-2/slerp/ with its query', async () => {
    const r = await rawRequest(site.port, requestText('/chapitre-2/slerp?t=0.25'));
    expect([301, 308], `status (got ${r.status})`).toContain(r.status);
    expect(r.headers.location).toBe('/chapitre-2/slerp/?t=0.25');
  });
});

describe('caching', () => {
  it('hashed files in assets/ are cached for good; pages and un-hashed files are revalidated every time', async () => {
    const asset = await get('/assets/style.css');
    expectStatus(asset, 200, '/assets/style.css');
    expect(asset.headers['cache-control'], 'an asset named by its hash').toBe('max-age=31536000, immutable');
    for (const target of ['/', '/chapitre-2/slerp/', '/404.html']) {
      const r = await get(target);
      expect(r.headers['cache-control'], `${target}: revalidated (ETag) so a new build shows at once`).toBe('no-cache');
    }
  });
});
