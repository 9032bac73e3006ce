// A widget's state is a small plain object (angles in degrees, t, toggles) described by fields.
// It round-trips through the URL hash — `#slerp?h0=0&p0=0&…&t=0.5` — and every value coming
// from outside (a hash, a lesson's front matter) is validated: a bad one gets a French message
// and its default.

/**
 * @typedef {{ kind: 'number', label: string, min: number, max: number, step: number, default: number, unit?: 'deg' | '' }} NumberField
 * @typedef {{ kind: 'choice', label: string, values: string[], labels?: Record<string, string>, default: string }} ChoiceField
 * @typedef {{ kind: 'bool', label: string, default: boolean }} BoolField
 * @typedef {Record<string, NumberField | ChoiceField | BoolField>} Fields
 */

const q = (s) => `«\u00a0${s}\u00a0»`;

/** The default state. */
export function defaults(fields) {
  return Object.fromEntries(Object.entries(fields).map(([k, f]) => [k, f.default]));
}

/**
 * Reads raw strings (or numbers) into a state; unknown keys and bad values are reported in
 * French and replaced by defaults, never thrown.
 * @returns {{ state: Record<string, number | string | boolean>, errors: string[] }}
 */
export function parseState(fields, raw) {
  const state = defaults(fields);
  const errors = [];
  for (const [key, value] of Object.entries(raw ?? {})) {
    const f = fields[key];
    const shown = String(value).slice(0, 30);
    if (!f) {
      errors.push(`paramètre inconnu ${q(key)}`);
      continue;
    }
    if (f.kind === 'number') {
      const x = typeof value === 'number' ? value : Number(String(value).trim().replace(',', '.').replace('−', '-'));
      if (String(value).trim() === '' || !Number.isFinite(x)) errors.push(`${q(key)} doit être un nombre (reçu ${q(shown)})`);
      else if (x < f.min || x > f.max) errors.push(`${q(key)} doit être entre ${f.min} et ${f.max} (reçu ${shown})`);
      else state[key] = x;
    } else if (f.kind === 'choice') {
      if (f.values.includes(String(value))) state[key] = String(value);
      else errors.push(`${q(key)} doit valoir ${f.values.map(q).join(' ou ')} (reçu ${q(shown)})`);
    } else {
      const v = String(value);
      if (['1', 'true', 'oui'].includes(v)) state[key] = true;
      else if (['0', 'false', 'non'].includes(v)) state[key] = false;
      else errors.push(`${q(key)} doit valoir 1 ou 0 (reçu ${q(shown)})`);
    }
  }
  return { state, errors };
}

/** The state as URL parameters, in field order. */
export function serialize(fields, state) {
  return Object.keys(fields)
    .map((k) => {
      const v = state[k];
      const s = typeof v === 'boolean' ? (v ? '1' : '0') : typeof v === 'number' ? String(Math.round(v * 1e6) / 1e6) : v;
      return `${k}=${encodeURIComponent(s)}`;
    })
    .join('&');
}

/**
 * Splits a hash `#id?k=v&…` into the widget id and its raw parameters; null for a plain
 * anchor (`#section`).
 */
export function parseHash(hash) {
  const h = hash.startsWith('#') ? hash.slice(1) : hash;
  const i = h.indexOf('?');
  if (i < 0) return null;
  let id, params;
  try {
    id = decodeURIComponent(h.slice(0, i));
    params = Object.fromEntries(new URLSearchParams(h.slice(i + 1)));
  } catch {
    return { id: h.slice(0, i), params: {}, malformed: true };
  }
  return { id, params, malformed: false };
}
