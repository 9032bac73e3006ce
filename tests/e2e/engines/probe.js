// The page-side watcher for an engine whose driver reports neither page errors nor console
// messages (WebKitWebDriver speaks classic WebDriver only). The test server puts this script
// first in every page's <head>, so it listens before any script of the site runs. It records
// uncaught errors, rejected promises, console errors and warnings, failed resource loads and
// Content-Security-Policy violations; the test reads `window.__engineProbe`.
(() => {
  const probe = { errors: [], blocked: [] };
  window.__engineProbe = probe;
  addEventListener(
    'error',
    (e) => {
      if (e instanceof ErrorEvent) probe.errors.push(`pageerror: ${e.message} (${e.filename}:${e.lineno})`);
      else if (e.target && e.target !== window) probe.errors.push(`resource error: ${e.target.currentSrc || e.target.src || e.target.href || e.target.tagName}`);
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
