// A formula wider than the screen scrolls sideways; it must then be reachable with the keyboard
// (focusable), and only then (a tab stop on every formula would be noise).
//
// A formula is measured when it comes near the screen (an IntersectionObserver: a long lesson
// lays out only the sections near the screen, and a folded hint is not laid out at all), again
// after a resize and when fonts have loaded; formulas drawn later (a new exercise) are given by
// their code (watchFormulas): no MutationObserver on the page, which animated readouts change
// every frame. Every measure of a batch is read before any
// attribute is written: a read after a write would force a layout per formula (on a self-test
// page, half a second of blocked main thread). No ResizeObserver: in WebKit, a section coming
// into view (content-visibility) then ends a ResizeObserver loop with an error.

const FORMULAS = '.katex-display';

/** Reads which formulas overflow, then marks them (and unmarks the others). */
function mark(els: Iterable<HTMLElement>): void {
  const list = [...els].filter((el) => el.isConnected);
  const wide = list.map((el) => el.scrollWidth > el.clientWidth + 1);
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

let watcher: { observe(scope: ParentNode): void } | null = null;

/**
 * Watches the formulas under `scope` too (new ones: an exercise drawn anew). A no-op before
 * keyboardScrollableMath has run.
 */
export function watchFormulas(scope: ParentNode): void {
  watcher?.observe(scope);
}

/** Watches every formula of the page, and any added later through watchFormulas. */
export function keyboardScrollableMath(): void {
  // the formulas that have come near the screen (the others are not measured: reading them
  // would force their layout)
  const seen = new Set<HTMLElement>();
  const pending = new Set<HTMLElement>();
  const flush = () => {
    mark(pending);
    pending.clear();
  };
  const near = new IntersectionObserver(
    (entries) => {
      if (!pending.size) requestAnimationFrame(flush);
      for (const e of entries) {
        if (!e.isIntersecting) continue;
        const el = e.target as HTMLElement;
        seen.add(el);
        pending.add(el);
      }
    },
    { rootMargin: '200px 0px' },
  );
  watcher = {
    observe: (scope) => {
      for (const el of scope.querySelectorAll<HTMLElement>(FORMULAS)) near.observe(el);
    },
  };
  watcher.observe(document);
  // a new width, or KaTeX's fonts in (they change a formula's width, not its box's): the
  // formulas met so far, again (reading `document.fonts.ready` at load would force a layout)
  let timer = 0;
  const again = () => {
    clearTimeout(timer);
    timer = window.setTimeout(() => mark(seen), 200);
  };
  addEventListener('resize', again);
  document.fonts?.addEventListener('loadingdone', again);
}
