// Who may put a page in an <iframe>: only the figure pages (/figure/<id>/, made for Moodle, a
// reveal.js deck or any web page) may be framed by any origin (`frame-ancestors *`, no
// X-Frame-Options); every other response keeps `frame-ancestors 'self'` and SAMEORIGIN, with
// or without a base path, and the figure pages keep every other security header.
import fs from 'node:fs';
import path from 'node:path';
import type { Server } from 'node:http';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { dist } from '../helpers/lessons';
import { REGISTRY } from '../../web/widgets/registry.mjs';
import { expectStatus, makeSite, rawRequest, requestText, startServer, stopServer, type Fixture, type RawResponse } from './http';

/** The frame-ancestors directive of a response's CSP, or null. */
const ancestors = (r: RawResponse) =>
  (r.headers['content-security-policy'] ?? '')
    .split(';')
    .map((d) => d.trim())
    .find((d) => d.startsWith('frame-ancestors')) ?? null;

function expectFramable(r: RawResponse, what: string): void {
  expect(ancestors(r), `${what}: frame-ancestors`).toBe('frame-ancestors *');
  expect(r.headers['x-frame-options'], `${what}: no X-Frame-Options`).toBeUndefined();
  expect(r.headers['x-content-type-options'], `${what}: nosniff kept`).toBe('nosniff');
  expect(r.headers['referrer-policy'], `${what}: Referrer-Policy kept`).toBe('no-referrer');
  expect(r.headers['content-security-policy'], `${what}: the rest of the CSP kept`).toContain("default-src 'self'");
}

function expectSameOrigin(r: RawResponse, what: string): void {
  expect(ancestors(r), `${what}: frame-ancestors`).toBe("frame-ancestors 'self'");
  expect(r.headers['x-frame-options'], `${what}: X-Frame-Options`).toBe('SAMEORIGIN');
}

let fx: Fixture;
beforeAll(() => {
  fx = makeSite();
  fs.mkdirSync(path.join(fx.site, 'figure/slerp'), { recursive: true });
  fs.writeFileSync(path.join(fx.site, 'figure/slerp/index.html'), '<!doctype html><title>Slerp</title><p>Figure slerp</p>');
  fs.mkdirSync(path.join(fx.site, 'chapitre-2/figure'), { recursive: true });
  fs.writeFileSync(path.join(fx.site, 'chapitre-2/figure/index.html'), '<!doctype html><title>Leçon</title><p>Une leçon nommée figure</p>');
  fs.writeFileSync(path.join(fx.site, 'figures.html'), '<!doctype html><title>Autre</title><p>Pas une figure</p>');
});
afterAll(() => fx?.remove());

describe('frame-ancestors, on a small site', () => {
  let server: Server;
  let port: number;
  beforeAll(async () => {
    ({ server, port } = await startServer({ dir: fx.site }));
  });
  afterAll(async () => server && stopServer(server));
  const get = (target: string, method = 'GET', headers: Record<string, string> = {}) =>
    rawRequest(port, requestText(target, { method, headers }));

  it('a figure page may be framed by any origin, by GET, HEAD, by its index.html and in a 304', async () => {
    for (const [target, method] of [
      ['/figure/slerp/', 'GET'],
      ['/figure/slerp/', 'HEAD'],
      ['/figure/slerp/index.html', 'GET'],
    ]) {
      const r = await get(target, method);
      expectStatus(r, 200, `${method} ${target}`);
      expectFramable(r, `${method} ${target}`);
    }
    const first = await get('/figure/slerp/');
    const again = await get('/figure/slerp/', 'GET', { 'If-None-Match': first.headers.etag });
    expectStatus(again, 304, 'GET /figure/slerp/ with its ETag');
    expectFramable(again, 'the 304 of /figure/slerp/');
  });

  it('every other page, asset, redirect and 404 keeps frame-ancestors self and SAMEORIGIN', async () => {
    for (const [target, status] of [
      ['/', 200],
      ['/chapitre-2/slerp/', 200],
      ['/chapitre-2/figure/', 200],
      ['/figures.html', 200],
      ['/assets/style.css', 200],
      ['/figure/slerp', 301],
      ['/figure/', 404],
      ['/figure/inconnue/', 404],
    ] as const) {
      const r = await get(target);
      expectStatus(r, status, `GET ${target}`);
      expectSameOrigin(r, `GET ${target}`);
    }
  });
});

describe('frame-ancestors, under a base path', () => {
  it('/cours/figure/slerp/ may be framed; /figure/slerp/ is outside the site (404, not framable)', async () => {
    const s = await startServer({ dir: fx.site, base: '/cours/' });
    try {
      const inside = await rawRequest(s.port, requestText('/cours/figure/slerp/'));
      expectStatus(inside, 200, 'GET /cours/figure/slerp/');
      expectFramable(inside, 'GET /cours/figure/slerp/');
      const outside = await rawRequest(s.port, requestText('/figure/slerp/'));
      expectStatus(outside, 404, 'GET /figure/slerp/ under /cours/');
      expectSameOrigin(outside, 'GET /figure/slerp/ under /cours/');
      expectSameOrigin(await rawRequest(s.port, requestText('/cours/')), 'GET /cours/');
    } finally {
      await stopServer(s.server);
    }
  });
});

describe('frame-ancestors, on the built site', () => {
  it('every widget of the registry has a figure page that may be framed; its lesson page may not', async () => {
    const s = await startServer({ dir: dist });
    try {
      for (const { id } of REGISTRY) {
        const r = await rawRequest(s.port, requestText(`/figure/${id}/`));
        expectStatus(r, 200, `GET /figure/${id}/`);
        expectFramable(r, `GET /figure/${id}/`);
      }
      expectSameOrigin(await rawRequest(s.port, requestText('/chapitre-2/slerp/')), 'GET /chapitre-2/slerp/');
    } finally {
      await stopServer(s.server);
    }
  });
});
