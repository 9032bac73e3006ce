// @ts-check
// The two conversions between a quaternion and the course's matrix, as text: the nine cells of
// M in w, x, y, z (quaternion-vers-matrice names the components a cell uses) and the four
// branches of the largest-component method (matrice-vers-quaternion: the square each branch
// estimates from the diagonal, and how the other three components follow). The exercise bank
// writes the same formulas in TeX. Formulas as text only: no number is computed here.

/** The names of a quaternion's components, in the course's order. */
export const Q_NAMES = /** @type {const} */ (['w', 'x', 'y', 'z']);

/**
 * The nine cells of the course's M (object → upright, row vectors) of a unit quaternion
 * [w (x y z)], row-major: the text, the TeX and the components each uses.
 * @type {{ text: string, tex: string, uses: string[] }[]}
 */
export const Q_CELLS = [
  { text: '1 − 2y² − 2z²', tex: '1 - 2y^2 - 2z^2', uses: ['y', 'z'] },
  { text: '2xy + 2wz', tex: '2xy + 2wz', uses: ['w', 'x', 'y', 'z'] },
  { text: '2xz − 2wy', tex: '2xz - 2wy', uses: ['w', 'x', 'y', 'z'] },
  { text: '2xy − 2wz', tex: '2xy - 2wz', uses: ['w', 'x', 'y', 'z'] },
  { text: '1 − 2x² − 2z²', tex: '1 - 2x^2 - 2z^2', uses: ['x', 'z'] },
  { text: '2yz + 2wx', tex: '2yz + 2wx', uses: ['w', 'x', 'y', 'z'] },
  { text: '2xz + 2wy', tex: '2xz + 2wy', uses: ['w', 'x', 'y', 'z'] },
  { text: '2yz − 2wx', tex: '2yz - 2wx', uses: ['w', 'x', 'y', 'z'] },
  { text: '1 − 2x² − 2y²', tex: '1 - 2x^2 - 2y^2', uses: ['x', 'y'] },
];

/**
 * The four branches of matrix → quaternion, one per component c: the square 4c² read on the
 * diagonal (its text and TeX), then the other three components, each a sum or difference of
 * two off-diagonal cells divided by 4c (text), and the off-diagonal cells used (indices 0 … 8).
 * @type {{ name: string, square: string, squareTex: string, rest: string, cells: number[] }[]}
 */
export const Q_BRANCHES = [
  {
    name: 'w',
    square: '4w² = m₁₁ + m₂₂ + m₃₃ + 1',
    squareTex: '4w^2 = m_{11} + m_{22} + m_{33} + 1',
    rest: 'x = (m₂₃ − m₃₂)/4w, y = (m₃₁ − m₁₃)/4w, z = (m₁₂ − m₂₁)/4w',
    cells: [5, 7, 6, 2, 1, 3],
  },
  {
    name: 'x',
    square: '4x² = m₁₁ − m₂₂ − m₃₃ + 1',
    squareTex: '4x^2 = m_{11} - m_{22} - m_{33} + 1',
    rest: 'w = (m₂₃ − m₃₂)/4x, y = (m₁₂ + m₂₁)/4x, z = (m₃₁ + m₁₃)/4x',
    cells: [5, 7, 1, 3, 6, 2],
  },
  {
    name: 'y',
    square: '4y² = −m₁₁ + m₂₂ − m₃₃ + 1',
    squareTex: '4y^2 = -m_{11} + m_{22} - m_{33} + 1',
    rest: 'w = (m₃₁ − m₁₃)/4y, x = (m₁₂ + m₂₁)/4y, z = (m₂₃ + m₃₂)/4y',
    cells: [6, 2, 1, 3, 5, 7],
  },
  {
    name: 'z',
    square: '4z² = −m₁₁ − m₂₂ + m₃₃ + 1',
    squareTex: '4z^2 = -m_{11} - m_{22} + m_{33} + 1',
    rest: 'w = (m₁₂ − m₂₁)/4z, x = (m₃₁ + m₁₃)/4z, y = (m₂₃ + m₃₂)/4z',
    cells: [1, 3, 6, 2, 5, 7],
  },
];

/**
 * The core's candidates (`matrixToQuaternionCandidates`, 25 numbers) read out: the four squares
 * w², x², y², z², the index chosen, and each branch's quaternion (null where its square is not
 * positive: a root of zero, a division by zero).
 * @param {ArrayLike<number>} flat
 */
export function readCandidates(flat) {
  const squares = Array.from(flat).slice(0, 4);
  const branches = [0, 1, 2, 3].map((i) => {
    const o = 5 + 5 * i;
    return flat[o] === 1 ? new Float64Array(Array.from(flat).slice(o + 1, o + 5)) : null;
  });
  return { squares, chosen: flat[4], branches };
}
