// What every page runs: the theme toggle, the offline cache, and — only on pages that have
// widgets — the widget runtime, loaded on demand.
import { setupTheme } from './theme';
import { registerServiceWorker } from './offline';
import { keyboardScrollableMath } from './scrollable';

setupTheme();
registerServiceWorker();
keyboardScrollableMath();

if (document.querySelector('figure.widget[data-widget]')) {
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

// the exercises (and the progress they record), only on pages that have them
if (document.querySelector('article.exercise[data-generateur]')) {
  import('../exercises/quiz').then(
    (m) => m.startQuiz(),
    () => {
      for (const f of document.querySelectorAll<HTMLElement>('.exercise-feedback')) {
        f.textContent = 'Les exercices n’ont pas pu se charger\u00a0: l’énoncé, les indices et la solution restent lisibles.';
      }
    },
  );
} else if (document.querySelector('[data-progress-summary]')) {
  import('../exercises/progress-ui').then((m) => m.startProgress());
}
