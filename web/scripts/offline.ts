// Registers the service worker that precaches the whole site, so that every page works
// offline after one visit. A new build's worker waits until no tab uses the old one: an open
// tab keeps the files it was loaded with (see web/offline/sw.template.js).
export function registerServiceWorker(): void {
  if (!('serviceWorker' in navigator) || location.protocol === 'file:') return;
  const base = document.body.dataset.base ?? '/';
  const register = () =>
    navigator.serviceWorker.register(`${base}sw.js`, { scope: base }).catch(() => {
      /* no offline cache (private mode, file://): the site still works online */
    });
  // after the page's own files, so that the precache does not compete with them
  if (document.readyState === 'complete') void register();
  else addEventListener('load', () => void register(), { once: true });
}
