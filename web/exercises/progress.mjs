// @ts-check
// The student's progress, in localStorage under one versioned key (`maths3d:progres:v1`): per
// generator, the attempts, the successes, the last four results, and the seeds already counted
// (an exercise counts once: its first graded answer; answering it again is practice). Every
// write re-reads the storage first, so that two tabs add up instead of overwriting each other.
// Data that cannot be read
// (corrupt JSON, a wrong shape, another version) is never overwritten: it is moved aside, under
// `maths3d:progres:ecarte:<date>`, reported in French, and kept for export. Pure functions over
// a Storage-like object, so that the tests run them in Node.

export const KEY = 'maths3d:progres:v1';
const NBSP = '\u00a0';
export const ASIDE_PREFIX = 'maths3d:progres:ecarte:';
/** How many of the last results count, and how many of them must be successes. */
export const MASTERY = { window: 4, successes: 3 };
/** The rule, as the pages state it. */
export const MASTERY_RULE = `Un type d’exercice est maîtrisé après ${MASTERY.successes} réussites sur les ${MASTERY.window} derniers essais. Chaque exercice compte une fois, à sa première réponse lisible.`;
/** How many counted seeds are kept per generator (older ones may count again: a new draw is unlikely to meet them). */
export const SEEDS_KEPT = 64;

/**
 * @typedef {{ attempts: number, successes: number, last: boolean[], seeds?: number[] }} Entry
 * @typedef {{ version: 1, generators: Record<string, Entry> }} Progress
 * @typedef {Pick<Storage, 'getItem' | 'setItem' | 'removeItem' | 'key' | 'length'>} Store
 */

/** A fresh, empty progress. */
export const empty = () => /** @type {Progress} */ ({ version: 1, generators: {} });

/** Whether a value has the shape of a progress of version 1 (every count a non-negative safe integer: 1e308 is not a count). */
export function isProgress(/** @type {unknown} */ v) {
  const p = /** @type {Progress} */ (v);
  if (!p || typeof p !== 'object' || p.version !== 1 || !p.generators || typeof p.generators !== 'object' || Array.isArray(p.generators))
    return false;
  return Object.values(p.generators).every(
    (e) =>
      e &&
      Number.isSafeInteger(e.attempts) &&
      Number.isSafeInteger(e.successes) &&
      e.attempts >= 0 &&
      e.successes >= 0 &&
      e.successes <= e.attempts &&
      Array.isArray(e.last) &&
      e.last.length <= MASTERY.window &&
      e.last.every((x) => typeof x === 'boolean') &&
      (e.seeds === undefined ||
        (Array.isArray(e.seeds) && e.seeds.length <= SEEDS_KEPT && e.seeds.every((x) => Number.isSafeInteger(x) && x >= 0))),
  );
}

/**
 * Reads the progress. Unreadable data is moved aside (never lost) and a French notice says so.
 * @param {Store} store
 * @returns {{ progress: Progress, notice: string, aside: string | null, readOnly?: boolean }}
 */
export function load(store) {
  let raw;
  try {
    raw = store.getItem(KEY);
  } catch {
    return {
      progress: empty(),
      notice: 'Ce navigateur ne permet pas d’enregistrer la progression (stockage local indisponible).',
      aside: null,
    };
  }
  if (raw === null) return { progress: empty(), notice: '', aside: null };
  /** @type {unknown} */
  let value;
  try {
    value = JSON.parse(raw);
  } catch {
    value = undefined;
  }
  if (isProgress(value)) return { progress: /** @type {Progress} */ (value), notice: '', aside: null };
  const old = value && typeof value === 'object' && 'version' in value && value.version !== 1;
  const what = old ? 'Votre progression enregistrée date d’une autre version du cours' : 'Votre progression enregistrée était illisible';
  const aside = `${ASIDE_PREFIX}${new Date().toISOString()}`;
  try {
    store.setItem(aside, raw);
    store.removeItem(KEY);
  } catch {
    // no room to copy it: it stays where it is, untouched, and nothing is saved over it
    try {
      store.removeItem(aside);
    } catch {
      // nothing was written
    }
    return {
      progress: empty(),
      notice: `${what} et n’a pas pu être mise de côté (stockage plein)${NBSP}: elle reste en place, intacte, et les réponses de cette page ne seront pas enregistrées.`,
      aside: null,
      readOnly: true,
    };
  }
  return {
    progress: empty(),
    notice: `${what}${NBSP}: elle est mise de côté, intacte (elle figure dans l’export), et une progression neuve commence.`,
    aside,
  };
}

/**
 * Records the first graded answer to an exercise (a generator and a seed) and saves; a seed
 * already counted changes nothing. The storage is read again first (another tab may have
 * written since this page loaded); if it has become unreadable, the page's own progress is the
 * base, and the unreadable data is set aside as `load` does.
 * @param {Store} store
 * @param {Progress} progress  the page's progress (used when the storage cannot be read)
 * @param {string} id  the generator
 * @param {number} seed
 * @param {boolean} correct
 * @returns {{ progress: Progress, counted: boolean, notice: string }}
 */
export function record(store, progress, id, seed, correct) {
  const fresh = load(store);
  const base = fresh.notice ? progress : fresh.progress;
  const e = base.generators[id] ?? { attempts: 0, successes: 0, last: [] };
  if (e.seeds?.includes(seed)) return { progress: base, counted: false, notice: fresh.notice };
  const next = {
    attempts: e.attempts + 1,
    successes: e.successes + (correct ? 1 : 0),
    last: [...e.last, correct].slice(-MASTERY.window),
    seeds: [...(e.seeds ?? []), seed].slice(-SEEDS_KEPT),
  };
  const out = /** @type {Progress} */ ({ version: 1, generators: { ...base.generators, [id]: next } });
  // unreadable data that could not be set aside is never written over
  if (fresh.readOnly) return { progress: out, counted: true, notice: fresh.notice };
  try {
    store.setItem(KEY, JSON.stringify(out));
  } catch {
    // a full or refused storage: the progress lives on in the page, and the student is told
    return { progress: out, counted: true, notice: UNSAVED };
  }
  return { progress: out, counted: true, notice: fresh.notice };
}

/** The notice when a progress cannot be saved. */
export const UNSAVED = `Votre progression n’a pas pu être enregistrée (stockage plein ou refusé par le navigateur)${NBSP}: elle vaut pour cette page seulement. Exportez-la pour la garder.`;

/** Whether a generator is mastered (the rule of MASTERY). */
export function mastered(/** @type {Entry | undefined} */ e) {
  return !!e && e.last.filter(Boolean).length >= MASTERY.successes;
}

/**
 * The French status of a generator: « maîtrisé », « en cours (2 réussites sur 3 essais) »…
 * @param {Entry | undefined} e
 */
export function status(e) {
  if (!e || e.attempts === 0) return 'pas encore essayé';
  const counts = `${e.successes} réussite${e.successes > 1 ? 's' : ''} sur ${e.attempts} essai${e.attempts > 1 ? 's' : ''}`;
  return mastered(e) ? `maîtrisé (${counts})` : `en cours (${counts})`;
}

/** The entries set aside, by key, as they were stored. */
export function asideEntries(/** @type {Store} */ store) {
  /** @type {Record<string, string>} */
  const out = {};
  for (let i = 0; i < store.length; i++) {
    const k = store.key(i);
    if (k?.startsWith(ASIDE_PREFIX)) out[k] = /** @type {string} */ (store.getItem(k));
  }
  return out;
}

/**
 * The export file's text: the progress, and whatever was set aside.
 * @param {Store} store
 * @param {Progress} progress
 */
export function exportText(store, progress) {
  return JSON.stringify(
    { format: 'maths3d-progres', exporte: new Date().toISOString(), progres: progress, ecarte: asideEntries(store) },
    null,
    2,
  );
}

/**
 * Reads an exported file. The current progress is set aside before it is replaced.
 * @param {Store} store
 * @param {string} text
 * @returns {{ progress: Progress } | { error: string }}
 */
export function importText(store, text) {
  /** @type {any} */
  let v;
  try {
    v = JSON.parse(text);
  } catch {
    return { error: 'Ce fichier n’est pas un export de progression lisible (JSON mal formé) : rien n’a changé.' };
  }
  const progress = v?.format === 'maths3d-progres' ? v.progres : v;
  if (!isProgress(progress)) return { error: 'Ce fichier ne contient pas une progression du cours (version 1) : rien n’a changé.' };
  const current = store.getItem(KEY);
  const aside = `${ASIDE_PREFIX}${new Date().toISOString()}`;
  try {
    if (current !== null) store.setItem(aside, current);
    store.setItem(KEY, JSON.stringify(progress));
  } catch {
    // no room: everything as it was
    try {
      store.removeItem(aside);
      if (current !== null) store.setItem(KEY, current);
    } catch {
      // the current progress was never removed
    }
    return { error: `Ce fichier n’a pas pu être importé (stockage plein ou refusé par le navigateur)${NBSP}: rien n’a changé.` };
  }
  return { progress };
}
