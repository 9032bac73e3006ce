// @ts-check
// The service worker: precaches the whole site of one build at install, so that every page
// works offline after one visit.
// - Pages and un-hashed files (theme.js, favicon.svg, the manifest): the network first (fresh
//   when online), this build's precache when offline. Precached with `cache: 'reload'`, so a
//   new build never precaches a stale copy from the HTTP cache.
// - Hashed assets (assets/*.<hash>.*): the precache first; their content never changes.
// - Nothing is cached at run time: the precache is the whole site, keyed without query strings.
// - A new worker waits until no tab uses the old one (no skipWaiting): an open tab keeps the
//   worker, and the cache, of the build it was loaded from, lazy chunks included.
// - Offline, it answers as the server does: the 404 page with the status 404, a lesson address
//   without its final slash redirected to the lesson, and a 503 for anything else.

/**
 * The service-worker types this file uses (lib.webworker's, which the site's DOM lib lacks).
 * @typedef {Event & { waitUntil(promise: Promise<unknown>): void }} WorkerEvent
 * @typedef {WorkerEvent & { request: Request, preloadResponse: Promise<Response | undefined>, respondWith(response: Response | Promise<Response>): void }} WorkerFetchEvent
 * @typedef {{
 *   addEventListener(type: 'install' | 'activate', listener: (event: WorkerEvent) => void): void,
 *   addEventListener(type: 'fetch', listener: (event: WorkerFetchEvent) => void): void,
 *   registration: ServiceWorkerRegistration,
 *   clients: { claim(): Promise<void> },
 *   location: { origin: string },
 * }} WorkerScope
 */
const VERSION = __VERSION__;
const BASE = __BASE__;
const FILES = __FILES__;
const HASHED = __HASHED__;

const hashed = new Set(HASHED.map((f) => BASE + f));
const worker = /** @type {WorkerScope} */ (/** @type {unknown} */ (self));

worker.addEventListener('install', (event) => {
  event.waitUntil(precache());
});

worker.addEventListener('activate', (event) => {
  event.waitUntil(
    Promise.all([
      caches.keys().then((keys) => Promise.all(keys.filter((k) => k.startsWith('maths3d-') && k !== VERSION).map((k) => caches.delete(k)))),
      // No navigation preload: Firefox (ESR 153) fails an offline navigation outright, with its
      // own error page, once a preload was started, whatever the worker answers (measured in the
      // engines' test). Off also for the workers of earlier builds that turned it on.
      worker.registration.navigationPreload?.disable(),
    ]).then(() => worker.clients.claim()),
  );
});

worker.addEventListener('fetch', (event) => {
  const request = event.request;
  const url = new URL(request.url);
  if (request.method !== 'GET' || url.origin !== worker.location.origin || !url.pathname.startsWith(BASE)) return;
  if (request.mode === 'navigate') event.respondWith(page(event, url));
  else if (hashed.has(url.pathname)) event.respondWith(cached(url).then((hit) => hit || network(request, url)));
  else event.respondWith(network(request, url));
});

/** Fills this version's cache: un-hashed files from the network, hashed ones from any older cache or the HTTP cache. */
async function precache() {
  const cache = await caches.open(VERSION);
  await Promise.all([
    cache.addAll(FILES.map((f) => new Request(BASE + f, { cache: 'reload' }))),
    ...HASHED.map(async (f) => {
      const old = await caches.match(BASE + f);
      return old ? cache.put(BASE + f, old) : cache.add(BASE + f);
    }),
  ]);
}

/**
 * This version's copy of `url`, whatever its query string; undefined if there is none.
 * @param {URL} url
 */
async function cached(url) {
  const cache = await caches.open(VERSION);
  return cache.match(url.origin + url.pathname, { ignoreSearch: true, ignoreVary: true });
}

/**
 * A page: the network first, this version's precache when offline.
 * @param {WorkerFetchEvent} event
 * @param {URL} url
 * @returns {Promise<Response>}
 */
async function page(event, url) {
  try {
    return await fetch(event.request);
  } catch {
    return offlinePage(url);
  }
}

/**
 * The offline answer to a navigation: the page, a redirect to the slash form, or the 404 page with the status 404.
 * @param {URL} url
 * @returns {Promise<Response>}
 */
async function offlinePage(url) {
  const path = url.pathname.endsWith('/index.html') ? url.pathname.slice(0, -'index.html'.length) : url.pathname;
  const hit = await cached(new URL(path, url));
  if (hit) return hit;
  if (!path.endsWith('/') && !/\.[a-z0-9]+$/i.test(path) && (await cached(new URL(`${path}/`, url)))) {
    return Response.redirect(`${url.origin}${path}/${url.search}`, 301);
  }
  const notFound = await cached(new URL(`${BASE}404.html`, url));
  if (notFound) return new Response(notFound.body, { status: 404, statusText: 'Not Found', headers: notFound.headers });
  return unavailable();
}

/**
 * Any other file: the network first, this version's precache when offline, else a 503.
 * @param {Request} request
 * @param {URL} url
 * @returns {Promise<Response>}
 */
async function network(request, url) {
  try {
    return await fetch(request);
  } catch {
    return (await cached(url)) || unavailable();
  }
}

/** The answer when neither the network nor the precache has the file. */
function unavailable() {
  return new Response('Hors ligne : ce fichier n’est pas dans le cache du cours.', {
    status: 503,
    statusText: 'Service Unavailable',
    headers: { 'Content-Type': 'text/plain; charset=utf-8' },
  });
}
