// @ts-check
// atan2: a point P = (x ; y) anywhere in the plane, its angle by arctan(y/x) and by
// atan2(y, x) side by side, the wrong one flagged (in red and in words), and the row of the
// course's case table that applies.
//
// The core has no `atan` export: arctan(y/x) is composed as atan2(y/x, 1), which equals
// arctan(y/x) for every finite quotient (1 > 0, so the case table's first row applies). For
// x = 0 the quotient does not exist (a division by zero), and the figure says so; the model
// never divides by zero. The case a point falls into is read from the signs of x and y (a
// sign test, no formula): −0 counts as « y ≥ 0 », as the core's atan2(−0, −1) = +π does.
import { fr, frDeg } from '../format.mjs';
import { arcPoints } from './polar-construction.mjs';
import { circle, line, polyline, svgDocument, text } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ x: number, y: number }} S */

/** The course's case table of atan2, in the order of the lesson. */
export const CASES = [
  { when: 'x = 0 et y = 0', value: '0 (convention)' },
  { when: 'x = 0 et y > 0', value: '+90°' },
  { when: 'x = 0 et y < 0', value: '−90°' },
  { when: 'x > 0', value: 'arctan(y/x)' },
  { when: 'x < 0 et y ≥ 0', value: 'arctan(y/x) + 180°' },
  { when: 'x < 0 et y < 0', value: 'arctan(y/x) − 180°' },
];

/** The row of CASES that applies to (x ; y). */
export function caseOf(/** @type {number} */ x, /** @type {number} */ y) {
  if (x === 0) return y === 0 ? 0 : y > 0 ? 1 : 2;
  if (x > 0) return 3;
  return y >= 0 ? 4 : 5;
}

/**
 * Both angles (radians): atan2(y, x) from the core, arctan(y/x) as the core's atan2(y/x, 1),
 * or null when x = 0 (no quotient); `wrong` when arctan(y/x) is not the point's angle.
 * @param {S} state
 * @param {Core} core
 */
export function angles(state, core) {
  const { x, y } = state;
  const atan2 = core.atan2(y, x);
  const arctan = x === 0 ? null : core.atan2(y / x, 1);
  const wrong = arctan === null || x < 0;
  return { atan2, arctan, wrong, row: caseOf(x, y) };
}

const deg2 = (/** @type {number} */ rad, /** @type {Core} */ core) => `${fr(core.degrees(rad), 2, { fixed: true })}°`;

/** What arctan(y/x) gives, in words when it is wrong. */
export function arctanText(/** @type {S} */ state, /** @type {Core} */ core) {
  const { arctan } = angles(state, core);
  if (arctan === null)
    return state.y === 0 ? 'faux\u00a0: indéfini (0/0, division par zéro)' : 'faux\u00a0: indéfini (x = 0, division par zéro)';
  if (state.x < 0) return `faux\u00a0: ${deg2(arctan, core)}, la direction opposée à P`;
  return deg2(arctan, core);
}

/** What atan2(y, x) gives: degrees and radians; at the origin, the course's convention. */
export function atan2Text(/** @type {S} */ state, /** @type {Core} */ core) {
  const { atan2, row } = angles(state, core);
  if (row === 0) return '0° (convention du cours à l’origine)';
  return `${deg2(atan2, core)} (${fr(atan2, 4, { fixed: true })}\u00a0rad)`;
}

/** One sentence: why the two agree or not, for the row that applies. */
export function verdict(/** @type {S} */ state) {
  switch (caseOf(state.x, state.y)) {
    case 0:
      return 'À l’origine, aucune direction n’a de sens\u00a0: le cours pose atan2(0, 0) = 0, comme la forme canonique (r = 0 ⇒ θ = 0). arctan(0/0) n’existe pas.';
    case 1:
    case 2:
      return 'Sur l’axe des y, x = 0\u00a0: le quotient y/x n’existe pas. atan2 donne ±90° selon le signe de y.';
    case 3:
      return 'Pour x > 0, les deux coïncident\u00a0: atan2(y, x) = arctan(y/x).';
    case 4:
      return 'P est à gauche de l’axe des y\u00a0: arctan, entre −90° et 90°, vise le point opposé\u00a0; atan2 ajoute 180°.';
    default:
      return 'P est à gauche de l’axe des y\u00a0: arctan, entre −90° et 90°, vise le point opposé\u00a0; atan2 retranche 180°.';
  }
}

/** @type {import('./types').Model<S, { atan2: number, arctan: number, quotient: number, row: number }>} */
const model = {
  id: 'atan2',
  title: 'atan2 contre arctan\u00a0: le bon quadrant',
  fields: {
    x: { kind: 'range', label: 'x (abscisse de P)', min: -4, max: 4, step: 0.1, default: -3, unit: '' },
    y: { kind: 'range', label: 'y (ordonnée de P)', min: -4, max: 4, step: 0.1, default: 2, unit: '' },
  },

  compute(state, core) {
    const { atan2, arctan, row } = angles(state, core);
    // x = 0: no quotient, no arctan (`quotient` 0, `arctan` then meaningless and set to 0)
    return { atan2, arctan: arctan ?? 0, quotient: arctan === null ? 0 : 1, row };
  },

  readouts(state, core) {
    const { row, wrong } = angles(state, core);
    return [
      { key: 'arctan', label: 'arctan(y/x)', kind: 'value', text: arctanText(state, core), flag: wrong ? 'faux' : '' },
      { key: 'atan2', label: 'atan2(y, x)', kind: 'value', text: atan2Text(state, core) },
      { key: 'verdict', label: 'Pourquoi', kind: 'value', text: verdict(state) },
      {
        key: 'cas',
        label: 'Table d’atan2',
        kind: 'table',
        caption: 'La table des cas d’atan2(y, x)\u00a0; la ligne du point P commence par «\u00a0▶\u00a0».',
        head: ['cas', 'atan2(y, x)'],
        rows: CASES.map((c, i) => [i === row ? `▶ ${c.when}` : c.when, c.value]),
        active: row,
      },
    ];
  },

  describe(state, core) {
    return `Repère du plan, x vers la droite, y vers le haut. Le point P (x = ${fr(state.x, 2)}\u00a0; y = ${fr(state.y, 2)})\u00a0: atan2(y, x) = ${atan2Text(state, core)}, arctan(y/x) = ${arctanText(state, core)}. Cas de la table\u00a0: ${CASES[caseOf(state.x, state.y)].when}.`;
  },

  poster(state, core) {
    const S = 36,
      C = [170, 165];
    const P = (/** @type {ArrayLike<number>} */ p) => [C[0] + S * p[0], C[1] - S * p[1]];
    const { atan2, arctan, wrong } = angles(state, core);
    const neutral = (/** @type {string} */ l) => l.replace('/>', ' stroke="currentColor"/>');
    let body = '';
    for (let k = -4; k <= 4; k++) {
      body += line(P([k, -4]), P([k, 4]), 'grid');
      body += line(P([-4, k]), P([4, k]), 'grid');
    }
    body += neutral(line(P([-4.3, 0]), P([4.3, 0]), 'axis'));
    body += neutral(line(P([0, -4.3]), P([0, 4.3]), 'axis')).replace('/>', ' stroke-dasharray="7 4"/>');
    body += text(P([4.3, -0.45]), 'x', 'label axis-label');
    body += text(P([0.2, 4.3]), 'y', 'label axis-label');
    for (const [q, at] of /** @type {[string, number[]][]} */ ([
      ['I', [3.4, 3.4]],
      ['II', [-3.6, 3.4]],
      ['III', [-3.7, -3.6]],
      ['IV', [3.3, -3.6]],
    ]))
      body += text(P(at), q, 'label');
    // atan2's ray and arc; arctan's ray, dashed and red when it is wrong
    body += line(P([0, 0]), P(core.polarToCartesian(4.2, atan2)), 'arc');
    if (state.x !== 0 || state.y !== 0) body += polyline(arcPoints(core.degrees(atan2), core, 0.8).map(P), 'arc');
    if (arctan !== null) {
      const end = core.polarToCartesian(4.2, arctan);
      body += line(P([0, 0]), P(end), wrong ? 'faux' : 'arc');
    }
    body += circle(P([state.x, state.y]), 6, 'point');
    body += text([8, 338], 'Trait plein\u00a0: atan2(y, x).', 'label');
    const dashed =
      arctan === null ? 'arctan(y/x)\u00a0: indéfini (x = 0), faux.' : `Pointillé\u00a0: arctan(y/x)${wrong ? ', faux' : ', juste'}.`;
    body += text([8, 356], dashed, wrong ? 'label faux-label' : 'label');
    body += text([8, 374], 'x vers la droite, y vers le haut', 'label');
    return svgDocument(
      340,
      382,
      `Le point P (${fr(state.x, 2)}\u00a0; ${fr(state.y, 2)})\u00a0: atan2(y, x) = ${frDeg(core.degrees(atan2), 1)}`,
      body,
    );
  },
};

export default model;
