// Registers the service worker that precaches the whole site, so that every page works
// offline after one visit.
export function registerServiceWorker(): void {
  if (!('serviceWorker' in navigator) || location.protocol === 'file:') return;
  const base = document.body.dataset.base ?? '/';
  addEventListener('load', () => {
    navigator.serviceWorker.register(`${base}sw.js`, { scope: base }).catch(() => {
      /* no offline cache (private mode, file://): the site still works online */
    });
  });
}
