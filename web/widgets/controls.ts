// Binds a widget's controls (written at build time by controls-html.mjs): a native range input
// (the APG slider pattern: arrows, Page Up/Down, Home/End, with a French aria-valuetext) paired
// with a text field that accepts French syntax (1,5 · π/4 · 45° · √2/2), read by the core;
// radio groups for choices. A value the core cannot read gets a French message and changes
// nothing, and the entry stays to be corrected.
import type { Core } from '../core/index';
import { fr } from '../format.mjs';
import { shown, spoken } from './controls-html.mjs';

type NumberField = { kind: 'number'; label: string; min: number; max: number; step: number; default: number; unit?: string };
type ChoiceField = { kind: 'choice'; label: string; values: string[]; labels?: Record<string, string>; default: string };
type BoolField = { kind: 'bool'; label: string; default: boolean };
export type Field = NumberField | ChoiceField | BoolField;
export type State = Record<string, number | string | boolean>;

export interface Controls {
  /** Shows a new state in every control (without firing changes). */
  show(state: State): void;
}

/** The core's message for a bad entry, without the function's name. */
function entryError(e: unknown): string {
  return (e as Error).message.replace(/^[A-Za-z]+\u00a0: «\u00a0.*?\u00a0» /, 'Cette valeur ');
}

export function bindControls(
  root: HTMLElement,
  fields: Record<string, Field>,
  core: Core,
  onChange: (key: string, value: number | string | boolean) => void,
  onAction: (id: string) => void,
  angleUnit: () => 'deg' | 'rad' = () => 'deg',
): Controls {
  const showers: ((s: State) => void)[] = [];
  for (const [key, field] of Object.entries(fields)) {
    const inputs = root.querySelectorAll<HTMLInputElement>(`input[data-field="${key}"]`);
    if (field.kind === 'number') {
      const range = [...inputs].find((i) => i.type === 'range')!;
      const text = [...inputs].find((i) => i.type === 'text')!;
      const error = root.querySelector<HTMLElement>(`[data-error="${key}"]`)!;
      const setError = (m: string) => {
        error.textContent = m;
        text.setAttribute('aria-invalid', m ? 'true' : 'false');
      };
      range.addEventListener('input', () => {
        setError('');
        onChange(key, Number(range.value));
      });
      text.addEventListener('change', () => {
        let value: number;
        try {
          value = field.unit === 'deg' ? core.degrees(core.parseAngle(text.value, angleUnit() === 'deg')) : core.parseNumber(text.value);
        } catch (e) {
          setError(entryError(e));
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
        if (document.activeElement !== text || text.getAttribute('aria-invalid') !== 'true') text.value = shown(field, v, core, angleUnit());
      });
    } else if (field.kind === 'choice') {
      for (const r of inputs) r.addEventListener('change', () => r.checked && onChange(key, r.value));
      showers.push((s) => inputs.forEach((r) => (r.checked = r.value === s[key])));
    } else {
      const box = inputs[0];
      box.addEventListener('change', () => onChange(key, box.checked));
      showers.push((s) => (box.checked = Boolean(s[key])));
    }
  }
  for (const b of root.querySelectorAll<HTMLButtonElement>('button[data-action]')) {
    b.addEventListener('click', () => onAction(b.dataset.action!));
  }
  for (const el of root.querySelectorAll<HTMLInputElement | HTMLButtonElement>('input, button')) el.disabled = false;
  return { show: (s) => showers.forEach((f) => f(s)) };
}
