// A formula wider than the screen scrolls sideways; it must then be reachable with the keyboard
// (focusable), and only then (a tab stop on every formula would be noise).
export function keyboardScrollableMath(): void {
  const update = () => {
    for (const el of document.querySelectorAll<HTMLElement>('.katex-display')) {
      if (el.scrollWidth > el.clientWidth + 1) {
        el.tabIndex = 0;
        el.setAttribute('role', 'group');
        el.setAttribute('aria-label', 'Formule (défilement horizontal)');
      } else if (el.tabIndex === 0) {
        el.removeAttribute('tabindex');
        el.removeAttribute('role');
        el.removeAttribute('aria-label');
      }
    }
  };
  update();
  let timer = 0;
  addEventListener('resize', () => {
    clearTimeout(timer);
    timer = window.setTimeout(update, 200);
  });
}
