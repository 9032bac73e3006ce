// Every widget's model, one table: its defaults are a valid state, a state survives the URL
// (serialize → parse), every readout it computes has its place in the static HTML, its poster is
// well-formed SVG, its description is French and follows the state, and compute() gives the
// finite numbers graders and sync read.
import { describe, expect, it } from 'vitest';
import { core } from '../../web/core/node.mjs';
import { REGISTRY } from '../../web/widgets/registry.mjs';
import { defaults, parseState, serialize } from '../../web/widgets/state.mjs';
import { staticWidget } from '../../web/widgets/static.mjs';
import type { Core, Field, Model, State } from '../../web/widgets/types';

const c = core as unknown as Core;
const rows = REGISTRY.map((e) => [e.id, e.model] as [string, Model]);

/** A state other than the default: the i-th range field at (15 + 10 i) % of its range, each choice at another value. */
function moved(fields: Record<string, Field>): State {
  const s = defaults(fields);
  Object.entries(fields).forEach(([k, f], i) => {
    if (f.kind === 'range') s[k] = Number((Math.round((f.min + (f.max - f.min) * (0.15 + 0.1 * (i % 8))) / f.step) * f.step).toFixed(6));
    else if (f.kind === 'choice') s[k] = f.values.find((v) => v !== s[k]) ?? s[k];
  });
  return parseState(fields, s).state;
}

/** The tag structure of an XML document: throws with the offending tag if it is not well formed. */
function checkXml(xml: string): string {
  const stack: string[] = [];
  let root = '';
  const re = /<(\/?)([A-Za-z][\w:.-]*)((?:\s+[\w:.-]+="[^"<]*")*)\s*(\/?)>|<|&(?!(?:amp|lt|gt|quot|#39|#x?[0-9a-fA-F]+);)/g;
  for (const m of xml.matchAll(re)) {
    if (!m[2]) throw new Error(`markup error at ${m.index}: « ${xml.slice(m.index!, m.index! + 30)} »`);
    const [, close, name, , self] = m;
    if (!root) root = name;
    if (close) {
      const open = stack.pop();
      if (open !== name) throw new Error(`</${name}> closes <${open}> at ${m.index}`);
    } else if (!self) stack.push(name);
  }
  if (stack.length) throw new Error(`unclosed: ${stack.join(', ')}`);
  return root;
}

describe.each(rows)('%s', (id, model) => {
  it('its registry entry has its id, and its fields have defaults inside their bounds', () => {
    expect(model.id).toBe(id);
    const { state, errors } = parseState(model.fields, defaults(model.fields));
    expect(errors, `defaults of ${id}`).toEqual([]);
    expect(state).toEqual(defaults(model.fields));
  });

  it.each([
    ['the defaults', (m: Model) => defaults(m.fields)],
    ['a moved state', (m: Model) => moved(m.fields)],
  ])('%s survive serialize → parse', (_, make) => {
    const state = make(model);
    const params = Object.fromEntries(new URLSearchParams(serialize(model.fields, state)));
    const back = parseState(model.fields, params);
    expect(back.errors).toEqual([]);
    expect(back.state, `${serialize(model.fields, state)}`).toEqual(state);
  });

  it('every readout key has its element in the static HTML, with the build-time text', () => {
    const state = defaults(model.fields);
    const html = staticWidget(model, state, c, 'légende');
    for (const r of model.readouts(state, c)) {
      expect(html, `data-key="${r.key}"`).toContain(`data-key="${r.key}"`);
      if (r.kind === 'value') expect(r.text, r.key).toMatch(/\S/);
      else if (r.kind === 'table') {
        // a table of a fixed shape, each row as wide as the header, one row marked active
        expect(r.rows?.length, r.key).toBeGreaterThan(0);
        for (const row of r.rows!) expect(row, r.key).toHaveLength(r.head!.length);
        expect(html, `${r.key}: the active row`).toContain(`<tr data-row="${r.active}" aria-current="true">`);
      } else expect(r.cells, r.key).toHaveLength(9);
    }
  });

  it.each([
    ['the defaults', (m: Model) => defaults(m.fields)],
    ['a moved state', (m: Model) => moved(m.fields)],
  ])('the poster of %s is well-formed SVG with a title', (_, make) => {
    const svg = model.poster(make(model), c);
    expect(checkXml(svg)).toBe('svg');
    expect(svg).toMatch(/^<svg xmlns="http:\/\/www\.w3\.org\/2000\/svg" viewBox="0 0 \d+ \d+"/);
    expect(svg).toMatch(/<title>[^<]+<\/title>/);
    expect(svg).not.toMatch(/NaN|undefined|Infinity/);
  });

  it('describe() is French, with French typography, and changes with the state', () => {
    const a = model.describe(defaults(model.fields), c);
    const b = model.describe(moved(model.fields), c);
    for (const d of [a, b]) {
      expect(d).toMatch(/[àâçéèêëîïôûùœ’]/);
      expect(d, 'a no-break space before « ; : ! ? »').not.toMatch(/ [;:!?]/);
      expect(d).not.toMatch(/NaN|undefined|\[object/);
    }
    expect(b, `describe of a moved state equals the default one: « ${a} »`).not.toBe(a);
  });

  it('compute() gives finite numbers, and readouts() shows them', () => {
    const values = model.compute(defaults(model.fields), c);
    for (const [k, v] of Object.entries(values)) {
      const xs = typeof v === 'number' ? [v] : Array.from(v);
      expect(xs.every(Number.isFinite), `${k} = ${JSON.stringify(xs)}`).toBe(true);
    }
    expect(
      model
        .readouts(defaults(model.fields), c)
        .map((r) => r.text ?? (r.cells ?? r.rows!.flat()).join(' '))
        .join(' '),
    ).not.toMatch(/NaN/);
  });

  it('a change of input mode it carries keeps the point where it was (x, y, z within 0,01)', () => {
    if (!model.carry) return;
    let carried = 0;
    for (const state of [defaults(model.fields), moved(model.fields)])
      for (const [k, f] of Object.entries(model.fields)) {
        if (f.kind !== 'choice') continue;
        for (const v of f.values.filter((v) => v !== state[k])) {
          const extra = model.carry({ [k]: v }, state, c);
          if (!Object.keys(extra).length) continue;
          carried++;
          const next = { ...state, ...extra, [k]: v };
          expect(parseState(model.fields, next).errors, `${k} → ${v}`).toEqual([]);
          const before = model.compute(state, c) as Record<string, number>;
          const after = model.compute(next, c) as Record<string, number>;
          for (const axis of ['x', 'y', 'z'].filter((a) => a in before)) {
            const diff = Math.abs(after[axis] - before[axis]);
            expect(diff, `${k} → ${v}: ${axis} expected ${before[axis]}, got ${after[axis]} (difference ${diff})`).toBeLessThan(0.011);
          }
        }
      }
    expect(carried, 'some change of mode carries keys').toBeGreaterThan(0);
  });

  it('its actions are a patch giving a valid state, a timeline over known keys, a text to copy, or a measurement', () => {
    for (const a of model.actions ?? []) {
      expect(a.label).toMatch(/\S/);
      if ('patch' in a) {
        const next = { ...defaults(model.fields), ...a.patch(defaults(model.fields), c) };
        expect(parseState(model.fields, next).errors, a.id).toEqual([]);
      } else if ('measure' in a) {
        expect(a.measure(defaults(model.fields), c), a.id).toMatch(/\S/);
      } else if ('copy' in a) {
        const copied = a.copy(defaults(model.fields), c);
        expect(copied.text, a.id).toMatch(/\S/);
        expect(copied.refused, `${a.id}: the refused status holds the text`).toContain(copied.text);
      } else {
        expect(a.timeline.length, a.id).toBeGreaterThan(0);
        for (const s of a.timeline)
          for (const k of Object.keys(s.state ?? {})) expect(model.fields[k]?.kind, `${a.id}: ${k}`).toBe('range');
      }
    }
  });
});

describe('slerp, the long way between one orientation and itself', () => {
  const model = REGISTRY.find((e) => e.id === 'slerp')!.model;
  const state = { ...defaults(model.fields), h1: 0, p1: 0, b1: 0, way: 'long' };
  it.each([
    ['compute', () => model.compute(state, c)],
    ['readouts', () => model.readouts(state, c)],
    ['poster', () => model.poster(state, c)],
  ])('%s throws a French error (it is not defined), never NaN', (_, f) => {
    expect(f).toThrow(/le chemin le plus long n’est pas défini/);
  });
  it('the short way between the same orientations is the orientation itself', () => {
    expect(model.readouts({ ...state, way: 'court' }, c).find((r) => r.key === 'q')!.text).toBe('[1,0000 (0,0000 0,0000 0,0000)]');
  });
});
