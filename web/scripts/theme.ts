// The light/dark toggle. The choice is kept in localStorage; a corrupt or unavailable storage
// is ignored (the system's preference applies).
const KEY = 'maths3d:theme';

function current(): 'clair' | 'sombre' {
  const t = document.documentElement.dataset.theme;
  if (t === 'clair' || t === 'sombre') return t;
  return matchMedia('(prefers-color-scheme: dark)').matches ? 'sombre' : 'clair';
}

export function setupTheme(): void {
  const button = document.querySelector<HTMLButtonElement>('.theme-toggle');
  if (!button) return;
  const show = () => {
    const dark = current() === 'sombre';
    button.setAttribute('aria-pressed', String(dark));
  };
  button.removeAttribute('data-pending');
  show();
  // the system's preference may change while the page is open (a phone at dusk)
  matchMedia('(prefers-color-scheme: dark)').addEventListener('change', () => {
    show();
    document.dispatchEvent(new CustomEvent('maths3d:theme', { detail: current() }));
  });
  button.addEventListener('click', () => {
    const next = current() === 'sombre' ? 'clair' : 'sombre';
    document.documentElement.dataset.theme = next;
    try {
      localStorage.setItem(KEY, next);
    } catch {
      /* not kept across visits, still applied now */
    }
    show();
    document.dispatchEvent(new CustomEvent('maths3d:theme', { detail: next }));
  });
}
