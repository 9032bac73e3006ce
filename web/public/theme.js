// Marks the page as scripted and applies the reader's chosen theme before the page paints (an external file: the CSP allows
// no inline script). A missing or corrupt choice falls back to the system's preference.
// Then the projector settings (web/slides/projector-state.mjs holds the same rules; a test
// checks that both read every stored value alike): a corrupt value is ignored.
(() => {
  const root = document.documentElement;
  // scripts run: what needs them may show (the search field; without them it would be a dead control)
  root.classList.add('js');
  try {
    const t = localStorage.getItem('maths3d:theme');
    if (t === 'clair' || t === 'sombre') root.dataset.theme = t;
  } catch {
    /* storage unavailable: keep the system's theme */
  }
  try {
    const v = JSON.parse(localStorage.getItem('maths3d:projecteur') || 'null');
    if (!v || typeof v !== 'object' || Array.isArray(v)) return;
    /** @type {(x: unknown, min: number, max: number, step: number) => number} */
    const pct = (x, min, max, step) =>
      typeof x === 'number' && Number.isFinite(x) && x >= min && x <= max ? Math.round(x / step) * step : 100;
    const b = pct(v.brightness, 50, 150, 5);
    const c = pct(v.contrast, 50, 200, 5);
    if (v.on === true) root.dataset.projector = 'on';
    if (b !== 100 || c !== 100) {
      root.dataset.projectorAdjust = '';
      root.style.setProperty('--projector-brightness', String(b / 100));
      root.style.setProperty('--projector-contrast', String(c / 100));
    }
  } catch {
    /* storage unavailable or corrupt: no projector settings */
  }
})();
