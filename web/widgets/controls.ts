// Binds a widget's controls (written at build time by controls-html.mjs), each by its kind
// (fields.mjs): a native range input (the APG slider pattern: arrows, Page Up/Down, Home/End,
// with a French aria-valuetext) paired with a text field that accepts French syntax
// (1,5 · π/4 · 45° · √2/2), read by the core; radio groups for choices; text fields for
// matrices and quaternions. A value the core cannot read gets a French message and changes
// nothing, and the entry stays to be corrected.
import type { Core } from '../core/index';
import { KINDS, type Value } from './fields.mjs';
import type { Field, State } from './types';

export type { Field, State };

export interface Controls {
  /** Shows a new state in every control (without firing changes). */
  show(state: State): void;
}

export function bindControls(
  root: HTMLElement,
  fields: Record<string, Field>,
  core: Core,
  onChange: (key: string, value: Value) => void,
  onAction: (id: string) => void,
  angleUnit: () => 'deg' | 'rad' = () => 'deg',
): Controls {
  const showers = Object.entries(fields).map(([key, field]) => {
    const show = KINDS[field.kind].bind(field, { root, base: '', key, core, unit: angleUnit, onChange: (v) => onChange(key, v) });
    return (s: State) => show(s[key]);
  });
  for (const b of root.querySelectorAll<HTMLButtonElement>('button[data-action]')) {
    b.addEventListener('click', () => onAction(b.dataset.action!));
  }
  for (const el of root.querySelectorAll<HTMLInputElement | HTMLButtonElement>('input, button')) el.disabled = false;
  return { show: (s) => showers.forEach((f) => f(s)) };
}
