// The page-side watcher, put first in every page's <head> by the test server (site.ts), so it
// listens before any script of the site runs. It records uncaught errors, rejected promises,
// console errors and warnings, failed resource loads and Content-Security-Policy violations;
// the test reads `window.__engineProbe`. In WebKit it is the one source of page errors
// (WebKitWebDriver speaks classic WebDriver only: no BiDi, no log endpoint); in every engine
// its CSP violations list the other origins the page tried, which the CSP blocks before any
// driver sees a request.
(() => {
  const probe = { errors: [], blocked: [] };
  window.__engineProbe = probe;
  addEventListener(
    'error',
    (e) => {
      if (e instanceof ErrorEvent) probe.errors.push(`pageerror: ${e.message} (${e.filename}:${e.lineno})`);
      else if (e.target && e.target !== window)
        probe.errors.push(`resource error: ${e.target.currentSrc || e.target.src || e.target.href || e.target.tagName}`);
    },
    true,
  );
  addEventListener('unhandledrejection', (e) => probe.errors.push(`unhandledrejection: ${e.reason?.message ?? e.reason}`));
  for (const level of ['error', 'warn']) {
    const original = console[level];
    console[level] = function (...args) {
      probe.errors.push(`${level}: ${args.map(String).join(' ')}`);
      return original.apply(this, args);
    };
  }
  document.addEventListener('securitypolicyviolation', (e) => probe.blocked.push({ uri: e.blockedURI, directive: e.violatedDirective }));
})();
