// A static file server for the built site (Node built-ins only), with the right MIME types
// (application/wasm), the site's security headers, and the configured base path.
// Usage: node scripts/serve.mjs [dir] [--port 4321] [--base /cours/]
//        node serveur.mjs            (in the unpacked zip)
// Standalone on purpose (built-ins only, no import from the project): the same file is the
// server of the zip an instructor unpacks on a lecture-hall machine (Node 18 or later).
//
// Nothing a client sends ends the process: a target that does not decode is a 400, a file that
// vanishes between two steps (a rebuild while serving) is a 404, every stream has an error
// handler, and the handler runs inside one `try`. GET and HEAD only (405 otherwise); symlinks
// that lead out of the site are not followed; ETag / Last-Modified with 304; single byte
// ranges (206, 416); gzip for text and wasm; a folder named without its slash redirects.
import http from 'node:http';
import zlib from 'node:zlib';
import fs from 'node:fs';
import path from 'node:path';
import { pipeline } from 'node:stream';
import { promisify } from 'node:util';
import { fileURLToPath } from 'node:url';

const gzip = promisify(zlib.gzip);
const readFd = promisify(fs.readFile);
// O_NONBLOCK: a FIFO put in the site cannot hang the open; O_NOFOLLOW: a symlink swapped in
// for the file after locate() checked it is not followed (ELOOP → 404). 0 where they do not
// exist (Windows).
const OPEN_FLAGS = fs.constants.O_RDONLY | (fs.constants.O_NONBLOCK ?? 0) | (fs.constants.O_NOFOLLOW ?? 0);
// On Linux, /proc/self/fd/<fd> names what an open descriptor really is: checked against the
// site's root, it catches a folder of the path swapped for a symlink between check and open.
const PROC_FD = process.platform === 'linux' && fs.existsSync('/proc/self/fd');
const here = path.dirname(fileURLToPath(import.meta.url));
// in the zip, the site sits next to this file; in the repository, in ../dist
const DEFAULT_DIR = fs.existsSync(path.join(here, 'site')) ? path.join(here, 'site') : path.resolve(here, '../dist');

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.webmanifest': 'application/manifest+json',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.webp': 'image/webp',
  '.ico': 'image/x-icon',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.txt': 'text/plain; charset=utf-8',
  '.xml': 'application/xml',
  '.pdf': 'application/pdf',
};
const TEXT = 'text/plain; charset=utf-8';
const COMPRESSIBLE = /^(text\/|application\/(json|wasm|xml|manifest)|image\/svg|font\/ttf)/;

/**
 * The pages' Content-Security-Policy, one directive a line: web/layouts/Base.astro writes it
 * in every page's <meta> (this file stays the one source, and a single file for the zip).
 */
export const PAGE_CSP = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "style-src 'self'",
  "style-src-attr 'unsafe-inline'",
  "img-src 'self' data: blob:",
  "font-src 'self'",
  "connect-src 'self'",
  "worker-src 'self'",
  "manifest-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'none'",
];
// plus frame-ancestors, which only a header can carry; sent with every response, errors included
const CSP = [...PAGE_CSP, "frame-ancestors 'self'"].join('; ');
const SECURITY = {
  'Content-Security-Policy': CSP,
  'X-Content-Type-Options': 'nosniff',
  'Referrer-Policy': 'no-referrer',
  'X-Frame-Options': 'SAMEORIGIN',
};
// The figure pages (/figure/<id>/) are made to be put in an <iframe> of any site (Moodle, a
// reveal.js deck): only they may be framed by any origin; every other page keeps 'self'.
const FRAMABLE = { ...SECURITY, 'Content-Security-Policy': [...PAGE_CSP, 'frame-ancestors *'].join('; ') };
delete FRAMABLE['X-Frame-Options'];

/** `cours`, `/cours`, `cours/`, `//cours//` → `/cours/`; `''` → `/`. */
export function normalizeBase(base) {
  const segments = String(base ?? '/')
    .split('/')
    .filter(Boolean);
  return segments.length ? `/${segments.join('/')}/` : '/';
}

/**
 * The request target → its decoded, normalized path segments, whether it ended with a slash,
 * and its query string (kept for redirects, made header-safe). Null when the target is not a
 * path (`*`, a malformed absolute URL), does not decode (`%`, `%zz`, `%c3`, lone surrogates),
 * or decodes to a NUL or a backslash. `..` never climbs above the root.
 */
export function parseTarget(raw) {
  let target = raw;
  if (!target.startsWith('/')) {
    // absolute form (`GET http://host/path`): only its path counts
    if (!/^https?:\/\//i.test(target)) return null;
    try {
      const u = new URL(target);
      target = u.pathname + u.search;
    } catch {
      return null;
    }
  }
  const q = target.indexOf('?');
  const rawPath = q < 0 ? target : target.slice(0, q);
  let decoded;
  try {
    decoded = decodeURIComponent(rawPath);
  } catch {
    return null;
  }
  if (/[\0\\]/.test(decoded)) return null;
  const segments = [];
  for (const s of decoded.split('/')) {
    if (s === '..') segments.pop();
    else if (s !== '' && s !== '.') segments.push(s);
  }
  return { segments, slash: decoded.endsWith('/'), query: q < 0 ? '' : headerSafe(target.slice(q)) };
}

/** Percent-encodes what a header value cannot carry (req.url holds bytes as latin1 chars). */
function headerSafe(s) {
  return s.replace(/[^\x21-\x7e]/g, (c) =>
    c.charCodeAt(0) < 256 ? `%${c.charCodeAt(0).toString(16).toUpperCase().padStart(2, '0')}` : encodeURIComponent(c),
  );
}

/** Whether `real` is `root` or lies inside it (both real paths). */
function inside(root, real) {
  const rel = path.relative(root, real);
  return rel === '' || (rel !== '..' && !rel.startsWith(`..${path.sep}`) && !path.isAbsolute(rel));
}

/**
 * The real path and lstat of `segments` under the site (and the site's real root), or null
 * (missing, out of the site, or a symlink by the time it is looked at: swapped in since the
 * realpath). Synchronous, as metadata on a local disk is microseconds; what may change
 * afterwards is settled by openLocated, which opens the file once, checks that the descriptor
 * is the file seen here, and reads only through that descriptor.
 */
function locate(root, segments) {
  try {
    const realRoot = fs.realpathSync.native(root);
    const real = fs.realpathSync.native(path.join(realRoot, ...segments));
    if (!inside(realRoot, real)) return null;
    const stat = fs.lstatSync(real);
    if (stat.isSymbolicLink()) return null;
    return { real, stat, realRoot };
  } catch {
    return null;
  }
}

/**
 * Opens the regular file `found` (from locate) without following a symlink at its end, and
 * returns the descriptor with its fstat, or null (closed) when it is gone, is not a regular
 * file, is not the file locate saw (device and inode), or (Linux) lies outside the site.
 */
function openLocated(found) {
  let fd;
  try {
    fd = fs.openSync(found.real, OPEN_FLAGS);
  } catch {
    return null;
  }
  try {
    const stat = fs.fstatSync(fd);
    let ok = stat.isFile() && stat.dev === found.stat.dev && stat.ino === found.stat.ino;
    if (ok && PROC_FD) ok = inside(found.realRoot, fs.readlinkSync(`/proc/self/fd/${fd}`));
    if (ok) return { fd, stat };
  } catch {
    // gone, or /proc would not say: not served
  }
  fs.close(fd, () => {});
  return null;
}

function sendText(req, res, status, text, headers = {}) {
  const body = Buffer.from(text, 'utf8');
  res.writeHead(status, { ...SECURITY, 'Content-Type': TEXT, 'Content-Length': body.length, 'Cache-Control': 'no-cache', ...headers });
  res.end(req.method === 'HEAD' ? undefined : body);
}

/** 404, with the site's own 404.html when it has one. */
/** Whether `file` lies in the site's `assets/` folder, whose names carry a content hash. */
function isHashedAsset(root, file) {
  const rel = path.relative(fs.realpathSync.native(root), file);
  return rel.startsWith(`assets${path.sep}`);
}

function sendNotFound(root, req, res) {
  const page = locate(root, ['404.html']);
  const opened = page?.stat.isFile() ? openLocated(page) : null;
  let body = null;
  if (opened) {
    try {
      body = fs.readFileSync(opened.fd);
    } catch {
      // unreadable: the plain-text 404
    } finally {
      fs.close(opened.fd, () => {});
    }
  }
  if (!body) return sendText(req, res, 404, 'Page introuvable\n');
  res.writeHead(404, { ...SECURITY, 'Content-Type': TYPES['.html'], 'Content-Length': body.length, 'Cache-Control': 'no-cache' });
  res.end(req.method === 'HEAD' ? undefined : body);
}

// file → { key, body: Promise<Buffer> }; at most GZIP_CACHE bytes, emptied when full
const GZIP_MAX_FILE = 16 << 20;
const GZIP_CACHE = 64 << 20;
const gzipped = new Map();
let gzippedBytes = 0;

/** The gzip of an open file (descriptor `fd`), cached by (inode, size, mtime). */
function gzipOf(file, fd, stat) {
  const key = `${stat.ino}:${stat.size}:${stat.mtimeMs}`;
  const hit = gzipped.get(file);
  if (hit && hit.key === key) return hit.body;
  if (gzippedBytes > GZIP_CACHE) {
    gzipped.clear();
    gzippedBytes = 0;
  }
  const body = readFd(fd).then((raw) => gzip(raw, { level: 9 }));
  gzipped.set(file, { key, body });
  body.then(
    (b) => {
      gzippedBytes += b.length;
    },
    () => gzipped.delete(file),
  );
  return body;
}

/**
 * Whether Accept-Encoding accepts gzip (RFC 9110 §12.5.3): gzip (or x-gzip) listed with q > 0;
 * when gzip is not listed, `*` with q > 0. An explicit `gzip;q=0` wins over `*`; an item whose
 * q is not a qvalue is ignored. (identity;q=0 is not honoured: gzip or identity can always go.)
 */
export function acceptsGzip(header = '') {
  let gzipQ = null;
  let anyQ = null;
  for (const item of String(header).split(',')) {
    const [name, ...params] = item.split(';').map((p) => p.trim().toLowerCase());
    let q = 1;
    const qParam = params.find((p) => /^q[ \t]*=/.test(p));
    if (qParam !== undefined) {
      const v = qParam.replace(/^q[ \t]*=[ \t]*/, '');
      if (!/^(0(\.\d{0,3})?|1(\.0{0,3})?)$/.test(v)) continue;
      q = Number(v);
    }
    if (name === 'gzip' || name === 'x-gzip') gzipQ = Math.max(gzipQ ?? 0, q);
    else if (name === '*') anyQ = Math.max(anyQ ?? 0, q);
  }
  return gzipQ !== null ? gzipQ > 0 : anyQ !== null && anyQ > 0;
}

const DAYS = ['Sun', 'Mon', 'Tue', 'Wed', 'Thu', 'Fri', 'Sat'];
const LONG_DAYS = ['Sunday', 'Monday', 'Tuesday', 'Wednesday', 'Thursday', 'Friday', 'Saturday'];
const MONTHS = ['Jan', 'Feb', 'Mar', 'Apr', 'May', 'Jun', 'Jul', 'Aug', 'Sep', 'Oct', 'Nov', 'Dec'];

/**
 * An HTTP-date (RFC 9110 §5.6.7) → milliseconds since the epoch, or NaN: IMF-fixdate
 * (`Sun, 06 Nov 1994 08:49:37 GMT`) and the two obsolete forms (`Sunday, 06-Nov-94 08:49:37 GMT`,
 * `Sun Nov  6 08:49:37 1994`), case-sensitive as the grammar is, with a day that exists and a
 * day name that matches it. Nothing else (Date.parse takes `x 2030` or `99999`).
 */
export function parseHttpDate(value, now = Date.now()) {
  if (typeof value !== 'string') return NaN;
  let day, mon, year, hh, mm, ss, wday;
  let m = /^(Mon|Tue|Wed|Thu|Fri|Sat|Sun), (\d{2}) (\w{3}) (\d{4}) (\d{2}):(\d{2}):(\d{2}) GMT$/.exec(value);
  if (m) {
    [, wday, day, mon, year, hh, mm, ss] = m;
    wday = DAYS.indexOf(wday);
  } else if (
    (m = /^(Monday|Tuesday|Wednesday|Thursday|Friday|Saturday|Sunday), (\d{2})-(\w{3})-(\d{2}) (\d{2}):(\d{2}):(\d{2}) GMT$/.exec(value))
  ) {
    [, wday, day, mon, year, hh, mm, ss] = m;
    wday = LONG_DAYS.indexOf(wday);
    // a two-digit year more than 50 years ahead is in the previous century
    const thisYear = new Date(now).getUTCFullYear();
    year = 2000 + Number(year) + Math.floor((thisYear - 2000) / 100) * 100;
    if (year > thisYear + 50) year -= 100;
  } else if ((m = /^(Mon|Tue|Wed|Thu|Fri|Sat|Sun) (\w{3}) ([ \d]\d) (\d{2}):(\d{2}):(\d{2}) (\d{4})$/.exec(value))) {
    [, wday, mon, day, hh, mm, ss, year] = m;
    wday = DAYS.indexOf(wday);
  } else return NaN;
  const month = MONTHS.indexOf(mon);
  [day, year, hh, mm, ss] = [day, year, hh, mm, ss].map((x) => Number(String(x).trim()));
  if (month < 0 || hh > 23 || mm > 59 || ss > 60) return NaN;
  const t = Date.UTC(year, month, day, hh, mm, Math.min(ss, 59));
  const d = new Date(t);
  if (d.getUTCFullYear() !== year || d.getUTCDate() !== day || d.getUTCMonth() !== month || d.getUTCDay() !== wday) return NaN;
  return t;
}

/** `bytes=a-b`, `bytes=a-`, `bytes=-n` → { start, end } (inclusive); 'unsatisfiable'; or null (ignored: a list, another unit, bad syntax). */
export function parseRange(header, size) {
  const m = /^bytes=[ \t]*(\d*)-(\d*)[ \t]*$/i.exec(header);
  if (!m || (m[1] === '' && m[2] === '')) return null;
  if (m[1] === '') {
    const n = Number(m[2]);
    return n === 0 || size === 0 ? 'unsatisfiable' : { start: Math.max(0, size - n), end: size - 1 };
  }
  const start = Number(m[1]);
  const last = m[2] === '' ? Infinity : Number(m[2]);
  if (last < start) return null;
  return start >= size ? 'unsatisfiable' : { start, end: Math.min(last, size - 1) };
}

/** If-None-Match (any of the file's tags, weak comparison), else If-Modified-Since (to the second). */
function notModified(req, tags, mtimeMs) {
  const inm = req.headers['if-none-match'];
  if (inm !== undefined) {
    const listed = inm.split(',').map((t) => t.trim().replace(/^W\//, ''));
    return listed.some((t) => t === '*' || tags.includes(t));
  }
  // RFC 9110 §13.1.3: ignored unless a valid HTTP-date, and ignored when in the future
  const now = Date.now();
  const since = parseHttpDate(req.headers['if-modified-since'], now);
  return !Number.isNaN(since) && since <= now && Math.floor(mtimeMs / 1000) * 1000 <= since;
}

/** If-Range: the Range counts only when the file is still the one the client has. */
function rangeStillValid(req, etag, mtimeMs) {
  const v = req.headers['if-range'];
  if (v === undefined) return true;
  if (v.startsWith('"') || v.startsWith('W/')) return v === etag;
  return parseHttpDate(v) === Math.floor(mtimeMs / 1000) * 1000;
}

/** Streams the open `fd` from `start` to `end` (inclusive) into `res`; closes `fd` however it ends. */
function stream(res, file, fd, start, end) {
  if (end < start) {
    res.end();
    fs.close(fd, () => {});
    return;
  }
  const rs = fs.createReadStream(file, { fd, start, end, autoClose: true });
  pipeline(rs, res, () => {
    // a client that goes away, or a read error after the headers: nothing more to do
  });
}

/**
 * Serves one regular file, `found` by locate; 404 if by the time it is opened it is gone or
 * is no longer that file (see openLocated).
 */
async function sendFile(root, req, res, found, security = SECURITY) {
  const file = found.real;
  const opened = openLocated(found);
  if (!opened) return sendNotFound(root, req, res);
  const { fd, stat } = opened;
  let streaming = false;
  try {
    const type = TYPES[path.extname(file).toLowerCase()] ?? 'application/octet-stream';
    const compressible = COMPRESSIBLE.test(type);
    const etag = `"${stat.size.toString(36)}-${Math.floor(stat.mtimeMs).toString(36)}"`;
    const gzTag = etag.replace(/"$/, '-gz"');
    const headers = {
      ...security,
      'Content-Type': type,
      // Astro names what it puts in assets/ by content hash: cached for good. Everything else
      // (pages, sw.js, theme.js, the favicon, the manifest) keeps its name across builds, so the
      // browser revalidates it every time (a 304 with the ETag).
      'Cache-Control': isHashedAsset(root, file) ? 'max-age=31536000, immutable' : 'no-cache',
      'Last-Modified': new Date(stat.mtimeMs).toUTCString(),
      'Accept-Ranges': 'bytes',
    };
    if (compressible) headers.Vary = 'Accept-Encoding';
    const wantsGzip = compressible && stat.size <= GZIP_MAX_FILE && acceptsGzip(req.headers['accept-encoding']);

    if (notModified(req, [etag, gzTag], stat.mtimeMs)) {
      res.writeHead(304, { ...headers, ETag: wantsGzip ? gzTag : etag });
      return res.end();
    }
    const range =
      req.method === 'GET' && req.headers.range && rangeStillValid(req, etag, stat.mtimeMs)
        ? parseRange(req.headers.range, stat.size)
        : null;
    if (range === 'unsatisfiable') {
      return sendText(req, res, 416, 'Plage demandée hors du fichier\n', {
        'Content-Range': `bytes */${stat.size}`,
        'Accept-Ranges': 'bytes',
      });
    }
    if (range) {
      res.writeHead(206, {
        ...headers,
        ETag: etag,
        'Content-Range': `bytes ${range.start}-${range.end}/${stat.size}`,
        'Content-Length': range.end - range.start + 1,
      });
      streaming = true;
      return stream(res, file, fd, range.start, range.end);
    }
    if (wantsGzip) {
      const body = await gzipOf(file, fd, stat);
      res.writeHead(200, { ...headers, ETag: gzTag, 'Content-Encoding': 'gzip', 'Content-Length': body.length });
      return res.end(req.method === 'HEAD' ? undefined : body);
    }
    res.writeHead(200, { ...headers, ETag: etag, 'Content-Length': stat.size });
    if (req.method === 'HEAD') return res.end();
    streaming = true;
    return stream(res, file, fd, 0, stat.size - 1);
  } finally {
    if (!streaming) fs.close(fd, () => {});
  }
}

/** One request: method, target, base, then the file, the folder's index.html, or 404. */
async function respond(site, req, res) {
  if (req.method !== 'GET' && req.method !== 'HEAD') {
    return sendText(req, res, 405, 'Méthode non autorisée : ce serveur ne fait que lire le site.\n', { Allow: 'GET, HEAD' });
  }
  const target = parseTarget(req.url ?? '');
  if (!target) return sendText(req, res, 400, 'Requête invalide : adresse mal formée.\n');
  const { segments, slash, query } = target;
  const inBase = site.base.every((s, i) => segments[i] === s);
  if (!inBase) return sendNotFound(site.root, req, res);
  const sub = segments.slice(site.base.length);
  let found = locate(site.root, sub);
  if (found?.stat.isDirectory()) {
    if (!slash) {
      const location = `/${[...site.base, ...sub].map(encodeURIComponent).join('/')}/`.replace(/^\/\/$/, '/');
      res.writeHead(301, { ...SECURITY, Location: location + query, 'Content-Length': 0, 'Cache-Control': 'no-cache' });
      return res.end();
    }
    found = locate(site.root, [...sub, 'index.html']);
  } else if (slash) {
    found = null; // a file named as if it were a folder
  }
  if (!found?.stat.isFile()) return sendNotFound(site.root, req, res);
  const figurePage = sub[0] === 'figure' && found.real.endsWith('.html');
  return sendFile(site.root, req, res, found, figurePage ? FRAMABLE : SECURITY);
}

/** The last resort: a response if none has started, else the connection is cut. */
function fail(res, err) {
  console.error(`Erreur interne du serveur : ${err?.message ?? err}`);
  if (res.headersSent) res.destroy();
  else {
    try {
      sendText({ method: 'GET' }, res, 500, 'Erreur interne du serveur\n');
    } catch {
      res.destroy();
    }
  }
}

/**
 * What Node itself refuses (a target without its leading slash, a raw non-ASCII byte, an
 * unknown method, headers over the limit, a header timeout): a minimal response with the
 * security headers, then the socket is destroyed, as Node's own handler does. Never throws.
 */
function onClientError(err, socket) {
  try {
    const inFlight = socket._httpMessage;
    if (err?.code !== 'ECONNRESET' && socket.writable && !inFlight?.headersSent) {
      const status = { HPE_HEADER_OVERFLOW: 431, HPE_CHUNK_EXTENSIONS_OVERFLOW: 413, ERR_HTTP_REQUEST_TIMEOUT: 408 }[err?.code] ?? 400;
      const body = Buffer.from(status === 408 ? 'Délai dépassé\n' : 'Requête invalide\n', 'utf8');
      const headers = {
        ...SECURITY,
        'Content-Type': TEXT,
        'Content-Length': body.length,
        'Cache-Control': 'no-cache',
        Connection: 'close',
      };
      const head = `HTTP/1.1 ${status} ${http.STATUS_CODES[status]}\r\n${Object.entries(headers)
        .map(([k, v]) => `${k}: ${v}\r\n`)
        .join('')}\r\n`;
      socket.write(Buffer.concat([Buffer.from(head, 'latin1'), body]));
    }
  } catch {
    // nothing more to say to this client
  }
  try {
    socket.destroy();
  } catch {
    // already gone
  }
}

/**
 * Starts the server on `host:port` (port 0: any free port) for the site in `dir`, under the
 * path `base` (normalized: `cours` → `/cours/`). Resolves with { server, url }.
 * Slow clients are bounded: `headersTimeout` (ms for the whole request head), `requestTimeout`
 * (ms for the whole request), `keepAliveTimeout` (ms an idle kept-alive socket waits), and at
 * most `maxConnections` sockets at once (the next ones are dropped).
 */
export function serve({
  dir = DEFAULT_DIR,
  port = 4321,
  base = '/',
  host = '127.0.0.1',
  headersTimeout = 10_000,
  requestTimeout = 30_000,
  keepAliveTimeout = 5_000,
  maxConnections = 1024,
} = {}) {
  const prefix = normalizeBase(base);
  const site = { root: path.resolve(dir), base: prefix.split('/').filter(Boolean) };
  const options = {
    headersTimeout,
    // Node rejects a headersTimeout above requestTimeout: the request gets at least as long
    requestTimeout: requestTimeout > 0 && headersTimeout > requestTimeout ? headersTimeout : requestTimeout,
    keepAliveTimeout,
    // how often Node looks for requests past those timeouts (30 s by default, which would let a
    // slow head live up to headersTimeout + 30 s)
    connectionsCheckingInterval: Math.max(50, Math.min(1000, Math.floor(Math.min(headersTimeout || 1000, requestTimeout || 1000) / 4))),
  };
  const handler = (req, res) => {
    req.on('error', () => {});
    res.on('error', () => res.destroy());
    try {
      respond(site, req, res).catch((err) => fail(res, err));
    } catch (err) {
      fail(res, err);
    }
  };
  let server;
  try {
    server = http.createServer(options, handler);
  } catch (err) {
    return Promise.reject(err); // an option Node refuses (a negative timeout)
  }
  server.maxConnections = maxConnections;
  server.on('clientError', onClientError);
  // `Expect:` other than 100-continue: the 417 with the security headers (Node's has none)
  server.on('checkExpectation', (req, res) => {
    req.on('error', () => {});
    res.on('error', () => res.destroy());
    try {
      sendText(req, res, 417, 'Attente non prise en charge\n', { Connection: 'close' });
    } catch (err) {
      fail(res, err);
    }
  });
  // A client that half-closes after its request (shutdown(SHUT_WR)) still gets its response:
  // without this, Node ends the socket as soon as the client's end arrives.
  server.httpAllowHalfOpen = true;
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      server.off('error', reject);
      server.on('error', (e) => console.error(`Erreur du serveur : ${e.message}`));
      const actual = server.address().port;
      const shown = host === '0.0.0.0' || host === '::' ? 'localhost' : host.includes(':') ? `[${host}]` : host;
      resolve({ server, url: `http://${shown}:${actual}${prefix}` });
    });
  });
}

function arg(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  if (i > 0 && i + 1 < process.argv.length) return process.argv[i + 1];
  const eq = process.argv.find((a) => a.startsWith(`--${name}=`));
  return eq ? eq.slice(name.length + 3) : fallback;
}

/** Whether this file is the one node was asked to run (also from a path with spaces, accents, or on Windows). */
function isMain() {
  if (!process.argv[1]) return false;
  const self = fileURLToPath(import.meta.url);
  try {
    return fs.realpathSync(process.argv[1]) === fs.realpathSync(self);
  } catch {
    return path.resolve(process.argv[1]) === self;
  }
}

if (isMain()) {
  const dirArg = process.argv[2] && !process.argv[2].startsWith('--') ? path.resolve(process.argv[2]) : undefined;
  const port = Number(arg('port', process.env.PORT ?? 4321));
  const base = arg('base', process.env.BASE_PATH ?? '/');
  const dir = dirArg ?? DEFAULT_DIR;
  if (!fs.existsSync(path.join(dir, 'index.html'))) console.error(`Attention : pas de site dans ${dir} (lancez « npm run build »).`);
  serve({ dir, port, base }).then(
    ({ url }) => console.log(`\nLe cours est servi sur ${url}\n(Ctrl+C pour arrêter)`),
    (e) => {
      console.error(`Impossible de servir le site sur le port ${port} : ${e.message}`);
      process.exit(1);
    },
  );
}
