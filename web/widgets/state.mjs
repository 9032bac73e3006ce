// @ts-check
// A widget's state is a small plain object (angles in degrees, t, choices) described by its
// fields (fields.mjs). Every value coming from outside (a hash, a lesson's attributes, a
// second window) is validated here: a bad one gets a French message and its default.
//
// The URL hash, read and written only here. Four forms:
//   #section                              a plain anchor: no state
//   #<slide>?k=v&k=v                      a slide of the slide view (an all-digit id before `?`)
//                                         and the state of that slide's widget: `#5?t=0.5`
//   #<instance>?k=v&k=v                   one widget (the historical form, still written when a
//                                         single widget has state and there is no slide number):
//                                         `#slerp?h0=0&p0=0&b0=0&h1=150&p1=-30&b1=60&t=0.5&way=court`
//   #<slide>&<instance>.<k>=<v>&…         any number of widgets and an optional slide number
//                                         first: `#3&slerp.t=0.5&euler-conventions.h=30`;
//                                         `#slerp.t=0.5&slerp-2.t=0.9` without a slide
// An instance is a widget's id for its first figure on the page, `<id>-2`, `<id>-3`… for the
// next ones (the build numbers them). Keys an instance does not give keep the lesson's starting
// state. Values are percent-encoded; numbers are written with a dot and at most 6 decimals.

import { KINDS, readField } from './fields.mjs';

/**
 * @typedef {import('./fields.mjs').Field} Field
 * @typedef {import('./fields.mjs').State} State
 * @typedef {{
 *   slide: number | null,
 *   widgets: Map<string, Record<string, string>>,
 *   params: Record<string, string> | null,
 *   malformed: boolean,
 * }} HashState  `params`: the state of the slide's own widget (`#5?t=0.5`), else null
 */

/**
 * The default state of some fields.
 * @param {Record<string, Field>} fields
 * @returns {State}
 */
export function defaults(fields) {
  return Object.fromEntries(Object.entries(fields).map(([k, f]) => [k, Array.isArray(f.default) ? [...f.default] : f.default]));
}

/**
 * Reads raw strings (or numbers) into a state; unknown keys and bad values are reported in
 * French and replaced by defaults, never thrown.
 * @param {Record<string, Field>} fields
 * @param {Record<string, unknown> | null | undefined} raw
 * @returns {{ state: State, errors: string[] }}
 */
export function parseState(fields, raw) {
  const state = defaults(fields);
  const errors = [];
  let unknown = 0;
  for (const [key, value] of Object.entries(raw ?? {})) {
    // own keys only: `__proto__`, `constructor` or `toString` in a link are unknown parameters
    const f = Object.hasOwn(fields, key) ? fields[key] : undefined;
    if (!f) {
      // a crafted link may hold thousands of keys, or one of 10,000 characters: the notice
      // names the first few, each cut short, and counts the rest
      unknown += 1;
      if (unknown <= MAX_UNKNOWN) errors.push(`paramètre inconnu «\u00a0${key.length > 30 ? `${key.slice(0, 30)}…` : key}\u00a0»`);
      continue;
    }
    const r = readField(key, f, value);
    if ('error' in r) errors.push(r.error);
    else state[key] = r.value;
  }
  if (unknown > MAX_UNKNOWN) errors.push(`et ${unknown - MAX_UNKNOWN} autres paramètres inconnus`);
  return { state, errors };
}

/**
 * The French reasons why a state's typed numbers are refused by their fields' `check` (a
 * matrix that is not a rotation, a zero quaternion or axis), as a link would be told: each
 * names its key, without the typed entry's « la figure garde … » (a link's state is replaced).
 * @param {Record<string, Field>} fields
 * @param {State} state
 * @param {unknown} core
 * @returns {string[]}
 */
export function checkState(fields, state, core) {
  const errors = [];
  for (const [key, f] of Object.entries(fields)) {
    const check = /** @type {{ check?: (v: unknown, core: unknown) => void }} */ (f).check;
    if (!check) continue;
    try {
      check(state[key], core);
    } catch (e) {
      const why = String(/** @type {Error} */ (e)?.message ?? e).replace(/\s*(Elle|Il) est refusée?\u00a0;[^.]*\.\s*$/, '');
      errors.push(`«\u00a0${key}\u00a0»\u00a0: ${why}`);
    }
  }
  return errors;
}

/** How many unknown parameters a notice names one by one. */
const MAX_UNKNOWN = 5;

/**
 * The state as URL parameters, in field order: `h=30&p=45&b=60`.
 * @param {Record<string, Field>} fields
 * @param {State} state
 */
export function serialize(fields, state) {
  return Object.entries(fields)
    .map(([k, f]) => `${k}=${encodeURIComponent(KINDS[f.kind].write(f, state[k]))}`)
    .join('&');
}

const SINGLE = /^([a-z0-9-]+)\?(.*)$/s;
const PAIR = /^([a-z0-9-]+)\.([A-Za-z0-9_]+)=(.*)$/s;

/**
 * Reads a hash in any of the three forms; null for a plain anchor (`#section`) or an empty hash.
 * Never throws: bad percent-encoding gives `malformed: true` (with what could be read).
 * @param {string} hash
 * @returns {HashState | null}
 */
export function decodeHash(hash) {
  const h = hash.startsWith('#') ? hash.slice(1) : hash;
  if (!h) return null;
  /** @type {HashState} */
  const out = { slide: null, widgets: new Map(), params: null, malformed: false };
  const dec = (/** @type {string} */ s) => {
    try {
      return decodeURIComponent(s.replace(/\+/g, ' '));
    } catch {
      out.malformed = true;
      return null;
    }
  };
  const single = h.match(SINGLE);
  if (single) {
    /** @type {Record<string, string>} */
    const params = Object.create(null);
    for (const part of single[2].split('&')) {
      if (!part) continue;
      const i = part.indexOf('=');
      const k = dec(i < 0 ? part : part.slice(0, i));
      const v = dec(i < 0 ? '' : part.slice(i + 1));
      if (k === null || v === null) continue;
      params[k] = v;
    }
    if (/^\d+$/.test(single[1])) {
      // `#5?t=0.5`: slide 5 and its widget's state (a number of any length: the slide view says
      // in French when there is no such slide)
      out.slide = Number(single[1]);
      out.params = params;
    } else out.widgets.set(single[1], params);
    return out;
  }
  const parts = h.split('&');
  const slide = /^\d{1,4}$/.test(parts[0]) ? Number(parts.shift()) : null;
  if (slide === null && !parts.some((p) => PAIR.test(p))) return null; // a plain anchor
  out.slide = slide;
  for (const part of parts) {
    const m = part.match(PAIR);
    if (!m) {
      if (part) out.malformed = true;
      continue;
    }
    const v = dec(m[3]);
    if (v === null) continue;
    const params = out.widgets.get(m[1]) ?? Object.create(null);
    params[m[2]] = v;
    out.widgets.set(m[1], params);
  }
  return out;
}

/**
 * Writes a hash: `#<slide>?k=v` for a slide and its widget's state (`params`), the
 * single-widget form when there is one widget and no slide, else the multi form. Params are
 * already serialized (`serialize`).
 * @param {{ slide?: number | null, widgets?: Map<string, string>, params?: string | null }} s
 *   widgets: instance → `k=v&k=v`; params: the slide's own widget, `k=v&k=v`
 * @returns {string}  with its leading `#`, or '' when there is nothing to say
 */
export function encodeHash({ slide = null, widgets = new Map(), params = null }) {
  if (slide !== null && params && widgets.size === 0) return `#${slide}?${params}`;
  if (slide === null && widgets.size === 1) {
    const [[id, kv]] = widgets;
    return `#${id}?${kv}`;
  }
  const parts = slide === null ? [] : [String(slide)];
  for (const [id, params] of widgets) {
    for (const kv of params.split('&')) if (kv) parts.push(`${id}.${kv}`);
  }
  return parts.length ? `#${parts.join('&')}` : '';
}
