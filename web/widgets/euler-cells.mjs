// @ts-check
// The nine cells of M = B·P·H (the course's object→upright matrix for row vectors) as sums of
// products of cosines and sines of h, p, b, spelled term by term: the euler-vers-matrice widget
// names the angles a cell uses and reads its factors from the core; the exercise bank writes a
// cell's formula in TeX. Formulas as text only: no number is computed here.

/** @typedef {['cos' | 'sin', 'h' | 'p' | 'b']} Factor */
/** @typedef {{ sign: 1 | -1, factors: Factor[] }} Term */

/**
 * The nine cells of M = B·P·H as sums of products of cosines and sines (Dunn & Parberry's
 * object→upright matrix), row-major: the formulas the lesson states, spelled term by term so
 * that the widget names the angles a cell uses and reads its factors from the core.
 * @type {Term[][]}
 */
export const CELL_TERMS = [
  [
    {
      sign: 1,
      factors: [
        ['cos', 'h'],
        ['cos', 'b'],
      ],
    },
    {
      sign: 1,
      factors: [
        ['sin', 'h'],
        ['sin', 'p'],
        ['sin', 'b'],
      ],
    },
  ],
  [
    {
      sign: 1,
      factors: [
        ['sin', 'b'],
        ['cos', 'p'],
      ],
    },
  ],
  [
    {
      sign: -1,
      factors: [
        ['sin', 'h'],
        ['cos', 'b'],
      ],
    },
    {
      sign: 1,
      factors: [
        ['cos', 'h'],
        ['sin', 'p'],
        ['sin', 'b'],
      ],
    },
  ],
  [
    {
      sign: -1,
      factors: [
        ['cos', 'h'],
        ['sin', 'b'],
      ],
    },
    {
      sign: 1,
      factors: [
        ['sin', 'h'],
        ['sin', 'p'],
        ['cos', 'b'],
      ],
    },
  ],
  [
    {
      sign: 1,
      factors: [
        ['cos', 'b'],
        ['cos', 'p'],
      ],
    },
  ],
  [
    {
      sign: 1,
      factors: [
        ['sin', 'b'],
        ['sin', 'h'],
      ],
    },
    {
      sign: 1,
      factors: [
        ['cos', 'h'],
        ['sin', 'p'],
        ['cos', 'b'],
      ],
    },
  ],
  [
    {
      sign: 1,
      factors: [
        ['sin', 'h'],
        ['cos', 'p'],
      ],
    },
  ],
  [{ sign: -1, factors: [['sin', 'p']] }],
  [
    {
      sign: 1,
      factors: [
        ['cos', 'h'],
        ['cos', 'p'],
      ],
    },
  ],
];

/** A cell's formula as text: `cos h cos b + sin h sin p sin b`, `−sin p`. */
export function formulaText(/** @type {Term[]} */ terms) {
  return terms
    .map((t, k) => {
      const body = t.factors.map(([f, a]) => `${f} ${a}`).join(' ');
      if (k === 0) return t.sign < 0 ? `−${body}` : body;
      return `${t.sign < 0 ? '−' : '+'} ${body}`;
    })
    .join(' ');
}

/** The angles a cell uses, in the order h, p, b. */
export function anglesUsed(/** @type {Term[]} */ terms) {
  const used = new Set(terms.flatMap((t) => t.factors.map(([, a]) => a)));
  return ['h', 'p', 'b'].filter((a) => used.has(/** @type {'h' | 'p' | 'b'} */ (a)));
}

/** A cell's formula in TeX: `\\cos h \\cos b + \\sin h \\sin p \\sin b`. */
export function formulaTex(/** @type {Term[]} */ terms) {
  return formulaText(terms)
    .replace(/(cos|sin) /g, '\\$1 ')
    .replace(/−/g, '-');
}
