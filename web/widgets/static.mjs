// @ts-check
// The static form of a widget: the HTML written at build time, before any JavaScript. It
// shows the poster and the readouts of the starting state (computed by the core), keeps the
// state for the runtime, and is what a printed page or a browser without WebGL shows.
// The n-th figure of one widget on a page is its instance `<id>-<n>` (the first is `<id>`):
// its own DOM ids, its own host in the browser, its own key in the URL hash.
import { escapeHtml } from '../html.mjs';
import { controlsHtml } from './controls-html.mjs';

/** One readout as HTML; the runtime updates the elements marked with data-key. */
export function readoutHtml(/** @type {import('./types').Readout} */ r) {
  const label = `<dt>${escapeHtml(r.label)}</dt>`;
  if (r.kind === 'matrix') {
    // row and column headers for screen readers ("ligne 2, colonne 3"), hidden on screen
    const head = `<thead class="visually-hidden"><tr><th scope="col">ligne</th>${[1, 2, 3].map((j) => `<th scope="col">colonne ${j}</th>`).join('')}</tr></thead>`;
    const rows = [0, 1, 2]
      .map(
        (i) =>
          `<tr><th scope="row" class="visually-hidden">ligne ${i + 1}</th>${[0, 1, 2].map((j) => `<td data-cell="${3 * i + j}">${escapeHtml(r.cells?.[3 * i + j] ?? '')}</td>`).join('')}</tr>`,
      )
      .join('');
    return `<div class="readout readout-matrix">${label}<dd><table class="matrix" data-key="${r.key}"><caption class="visually-hidden">${escapeHtml(r.caption ?? r.label)}</caption>${head}<tbody>${rows}</tbody></table></dd></div>`;
  }
  if (r.kind === 'table') {
    // the active row is marked by aria-current and by the text of its cells, not colour alone
    const head = `<thead><tr>${(r.head ?? []).map((h) => `<th scope="col">${escapeHtml(h)}</th>`).join('')}</tr></thead>`;
    const rows = (r.rows ?? [])
      .map(
        (row, i) =>
          `<tr data-row="${i}"${i === r.active ? ' aria-current="true"' : ''}>${row.map((c) => `<td>${escapeHtml(c)}</td>`).join('')}</tr>`,
      )
      .join('');
    return `<div class="readout readout-table">${label}<dd><table class="readout-cases" data-key="${r.key}"><caption class="visually-hidden">${escapeHtml(r.caption ?? r.label)}</caption>${head}<tbody>${rows}</tbody></table></dd></div>`;
  }
  const flag = r.flag ? ` data-flag="${r.flag}"` : '';
  const current = r.current ? ' aria-current="step"' : '';
  return `<div class="readout"${current}>${label}<dd data-key="${r.key}"${flag}>${escapeHtml(r.text ?? '')}</dd></div>`;
}

export function readoutsHtml(/** @type {import('./types').Readout[]} */ readouts) {
  return readouts.map(readoutHtml).join('');
}

/** The instance id of the n-th figure of a widget on a page: `slerp`, `slerp-2`… */
export const instanceId = (/** @type {string} */ id, n = 1) => (n > 1 ? `${id}-${n}` : id);

/**
 * The whole figure, as the build writes it into the lesson.
 * @param {import('./types').Model} model
 * @param {import('./types').State} state
 * @param {import('./types').Core} core
 * @param {string} captionHtml
 * @param {number} [n]  which figure of this widget on the page: 1, 2…
 */
export function staticWidget(model, state, core, captionHtml, n = 1) {
  const id = instanceId(model.id, n);
  const stateJson = escapeHtml(JSON.stringify(state));
  return (
    `<figure class="widget${model.layout === 'wide' ? ' widget-wide' : ''}" data-widget="${model.id}" data-instance="${id}" data-state="${stateJson}" id="widget-${id}" aria-labelledby="widget-${id}-legende">` +
    `<figcaption id="widget-${id}-legende">${captionHtml}</figcaption>` +
    `<div class="widget-body">` +
    `<div class="widget-stage"><div class="widget-poster">${model.poster(state, core)}</div></div>` +
    `<div class="widget-panel">` +
    `<div class="widget-controls">${controlsHtml(model, state, core, n)}</div>` +
    `<dl class="widget-readouts" aria-label="Valeurs calculées">${readoutsHtml(model.readouts(state, core))}</dl>` +
    `<p class="widget-status" role="status" aria-live="polite"></p>` +
    `<noscript><p class="widget-note">Activez JavaScript pour manipuler cette figure${'\u00a0'}; voici son état de départ.</p></noscript>` +
    `</div></div></figure>`
  );
}
