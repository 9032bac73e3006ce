// @ts-check
// The markup of a widget's controls, written at build time (so the page does not move when
// they come alive) and bound by the runtime (controls.ts). Disabled until the core is ready.
// Each field's markup comes from its kind (fields.mjs). Element ids are predictable:
// `<widget>-<field>-range` for the first instance of a widget on the page (`slerp-t-range`),
// with `-2`, `-3`… at the end for the next ones (`slerp-t-range-2`).
import { escapeHtml } from '../html.mjs';
import { KINDS, fieldBase } from './fields.mjs';

export { shown, spoken } from './fields.mjs';

/**
 * Every control of the model in the order of its fields (a group where its first field comes),
 * then the action buttons.
 * @param {import('./types').Model} model
 * @param {import('./types').State} state
 * @param {import('./fields.mjs').EntryCore} core
 * @param {number} [n]  which instance of the widget on the page: 1, 2…
 */
export function controlsHtml(model, state, core, n = 1) {
  const unit = model.angleUnit?.(state) ?? 'deg';
  const one = (/** @type {string} */ key) => {
    const f = model.fields[key];
    const base = fieldBase(model.id, key, n);
    const name = `${model.id}-${key}${n > 1 ? `-${n}` : ''}`;
    return KINDS[f.kind].html(f, { base, name, key, value: state[key], core, unit });
  };
  // the fields in their order, a group where its first field comes
  const groupOf = new Map((model.groups ?? []).flatMap((g) => g.keys.map((k) => [k, g])));
  const shown = new Set();
  const html = Object.keys(model.fields)
    .map((k) => {
      const g = groupOf.get(k);
      if (!g) return one(k);
      if (shown.has(g)) return '';
      shown.add(g);
      return `<fieldset class="control-group"><legend>${escapeHtml(g.legend)}</legend>${g.keys.map(one).join('')}</fieldset>`;
    })
    .join('');
  const buttons = [
    ...(model.actions ?? []),
    { id: 'copier-lien', label: 'Copier le lien vers cet état' },
    { id: 'copier-integration', label: 'Copier le code d’intégration' },
  ]
    .map((a) => `<button type="button" data-action="${a.id}" disabled>${escapeHtml(a.label)}</button>`)
    .join('');
  return `${html}<div class="control-row">${buttons}</div>`;
}
