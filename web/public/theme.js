// Applies the reader's chosen theme before the page paints (an external file: the CSP allows
// no inline script). A missing or corrupt choice falls back to the system's preference.
(() => {
  try {
    const t = localStorage.getItem('maths3d:theme');
    if (t === 'clair' || t === 'sombre') document.documentElement.dataset.theme = t;
  } catch {
    /* storage unavailable: keep the system's theme */
  }
})();
