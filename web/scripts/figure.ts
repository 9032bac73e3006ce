// What a figure page (/figure/<id>/) runs: the widget runtime, loaded on demand as on lesson
// pages, and the offline cache only when the page is opened on its own. Inside another site's
// <iframe> it registers nothing: an instructor's Moodle page must not make every student's
// browser download the whole course for one figure.
import { registerServiceWorker } from './offline';

if (window.top === window) registerServiceWorker();

import('../widgets/runtime').then(
  (m) => m.startWidgets(),
  () => {
    const status = document.querySelector<HTMLElement>('.widget-status');
    if (status)
      status.textContent = 'La figure interactive n’a pas pu se charger : voici son état de départ, calculé à la construction du site.';
  },
);
