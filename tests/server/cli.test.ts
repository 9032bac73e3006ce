// The server as it really runs: `node scripts/serve.mjs` and the zip's `node serveur.mjs`, each
// a child process, sent what ended the old one (malformed targets, other methods, half-closed
// sockets, files deleted while they are requested); each must still be running and answering.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { unzipSync } from 'fflate';
import { root } from '../helpers/lessons';
import { MALFORMED, makeSite, rawRequest, requestText, startChild, type Child, type Fixture } from './http';

const SERVER = path.join(root, 'scripts/serve.mjs');

/**
 * Everything that ended the old server, sent to the child (base `/`); returns what went wrong
 * (empty when each request got a response with a status line).
 */
async function hostileSession(c: Child, site: string): Promise<string[]> {
  const wrong: string[] = [];
  const check = async (what: string, request: Promise<{ status: number | null; head: string }>) => {
    const r = await request;
    if (r.status === null) wrong.push(`${what}: no response (${JSON.stringify(r.head)}); the server's output:\n${c.output()}`);
  };
  for (const target of MALFORMED) await check(`GET ${target}`, rawRequest(c.port, requestText(target)));
  for (const method of ['POST', 'PUT', 'DELETE', 'OPTIONS'])
    await check(method, rawRequest(c.port, requestText(new URL(c.url).pathname, { method, body: 'x' })));
  await check(
    'GET, then end()',
    rawRequest(c.port, `GET ${new URL(c.url).pathname}assets/big.bin HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n`, { halfClose: true }),
  );

  // a rebuild while serving: the file is deleted right after each request leaves
  const file = path.join(site, 'assets/volatile.css');
  const content = 'p { color: teal; }\n'.repeat(2000);
  const volatile = new URL('assets/volatile.css', c.url).href;
  for (let i = 0; i < 200 && c.alive(); i++) {
    fs.writeFileSync(file, content);
    const answer = fetch(volatile, { headers: { 'Accept-Encoding': i % 2 ? 'gzip' : 'identity' } }).then(
      async (r) => ({ status: r.status, body: await r.text() }),
      (e: Error) => ({ status: 0, body: e.message }),
    );
    await new Promise((r) => setTimeout(r, i % 4));
    fs.rmSync(file, { force: true });
    const r = await answer;
    if (!((r.status === 200 && r.body === content) || r.status === 404)) {
      wrong.push(
        `request ${i} for a file being deleted: status ${r.status}, ${r.body.length} characters (expected 200 with ${content.length}, or 404)`,
      );
      break;
    }
  }
  return wrong;
}

async function expectAnswering(c: Child, what: string): Promise<void> {
  expect(c.alive(), `${what} still running; its output:\n${c.output()}`).toBe(true);
  const home = await fetch(c.url);
  expect(home.status, `${what}: GET ${c.url} afterwards`).toBe(200);
  expect(await home.text()).toContain('Accueil du cours');
}

let fx: Fixture;
beforeAll(() => {
  fx = makeSite();
});
afterAll(() => fx?.remove());

describe('node scripts/serve.mjs', () => {
  it('survives malformed targets, other methods, a half-closed socket and 200 requests for a file being deleted', async () => {
    const c = await startChild(SERVER, [fx.site, '--port', '0'], root);
    try {
      expect(await hostileSession(c, fx.site)).toEqual([]);
      await expectAnswering(c, 'scripts/serve.mjs');
    } finally {
      await c.stop();
    }
  });

  it('--base cours (no leading slash) serves under /cours/', async () => {
    const c = await startChild(SERVER, [fx.site, '--port', '0', '--base', 'cours'], root);
    try {
      expect(new URL(c.url).pathname, 'the address it prints').toBe('/cours/');
      await expectAnswering(c, 'scripts/serve.mjs --base cours');
    } finally {
      await c.stop();
    }
  });
});

describe('the zip’s node serveur.mjs', () => {
  let unpacked: string;
  beforeAll(() => {
    // unpacked where an instructor might: a folder with a space and an accent in its name
    unpacked = fs.mkdtempSync(path.join(os.tmpdir(), 'Cours de maths – é '));
    fs.copyFileSync(SERVER, path.join(unpacked, 'serveur.mjs'));
    fs.cpSync(fx.site, path.join(unpacked, 'site'), { recursive: true, verbatimSymlinks: true });
  });
  afterAll(() => unpacked && fs.rmSync(unpacked, { recursive: true, force: true }));

  it('is scripts/serve.mjs, byte for byte', () => {
    const zip = path.join(root, 'dist-zip/maths3d-cours.zip');
    expect(fs.existsSync(zip), `${zip} (npm run build writes it)`).toBe(true);
    const entry = unzipSync(fs.readFileSync(zip), { filter: (f) => f.name === 'maths3d-cours/serveur.mjs' })['maths3d-cours/serveur.mjs'];
    expect(entry, 'maths3d-cours/serveur.mjs in the zip').toBeDefined();
    expect(Buffer.from(entry).equals(fs.readFileSync(SERVER)), 'the zip’s serveur.mjs equals scripts/serve.mjs').toBe(true);
  });

  it('started from a folder named « Cours de maths – é », serves the site beside it and survives the same session', async () => {
    const c = await startChild('serveur.mjs', ['--port', '0'], unpacked);
    try {
      const big = await fetch(new URL('assets/big.bin', c.url));
      expect(Buffer.from(await big.arrayBuffer()).equals(fx.big), 'site/assets/big.bin, served').toBe(true);
      expect(await hostileSession(c, path.join(unpacked, 'site'))).toEqual([]);
      await expectAnswering(c, 'serveur.mjs');
      const gz = await rawRequest(c.port, requestText('/assets/style.css', { headers: { 'Accept-Encoding': 'gzip' } }));
      expect(zlib.gunzipSync(gz.body).toString(), 'the stylesheet, gzipped').toBe(fx.css);
    } finally {
      await c.stop();
    }
  });
});
