// The progress on the page: each panel (`[data-progress]`, on a chapter's self-test) lists the
// chapter's exercise types with their status, states the mastery rule, and exports or imports
// the progress as a JSON file; each summary (`[data-progress-summary]`, on the home page) says
// how many types are mastered, and each lesson's line there (`[data-lesson-progress]`) the same
// for the lesson's own types. Notices (data set aside, a bad import) are in French.
import { KEY, exportText, importText, load, mastered, status, type Progress } from './progress.mjs';

let current: Progress | null = null;

/**
 * The page's localStorage, reached at each call: a browser that refuses site data throws on
 * the mere `localStorage` (SecurityError); `load` then reports the storage as unavailable and
 * the exercises still work.
 */
export const browserStore = {
  getItem: (k: string) => localStorage.getItem(k),
  setItem: (k: string, v: string) => localStorage.setItem(k, v),
  removeItem: (k: string) => localStorage.removeItem(k),
  key: (i: number) => localStorage.key(i),
  get length() {
    try {
      return localStorage.length;
    } catch {
      return 0;
    }
  },
};

/** Shows a notice in every progress panel and quiz of the page (an empty one hides them). */
function notify(message: string): void {
  for (const el of document.querySelectorAll<HTMLElement>('.progress-notice, .quiz-notice')) {
    el.textContent = message;
    el.hidden = !message;
  }
}

function bind(panel: HTMLElement): void {
  if (panel.dataset.bound) return;
  panel.dataset.bound = '1';
  panel.querySelector('[data-progress-action="exporter"]')?.addEventListener('click', () => {
    const blob = new Blob([exportText(browserStore, current!)], { type: 'application/json' });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = 'maths3d-progression.json';
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  });
  const file = panel.querySelector<HTMLInputElement>('input[type="file"]');
  file?.addEventListener('change', async () => {
    const f = file.files?.[0];
    if (!f) return;
    const r = importText(browserStore, await f.text());
    if ('error' in r) notify(r.error);
    else {
      showProgress(r.progress, 'Progression importée\u00a0; la précédente est mise de côté et reste dans l’export.');
    }
    file.value = '';
  });
  for (const c of panel.querySelectorAll<HTMLButtonElement | HTMLInputElement>('button, input')) c.disabled = false;
}

/** Shows a progress in every panel and summary of the page, and a notice if there is one. */
export function showProgress(progress: Progress, notice: string): void {
  current = progress;
  for (const panel of document.querySelectorAll<HTMLElement>('[data-progress]')) {
    bind(panel);
    for (const li of panel.querySelectorAll<HTMLElement>('li[data-generateur]')) {
      const e = progress.generators[li.dataset.generateur!];
      li.querySelector('.progress-status')!.textContent = status(e);
      li.dataset.status = mastered(e) ? 'maitrise' : e?.attempts ? 'en-cours' : 'nouveau';
    }
  }
  for (const s of document.querySelectorAll<HTMLElement>('[data-progress-summary]')) {
    const ids = (s.dataset.ids ?? '').split(' ').filter(Boolean);
    const n = ids.filter((id) => mastered(progress.generators[id])).length;
    const tried = ids.filter((id) => progress.generators[id]?.attempts).length;
    const done = n === 0 ? 'aucun type d’exercice maîtrisé' : `${n} type${n > 1 ? 's' : ''} d’exercice maîtrisé${n > 1 ? 's' : ''}`;
    s.textContent = `Votre progression\u00a0: ${done} sur ${ids.length}, ${tried === 0 ? 'aucun' : tried} essayé${tried > 1 ? 's' : ''}.`;
  }
  for (const s of document.querySelectorAll<HTMLElement>('[data-lesson-progress]')) showLessonProgress(s, progress);
  if (notice) notify(notice);
}

/** A lesson's line on the home page: how many of its exercise types are mastered, tried, new. */
function showLessonProgress(s: HTMLElement, progress: Progress): void {
  const ids = (s.dataset.ids ?? '').split(' ').filter(Boolean);
  const n = ids.filter((id) => mastered(progress.generators[id])).length;
  const tried = ids.filter((id) => progress.generators[id]?.attempts).length;
  const types = `${ids.length} type${ids.length > 1 ? 's' : ''} d’exercice`;
  s.textContent =
    n === ids.length
      ? `Quiz maîtrisé (${types}).`
      : tried === 0
        ? `Quiz\u00a0: ${types}, pas encore essayé${ids.length > 1 ? 's' : ''}.`
        : `Quiz\u00a0: ${n === 0 ? 'aucun' : n} maîtrisé${n > 1 ? 's' : ''} sur ${ids.length}, ${tried} essayé${tried > 1 ? 's' : ''}.`;
  const item = s.closest('li');
  if (item) item.dataset.status = n === ids.length ? 'maitrise' : tried ? 'en-cours' : 'nouveau';
}

/** Calls `then` with the progress read again each time another tab saves it. */
export function onSavedElsewhere(then: (progress: Progress, notice: string) => void): void {
  addEventListener('storage', (e) => {
    if (e.key !== KEY && e.key !== null) return;
    const { progress, notice } = load(browserStore);
    then(progress, notice);
  });
}

/** On a page without exercises (the home page): reads the progress and shows it, and keeps it current. */
export function startProgress(): void {
  const { progress, notice } = load(browserStore);
  showProgress(progress, notice);
  onSavedElsewhere(showProgress);
}
