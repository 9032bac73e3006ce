// A formula wider than the screen scrolls sideways; it must then be reachable with the keyboard
// (focusable), and only then (a tab stop on every formula would be noise).
//
// Measured when the browser lays a formula out (a ResizeObserver: at load, on a resize, when a
// folded hint or a card far down the page is first shown), and again when fonts have loaded.
// Every measure of a batch is read before any attribute is written: a read after a write would
// force a layout per formula (on a self-test page, half a second of blocked main thread).

const FORMULAS = '.katex-display';

/** Reads which formulas overflow, then marks them (and unmarks the others). */
function mark(els: Iterable<HTMLElement>): void {
  const list = [...els];
  const wide = list.map((el) => el.isConnected && el.scrollWidth > el.clientWidth + 1);
  list.forEach((el, i) => {
    if (wide[i]) {
      if (el.tabIndex === 0) return;
      el.tabIndex = 0;
      el.setAttribute('role', 'group');
      el.setAttribute('aria-label', 'Formule (défilement horizontal)');
    } else if (el.tabIndex === 0) {
      el.removeAttribute('tabindex');
      el.removeAttribute('role');
      el.removeAttribute('aria-label');
    }
  });
}

/** Watches every formula of the page (and those added later under `root`, e.g. a new exercise). */
export function keyboardScrollableMath(root: ParentNode = document): void {
  // the formulas laid out so far (the others, folded or far down a long page, are not measured:
  // reading them would force their layout)
  const seen = new Set<HTMLElement>();
  const observer = new ResizeObserver((entries) => {
    const els = entries.map((e) => e.target as HTMLElement);
    for (const el of els) seen.add(el);
    mark(els);
  });
  const watch = (scope: ParentNode) => {
    for (const el of scope.querySelectorAll<HTMLElement>(FORMULAS)) observer.observe(el);
  };
  watch(root);
  // new formulas (an exercise drawn anew): observed as they come
  new MutationObserver((records) => {
    for (const r of records)
      for (const n of r.addedNodes) {
        if (!(n instanceof HTMLElement)) continue;
        if (n.matches(FORMULAS)) observer.observe(n);
        else watch(n);
      }
  }).observe(root instanceof Document ? root.body : (root as Node), { childList: true, subtree: true });
  // KaTeX's fonts change a formula's width, not its box's (the event: reading
  // `document.fonts.ready` at load would force a layout of the whole page)
  document.fonts?.addEventListener('loadingdone', () => mark([...seen].filter((el) => el.isConnected)));
}
