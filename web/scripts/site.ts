// What every page runs: the theme toggle, the offline cache, the search field, and — only on pages that have
// widgets — the widget runtime, loaded on demand.
import { setupTheme } from './theme';
import { registerServiceWorker } from './offline';
import { keyboardScrollableMath } from './scrollable';
import { seedFromHash } from '../exercises/seed-link';
import { setupSearch } from './search';

setupTheme();
registerServiceWorker();
keyboardScrollableMath();
setupSearch();

// a page marked `data-posters-only` (the whole course, /cours-complet/) shows its figures as
// their posters and readouts: no widget code, no WebGL context
if (document.querySelector('figure.widget[data-widget]') && !document.querySelector('[data-posters-only]')) {
  import('../widgets/runtime').then(
    (m) => m.startWidgets(),
    () => {
      for (const status of document.querySelectorAll<HTMLElement>('.widget-status')) {
        status.textContent =
          'Les figures interactives n’ont pas pu se charger : voici leur état de départ, calculé à la construction du site.';
      }
    },
  );
}

// the exercises (and the progress they record), only on pages that have them; a lesson's quiz,
// at the end of its page, comes when it nears the screen (its cards read without it: statement,
// hints, solution), so that the page's first seconds are the lesson's own
const cards = [...document.querySelectorAll<HTMLElement>('article.exercise[data-generateur]')];
if (cards.length) whenQuizNeeded(cards, startExercises);
else if (document.querySelector('[data-progress-summary]')) {
  import('../exercises/progress-ui').then((m) => m.startProgress());
}

function startExercises(): void {
  import('../exercises/quiz').then(
    (m) => m.startQuiz(),
    () => {
      for (const f of document.querySelectorAll<HTMLElement>('.exercise-feedback')) {
        f.textContent = 'Les exercices n’ont pas pu se charger\u00a0: l’énoncé, les indices et la solution restent lisibles.';
      }
    },
  );
}

/**
 * Calls `start` once, as soon as the exercises are needed: at once on a self-test page or for a
 * link to an exercise (`#<generateur>?graine=…`, read as the quiz reads it); otherwise when a card comes within a screen of
 * the viewport, when a link to one is followed, or at the reader's first Tab (a keyboard reader
 * meets live cards).
 */
function whenQuizNeeded(cards: HTMLElement[], start: () => void): void {
  const ids = new Set(cards.map((c) => c.dataset.generateur));
  const linked = () => {
    const target = seedFromHash(location.hash);
    return target !== null && ids.has(target.id);
  };
  if (document.querySelector('.self-test') || linked() || typeof IntersectionObserver !== 'function') {
    start();
    return;
  }
  let done = false;
  const once = () => {
    if (done) return;
    done = true;
    near.disconnect();
    removeEventListener('hashchange', onHash);
    removeEventListener('keydown', onTab, true);
    start();
  };
  const near = new IntersectionObserver((entries) => entries.some((e) => e.isIntersecting) && once(), { rootMargin: '100% 0px' });
  // the quiz itself, not its cards: a quiz not yet laid out (content-visibility) has a box, its cards not
  for (const t of new Set(cards.map((c) => c.closest<HTMLElement>('.quiz') ?? c))) near.observe(t);
  const onHash = () => linked() && once();
  const onTab = (e: KeyboardEvent) => e.key === 'Tab' && once();
  addEventListener('hashchange', onHash);
  addEventListener('keydown', onTab, true);
}
