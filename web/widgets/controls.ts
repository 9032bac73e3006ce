// The accessible controls of a widget, built from its fields: a native range input (the APG
// slider pattern: arrows, Page Up/Down, Home/End, with a French aria-valuetext) paired with a
// text field that accepts French syntax (1,5 · π/4 · 45° · √2/2), read by the core; radio
// groups for choices. A value the core cannot read gets a French message and changes nothing.
import type { Core } from '../core/index';
import { fr } from '../format.mjs';

type NumberField = { kind: 'number'; label: string; min: number; max: number; step: number; default: number; unit?: string };
type ChoiceField = { kind: 'choice'; label: string; values: string[]; labels?: Record<string, string>; default: string };
type BoolField = { kind: 'bool'; label: string; default: boolean };
export type Field = NumberField | ChoiceField | BoolField;
export type State = Record<string, number | string | boolean>;

let counter = 0;

function el<K extends keyof HTMLElementTagNameMap>(tag: K, props: Record<string, string> = {}, text?: string) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

/** "30 degrés", "0,5236 radian", "2,5" — what a screen reader says for a slider value. */
export function spoken(field: NumberField, value: number, core: Core, unit: 'deg' | 'rad'): string {
  if (field.unit !== 'deg') return fr(value, 3);
  if (unit === 'rad') {
    const r = core.radians(value);
    return `${fr(r, 4)} radian${Math.abs(r) >= 2 ? 's' : ''}`;
  }
  return `${fr(value, 2)} degré${Math.abs(value) >= 2 ? 's' : ''}`;
}

/** The value as the text field shows it: `40°`, `0,6981 rad`, `2,5`. */
function shown(field: NumberField, value: number, core: Core, unit: 'deg' | 'rad'): string {
  if (field.unit !== 'deg') return fr(value, 3);
  return unit === 'rad' ? `${fr(core.radians(value), 4)} rad` : `${fr(value, 2)}°`;
}

export interface Controls {
  /** Shows a new state in every control (without firing changes). */
  show(state: State): void;
  /** Enables or disables every control. */
  setDisabled(disabled: boolean): void;
  root: HTMLElement;
}

/**
 * Builds the controls of `fields` into `root`; `onChange(key, value)` is called for every
 * accepted change. `groups` puts fields into labelled fieldsets.
 */
export function buildControls(
  root: HTMLElement,
  fields: Record<string, Field>,
  core: Core,
  onChange: (key: string, value: number | string | boolean) => void,
  groups: { legend: string; keys: string[] }[] = [],
  angleUnit: () => 'deg' | 'rad' = () => 'deg',
): Controls {
  const showers: ((s: State) => void)[] = [];
  const inputs: (HTMLInputElement | HTMLButtonElement)[] = [];
  const containers = new Map<string, HTMLElement>();
  for (const g of groups) {
    const fs = el('fieldset', { class: 'control-group' });
    fs.append(el('legend', {}, g.legend));
    root.append(fs);
    for (const k of g.keys) containers.set(k, fs);
  }

  for (const [key, field] of Object.entries(fields)) {
    const parent = containers.get(key) ?? root;
    const id = `c${++counter}-${key}`;
    if (field.kind === 'number') {
      const box = el('div', { class: 'control' });
      const label = el('label', { for: `${id}-range` }, field.label);
      const range = el('input', {
        type: 'range',
        id: `${id}-range`,
        min: String(field.min),
        max: String(field.max),
        step: String(field.step),
      }) as HTMLInputElement;
      const text = el('input', {
        type: 'text',
        id: `${id}-text`,
        inputmode: 'decimal',
        autocomplete: 'off',
        spellcheck: 'false',
        'aria-label': `${field.label}, valeur exacte`,
        'aria-describedby': `${id}-err`,
      }) as HTMLInputElement;
      const error = el('p', { class: 'control-error', id: `${id}-err`, 'aria-live': 'polite' });
      box.append(label, range, text, error);
      parent.append(box);
      inputs.push(range, text);
      const setError = (m: string) => {
        error.textContent = m;
        text.setAttribute('aria-invalid', m ? 'true' : 'false');
      };
      range.addEventListener('input', () => {
        setError('');
        onChange(key, Number(range.value));
      });
      text.addEventListener('change', () => {
        const raw = text.value;
        let value: number;
        try {
          value = field.unit === 'deg' ? core.degrees(core.parseAngle(raw, angleUnit() === 'deg')) : core.parseNumber(raw);
        } catch (e) {
          // the core's message, without the function name
          setError((e as Error).message.replace(/^[A-Za-z]+\u00a0: /, '').replace(/^«\u00a0.*?\u00a0» /, 'Cette valeur '));
          return;
        }
        if (value < field.min || value > field.max) {
          const u = field.unit === 'deg' ? '°' : '';
          setError(`Choisissez une valeur entre ${fr(field.min)}${u} et ${fr(field.max)}${u}.`);
          return;
        }
        setError('');
        onChange(key, value);
      });
      text.addEventListener('keydown', (e) => {
        if (e.key === 'Enter') text.dispatchEvent(new Event('change'));
      });
      showers.push((s) => {
        const v = s[key] as number;
        range.value = String(v);
        range.setAttribute('aria-valuetext', spoken(field, v, core, angleUnit()));
        if (document.activeElement !== text || text.getAttribute('aria-invalid') !== 'true') {
          text.value = shown(field, v, core, angleUnit());
        }
      });
    } else if (field.kind === 'choice') {
      const fs = el('fieldset', { class: 'control-group' });
      fs.append(el('legend', {}, field.label));
      const row = el('div', { class: 'control-row' });
      fs.append(row);
      const radios = field.values.map((v) => {
        const rid = `${id}-${v}`;
        const input = el('input', { type: 'radio', name: id, id: rid, value: v }) as HTMLInputElement;
        const label = el('label', { for: rid }, field.labels?.[v] ?? v);
        const wrap = el('span');
        wrap.append(input, label);
        row.append(wrap);
        input.addEventListener('change', () => input.checked && onChange(key, v));
        inputs.push(input);
        return input;
      });
      parent.append(fs);
      showers.push((s) => radios.forEach((r) => (r.checked = r.value === s[key])));
    } else {
      const box = el('div', { class: 'control' });
      const input = el('input', { type: 'checkbox', id }) as HTMLInputElement;
      const label = el('label', { for: id }, field.label);
      box.append(input, label);
      parent.append(box);
      inputs.push(input);
      input.addEventListener('change', () => onChange(key, input.checked));
      showers.push((s) => (input.checked = Boolean(s[key])));
    }
  }

  return {
    root,
    show: (s) => showers.forEach((f) => f(s)),
    setDisabled: (d) => inputs.forEach((i) => (i.disabled = d)),
  };
}

/** A row of action buttons (play, reset, share…). */
export function buttonRow(root: HTMLElement, buttons: { label: string; onClick: () => void; pressed?: boolean }[]) {
  const row = el('div', { class: 'control-row' });
  const made = buttons.map((b) => {
    const button = el('button', { type: 'button' }, b.label) as HTMLButtonElement;
    if (b.pressed !== undefined) button.setAttribute('aria-pressed', String(b.pressed));
    button.addEventListener('click', b.onClick);
    row.append(button);
    return button;
  });
  root.append(row);
  return made;
}
