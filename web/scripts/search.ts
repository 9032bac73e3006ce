// The search field of the site's header, as the page loads it: only the `/` key (which focuses
// the field, unless the reader is typing in another one) and a first-focus listener. The search
// itself (web/scripts/search-ui.ts, then Pagefind) loads on that first focus, not with the page.

/** True when a key typed now goes into a field (`/` then belongs to it). */
function typingInField(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable) return true;
  if (target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  return (
    target instanceof HTMLInputElement &&
    !['button', 'checkbox', 'radio', 'range', 'reset', 'submit', 'color', 'file'].includes(target.type)
  );
}

/** Wires the header's search field, if the page has one. */
export function setupSearch(): void {
  const input = document.querySelector<HTMLInputElement>('#recherche');
  const list = document.querySelector<HTMLOListElement>('#recherche-resultats');
  const status = document.querySelector<HTMLElement>('#recherche-etat');
  if (!input || !list || !status) return;
  // an Enter typed before the search has loaded opens the first result once it comes
  let early = false;
  const enter = (e: KeyboardEvent) => {
    if (e.key === 'Enter') {
      e.preventDefault();
      early = input.value.trim() !== '';
    }
  };
  input.addEventListener('keydown', enter);
  input.addEventListener(
    'focus',
    () => {
      import('./search-ui').then(
        (m) => {
          input.removeEventListener('keydown', enter);
          m.startSearch(input, list, status, early);
        },
        () => {
          status.textContent = 'La recherche n’a pas pu se charger\u00a0: rechargez la page une fois connecté.';
        },
      );
    },
    { once: true },
  );
  document.addEventListener('keydown', (e) => {
    if (e.key !== '/' || e.ctrlKey || e.metaKey || e.altKey || e.defaultPrevented || typingInField(e.target)) return;
    e.preventDefault();
    input.focus();
    input.select();
  });
}
