// What a link to an exercise says (`#<generateur>?graine=<n>`): read by the quiz, and by every
// page at load to know whether its quiz is needed at once (without loading the quiz's module).

/** The largest seed a link may give (seeds are 32-bit unsigned integers). */
const MAX_SEED = 2 ** 32 - 1;

/**
 * `#placer-point?graine=12` → the generator and the seed; `{ id, error }` when the hash names a
 * generator (`#<id>?graine=…`) with a seed that is not one (French, for the card's notice);
 * null for any other hash.
 */
export function seedFromHash(hash: string): { id: string; seed: number } | { id: string; error: string } | null {
  const m = hash.match(/^#([a-z0-9-]+)\?(.*)$/);
  if (!m || !/(^|&)graine=/.test(m[2])) return null;
  const raw = m[2].match(/(?:^|&)graine=([^&]*)/)![1];
  let text = raw;
  try {
    text = decodeURIComponent(raw);
  } catch {
    // shown as written
  }
  const shown = `«\u00a0${text.slice(0, 24)}${text.length > 24 ? '…' : ''}\u00a0»`;
  if (!/^\d{1,10}$/.test(text) || Number(text) > MAX_SEED)
    return {
      id: m[1],
      error: `Le lien donne la graine ${shown}, qui n’est pas un entier de 0 à 4\u202f294\u202f967\u202f295\u00a0: l’exercice affiché est gardé.`,
    };
  return { id: m[1], seed: Number(text) };
}
