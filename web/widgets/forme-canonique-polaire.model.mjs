// @ts-check
// forme-canonique-polaire: any (r ; θ), typed the French way, brought into canonical form by
// the course's algorithm, one step at a time. The steps come from the core
// (canonicalPolarSteps): the list shows the algorithm's text with the step on view marked,
// and the figure draws the pair after that step, which is always the same point.
import { fr, frDeg, frTuple } from '../format.mjs';
import { construction, constructionSvg, pair, planeSvg, walkText } from './polar-construction.mjs';
import { circle, svgDocument, text } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ r: number, theta: number, etape: number }} S  θ in degrees; etape 0 (the pair typed) to 3 */
/** @typedef {{ code: number, applied: boolean, turns: number, r: number, theta: number }} Step  θ in degrees */

/** The algorithm's text, one line per rule, in the course's order (codes 1, 2, 3 of the core). */
export const RULES = [
  'Étape 1. Si r = 0, alors θ ← 0 (et c’est fini).',
  'Étape 2. Si r < 0, alors r ← −r et θ ← θ + 180°.',
  'Étape 3. Tant que θ ≤ −180°, ajouter 360° à θ\u00a0; tant que θ > 180°, retirer 360° à θ.',
];

/** The number of steps (the pair typed is step 0). */
export const LAST = RULES.length;

/** The core's steps for the state's pair: `{ code, applied, turns, r, theta }`, θ in degrees. */
export function steps(/** @type {S} */ state, /** @type {Core} */ core) {
  const flat = core.canonicalPolarSteps(state.r, core.radians(state.theta));
  /** @type {Step[]} */
  const out = [];
  for (let i = 0; i + 4 < flat.length; i += 5) {
    out.push({ code: flat[i], applied: flat[i + 1] === 1, turns: flat[i + 2], r: flat[i + 3], theta: core.degrees(flat[i + 4]) });
  }
  return out;
}

/** The pair after step `n` (0: the pair typed), θ in degrees. */
export function after(/** @type {S} */ state, /** @type {Core} */ core, n = state.etape) {
  if (n <= 0) return { r: state.r, theta: state.theta };
  const s = steps(state, core)[Math.min(n, LAST) - 1];
  return { r: s.r, theta: s.theta };
}

/** What one step did, in French. */
export function stepText(/** @type {Step} */ s, /** @type {number} */ i) {
  if (!s.applied) {
    if (i === 0) return 'r ≠ 0, rien ne change.';
    if (s.r === 0) return 'sans objet, r = 0.';
    if (i === 1) return 'r > 0, rien ne change.';
    return 'θ est déjà entre −180° (exclu) et 180° (inclus), rien ne change.';
  }
  const gives = `\u00a0; on obtient ${pair(s.r, s.theta)}.`;
  if (i === 0) return `r = 0, donc θ ← 0${gives}`;
  if (i === 1) return `r < 0, donc r ← −r et θ ← θ + 180°${gives}`;
  const n = Math.abs(s.turns);
  return `${s.turns > 0 ? 'on ajoute' : 'on retire'} ${n === 1 ? '360°' : `${fr(n)} × 360°`} à θ${gives}`;
}

/** How far the figure must reach for the state (plane units): every step draws within it. */
export function extent(/** @type {S} */ state) {
  return Math.max(4, Math.ceil(Math.abs(state.r))) + 0.7;
}

/** @type {import('./types').Model<S, { r: number, theta: number, x: number, y: number }>} */
const model = {
  id: 'forme-canonique-polaire',
  title: 'La forme canonique polaire, étape par étape',
  fields: {
    r: { kind: 'range', label: 'r (distance signée)', min: -10, max: 10, step: 0.1, default: -5, unit: '' },
    theta: {
      kind: 'range',
      label: 'θ (angle, de −1\u202f800° à 1\u202f800°\u00a0: tapez une valeur précise dans le champ)',
      min: -1800,
      max: 1800,
      step: 1,
      default: -720,
      unit: 'deg',
    },
    etape: {
      kind: 'range',
      label: 'étape affichée (0\u00a0: le couple saisi)',
      min: 0,
      max: LAST,
      step: 1,
      default: LAST,
      unit: '',
      integer: true,
    },
  },
  groups: [{ legend: 'Le couple (r\u00a0; θ) à mettre en forme canonique', keys: ['r', 'theta'] }],
  actions: [
    { id: 'precedente', label: 'Étape précédente', patch: (s) => ({ etape: Math.max(0, s.etape - 1) }) },
    { id: 'suivante', label: 'Étape suivante', patch: (s) => ({ etape: Math.min(LAST, s.etape + 1) }) },
    {
      id: 'derouler',
      label: 'Dérouler l’algorithme',
      timeline: [
        { ms: 700, state: { etape: [0, 0] }, steps: [1], status: () => 'Le couple saisi…' },
        { ms: 2400, state: { etape: [0, LAST] }, steps: [1 / 3, 2 / 3, 1], status: () => '… puis les trois étapes, une à une.' },
      ],
      done: () => 'Forme canonique atteinte.',
    },
  ],

  compute(state, core) {
    const now = after(state, core);
    const [x, y] = core.polarToCartesian(now.r, core.radians(now.theta));
    return { r: now.r, theta: core.radians(now.theta), x, y };
  },

  readouts(state, core) {
    const all = steps(state, core);
    const now = after(state, core);
    const { x, y } = model.compute(state, core);
    const last = all[all.length - 1];
    const marker = (/** @type {number} */ i) => (state.etape === i ? '▶ ' : '');
    return [
      {
        key: 's0',
        label: 'Étape 0. Le couple saisi.',
        kind: 'value',
        text: `${marker(0)}${pair(state.r, state.theta)}`,
        current: state.etape === 0,
      },
      ...all.map((s, i) => ({
        key: `s${i + 1}`,
        label: RULES[i],
        kind: /** @type {const} */ ('value'),
        text: `${marker(i + 1)}${stepText(s, i)}`,
        current: state.etape === i + 1,
      })),
      {
        key: 'etat',
        label: '(r\u00a0; θ) après l’étape affichée',
        kind: 'value',
        text: `étape ${fr(state.etape)}\u00a0: ${pair(now.r, now.theta)}`,
      },
      { key: 'xy', label: 'le point (x\u00a0; y), à chaque étape', kind: 'value', text: frTuple([x, y], 3, { fixed: true }) },
      { key: 'canonique', label: 'forme canonique', kind: 'value', text: pair(last.r, last.theta) },
    ];
  },

  describe(state, core) {
    const now = after(state, core);
    const { x, y } = model.compute(state, core);
    return `Étape ${fr(state.etape)} sur ${fr(LAST)}${'\u00a0'}: le couple ${pair(now.r, now.theta)} — tourner de ${frDeg(now.theta, 2)}, puis ${walkText(now.r)} — désigne toujours le même point (x = ${fr(x, 3)}, y = ${fr(y, 3)}).`;
  },

  poster(state, core) {
    const E = extent(state);
    const { body: plane, P } = planeSvg(E);
    let body = plane;
    const now = after(state, core);
    const scale = E / 4.7;
    const opts = { arc: 0.6 * scale, growth: 0.35 * scale, reach: E - 0.4 };
    if (state.etape > 0) {
      const before = after(state, core, state.etape - 1);
      body += constructionSvg(construction(core, before.r, before.theta, opts), P, { odd: true, faint: true });
    }
    const c = construction(core, now.r, now.theta, opts);
    body += constructionSvg(c, P);
    const [px, py] = P(c.point);
    body += circle([px, py], 6, 'point');
    const right = c.point[0] > 0;
    body += text([px + (right ? -10 : 10), py - 10], 'P', right ? 'label label-end' : 'label');
    body += text([12, 20], `Étape ${fr(state.etape)}${'\u00a0'}: ${pair(now.r, now.theta)}`);
    return svgDocument(
      320,
      320,
      `Étape ${fr(state.etape)} de la forme canonique${'\u00a0'}: ${pair(now.r, now.theta)}, toujours le point P`,
      body,
    );
  },
};

export default model;
