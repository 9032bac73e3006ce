// The built site for the engines' tests: scripts/serve.mjs as it is, behind a small proxy on
// localhost that keeps a log of what it served (so a same-origin request that failed shows up,
// whatever the engine) and puts the page-side watcher (probe.js) first in every page's <head>:
// the one source of page errors in WebKit, whose driver reports none, and in every engine the
// list of other origins the page tried (the CSP blocks them before any driver sees a request).
import fs from 'node:fs';
import http from 'node:http';
import type { AddressInfo } from 'node:net';
import { serve } from '../../../scripts/serve.mjs';

const PROBE_PATH = '/__engines/probe.js';
const PROBE = fs.readFileSync(new URL('./probe.js', import.meta.url), 'utf8');

export interface Served {
  path: string;
  status: number;
}

export interface TestSite {
  /** The site's origin, without a trailing slash. */
  url: string;
  /** Every request served since the last `clearLog()`. */
  log: Served[];
  clearLog(): void;
  close(): Promise<void>;
}

function listen(server: http.Server): Promise<string> {
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => resolve(`http://127.0.0.1:${(server.address() as AddressInfo).port}`));
  });
}

/** Serves dist/; every HTML page gets `<script src="/__engines/probe.js">` first. */
export async function openTestSite(): Promise<TestSite> {
  const { server: origin, url: originUrl } = (await serve({ port: 0 })) as { server: http.Server; url: string };
  const upstream = new URL(originUrl);
  const log: Served[] = [];
  const proxy = http.createServer((req, res) => {
    if (req.url === PROBE_PATH) {
      res.writeHead(200, { 'Content-Type': 'text/javascript; charset=utf-8', 'Cache-Control': 'no-store' }).end(PROBE);
      return;
    }
    const headers = { ...req.headers, host: upstream.host, 'accept-encoding': 'identity' };
    const forward = http.request({ host: upstream.hostname, port: upstream.port, path: req.url, method: req.method, headers }, (up) => {
      log.push({ path: req.url ?? '', status: up.statusCode ?? 0 });
      const isHtml = /^text\/html/.test(up.headers['content-type'] ?? '');
      if (!isHtml) {
        res.writeHead(up.statusCode ?? 502, up.headers);
        up.pipe(res);
        return;
      }
      const chunks: Buffer[] = [];
      up.on('data', (c) => chunks.push(c));
      up.on('end', () => {
        const html = Buffer.concat(chunks).toString('utf8').replace('<head>', `<head><script src="${PROBE_PATH}"></script>`);
        const body = Buffer.from(html);
        res.writeHead(up.statusCode ?? 502, { ...up.headers, 'content-length': String(body.length) }).end(body);
      });
    });
    forward.on('error', (e) => res.writeHead(502).end(e.message));
    req.pipe(forward);
  });
  const url = await listen(proxy);
  return {
    url,
    log,
    clearLog: () => void log.splice(0),
    async close() {
      proxy.closeAllConnections();
      origin.closeAllConnections();
      await Promise.all([new Promise((r) => proxy.close(r)), new Promise((r) => origin.close(r))]);
    },
  };
}
