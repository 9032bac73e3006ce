// A static file server for the built site (Node built-ins only), with the right MIME types
// (application/wasm), the site's security headers, and the configured base path.
// Usage: node scripts/serve.mjs [dir] [--port 4321] [--base /cours/]
//        node serveur.mjs            (in the unpacked zip)
// Standalone on purpose (built-ins only, no import from the project): the same file is the
// server of the zip an instructor unpacks on a lecture-hall machine.
import http from 'node:http';
import zlib from 'node:zlib';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
// in the zip, the site sits next to this file; in the repository, in ../dist
const DEFAULT_DIR = fs.existsSync(path.join(here, 'site')) ? path.join(here, 'site') : path.resolve(here, '../dist');

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.webmanifest': 'application/manifest+json',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.ico': 'image/x-icon',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.txt': 'text/plain; charset=utf-8',
  '.xml': 'application/xml',
};

const COMPRESSIBLE = /^(text\/|application\/(json|wasm|xml|manifest)|image\/svg)/;
const gzipped = new Map(); // file → { mtime, body }

function gzipOf(file) {
  const mtime = fs.statSync(file).mtimeMs;
  const hit = gzipped.get(file);
  if (hit && hit.mtime === mtime) return hit.body;
  const body = zlib.gzipSync(fs.readFileSync(file), { level: 9 });
  gzipped.set(file, { mtime, body });
  return body;
}

/** Starts the server; resolves with { server, url }. */
export function serve({ dir = DEFAULT_DIR, port = 4321, base = '/', host = '127.0.0.1' } = {}) {
  const prefix = base.endsWith('/') ? base : `${base}/`;
  const server = http.createServer((req, res) => {
    const url = new URL(req.url ?? '/', 'http://localhost');
    let pathname = decodeURIComponent(url.pathname);
    if (!pathname.startsWith(prefix)) {
      if (pathname === prefix.slice(0, -1)) {
        res.writeHead(301, { Location: prefix }).end();
        return;
      }
      res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' }).end('Page introuvable');
      return;
    }
    pathname = pathname.slice(prefix.length - 1);
    let file = path.join(dir, path.normalize(pathname).replace(/^(\.\.[/\\])+/, ''));
    if (!file.startsWith(dir)) {
      res.writeHead(403).end();
      return;
    }
    if (fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, 'index.html');
    if (!fs.existsSync(file)) {
      const notFound = path.join(dir, '404.html');
      res.writeHead(404, { 'Content-Type': TYPES['.html'] });
      fs.createReadStream(fs.existsSync(notFound) ? notFound : path.join(dir, 'index.html')).pipe(res);
      return;
    }
    const type = TYPES[path.extname(file)] ?? 'application/octet-stream';
    const headers = {
      'Content-Type': type,
      'X-Content-Type-Options': 'nosniff',
      'Referrer-Policy': 'no-referrer',
      'Cache-Control': path.basename(file) === 'sw.js' || type.startsWith('text/html') ? 'no-cache' : 'max-age=3600',
    };
    // compressed like any static host would
    if (COMPRESSIBLE.test(type) && /\bgzip\b/.test(req.headers['accept-encoding'] ?? '')) {
      const body = gzipOf(file);
      res.writeHead(200, { ...headers, 'Content-Encoding': 'gzip', 'Content-Length': body.length, Vary: 'Accept-Encoding' });
      res.end(req.method === 'HEAD' ? undefined : body);
      return;
    }
    res.writeHead(200, headers);
    if (req.method === 'HEAD') res.end();
    else fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      const actual = server.address().port;
      resolve({ server, url: `http://${host === '0.0.0.0' ? 'localhost' : host}:${actual}${prefix}` });
    });
  });
}

function arg(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const dirArg = process.argv[2] && !process.argv[2].startsWith('--') ? path.resolve(process.argv[2]) : undefined;
  const port = Number(arg('port', process.env.PORT ?? 4321));
  const base = arg('base', process.env.BASE_PATH ?? '/');
  serve({ dir: dirArg, port, base }).then(
    ({ url }) => console.log(`\nLe cours est servi sur ${url}\n(Ctrl+C pour arrêter)`),
    (e) => {
      console.error(`Impossible de servir le site sur le port ${port} : ${e.message}`);
      process.exit(1);
    },
  );
}
