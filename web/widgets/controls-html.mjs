// The markup of a widget's controls, written at build time (so the page does not move when
// they come alive) and bound by the runtime (controls.ts). Disabled until the core is ready.
import { fr } from '../format.mjs';
import { escapeHtml } from '../html.mjs';


/** "30 degrés", "0,5236 radian", "2,5": what a screen reader says for a slider value. */
export function spoken(field, value, core, unit) {
  if (field.unit !== 'deg') return fr(value, 3);
  if (unit === 'rad') {
    const r = core.radians(value);
    return `${fr(r, 4)} radian${Math.abs(r) >= 2 ? 's' : ''}`;
  }
  return `${fr(value, 2)} degré${Math.abs(value) >= 2 ? 's' : ''}`;
}

/** The value as the text field shows it: `40°`, `0,6981 rad`, `2,5`. */
export function shown(field, value, core, unit) {
  if (field.unit !== 'deg') return fr(value, 3);
  return unit === 'rad' ? `${fr(core.radians(value), 4)}\u00a0rad` : `${fr(value, 2)}°`;
}

function numberControl(id, key, f, v, core, unit) {
  const base = `${id}-${key}`;
  return (
    `<div class="control">` +
    `<label for="${base}-range">${escapeHtml(f.label)}</label>` +
    `<input type="range" id="${base}-range" data-field="${key}" min="${f.min}" max="${f.max}" step="${f.step}" value="${v}" aria-valuetext="${escapeHtml(spoken(f, v, core, unit))}" disabled>` +
    `<input type="text" id="${base}-text" data-field="${key}" inputmode="decimal" autocomplete="off" spellcheck="false" aria-label="${escapeHtml(f.label)}, valeur exacte" aria-describedby="${base}-err" value="${escapeHtml(shown(f, v, core, unit))}" disabled>` +
    `<p class="control-error" id="${base}-err" data-error="${key}" aria-live="polite"></p>` +
    `</div>`
  );
}

function choiceControl(id, key, f, v) {
  const radios = f.values
    .map(
      (value) =>
        `<span><input type="radio" name="${id}-${key}" id="${id}-${key}-${value}" data-field="${key}" value="${escapeHtml(value)}"${value === v ? ' checked' : ''} disabled>` +
        `<label for="${id}-${key}-${value}">${escapeHtml(f.labels?.[value] ?? value)}</label></span>`,
    )
    .join('');
  return `<fieldset class="control-group"><legend>${escapeHtml(f.label)}</legend><div class="control-row">${radios}</div></fieldset>`;
}

function boolControl(id, key, f, v) {
  return `<div class="control"><input type="checkbox" id="${id}-${key}" data-field="${key}"${v ? ' checked' : ''} disabled><label for="${id}-${key}">${escapeHtml(f.label)}</label></div>`;
}

/** Every control of the model, grouped as it says, then the action buttons. */
export function controlsHtml(model, state, core) {
  const unit = model.angleUnit?.(state) ?? 'deg';
  const one = (key) => {
    const f = model.fields[key];
    if (f.kind === 'number') return numberControl(model.id, key, f, state[key], core, unit);
    if (f.kind === 'choice') return choiceControl(model.id, key, f, state[key]);
    return boolControl(model.id, key, f, state[key]);
  };
  const grouped = new Set((model.groups ?? []).flatMap((g) => g.keys));
  let html = (model.groups ?? [])
    .map((g) => `<fieldset class="control-group"><legend>${escapeHtml(g.legend)}</legend>${g.keys.map(one).join('')}</fieldset>`)
    .join('');
  html += Object.keys(model.fields)
    .filter((k) => !grouped.has(k))
    .map(one)
    .join('');
  const buttons = [...(model.actions ?? []), { id: 'copier-lien', label: 'Copier le lien vers cet état' }]
    .map((a) => `<button type="button" data-action="${a.id}" disabled>${escapeHtml(a.label)}</button>`)
    .join('');
  return html + `<div class="control-row">${buttons}</div>`;
}
