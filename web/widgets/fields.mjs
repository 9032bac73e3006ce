// @ts-check
// The kinds of field a widget's state is made of, in one table. Each kind says, once:
//   read   how a raw value (URL hash, lesson attribute, number) becomes a value, or a French error;
//   write  how a value goes into the URL;
//   html   the control's markup, written at build time (so the page does not move later);
//   bind   how the browser brings that markup alive (only ever called in the browser).
// The state validator (state.mjs), the build's controls (controls-html.mjs) and the browser's
// controls (controls.ts) all go through this table; a new kind is one new entry.
//
// Values: `range` a number (angles in degrees, the UI's unit), `choice` and `text` strings,
// `bool` a boolean, `matrix` 9 numbers row-major, `quaternion` [w, x, y, z], `axis-angle`
// [nx, ny, nz, θ in degrees].
import { fr } from '../format.mjs';
import { escapeHtml } from '../html.mjs';

/**
 * @typedef {{ kind: 'range', label: string, min: number, max: number, step: number, default: number, unit?: 'deg' | '', integer?: boolean }} RangeField
 *   `integer`: only whole numbers (a count, a step number, an index k), from a link or typed
 * @typedef {{ kind: 'choice', label: string, values: string[], labels?: Record<string, string>, default: string }} ChoiceField
 * @typedef {{ kind: 'bool', label: string, default: boolean }} BoolField
 * @typedef {{ kind: 'text', label: string, default: string, maxLength?: number }} TextField
 * @typedef {{ kind: 'matrix', label: string, default: number[], check?: (values: number[], core: any) => void }} MatrixField
 *   `check`: throws a French error when a typed matrix must be refused (not a rotation); the state is kept
 * @typedef {{ kind: 'quaternion', label: string, default: number[], check?: (values: number[], core: any) => void }} QuaternionField
 *   `check`: throws a French error when a typed quaternion must be refused (the zero quaternion)
 * @typedef {{ kind: 'axis-angle', label: string, default: number[], check?: (values: number[], core: any) => void }} AxisAngleField
 *   `check`: as for a matrix (a zero axis)
 * @typedef {RangeField | ChoiceField | BoolField | TextField | MatrixField | QuaternionField | AxisAngleField} Field
 * @typedef {number | string | boolean | number[]} Value
 * @typedef {Record<string, Value>} State
 * @typedef {{ value: Value } | { error: string }} Read
 * @typedef {'deg' | 'rad'} AngleUnit
 * @typedef {{ parseNumber(text: string): number, parseAngle(text: string, degrees: boolean): number, radians(x: number): number, degrees(x: number): number }} EntryCore
 * @typedef {{ base: string, name: string, key: string, value: Value, core: EntryCore, unit: AngleUnit }} HtmlContext
 * @typedef {{ root: ParentNode, base: string, key: string, core: EntryCore, unit: () => AngleUnit, onChange: (value: Value) => void }} BindContext
 * @typedef {{ read(f: any, raw: unknown): Read, write(f: any, v: any): string, html(f: any, c: HtmlContext): string, bind(f: any, c: BindContext): (v: any) => void }} Kind
 */

const NBSP = '\u00a0';
const q = (/** @type {string} */ s) => `«${NBSP}${s}${NBSP}»`;
const shownRaw = (/** @type {unknown} */ v) => String(v).slice(0, 30);
const round6 = (/** @type {number} */ x) => String(Math.round(x * 1e6) / 1e6);

/**
 * The largest magnitude of an entry of a matrix, a quaternion or an axis and angle: beyond it a
 * link would have to write an exponent (refused), and no rotation of the course needs it.
 */
const ENTRY_BOUND = 1e6;
const boundText = `chaque nombre doit être entre −1${NBSP}000${NBSP}000 et 1${NBSP}000${NBSP}000`;

/** A plain decimal as links and lessons write it: no hexadecimal, exponent, `Infinity` or blank. */
const DECIMAL = /^[-−]?\d+(?:[.,]\d+)?$/;

/** A raw number as a link or a lesson writes it (`1.5`, `1,5`, `−2`); NaN if it is not one. */
function rawNumber(/** @type {unknown} */ v) {
  if (typeof v === 'number') return v;
  const s = String(v).trim();
  return DECIMAL.test(s) ? Number(s.replace(',', '.').replace('−', '-')) : NaN;
}

/**
 * What to tell a reader about an entry the core refused. The core's errors carry
 * `{ func, arg, code }` (the wasm layer's helper adds them): the sentence then starts after
 * « func : « arg » », which is known exactly; without them, the message as it is, minus a
 * leading « func : « … » » if it has one.
 * @param {unknown} e
 */
export function entryError(e) {
  const err = /** @type {{ message?: string, func?: string, arg?: string, code?: number }} */ (e ?? {});
  const message = String(err.message ?? err);
  if (typeof err.code === 'number' && typeof err.func === 'string' && typeof err.arg === 'string') {
    const prefix = `${err.func}${NBSP}: ${q(err.arg)} `;
    if (message.startsWith(prefix)) return `Le texte saisi ${message.slice(prefix.length)}`;
    return message;
  }
  return message.replace(/^[A-Za-z]+\u00a0: «\u00a0.*?\u00a0» /, 'Le texte saisi ');
}

/** "30 degrés", "0,5236 radian", "2,5": what a screen reader says for a slider value. */
export function spoken(
  /** @type {RangeField} */ field,
  /** @type {number} */ value,
  /** @type {EntryCore} */ core,
  /** @type {AngleUnit} */ unit,
) {
  if (field.unit !== 'deg') return fr(value, 3);
  if (unit === 'rad') {
    const r = core.radians(value);
    return `${fr(r, 4)} radian${Math.abs(r) >= 2 ? 's' : ''}`;
  }
  return `${fr(value, 2)} degré${Math.abs(value) >= 2 ? 's' : ''}`;
}

/** The value as the text field shows it: `40°`, `0,6981 rad`, `2,5`. */
export function shown(
  /** @type {RangeField} */ field,
  /** @type {number} */ value,
  /** @type {EntryCore} */ core,
  /** @type {AngleUnit} */ unit,
) {
  if (field.unit !== 'deg') return fr(value, 3);
  return unit === 'rad' ? `${fr(core.radians(value), 4)}${NBSP}rad` : `${fr(value, 2)}°`;
}

/** A text entry with its error line, bound: `read` turns the text into a value or throws. */
function bindEntry(
  /** @type {HTMLInputElement} */ input,
  /** @type {HTMLElement | null} */ error,
  /** @type {(text: string) => void} */ read,
) {
  const setError = (/** @type {string} */ m) => {
    if (error) error.textContent = m;
    input.setAttribute('aria-invalid', m ? 'true' : 'false');
  };
  input.addEventListener('change', () => {
    try {
      read(input.value);
      setError('');
    } catch (e) {
      setError(entryError(e));
    }
  });
  input.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') input.dispatchEvent(new Event('change'));
  });
  return setError;
}

const entryInput = (
  /** @type {string} */ id,
  /** @type {string} */ key,
  /** @type {string} */ label,
  /** @type {string} */ value,
  /** @type {string} */ errId,
) =>
  `<input type="text" id="${id}" data-field="${key}" inputmode="decimal" autocomplete="off" spellcheck="false" aria-label="${escapeHtml(label)}" aria-describedby="${errId}" value="${escapeHtml(value)}" disabled>`;
const errorLine = (/** @type {string} */ id, /** @type {string} */ key) =>
  `<p class="control-error" id="${id}" data-error="${key}" aria-live="polite"></p>`;

/** @type {Kind} */
const range = {
  read(/** @type {RangeField} */ f, raw) {
    const x = rawNumber(raw);
    if (!Number.isFinite(x)) return { error: `${q('KEY')} doit être un nombre décimal sans exposant (reçu ${q(shownRaw(raw))})` };
    if (x < f.min || x > f.max) return { error: `${q('KEY')} doit être entre ${fr(f.min, 6)} et ${fr(f.max, 6)} (reçu ${shownRaw(raw)})` };
    if (f.integer && !Number.isInteger(x)) return { error: `${q('KEY')} doit être un nombre entier (reçu ${shownRaw(raw)})` };
    return { value: x };
  },
  write: (_f, v) => round6(v),
  html(/** @type {RangeField} */ f, { base, key, value, core, unit }) {
    const v = /** @type {number} */ (value);
    return (
      `<div class="control">` +
      `<label for="${base.replace('@', 'range')}">${escapeHtml(f.label)}</label>` +
      `<input type="range" id="${base.replace('@', 'range')}" data-field="${key}" min="${f.min}" max="${f.max}" step="${f.step}" value="${v}" aria-valuetext="${escapeHtml(spoken(f, v, core, unit))}" disabled>` +
      entryInput(base.replace('@', 'text'), key, `${f.label}, valeur exacte`, shown(f, v, core, unit), base.replace('@', 'err')) +
      errorLine(base.replace('@', 'err'), key) +
      `</div>`
    );
  },
  bind(/** @type {RangeField} */ f, { root, key, core, unit, onChange }) {
    const inputs = [...root.querySelectorAll(`input[data-field="${key}"]`)].map((i) => /** @type {HTMLInputElement} */ (i));
    const slider = /** @type {HTMLInputElement} */ (inputs.find((i) => i.type === 'range'));
    const text = /** @type {HTMLInputElement} */ (inputs.find((i) => i.type === 'text'));
    // the text this field last wrote (rounded: « 57,3° » for 1 rad): a second change event on
    // it (Enter's own, after the one bindEntry sends) must not read the rounding back
    let written = '';
    const setError = bindEntry(text, root.querySelector(`[data-error="${key}"]`), (s) => {
      if (s === written) return;
      const value = f.unit === 'deg' ? core.degrees(core.parseAngle(s, unit() === 'deg')) : core.parseNumber(s);
      if (value < f.min || value > f.max) {
        const u = f.unit === 'deg' ? '°' : '';
        throw new Error(`Choisissez une valeur entre ${fr(f.min)}${u} et ${fr(f.max)}${u}.`);
      }
      if (f.integer && !Number.isInteger(value)) throw new Error(`Choisissez un nombre entier entre ${fr(f.min)} et ${fr(f.max)}.`);
      onChange(value);
      // the field now shows the value read, the way the field writes it (« --1 » becomes « 1 »):
      // the state's setter leaves a field alone while it is marked invalid
      text.value = written = shown(f, value, core, unit());
    });
    slider.addEventListener('input', () => {
      setError('');
      onChange(Number(slider.value));
    });
    return (/** @type {number} */ v) => {
      slider.value = String(v);
      slider.setAttribute('aria-valuetext', spoken(f, v, core, unit()));
      if (document.activeElement !== text || text.getAttribute('aria-invalid') !== 'true') text.value = written = shown(f, v, core, unit());
    };
  },
};

/** @type {Kind} */
const choice = {
  read(/** @type {ChoiceField} */ f, raw) {
    if (f.values.includes(String(raw))) return { value: String(raw) };
    return { error: `${q('KEY')} doit valoir ${f.values.map(q).join(' ou ')} (reçu ${q(shownRaw(raw))})` };
  },
  write: (_f, v) => String(v),
  html(/** @type {ChoiceField} */ f, { base, name, key, value }) {
    const radios = f.values
      .map((v) => {
        const id = base.replace('@', v);
        return (
          `<span><input type="radio" name="${name}" id="${id}" data-field="${key}" value="${escapeHtml(v)}"${v === value ? ' checked' : ''} disabled>` +
          `<label for="${id}">${escapeHtml(f.labels?.[v] ?? v)}</label></span>`
        );
      })
      .join('');
    return `<fieldset class="control-group"><legend>${escapeHtml(f.label)}</legend><div class="control-row">${radios}</div></fieldset>`;
  },
  bind(_f, { root, key, onChange }) {
    const radios = [...root.querySelectorAll(`input[data-field="${key}"]`)].map((i) => /** @type {HTMLInputElement} */ (i));
    for (const r of radios) r.addEventListener('change', () => r.checked && onChange(r.value));
    return (v) => radios.forEach((r) => (r.checked = r.value === v));
  },
};

/** @type {Kind} */
const bool = {
  read(_f, raw) {
    const v = String(raw);
    if (raw === true || ['1', 'true', 'oui'].includes(v)) return { value: true };
    if (raw === false || ['0', 'false', 'non'].includes(v)) return { value: false };
    return { error: `${q('KEY')} doit valoir 1 ou 0 (reçu ${q(shownRaw(raw))})` };
  },
  write: (_f, v) => (v ? '1' : '0'),
  html(/** @type {BoolField} */ f, { base, key, value }) {
    const id = base.replace('-@', '');
    return `<div class="control"><input type="checkbox" id="${id}" data-field="${key}"${value ? ' checked' : ''} disabled><label for="${id}">${escapeHtml(f.label)}</label></div>`;
  },
  bind(_f, { root, key, onChange }) {
    const box = /** @type {HTMLInputElement} */ (root.querySelector(`input[data-field="${key}"]`));
    box.addEventListener('change', () => onChange(box.checked));
    return (v) => (box.checked = Boolean(v));
  },
};

/** @type {Kind} */
const textKind = {
  read(/** @type {TextField} */ f, raw) {
    const s = String(raw);
    const max = f.maxLength ?? 80;
    if (s.length > max) return { error: `${q('KEY')} doit tenir en ${max} caractères (reçu ${s.length})` };
    return { value: s };
  },
  write: (_f, v) => String(v),
  html(/** @type {TextField} */ f, { base, key, value }) {
    return (
      `<div class="control"><label for="${base.replace('@', 'text')}">${escapeHtml(f.label)}</label>` +
      `<input type="text" id="${base.replace('@', 'text')}" data-field="${key}" autocomplete="off" maxlength="${f.maxLength ?? 80}" value="${escapeHtml(String(value))}" disabled></div>`
    );
  },
  bind(_f, { root, key, onChange }) {
    const input = /** @type {HTMLInputElement} */ (root.querySelector(`input[data-field="${key}"]`));
    input.addEventListener('change', () => onChange(input.value));
    return (v) => {
      if (document.activeElement !== input) input.value = String(v);
    };
  },
};

/**
 * A kind made of n numbers typed in n text fields (a matrix, a quaternion, an axis and an
 * angle); `angle` is the index of an entry read as an angle in degrees, if any.
 * @param {number} n
 * @param {(i: number) => string} name  the spoken name of entry i
 * @param {number} [angle]
 * @param {string[]} [shown]  the visible names of the entries, if any (a matrix's grid needs none)
 * @returns {Kind}
 */
function numbers(n, name, angle = -1, shown = []) {
  const cellText = (/** @type {number} */ v, /** @type {number} */ i) => (i === angle ? `${fr(v, 2)}°` : fr(v, 4));
  return {
    read(_f, raw) {
      const parts = Array.isArray(raw) ? raw : String(raw).split(/[;,]/);
      const xs = parts.map(rawNumber);
      if (xs.length !== n || !xs.every(Number.isFinite)) {
        return {
          error: `${q('KEY')} doit être une liste de ${n} nombres décimaux sans exposant, séparés par des virgules (reçu ${q(shownRaw(raw))})`,
        };
      }
      if (xs.some((x) => Math.abs(x) > ENTRY_BOUND)) return { error: `${q('KEY')}${NBSP}: ${boundText} (reçu ${q(shownRaw(raw))})` };
      return { value: xs };
    },
    write: (_f, v) => v.map(round6).join(','),
    html(f, { base, key, value }) {
      const xs = /** @type {number[]} */ (value);
      const cells = xs
        .map((v, i) => {
          const input = entryInput(base.replace('@', `${i}`), key, `${f.label}, ${name(i)}`, cellText(v, i), base.replace('@', 'err'));
          return shown[i] ? `<label class="control-entry"><span aria-hidden="true">${escapeHtml(shown[i])}</span>${input}</label>` : input;
        })
        .join('');
      return `<fieldset class="control-group control-numbers" data-count="${n}"><legend>${escapeHtml(f.label)}</legend><div class="control-row">${cells}</div>${errorLine(base.replace('@', 'err'), key)}</fieldset>`;
    },
    bind(f, { root, key, core, onChange }) {
      const inputs = [...root.querySelectorAll(`input[data-field="${key}"]`)].map((i) => /** @type {HTMLInputElement} */ (i));
      const error = root.querySelector(`[data-error="${key}"]`);
      const setErrors = inputs.map((input) =>
        bindEntry(input, /** @type {HTMLElement | null} */ (error), () => {
          const xs = inputs.map((c, i) => (i === angle ? core.degrees(core.parseAngle(c.value, true)) : core.parseNumber(c.value)));
          const far = xs.findIndex((x) => Math.abs(x) > ENTRY_BOUND);
          if (far >= 0) throw new Error(`Entrée ${q(name(far))}${NBSP}: ${boundText}.`);
          f.check?.(xs, core);
          onChange(xs);
          setErrors.forEach((s) => s(''));
        }),
      );
      return (/** @type {number[]} */ v) =>
        inputs.forEach((c, i) => {
          if (document.activeElement !== c || c.getAttribute('aria-invalid') !== 'true') c.value = cellText(v[i], i);
        });
    },
  };
}

/** Every kind of field, by `kind`. */
export const KINDS = /** @type {Record<Field['kind'], Kind>} */ ({
  range,
  choice,
  bool,
  text: textKind,
  matrix: numbers(9, (i) => `ligne ${Math.floor(i / 3) + 1}, colonne ${(i % 3) + 1}`),
  quaternion: numbers(4, (i) => ['w', 'x', 'y', 'z'][i], -1, ['w', 'x', 'y', 'z']),
  'axis-angle': numbers(4, (i) => ['axe, x', 'axe, y', 'axe, z', 'angle'][i], 3, ['axe x', 'axe y', 'axe z', 'angle']),
});

/**
 * Reads one raw value for field `key`: the value, or the French reason it was refused.
 * @param {string} key
 * @param {Field} field
 * @param {unknown} raw
 * @returns {Read}
 */
export function readField(key, field, raw) {
  const r = KINDS[field.kind].read(field, raw);
  return 'error' in r ? { error: r.error.replace(q('KEY'), q(key)) } : r;
}

/** The id pattern of a field's elements: `@` is replaced by `range`, `text`, `err`, a choice… */
export function fieldBase(/** @type {string} */ widget, /** @type {string} */ key, /** @type {number} */ n) {
  return `${widget}-${key}-@${n > 1 ? `-${n}` : ''}`;
}
