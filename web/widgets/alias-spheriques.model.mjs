// @ts-check
// alias-spheriques: one point of the course's game frame (left-handed, y up, z forward) written
// as (r ; h ; p) with any values; its alias (r ; h + 180° ; 180° − p) drawn as a second
// construction landing on the same point; at the poles (|p| = 90°) every heading gives the same
// point (a fan of headings); the canonical form step by step, from the core's
// canonicalSphericalHpSteps. Every number from the core.
import { fr, frDeg, frTuple } from '../format.mjs';
import { arc, axes3d, circle, polyline, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ r: number, h: number, p: number, etape: number, eventail: boolean }} S  angles in degrees */

/** The rules of the course's algorithm, in the order the core runs them (its codes). */
export const RULES = [
  { code: 1, text: 'Si r = 0\u00a0: h ← 0 et p ← 0.' },
  { code: 2, text: 'Si r < 0\u00a0: r ← −r, h ← h + 180°, p ← −p.' },
  { code: 4, text: 'Ramener p dans [−90°\u00a0; 270°[ par des tours entiers.' },
  { code: 5, text: 'Si p > 90°\u00a0: h ← h + 180°, p ← 180° − p.' },
  { code: 9, text: 'Ramener h dans ]−180°\u00a0; 180°] par des tours entiers.' },
  { code: 6, text: 'Si |p| = 90°\u00a0: h ← 0.' },
];
const LAST = RULES.length;

/**
 * The core's steps of the canonicalization of the state's (r ; h ; p): `{ code, applied,
 * turns, rhp }` (rhp in radians), in the order of RULES.
 * @param {S} state
 * @param {Core} core
 */
export function steps(state, core) {
  const flat = core.canonicalSphericalHpSteps(state.r, core.radians(state.h), core.radians(state.p));
  const out = [];
  for (let i = 0; i + 5 < flat.length; i += 6) {
    out.push({ code: flat[i], applied: flat[i + 1] !== 0, turns: flat[i + 2], rhp: flat.slice(i + 3, i + 6) });
  }
  return out;
}

/**
 * The construction of (r ; h ; p) (radians) in the game frame: the heading arc on the
 * horizontal great circle of radius r from straight ahead, then the pitch arc to the point;
 * with r < 0 both run on the far side (going backwards). Flat [x, y, z, …].
 * @param {Core} core
 * @param {ArrayLike<number>} rhp
 */
export function construction(core, rhp) {
  const [r, h, p] = [rhp[0], rhp[1], rhp[2]];
  const heading = arc((t) => core.sphericalHpToCartesian(r, core.lerp(0, h, t), 0), 48);
  const pitch = arc((t) => core.sphericalHpToCartesian(r, h, core.lerp(0, p, t)), 48);
  const out = new Float64Array(heading.length + pitch.length);
  out.set(heading);
  out.set(pitch, heading.length);
  return out;
}

/** The 8 headings h + k·45° at pitch p (radians) of the fan: points of the game frame. */
export function fan(/** @type {Core} */ core, /** @type {ArrayLike<number>} */ rhp) {
  return Array.from({ length: 8 }, (_, k) =>
    core.sphericalHpToCartesian(rhp[0], core.lerp(rhp[1], rhp[1] + core.radians(360), k / 8), rhp[2]),
  );
}

const angle = (/** @type {Core} */ core, /** @type {number} */ rad) => frDeg(core.degrees(rad), 1);
/** (r ; h ; p) with h and p in degrees. */
export const rhpText = (/** @type {Core} */ core, /** @type {ArrayLike<number>} */ v) =>
  `(${fr(v[0], 2)}\u00a0; ${angle(core, v[1])}\u00a0; ${angle(core, v[2])})`;

/**
 * The state shown after `etape` steps (0: the input), in radians.
 * @param {S} state
 * @param {Core} core
 */
export function shownStep(state, core) {
  const all = steps(state, core);
  const k = Math.min(LAST, Math.max(0, Math.round(state.etape)));
  return { all, k, rhp: k === 0 ? new Float64Array([state.r, core.radians(state.h), core.radians(state.p)]) : all[k - 1].rhp };
}

/** @type {import('./types').Model<S, { x: number, y: number, z: number, aliasH: number, aliasP: number, r: number, h: number, p: number }>} */
const model = {
  id: 'alias-spheriques',
  title: 'Alias et forme canonique des sphériques (cap, tangage)',
  fields: {
    r: { kind: 'range', label: 'r (négatif\u00a0: reculer)', min: -3, max: 3, step: 0.1, default: 2, unit: '' },
    h: { kind: 'range', label: 'h, cap', min: -540, max: 540, step: 1, default: 30, unit: 'deg' },
    p: { kind: 'range', label: 'p, tangage (positif vers le bas)', min: -270, max: 270, step: 1, default: 120, unit: 'deg' },
    etape: {
      kind: 'range',
      label: 'Étape de l’algorithme affichée (0 = départ)',
      min: 0,
      max: LAST,
      step: 1,
      default: 0,
      unit: '',
      integer: true,
    },
    eventail: { kind: 'bool', label: 'Montrer l’éventail des caps h + k × 45° au même tangage', default: false },
  },
  actions: [
    { id: 'precedente', label: 'Étape précédente', patch: (s) => ({ etape: Math.max(0, s.etape - 1) }) },
    { id: 'suivante', label: 'Étape suivante', patch: (s) => ({ etape: Math.min(LAST, s.etape + 1) }) },
    { id: 'pole', label: 'Au pôle\u00a0: p = 90° et l’éventail', patch: () => ({ p: 90, eventail: true, etape: 0 }) },
  ],
  layout: 'wide',

  compute(state, core) {
    const [r, h, p] = [state.r, core.radians(state.h), core.radians(state.p)];
    const v = core.sphericalHpToCartesian(r, h, p);
    const alias = core.sphericalHpAlias(r, h, p);
    const c = core.canonicalSphericalHp(r, h, p);
    return { x: v[0], y: v[1], z: v[2], aliasH: alias[1], aliasP: alias[2], r: c[0], h: c[1], p: c[2] };
  },

  readouts(state, core) {
    const [r, h, p] = [state.r, core.radians(state.h), core.radians(state.p)];
    const v = core.sphericalHpToCartesian(r, h, p);
    const alias = core.sphericalHpAlias(r, h, p);
    const va = core.sphericalHpToCartesian(alias[0], alias[1], alias[2]);
    const { all, k } = shownStep(state, core);
    const xyz = (/** @type {ArrayLike<number>} */ u) => frTuple(u, 3, { fixed: true });
    return [
      {
        key: 'donne',
        label: 'Donné (r\u00a0; h\u00a0; p) → (x\u00a0; y\u00a0; z)',
        kind: 'value',
        text: `${rhpText(core, [r, h, p])} → ${xyz(v)}`,
      },
      {
        key: 'alias',
        label: 'Alias (r\u00a0; h + 180°\u00a0; 180° − p) → (x\u00a0; y\u00a0; z)',
        kind: 'value',
        text: `${rhpText(core, alias)} → ${xyz(va)}`,
      },
      {
        key: 'etape0',
        label: 'Départ',
        kind: 'value',
        text: `${k === 0 ? '▶ étape affichée\u00a0: ' : ''}${rhpText(core, [r, h, p])}`,
      },
      ...RULES.map((rule, i) => {
        const s = all[i];
        const turns = s.turns
          ? `, ${fr(Math.abs(s.turns), 0)} tour${Math.abs(s.turns) > 1 ? 's' : ''} ${s.turns > 0 ? 'ajouté' : 'retiré'}${Math.abs(s.turns) > 1 ? 's' : ''}`
          : '';
        const result = i < k ? `${s.applied ? 'appliquée' : 'sans effet'}${turns} → ${rhpText(core, s.rhp)}` : 'à venir';
        return {
          key: `etape${i + 1}`,
          label: `${i + 1}. ${rule.text}`,
          kind: /** @type {const} */ ('value'),
          text: `${i + 1 === k ? '▶ étape affichée\u00a0: ' : ''}${result}`,
        };
      }),
      {
        key: 'canonique',
        label: 'Forme canonique (canonicalSphericalHp)',
        kind: 'value',
        text: rhpText(core, core.canonicalSphericalHp(r, h, p)),
      },
    ];
  },

  describe(state, core) {
    const [r, h, p] = [state.r, core.radians(state.h), core.radians(state.p)];
    const alias = core.sphericalHpAlias(r, h, p);
    const { k, rhp } = shownStep(state, core);
    return (
      `Repère main gauche du cours, y vers le haut, z vers l’avant. Le point ${rhpText(core, [r, h, p])} et son alias ${rhpText(core, alias)}, ` +
      `deux constructions qui aboutissent au même point. ${k === 0 ? 'Départ de l’algorithme' : `Après l’étape ${k}`}\u00a0: ${rhpText(core, rhp)}.` +
      (state.eventail ? ' L’éventail montre huit caps au même tangage.' : '')
    );
  },

  poster(state, core) {
    const project = view3d(core, { scale: 52, cx: 250, cy: 160, heading: -40, pitch: 20 });
    const [r, h, p] = [state.r, core.radians(state.h), core.radians(state.p)];
    const pts = (/** @type {ArrayLike<number>} */ flat) => {
      const out = [];
      for (let i = 0; i < flat.length; i += 3) out.push(project([flat[i], flat[i + 1], flat[i + 2]]));
      return out;
    };
    let body = axes3d(project, 2.6);
    body += polyline(pts(construction(core, [r, h, p])), 'arc');
    // the alias as beads, like the live view (never colour alone: the given triplet is solid)
    body += pts(construction(core, core.sphericalHpAlias(r, h, p)))
      .filter((_, i) => i % 4 === 0)
      .map((c) => circle(c, 2.2, 'point'))
      .join('');
    if (state.eventail) for (const f of fan(core, [r, h, p])) body += circle(project(f), 3, 'ghost point');
    const P = project(core.sphericalHpToCartesian(r, h, p));
    body += circle(P, 5, 'point') + text([P[0] + 8, P[1] - 8], 'P');
    body += text([12, 22], 'Repère main gauche, y vers le haut, z vers l’avant');
    body += text([12, 300], 'trait plein\u00a0: (r\u00a0; h\u00a0; p)\u00a0; perles\u00a0: l’alias (r\u00a0; h + 180°\u00a0; 180° − p)');
    return svgDocument(500, 320, `Le point ${rhpText(core, [r, h, p])} et son alias`, body);
  },
};

export default model;
