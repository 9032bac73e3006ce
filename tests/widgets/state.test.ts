// The URL hash, read and written in one place (state.mjs): the historical one-widget form,
// the multi form with a slide number, plain anchors, bad input; states validated field by field.
import { describe, expect, it } from 'vitest';
import { checkState, decodeHash, encodeHash, parseState, serialize } from '../../web/widgets/state.mjs';
import { core } from '../helpers/core';
import { MODELS } from '../../web/widgets/models.mjs';

const slerp = MODELS.slerp.fields;
const obj = (m: Map<string, Record<string, string>> | undefined) => Object.fromEntries(m ?? []);

describe('decodeHash', () => {
  it('reads the historical form « #id?k=v » (old links keep working)', () => {
    const h = decodeHash('#slerp?h0=0&t=0.5&way=long');
    expect(h && { slide: h.slide, malformed: h.malformed, widgets: obj(h.widgets) }).toEqual({
      slide: null,
      malformed: false,
      widgets: { slerp: { h0: '0', t: '0.5', way: 'long' } },
    });
  });

  it('reads the multi form: a slide number, then instance.key=value for several widgets', () => {
    const h = decodeHash('#3&slerp.t=0.5&euler-conventions.h=30&slerp-2.way=long');
    expect(h && { slide: h.slide, widgets: obj(h.widgets) }).toEqual({
      slide: 3,
      widgets: { slerp: { t: '0.5' }, 'euler-conventions': { h: '30' }, 'slerp-2': { way: 'long' } },
    });
  });

  it('reads a slide number alone, and the multi form without a slide', () => {
    expect(decodeHash('#12')?.slide).toBe(12);
    expect(obj(decodeHash('#polaire-2d.r=2&polaire-2d.theta=-45')?.widgets)).toEqual({ 'polaire-2d': { r: '2', theta: '-45' } });
  });

  it('reads « #<slide>?k=v » as a slide of the slide view and its widget’s state, not as a widget id', () => {
    const h = decodeHash('#5?t=0.5&way=long');
    expect(h && { slide: h.slide, params: h.params, widgets: obj(h.widgets), malformed: h.malformed }).toEqual({
      slide: 5,
      params: { t: '0.5', way: 'long' },
      widgets: {},
      malformed: false,
    });
    // a number of any length reaches the slide view, which says there is no such slide
    expect(decodeHash('#0?t=1')?.slide).toBe(0);
    expect(decodeHash('#123456?t=1')?.slide).toBe(123456);
    expect(decodeHash('#5?t=%E0%A4%A')?.malformed).toBe(true);
    // a widget id that merely contains digits is still a widget
    expect(obj(decodeHash('#slerp-2?t=0.5')?.widgets)).toEqual({ 'slerp-2': { t: '0.5' } });
    expect(decodeHash('#slerp-2?t=0.5')?.params).toBeNull();
    expect(decodeHash('#3&slerp.t=0.5')?.params).toBeNull();
  });

  it('gives null for a plain anchor or an empty hash', () => {
    for (const h of ['', '#', '#polaire-2d', '#sommaire', '#a.b']) expect(decodeHash(h), h).toBeNull();
  });

  it('marks bad percent-encoding as malformed, without throwing', () => {
    expect(decodeHash('#slerp?t=%E0%A4%A')?.malformed).toBe(true);
    expect(decodeHash('#2&slerp.t=%E0%A4%A')?.malformed).toBe(true);
    expect(decodeHash('#2&slerp.t=0.5&n’importe')?.malformed).toBe(true);
  });
});

describe('encodeHash', () => {
  it('writes one widget without a slide in the historical form', () => {
    expect(encodeHash({ widgets: new Map([['euler-conventions', 'h=10&p=20&b=29']]) })).toBe('#euler-conventions?h=10&p=20&b=29');
  });

  it('writes several widgets, or a slide, in the multi form, which reads back the same', () => {
    const widgets = new Map([
      ['slerp', 't=0.5&way=long'],
      ['slerp-2', 't=0.9'],
    ]);
    const hash = encodeHash({ slide: 4, widgets });
    expect(hash).toBe('#4&slerp.t=0.5&slerp.way=long&slerp-2.t=0.9');
    expect(obj(decodeHash(hash)!.widgets)).toEqual({ slerp: { t: '0.5', way: 'long' }, 'slerp-2': { t: '0.9' } });
    expect(encodeHash({ widgets: new Map() })).toBe('');
  });

  it('writes a slide and its widget’s state as « #<slide>?k=v », which reads back the same', () => {
    const hash = encodeHash({ slide: 5, params: 't=0.5&way=long' });
    expect(hash).toBe('#5?t=0.5&way=long');
    expect(decodeHash(hash)?.params).toEqual({ t: '0.5', way: 'long' });
    expect(encodeHash({ slide: 5 })).toBe('#5');
    expect(encodeHash({ slide: 5, params: '' })).toBe('#5');
  });

  it('round-trips a whole state through the hash, percent-encoding included', () => {
    const state = { ...parseState(slerp, {}).state, t: 0.123456789, h1: -170 };
    const hash = encodeHash({ slide: 1, widgets: new Map([['slerp', serialize(slerp, state)]]) });
    const back = parseState(slerp, decodeHash(hash)!.widgets.get('slerp'));
    expect(back.errors).toEqual([]);
    expect(back.state).toEqual({ ...state, t: 0.123457 });
  });
});

describe('parseState', () => {
  it('reports each bad value in French and keeps its default', () => {
    const { state, errors } = parseState(MODELS['euler-conventions'].fields, { h: 'abc', p: '500', x: '1' });
    expect(state).toEqual({ h: 30, p: 45, b: 60, systeme: 'threejs', ordre: 'YXZ' });
    expect(errors).toEqual([
      '«\u00a0h\u00a0» doit être un nombre décimal sans exposant (reçu «\u00a0abc\u00a0»)',
      '«\u00a0p\u00a0» doit être entre −90 et 90 (reçu 500)',
      'paramètre inconnu «\u00a0x\u00a0»',
    ]);
  });

  it('refuses an entry of a quaternion or an axis and angle beyond a million (a link would need an exponent), keeping the default', () => {
    const fields = MODELS['quaternion-rotation-vecteur'].fields;
    const { state, errors } = parseState(fields, { a: '10000000,1,0,90', b: '0,0,1,1e30' });
    expect(state.a).toEqual(fields.a.default);
    expect(state.b).toEqual(fields.b.default);
    expect(errors).toEqual([
      '«\u00a0a\u00a0»\u00a0: chaque nombre doit être entre −1\u00a0000\u00a0000 et 1\u00a0000\u00a0000 (reçu «\u00a010000000,1,0,90\u00a0»)',
      '«\u00a0b\u00a0» doit être une liste de 4 nombres décimaux sans exposant, séparés par des virgules (reçu «\u00a00,0,1,1e30\u00a0»)',
    ]);
  });

  it('treats keys every JS object has (__proto__, constructor, toString, hasOwnProperty) as unknown parameters', () => {
    const { state, errors } = parseState(
      MODELS['euler-conventions'].fields,
      JSON.parse('{"__proto__": "x", "constructor": "1", "toString": "1", "hasOwnProperty": "0"}'),
    );
    expect(state).toEqual({ h: 30, p: 45, b: 60, systeme: 'threejs', ordre: 'YXZ' });
    expect(errors).toEqual(['__proto__', 'constructor', 'toString', 'hasOwnProperty'].map((k) => `paramètre inconnu «\u00a0${k}\u00a0»`));
  });

  it('reads plain decimals only, as the text fields do: no hexadecimal, exponent or Infinity', () => {
    for (const raw of ['0x10', '1e1', 'Infinity', '0b11', ' ', '1.', '.5']) {
      const { state, errors } = parseState(MODELS['euler-conventions'].fields, { h: raw });
      expect(state.h, `h=${raw} keeps the default`).toBe(30);
      expect(errors.length, `h=${raw} is refused: ${JSON.stringify(errors)}`).toBe(1);
    }
  });

  it('reads French decimals and the true minus sign', () => {
    expect(parseState(slerp, { t: '0,25', h0: '−30' }).state).toMatchObject({ t: 0.25, h0: -30 });
  });
});

describe('checkState', () => {
  it('names the typed numbers a link gives that their fields refuse, without the typed entry’s « la figure garde »', () => {
    const fields = MODELS['matrice-vers-euler'].fields;
    const ok = { ...Object.fromEntries(Object.entries(fields).map(([k, f]) => [k, f.default])) };
    expect(checkState(fields, ok, core)).toEqual([]);
    const errors = checkState(fields, { ...ok, M: [1, 0, 0, 0, 1, 0, 0, 0, 0] }, core);
    expect(errors).toHaveLength(1);
    expect(errors[0]).toMatch(/^«\u00a0M\u00a0»\u00a0: Cette matrice n’est pas une rotation/);
    expect(errors[0]).not.toContain('garde');
  });
});
