// The table of field kinds: each kind reads what it writes, refuses bad input in French, and
// writes predictable control ids; the controls use the core's error properties when present.
import { describe, expect, it } from 'vitest';
import { KINDS, entryError, fieldBase, readField } from '../../web/widgets/fields.mjs';
import { controlsHtml } from '../../web/widgets/controls-html.mjs';
import { MODELS } from '../../web/widgets/models.mjs';
import { core } from '../../web/core/node.mjs';
import type { Core, Field } from '../../web/widgets/types';

const c = core as unknown as Core;
const FIELDS: [string, Field, unknown, unknown][] = [
  ['range', { kind: 'range', label: 'r', min: 0, max: 4, step: 0.1, default: 1, unit: '' }, 2.5, '9'],
  ['choice', { kind: 'choice', label: 'u', values: ['deg', 'rad'], default: 'deg' }, 'rad', 'grad'],
  ['bool', { kind: 'bool', label: 'b', default: false }, true, 'peut-être'],
  ['text', { kind: 'text', label: 'n', default: '', maxLength: 5 }, 'abc', 'abcdefgh'],
  ['matrix', { kind: 'matrix', label: 'M', default: [1, 0, 0, 0, 1, 0, 0, 0, 1] }, [0, 0, -1, 0, 1, 0, 1, 0, 0], '1,2,3'],
  ['quaternion', { kind: 'quaternion', label: 'q', default: [1, 0, 0, 0] }, [0.5, 0.5, 0.5, 0.5], '1,0,0,x'],
  ['axis-angle', { kind: 'axis-angle', label: 'n, θ', default: [0, 1, 0, 0] }, [0, 0, 1, 90], '0,1,0'],
];

describe.each(FIELDS)('the %s kind', (kind, field, good, bad) => {
  it('reads back what it writes', () => {
    const written = KINDS[field.kind].write(field, good);
    expect(readField('k', field, written)).toEqual({ value: good });
  });

  it('refuses a bad value with a French reason naming the key', () => {
    const r = readField('clé', field, bad);
    expect('error' in r && r.error, JSON.stringify(r)).toMatch(/^«\u00a0clé\u00a0» doit /);
  });

  it('writes its control, disabled until the core is ready, with ids from the widget, the field and the instance', () => {
    const base = fieldBase('essai', 'k', 2);
    const html = KINDS[field.kind].html(field, { base, name: 'essai-k-2', key: 'k', value: good as never, core: c, unit: 'deg' });
    expect(html).toContain('data-field="k"');
    expect(html).toContain(' disabled');
    for (const id of html.matchAll(/ id="([^"]+)"/g)) expect(id[1], kind).toMatch(/^essai-k(-[a-z0-9]+)?-2$/);
  });
});

describe('control ids', () => {
  it('are <widget>-<field>-range for the first instance, with a suffix for the next', () => {
    const model = MODELS.slerp;
    const state = Object.fromEntries(Object.entries(model.fields).map(([k, f]) => [k, f.default]));
    const first = controlsHtml(model, state, c, 1);
    const second = controlsHtml(model, state, c, 2);
    expect(first).toContain('id="slerp-t-range"');
    expect(first).toContain('id="slerp-way-long"');
    expect(second).toContain('id="slerp-t-range-2"');
    expect(second).toContain('name="slerp-way-2"');
    const ids = (h: string) => [...h.matchAll(/ id="([^"]+)"/g)].map((m) => m[1]);
    expect(
      ids(first).filter((i) => ids(second).includes(i)),
      'ids shared by two instances',
    ).toEqual([]);
  });
});

describe('entryError', () => {
  it('agrees with the core’s sentence (a masculine subject): « Le texte saisi est trop long », not « Cette valeur est trop long »', () => {
    const e = Object.assign(new Error('parseNumber\u00a0: «\u00a0texte\u00a0» est trop long\u00a0: 300 caractères, au plus 200.'), {
      func: 'parseNumber',
      arg: 'texte',
      code: 26,
    });
    expect(entryError(e)).toBe('Le texte saisi est trop long\u00a0: 300 caractères, au plus 200.');
  });

  const message =
    'parseAngle\u00a0: «\u00a045 degrés\u00a0» ne se lit pas comme un nombre\u00a0: le caractère «\u00a0d\u00a0» n’a pas de sens ici (caractère 4).';
  it('uses the core error’s func and arg, when it carries them, to drop the prefix', () => {
    const e = Object.assign(new Error(message), { func: 'parseAngle', arg: '45 degrés', code: 16 });
    expect(entryError(e)).toBe(
      'Le texte saisi ne se lit pas comme un nombre\u00a0: le caractère «\u00a0d\u00a0» n’a pas de sens ici (caractère 4).',
    );
  });

  it('keeps an argument with « » inside it whole (the old sentence parsing cut it short)', () => {
    const arg = '1 » 2';
    const m = `parseNumber\u00a0: «\u00a0${arg}\u00a0» ne se lit pas comme un nombre\u00a0: le caractère «\u00a0»\u00a0» n’a pas de sens ici (caractère 3).`;
    const e = Object.assign(new Error(m), { func: 'parseNumber', arg, code: 16 });
    expect(entryError(e)).toBe(
      'Le texte saisi ne se lit pas comme un nombre\u00a0: le caractère «\u00a0»\u00a0» n’a pas de sens ici (caractère 3).',
    );
  });

  it('falls back to the message when the error has no code', () => {
    expect(entryError(new Error(message))).toMatch(/^Le texte saisi ne se lit pas comme un nombre/);
    expect(entryError(new Error('Choisissez une valeur entre 0 et 4.'))).toBe('Choisissez une valeur entre 0 et 4.');
  });

  it('reads a real error of the core', () => {
    let err: unknown;
    try {
      c.parseAngle('45 tours', true);
    } catch (e) {
      err = e;
    }
    expect(entryError(err)).toMatch(/^Le texte saisi ne se lit pas comme un nombre/);
  });
});
