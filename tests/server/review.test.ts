// scripts/serve.mjs against the findings of a hostile review: a symlink swapped in between the
// check and the open, requests Node itself rejects (they keep the security headers), a loose
// If-Modified-Since, Accept-Encoding with q=0, and slow-header clients.
import fs from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import { Worker } from 'node:worker_threads';
import type { Server } from 'node:http';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { expectStatus, startServer, stopServer, makeSite, rawRequest, requestText, type Fixture, type RawResponse } from './http';

const SECURITY = ['content-security-policy', 'x-content-type-options', 'referrer-policy', 'x-frame-options'];
const securityOf = (r: RawResponse) => Object.fromEntries(SECURITY.map((h) => [h, r.headers[h]]));

const start = startServer;
const stop = stopServer;

let fx: Fixture;
let server: Server;
let port: number;
const get = (target: string, headers: Record<string, string> = {}) => rawRequest(port, requestText(target, { headers }));

beforeAll(async () => {
  fx = makeSite();
  ({ server, port } = await start({ dir: fx.site }));
});
afterAll(async () => {
  if (server) await stop(server);
  fx?.remove();
});

/**
 * In another thread (the server's checks are synchronous, so a swap in this thread could never
 * land between them): `steps` swaps, in a loop, until told to stop or after 30 s.
 */
function swapper(kind: 'file' | 'dir', site: string, outside: string): { stop(): Promise<number> } {
  const flag = new Int32Array(new SharedArrayBuffer(4));
  const code = `
    const { workerData: { kind, site, outside, flag }, parentPort } = require('node:worker_threads');
    const fs = require('node:fs');
    const path = require('node:path');
    const deadline = Date.now() + 30000;
    let n = 0;
    if (kind === 'file') {
      // site/r.txt: a regular file, then a symlink to outside/r.txt, and so on (rename is atomic)
      const target = path.join(site, 'r.txt');
      const tmp = path.join(site, '.r.tmp');
      for (; n < 5e6 && Atomics.load(flag, 0) === 0 && Date.now() < deadline; n++) {
        fs.rmSync(tmp, { force: true });
        if (n % 2) fs.writeFileSync(tmp, 'inside r.txt');
        else fs.symlinkSync(path.join(outside, 'r.txt'), tmp);
        fs.renameSync(tmp, target);
      }
      fs.rmSync(tmp, { force: true });
    } else {
      // site/d: the real folder site/.d-real and a symlink to outside/, exchanged by renames
      const d = path.join(site, 'd'), other = path.join(site, '.d-other'), tmp = path.join(site, '.d-tmp');
      for (; n < 5e6 && Atomics.load(flag, 0) === 0 && Date.now() < deadline; n++) {
        try {
          fs.renameSync(d, tmp);
          fs.renameSync(other, d);
          fs.renameSync(tmp, other);
        } catch {}
      }
    }
    parentPort.postMessage(n);
  `;
  const worker = new Worker(code, { eval: true, workerData: { kind, site, outside, flag } });
  const done = new Promise<number>((resolve, reject) => {
    worker.once('message', resolve);
    worker.once('error', reject);
  });
  return {
    stop: async () => {
      Atomics.store(flag, 0, 1);
      const n = await done;
      await worker.terminate();
      return n;
    },
  };
}

/** `total` GETs of `target` (every other one with a Range), `concurrency` at a time → those that carried `secret`. */
async function hammer(
  target: string,
  total: number,
  concurrency: number,
  secret: string,
): Promise<{ leaks: string[]; statuses: Record<string, number> }> {
  const leaks: string[] = [];
  const statuses: Record<string, number> = {};
  let next = 0;
  const lane = async () => {
    while (next < total) {
      const i = next++;
      const headers: Record<string, string> = i % 2 ? { Range: 'bytes=0-5' } : {};
      const r = await rawRequest(port, requestText(target, { headers }), { timeoutMs: 5000 });
      statuses[String(r.status)] = (statuses[String(r.status)] ?? 0) + 1;
      const body = r.body.toString('latin1');
      if (body.includes(secret) || body.includes(secret.slice(0, 6)))
        leaks.push(`#${i} ${headers.Range ? 'Range' : 'plain'}: ${r.status} ${JSON.stringify(body.slice(0, 40))}`);
    }
  };
  await Promise.all(Array.from({ length: concurrency }, lane));
  return { leaks, statuses };
}

describe('a symlink swapped in between the check and the open', () => {
  const secret = 'SECRET r.txt hors du site';

  /** 2,000 GETs of `url` while a `kind` is swapped with a symlink to outside: enough swaps ran, none leaked. */
  async function raceWithoutLeak(kind: 'file' | 'dir', url: string) {
    const swaps = swapper(kind, fx.site, path.join(fx.top, 'outside'));
    let result: Awaited<ReturnType<typeof hammer>> | undefined;
    try {
      result = await hammer(url, 2000, 16, secret);
    } finally {
      const n = await swaps.stop();
      expect(n, 'swaps done while the requests ran').toBeGreaterThan(100);
    }
    expect(
      result.leaks,
      `responses with the outside content: expected none, got ${result.leaks.length} (${result.leaks.slice(0, 5).join('; ')}); statuses ${JSON.stringify(result.statuses)}`,
    ).toEqual([]);
    return result;
  }

  it('2,000 GETs of a file swapped with a symlink to outside never return the outside content', async () => {
    const outside = path.join(fx.top, 'outside');
    fs.writeFileSync(path.join(outside, 'r.txt'), secret);
    fs.writeFileSync(path.join(fx.site, 'r.txt'), 'inside r.txt');
    const result = await raceWithoutLeak('file', '/r.txt');
    expect(
      (result.statuses['200'] ?? 0) + (result.statuses['206'] ?? 0),
      `the inside file was still served sometimes (statuses ${JSON.stringify(result.statuses)})`,
    ).toBeGreaterThan(0);
  }, 60_000);

  it('2,000 GETs through a folder swapped with a symlink to outside never return the outside content', async () => {
    const outside = path.join(fx.top, 'outside');
    fs.writeFileSync(path.join(outside, 'r.txt'), secret);
    fs.mkdirSync(path.join(fx.site, 'd'));
    fs.writeFileSync(path.join(fx.site, 'd/r.txt'), 'inside d/r.txt');
    fs.symlinkSync(outside, path.join(fx.site, '.d-other'));
    await raceWithoutLeak('dir', '/d/r.txt');
  }, 60_000);
});

describe('what Node itself rejects keeps the security headers', () => {
  const line = (s: string) => Buffer.from(s, 'latin1');
  const cases: Array<[string, Buffer, number]> = [
    ['a target without its leading slash', line('GET index.html HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n'), 400],
    ['a raw non-ASCII byte in the target', line('GET /\xe9 HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n'), 400],
    ['an unknown method', line('FOO / HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n'), 400],
    ['headers over the limit', line(`GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: ${'a'.repeat(20_000)}\r\nConnection: close\r\n\r\n`), 431],
    ['Expect: foo', line('GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nExpect: foo\r\nConnection: close\r\n\r\n'), 417],
  ];
  it.each(cases)('%s: its status, the security headers of a 200, and the server goes on', async (what, request, status) => {
    const ok = await get('/');
    expectStatus(ok, 200, 'GET /');
    const r = await rawRequest(port, request);
    expectStatus(r, status, what);
    expect(
      securityOf(r),
      `${what}: the security headers; expected ${JSON.stringify(securityOf(ok))}, got ${JSON.stringify(securityOf(r))}`,
    ).toEqual(securityOf(ok));
    expectStatus(await get('/'), 200, `GET / after ${what}`);
  });
});

describe('If-Modified-Since: only a valid HTTP-date, not in the future', () => {
  it.each([
    ['x 2030', 200],
    ['99999', 200],
    ['Sat, 01 Jan 2100 00:00:00 GMT', 200],
    ['Mon, 01 Jan 2100 00:00:00 GMT', 200],
    ['Fri, 02 Jan 2026 00:00:00 GMT', 304],
    ['Fri, 02 Jan 2026 00:00:00 UTC', 200],
    ['2026-01-02T00:00:00Z', 200],
    ['Friday, 02-Jan-26 00:00:00 GMT', 304],
    ['Fri Jan  2 00:00:00 2026', 304],
    ['Sat, 02 Jan 2026 00:00:00 GMT', 200],
    ['Fri, 31 Feb 2026 00:00:00 GMT', 200],
    ['Wed, 31 Dec 2025 00:00:00 GMT', 200],
  ] as Array<[string, number]>)('If-Modified-Since: %s → %i', async (since, status) => {
    const file = path.join(fx.site, 'assets/ims.css');
    fs.writeFileSync(file, 'a { color: red; }\n');
    fs.utimesSync(file, new Date('2026-01-01T00:00:00Z'), new Date('2026-01-01T00:00:00Z'));
    expectStatus(await get('/assets/ims.css', { 'If-Modified-Since': since }), status, `If-Modified-Since: ${since}`);
  });
});

describe('Accept-Encoding: q=0 is honoured', () => {
  it.each([
    ['gzip;q=0, *', false],
    ['*, gzip;q=0', false],
    ['*;q=0', false],
    ['*;q=0, gzip', true],
    ['gzip, *;q=0', true],
    ['*', true],
    ['br;q=1, *;q=0.1', true],
    ['identity;q=0', false],
    ['identity;q=0, gzip', true],
    ['GZIP;Q=0.5', true],
    ['gzip ; q=0', false],
    ['gzip;q=0.000', false],
    ['gzip;q=0.001', true],
    ['gzip;q=2', false],
    ['x-gzip', true],
  ] as Array<[string, boolean]>)('Accept-Encoding: %s → gzip %s', async (accept, gzipped) => {
    const r = await get('/assets/style.css', { 'Accept-Encoding': accept });
    expectStatus(r, 200, `Accept-Encoding: ${accept}`);
    expect(r.headers['content-encoding'], `Accept-Encoding: ${accept}: Content-Encoding`).toBe(gzipped ? 'gzip' : undefined);
  });
});

describe('slow-header clients', () => {
  it('a client that sends half a header is cut after headersTimeout (serve({ headersTimeout: 300 }))', async () => {
    const s = await start({ dir: fx.site, headersTimeout: 300 });
    try {
      const t0 = Date.now();
      const outcome = await new Promise<{ closedBy: 'server' | 'client'; ms: number; data: string }>((resolve) => {
        const chunks: Buffer[] = [];
        const socket = net.connect({ port: s.port, host: '127.0.0.1' }, () =>
          socket.write('GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: a'),
        );
        let closedBy: 'server' | 'client' = 'server';
        const timer = setTimeout(() => {
          closedBy = 'client';
          socket.destroy();
        }, 5000);
        socket.on('data', (d: Buffer) => chunks.push(d));
        socket.on('error', () => {});
        socket.on('close', () => {
          clearTimeout(timer);
          resolve({ closedBy, ms: Date.now() - t0, data: Buffer.concat(chunks).toString('latin1') });
        });
      });
      expect(outcome.closedBy, `who closed the socket (expected the server, after ~300 ms; it was open ${outcome.ms} ms)`).toBe('server');
      expect(outcome.ms, 'ms until the server closed it (expected between 250 and 3000)').toBeGreaterThanOrEqual(250);
      expect(outcome.ms, 'ms until the server closed it (expected between 250 and 3000)').toBeLessThan(3000);
      expect(outcome.data, 'what came before the close').toMatch(/^(HTTP\/1\.1 408 |$)/);
      expectStatus(await rawRequest(s.port, requestText('/')), 200, 'GET / afterwards');
    } finally {
      await stop(s.server);
    }
  });

  it('the defaults: headersTimeout 10 s, requestTimeout 30 s, keepAliveTimeout 5 s, maxConnections 1024', async () => {
    const s = await start({ dir: fx.site });
    try {
      const got = {
        headersTimeout: s.server.headersTimeout,
        requestTimeout: s.server.requestTimeout,
        keepAliveTimeout: s.server.keepAliveTimeout,
        maxConnections: s.server.maxConnections,
      };
      expect(got, 'the server’s limits').toEqual({
        headersTimeout: 10_000,
        requestTimeout: 30_000,
        keepAliveTimeout: 5_000,
        maxConnections: 1024,
      });
    } finally {
      await stop(s.server);
    }
  });
});
