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
