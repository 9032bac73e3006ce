// The projector settings as stored (web/slides/projector-state.mjs) and as applied before the
// first paint (web/public/theme.js, a plain script with its own copy of the rules): both read
// every stored value alike, corrupt ones included, and neither throws.
import fs from 'node:fs';
import path from 'node:path';
import vm from 'node:vm';
import { describe, expect, it } from 'vitest';
import { applySettings, DEFAULTS, KEY, LIMITS, percentText, readSettings } from '../../web/slides/projector-state.mjs';

const themeJs = fs.readFileSync(path.resolve(import.meta.dirname, '../../web/public/theme.js'), 'utf8');

/** A stand-in for <html>: its dataset, its classes and the custom properties of its style. */
function fakeRoot() {
  const props = new Map<string, string>();
  const classes = new Set<string>();
  return {
    classList: { add: (c: string) => void classes.add(c) },
    classes,
    dataset: {} as Record<string, string>,
    style: {
      setProperty: (k: string, v: string) => void props.set(k, v),
      removeProperty: (k: string) => void props.delete(k),
    },
    props,
  };
}

const snapshot = (r: ReturnType<typeof fakeRoot>) => ({ dataset: { ...r.dataset }, props: Object.fromEntries(r.props) });

/** What theme.js leaves on the root for a stored value (null: nothing stored). */
function runThemeJs(stored: string | null, throwing = false) {
  const root = fakeRoot();
  const localStorage = {
    getItem: (k: string) => {
      if (throwing) throw new Error('SecurityError');
      return k === KEY ? stored : null;
    },
  };
  vm.runInNewContext(themeJs, { document: { documentElement: root }, localStorage });
  return snapshot(root);
}

/** What the module's rules leave on a fresh root for the same value. */
function runModule(stored: string | null) {
  const root = fakeRoot();
  applySettings(root as unknown as HTMLElement, readSettings(stored));
  return snapshot(root);
}

const STORED = [
  null,
  '',
  '{bad json',
  'null',
  '42',
  '"on"',
  '[true, 120, 120]',
  '{}',
  '{"on": true}',
  '{"on": "true"}',
  '{"on": true, "brightness": 120, "contrast": 150}',
  '{"on": false, "brightness": 80, "contrast": 100}',
  '{"brightness": 1e9, "contrast": -3}',
  '{"brightness": "120", "contrast": null}',
  '{"brightness": 112, "contrast": 133}',
  '{"brightness": 50, "contrast": 200}',
  '{"brightness": 45, "contrast": 205}',
  '{"__proto__": {"on": true}, "brightness": 90}',
];

describe('projector settings', () => {
  it('read defaults from missing, corrupt or wrongly shaped storage, field by field', () => {
    expect(readSettings(null)).toEqual(DEFAULTS);
    expect(readSettings('{bad json')).toEqual(DEFAULTS);
    expect(readSettings('[1,2]')).toEqual(DEFAULTS);
    expect(readSettings('{"on": "true", "brightness": 300, "contrast": 150}')).toEqual({ on: false, brightness: 100, contrast: 150 });
    expect(readSettings('{"on": true, "brightness": 112}')).toEqual({ on: true, brightness: 110, contrast: 100 });
  });

  it('keep every value within its slider’s range, on its step', () => {
    for (const [key, r] of Object.entries(LIMITS) as [keyof typeof LIMITS, (typeof LIMITS)['brightness']][]) {
      for (const v of [r.min - 1, r.min, r.max, r.max + 1, 97.4]) {
        const got = readSettings(JSON.stringify({ [key]: v }))[key];
        expect(got >= r.min && got <= r.max && got % r.step === 0, `${key} = ${v} → ${got}`).toBe(true);
      }
    }
  });

  it.each(STORED.map((s) => [s]))('theme.js applies stored %j exactly as the module does', (stored) => {
    expect(runThemeJs(stored)).toEqual(runModule(stored));
  });

  it('theme.js survives a storage that throws, and applies nothing', () => {
    expect(runThemeJs('{"on": true}', true)).toEqual({ dataset: {}, props: {} });
  });

  it('theme.js marks the page as scripted (class js: the search field shows only then), storage or not', () => {
    for (const throwing of [false, true]) {
      const root = fakeRoot();
      const localStorage = {
        getItem: () => {
          if (throwing) throw new Error('SecurityError');
          return null;
        },
      };
      vm.runInNewContext(themeJs, { document: { documentElement: root }, localStorage });
      expect([...root.classes], `classes of <html> (storage ${throwing ? 'throwing' : 'empty'})`).toEqual(['js']);
    }
  });

  it('says percentages the French way, with a no-break space', () => {
    expect(percentText(110)).toBe('110\u00a0%');
  });
});
