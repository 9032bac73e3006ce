// @ts-check
// alias-euler: two Euler triples A and B drawn as two ghost planes, with the path of each one's
// nose while its three rotations are played; when the triples are aliases ((180° ; 45° ; 180°)
// and (0° ; 135° ; 0°), or a triple and the same plus 360°), the ghosts lie exactly on each
// other, by two different routes. The canonical form of one of them, step by step, from the
// core's canonicalEulerSteps: the list shows the algorithm's text with the step on view marked.
// Every number from the core.
import { fr, frDeg, frTuple } from '../format.mjs';
import { eulerTrail, trailPoints, tripleRadians, tripleText, tripleTextRad } from './euler-triples.mjs';
import { PLANE, planeOutline, planeSvg } from './plane.mjs';
import { axes3d, polyline, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/**
 * @typedef {{ hA: number, pA: number, bA: number, hB: number, pB: number, bB: number, qui: string, etape: number }} S
 *   angles in degrees; `qui` the triple whose canonical form is shown, `etape` 0 (the triple) to 5
 */
/** @typedef {{ code: number, applied: boolean, turns: number, hpb: Float64Array }} Step  hpb in radians */

const LIMIT = 720;

/** The algorithm's text, one line per rule, in the order the core runs them (codes 4, 5, 7, 8, 9). */
export const RULES = [
  'Étape 1. p ramené dans ]−180°\u00a0; 180°].',
  'Étape 2. Si |p| > 90°\u00a0: (h + 180°\u00a0; ±180° − p\u00a0; b + 180°).',
  'Étape 3. Si p = ±90°\u00a0: h ← h ∓ b, puis b ← 0.',
  'Étape 4. b ramené dans ]−180°\u00a0; 180°].',
  'Étape 5. h ramené dans ]−180°\u00a0; 180°].',
];

/** The number of steps (the triple typed is step 0). */
export const LAST = RULES.length;

/** The triple A or B of the state, in degrees. */
export const triple = (/** @type {S} */ s, /** @type {string} */ which) => (which === 'A' ? [s.hA, s.pA, s.bA] : [s.hB, s.pB, s.bB]);

/** The core's steps of the canonicalization of the followed triple. */
export function steps(/** @type {S} */ state, /** @type {Core} */ core) {
  const [h, p, b] = tripleRadians(core, triple(state, state.qui));
  const flat = core.canonicalEulerSteps(h, p, b);
  /** @type {Step[]} */
  const out = [];
  for (let i = 0; i + 5 < flat.length; i += 6) {
    out.push({ code: flat[i], applied: flat[i + 1] === 1, turns: flat[i + 2], hpb: flat.slice(i + 3, i + 6) });
  }
  return out;
}

/** The followed triple after step `n` (0: as typed), in radians. */
export function after(/** @type {S} */ state, /** @type {Core} */ core, n = state.etape) {
  if (n <= 0) return new Float64Array(tripleRadians(core, triple(state, state.qui)));
  return steps(state, core)[Math.min(n, LAST) - 1].hpb;
}

const turnsText = (/** @type {number} */ t, /** @type {string} */ what) => {
  const n = Math.abs(t);
  return `${t > 0 ? 'on ajoute' : 'on retire'} ${n === 1 ? '360°' : `${fr(n)} × 360°`} à ${what}`;
};

/** What step `i` (0 to 4) did, in French. */
export function stepText(/** @type {Core} */ core, /** @type {Step} */ s, /** @type {number} */ i) {
  if (!s.applied) return 'rien à faire.';
  const gives = ` → ${tripleTextRad(core, s.hpb, 2)}`;
  if (i === 0) return `${turnsText(s.turns, 'p')}${gives}`;
  if (i === 1) return `|p| > 90°, le demi-tour${gives}`;
  if (i === 2) return `au pôle, le roulis passe dans le cap${gives}`;
  return `${turnsText(s.turns, i === 3 ? 'b' : 'h')}${gives}`;
}

/** The alias of A by a half-turn: (h ± 180° ; ±180° − p ; b ± 180°), the signs keeping it within the fields. */
const halfTurnAlias = (/** @type {S} */ s) => ({
  hB: s.hA > LIMIT - 180 ? s.hA - 180 : s.hA + 180,
  pB: s.pA < 180 - LIMIT ? -180 - s.pA : 180 - s.pA,
  bB: s.bA > LIMIT - 180 ? s.bA - 180 : s.bA + 180,
});

/** @type {import('./types').Model<S, { angle: number, qA: Float64Array, qB: Float64Array, canonA: Float64Array, canonB: Float64Array }>} */
const model = {
  id: 'alias-euler',
  title: 'Deux triplets, une orientation\u00a0: les alias des angles d’Euler',
  fields: {
    hA: { kind: 'range', label: 'h de A, cap', min: -LIMIT, max: LIMIT, step: 1, default: 180, unit: 'deg' },
    pA: { kind: 'range', label: 'p de A, tangage', min: -LIMIT, max: LIMIT, step: 1, default: 45, unit: 'deg' },
    bA: { kind: 'range', label: 'b de A, roulis', min: -LIMIT, max: LIMIT, step: 1, default: 180, unit: 'deg' },
    hB: { kind: 'range', label: 'h de B, cap', min: -LIMIT, max: LIMIT, step: 1, default: 0, unit: 'deg' },
    pB: { kind: 'range', label: 'p de B, tangage', min: -LIMIT, max: LIMIT, step: 1, default: 135, unit: 'deg' },
    bB: { kind: 'range', label: 'b de B, roulis', min: -LIMIT, max: LIMIT, step: 1, default: 0, unit: 'deg' },
    qui: {
      kind: 'choice',
      label: 'Forme canonique du triplet',
      values: ['A', 'B'],
      labels: { A: 'A', B: 'B' },
      default: 'B',
    },
    etape: {
      kind: 'range',
      label: 'étape affichée (0\u00a0: le triplet saisi)',
      min: 0,
      max: LAST,
      step: 1,
      default: LAST,
      unit: '',
      integer: true,
    },
  },
  groups: [
    { legend: 'Triplet A (h\u00a0; p\u00a0; b), trait plein', keys: ['hA', 'pA', 'bA'] },
    { legend: 'Triplet B (h\u00a0; p\u00a0; b), perles', keys: ['hB', 'pB', 'bB'] },
    { legend: 'L’algorithme de la forme canonique', keys: ['qui', 'etape'] },
  ],
  actions: [
    { id: 'demi-tour', label: 'B ← demi-tour de A', patch: halfTurnAlias },
    {
      id: 'tour',
      label: 'B ← A + 360° au cap',
      patch: (s) => ({ hB: s.hA > LIMIT - 360 ? s.hA - 360 : s.hA + 360, pB: s.pA, bB: s.bA }),
    },
    {
      id: 'diaporama',
      label: 'L’exemple du diaporama',
      reset: true,
      patch: () => ({ hA: 180, pA: 45, bA: 180, hB: 0, pB: 135, bB: 0, qui: 'B', etape: LAST }),
    },
    { id: 'suivante', label: 'Étape suivante', patch: (s) => ({ etape: Math.min(LAST, s.etape + 1) }) },
    {
      id: 'derouler',
      label: 'Dérouler l’algorithme',
      timeline: [
        { ms: 700, state: { etape: [0, 0] }, steps: [1], status: () => 'Le triplet saisi…' },
        {
          ms: 3000,
          state: { etape: [0, LAST] },
          steps: [0.2, 0.4, 0.6, 0.8, 1],
          status: () => '… puis les cinq étapes, une à une.',
        },
      ],
      done: () => 'Forme canonique atteinte\u00a0: la même orientation.',
    },
  ],
  layout: 'wide',

  compute(state, core) {
    const a = tripleRadians(core, triple(state, 'A'));
    const b = tripleRadians(core, triple(state, 'B'));
    const qA = core.eulerToQuaternion(...a);
    const qB = core.eulerToQuaternion(...b);
    return { angle: core.quatAngle(qA, qB), qA, qB, canonA: core.canonicalEuler(...a), canonB: core.canonicalEuler(...b) };
  },

  readouts(state, core) {
    const { angle, qA, qB } = model.compute(state, core);
    const degrees = core.degrees(angle);
    const same = degrees < 1e-6;
    const all = steps(state, core);
    const now = after(state, core);
    const marker = (/** @type {number} */ i) => (state.etape === i ? '▶ ' : '');
    const nose = (/** @type {Float64Array} */ q) => frTuple(core.quatRotateVector(q, new Float64Array([0, 0, 1])), 4, { fixed: true });
    return [
      {
        key: 'ecart',
        label: 'Angle de A à B',
        kind: 'value',
        text: same
          ? `${frDeg(degrees, 2)}\u00a0: des alias, la même orientation`
          : `${frDeg(degrees, 2)}\u00a0: pas des alias, deux orientations`,
        flag: same ? '' : 'faux',
      },
      { key: 'nez', label: 'Nez de A, puis de B', kind: 'value', text: `${nose(qA)}, ${nose(qB)}` },
      {
        key: 's0',
        label: 'Étape 0. Le triplet suivi.',
        kind: 'value',
        text: `${marker(0)}${state.qui} = ${tripleText(triple(state, state.qui))}`,
        current: state.etape === 0,
      },
      ...all.map((s, i) => ({
        key: `s${i + 1}`,
        label: RULES[i],
        kind: /** @type {const} */ ('value'),
        text: `${marker(i + 1)}${stepText(core, s, i)}`,
        current: state.etape === i + 1,
      })),
      {
        key: 'etat',
        label: 'Après l’étape affichée',
        kind: 'value',
        text: `${state.qui}, étape ${fr(state.etape)}\u00a0: ${tripleTextRad(core, now, 2)}`,
      },
    ];
  },

  describe(state, core) {
    const { angle } = model.compute(state, core);
    const same = core.degrees(angle) < 1e-6;
    return `Deux avions fantômes, A orienté par ${tripleText(triple(state, 'A'))} et B par ${tripleText(triple(state, 'B'))}, avec le chemin du nez de chacun pendant ses trois rotations\u00a0; ${same ? 'ils sont exactement superposés\u00a0: la même orientation' : `ils diffèrent d’une rotation de ${frDeg(core.degrees(angle), 1)}`}.`;
  },

  poster(state, core) {
    // wide, as the widget's layout: the figure spans the width of the lesson
    const project = view3d(core, { scale: 62, cx: 300, cy: 150 });
    const { qA, qB } = model.compute(state, core);
    let body = axes3d(project, 1.7);
    const trail = (/** @type {string} */ w) =>
      trailPoints(eulerTrail(core, tripleRadians(core, triple(state, w)), PLANE.nose)).map(project);
    body += polyline(trail('A'), 'arc');
    body += polyline(trail('B'), 'trail');
    body += planeSvg(core, qA, project, 'plane ghost');
    body += planeSvg(core, qB, project, 'plane ghost');
    const nose = planeOutline(core, qA, project).nose;
    body += text([nose[0] + 6, nose[1] - 6], 'nez');
    body += text([10, 20], `A = ${tripleText(triple(state, 'A'))}, trait plein`);
    body += text([10, 38], `B = ${tripleText(triple(state, 'B'))}, tirets`);
    body += text([10, 290], 'Repère main gauche, y vers le haut');
    return svgDocument(600, 300, `Les avions fantômes A ${tripleText(triple(state, 'A'))} et B ${tripleText(triple(state, 'B'))}`, body);
  },
};

export default model;
