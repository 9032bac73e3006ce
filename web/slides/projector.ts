// The projector settings brought alive (web/slides/ProjectorSettings.astro): the theme's
// switch, the brightness and contrast sliders, the reset. Every change is applied to the page
// at once, stored (projector-state.mjs), announced with the `maths3d:theme` event (the widget
// runtime repaints its 3D views: thick lines, the theme's colours) and `maths3d:projector`, and
// followed by every other settings block of the page and by the course's other windows
// (the `storage` event: the presenter's window and the audience's stay alike).
import { applySettings, DEFAULTS, KEY, percentText, readSettings, type ProjectorSettings } from './projector-state.mjs';

/** The stored settings (defaults when storage is unavailable or corrupt). */
export function loadSettings(): ProjectorSettings {
  try {
    return readSettings(localStorage.getItem(KEY));
  } catch {
    return { ...DEFAULTS };
  }
}

/** The light or dark theme in force, for the `maths3d:theme` event's detail. */
function baseTheme(): 'clair' | 'sombre' {
  const t = document.documentElement.dataset.theme;
  if (t === 'clair' || t === 'sombre') return t;
  return matchMedia('(prefers-color-scheme: dark)').matches ? 'sombre' : 'clair';
}

/** Applies settings to this page, keeps them (if storage allows) and tells the page. */
export function saveSettings(s: ProjectorSettings): void {
  applySettings(document.documentElement, s);
  try {
    localStorage.setItem(KEY, JSON.stringify(s));
  } catch {
    /* not kept across visits, still applied now */
  }
  announce(s);
}

function announce(s: ProjectorSettings): void {
  document.dispatchEvent(new CustomEvent('maths3d:projector', { detail: s }));
  document.dispatchEvent(new CustomEvent('maths3d:theme', { detail: baseTheme() }));
}

/** What one settings block shows, from settings. */
function show(root: HTMLElement, s: ProjectorSettings): void {
  const theme = root.querySelector<HTMLInputElement>('[data-projector-theme]');
  if (theme) theme.checked = s.on;
  for (const key of ['brightness', 'contrast'] as const) {
    const input = root.querySelector<HTMLInputElement>(`[data-projector-${key}]`);
    const out = root.querySelector<HTMLOutputElement>(`[data-projector-${key}-value]`);
    if (input) {
      input.value = String(s[key]);
      input.setAttribute('aria-valuetext', percentText(s[key]));
    }
    if (out) out.textContent = percentText(s[key]);
  }
}

const blocks = new Set<HTMLElement>();
const showAll = (s: ProjectorSettings) => {
  for (const b of blocks) show(b, s);
};

/**
 * Brings one settings block alive. Returns a function that detaches it (its listeners stay
 * on its own elements, which the caller may drop).
 */
export function setupProjector(root: HTMLElement): () => void {
  if (blocks.has(root)) return () => blocks.delete(root);
  blocks.add(root);
  const change = (patch: Partial<ProjectorSettings>) => {
    const s = { ...loadSettings(), ...patch };
    saveSettings(s);
    showAll(s);
  };
  const theme = root.querySelector<HTMLInputElement>('[data-projector-theme]');
  theme?.addEventListener('change', () => change({ on: theme.checked }));
  for (const key of ['brightness', 'contrast'] as const) {
    const input = root.querySelector<HTMLInputElement>(`[data-projector-${key}]`);
    input?.addEventListener('input', () => change({ [key]: Number(input.value) }));
  }
  root.querySelector('[data-projector-reset]')?.addEventListener('click', () => change({ ...DEFAULTS }));
  // Escape closes the panel and gives the focus back to its summary (no trap, nothing lost)
  root.addEventListener('keydown', (e) => {
    if (e.key !== 'Escape' || !(root instanceof HTMLDetailsElement) || !root.open) return;
    root.open = false;
    root.querySelector('summary')?.focus();
    e.stopPropagation();
  });
  for (const el of root.querySelectorAll<HTMLInputElement | HTMLButtonElement>('input, button')) el.disabled = false;
  show(root, loadSettings());
  return () => blocks.delete(root);
}

let listening = false;

/** Every settings block of the page, alive; another window's change is followed here. */
export function setupProjectors(): void {
  for (const el of document.querySelectorAll<HTMLElement>('[data-projector-settings]')) setupProjector(el);
  if (listening) return;
  listening = true;
  addEventListener('storage', (e) => {
    if (e.key !== KEY && e.key !== null) return;
    const s = loadSettings();
    applySettings(document.documentElement, s);
    showAll(s);
    announce(s);
  });
}
