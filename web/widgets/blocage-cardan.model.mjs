// @ts-check
// blocage-cardan: two sets of three nested gimbal rings (outer = heading, middle = pitch,
// inner = bank) carrying the plane, side by side, each set by its own (h ; p ; b). The deck's
// two sequences, « cap 45° puis tangage 90° » (left) and « tangage 90° puis roulis −45° »
// (right), played together end in the same orientation (the core's matrices, and the angle
// between the two orientations, say so). At p = ±90° the determinant of the rings' axes is 0
// and a turn about the lost axis needs a jump of the angles, computed by the core.
import { fr, frDeg } from '../format.mjs';
import { lockInfo, NUDGE_DEG, ringPoints, ringQuaternions } from './gimbal.mjs';
import { planeSvg } from './plane.mjs';
import { axes3d, line, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/**
 * @typedef {{ h: number, p: number, b: number, h2: number, p2: number, b2: number }} S
 *   the left and the right triples, in degrees
 */
/** @typedef {import('./gimbal.mjs').Triple} Triple */

const NBSP = '\u00a0';
/** The poster's class of each ring, outermost first: the colour of the axis it turns about (y, x, z). */
const RING_CLASS = ['axis-y', 'axis-x', 'axis-z'];
/** Below this |det| of the rings' axes (|cos p|), the gimbal is locked. */
export const LOCKED = 1e-9;

const angle = (/** @type {string} */ label, /** @type {number} */ def, min = -180, max = 180) =>
  /** @type {import('./fields.mjs').RangeField} */ ({ kind: 'range', label, min, max, step: 1, default: def, unit: 'deg' });
const deg = (/** @type {number} */ x) => frDeg(x, 2);

/** The left and the right triples, in radians. */
export function triples(/** @type {S} */ s, /** @type {Core} */ core) {
  const r = core.radians;
  return /** @type {[Triple, Triple]} */ ([
    [r(s.h), r(s.p), r(s.b)],
    [r(s.h2), r(s.p2), r(s.b2)],
  ]);
}

/** « (45° ; 90° ; 0°) » from a triple in radians. */
export function tripleText(/** @type {Core} */ core, /** @type {ArrayLike<number>} */ e) {
  return `(${Array.from(e, (a) => deg(core.degrees(a))).join(`${NBSP}; `)})`;
}

/** Whether a triple (radians) locks its gimbal: the rings' axes no longer span space. */
export const isLocked = (/** @type {Core} */ core, /** @type {Triple} */ e) => Math.abs(lockInfo(core, e).det) < LOCKED;

/**
 * The core the readouts were last computed with: an action's patch receives only the state,
 * and the runtime shows the readouts (hence sets this) before any button can be pressed.
 * @type {Core | null}
 */
let shownWith = null;

/** The end states of the two sequences after their first and their second rotation. */
const AFTER = [
  { h: 45, p: 0, b: 0, h2: 0, p2: 90, b2: 0 },
  { h: 45, p: 90, b: 0, h2: 0, p2: 90, b2: -45 },
];

/**
 * The readout of the lost axis, at left: locked, the triple a turn of NUDGE_DEG about it asks
 * for and the jump; not locked (the core's determinant away from 0), that no axis is lost.
 * @param {S} state
 * @param {{ target: Float64Array, jump: number }} c  the model's compute
 * @param {boolean} locked
 * @param {Core} core
 */
export function lostReadout(state, c, locked, core) {
  if (!locked)
    return {
      key: 'perdu',
      label: 'Axe perdu, à gauche',
      kind: /** @type {const} */ ('value'),
      text: `aucun (tangage à ${deg(state.p)}, pas à ±90°)`,
    };
  return {
    key: 'perdu',
    label: `${NUDGE_DEG}° autour de l’axe perdu demandent, à gauche`,
    kind: /** @type {const} */ ('value'),
    text: `${tripleText(core, c.target)}, un saut de ${deg(core.degrees(c.jump))}`,
  };
}

/** @type {import('./types').Model<S, { angle: number, det: number, jump: number, ML: Float64Array, MR: Float64Array, target: Float64Array }>} */
const model = {
  id: 'blocage-cardan',
  title: 'Le blocage de cardan, avec de vrais anneaux',
  fields: {
    h: angle('h, cap (anneau extérieur)', 45),
    p: angle('p, tangage (anneau du milieu)', 90, -90, 90),
    b: angle('b, roulis (anneau intérieur)', 0),
    h2: angle('h, cap (anneau extérieur)', 0),
    p2: angle('p, tangage (anneau du milieu)', 90, -90, 90),
    b2: angle('b, roulis (anneau intérieur)', -45),
  },
  groups: [
    { legend: 'Anneaux de gauche', keys: ['h', 'p', 'b'] },
    { legend: 'Anneaux de droite', keys: ['h2', 'p2', 'b2'] },
  ],
  actions: [
    {
      id: 'sequences',
      label: 'Jouer les deux séquences',
      timeline: [
        {
          ms: 1600,
          state: { h: [0, 45], p: [0, 0], b: [0, 0], h2: [0, 0], p2: [0, 90], b2: [0, 0] },
          steps: [1],
          status: () => `Rotation 1 sur 2${NBSP}: à gauche, cap 45°${NBSP}; à droite, tangage 90°.`,
        },
        {
          ms: 1600,
          state: { p: [0, 90], b2: [0, -45] },
          steps: [1],
          status: () => `Rotation 2 sur 2${NBSP}: à gauche, tangage 90°${NBSP}; à droite, roulis −45°.`,
        },
      ],
      done: () => `Les deux séquences sont jouées${NBSP}: les deux avions ont la même orientation, mais pas les mêmes anneaux.`,
    },
    { id: 'rotation1', label: 'Après la 1ʳᵉ rotation', patch: () => AFTER[0] },
    { id: 'rotation2', label: 'Après la 2ᵉ rotation', patch: () => AFTER[1] },
    {
      id: 'axe-perdu',
      label: `Tourner de ${NUDGE_DEG}° autour de l’axe perdu`,
      // the triple the core finds for the turned plane (to 1e-6°, as a link writes it)
      patch(s) {
        if (!shownWith) throw new Error('le moteur de calcul n’est pas encore chargé');
        const core = shownWith;
        const [h, p, b] = lockInfo(core, triples(s, core)[0]).target.map((a) => Math.round(core.degrees(a) * 1e6) / 1e6 + 0);
        return { h, p, b };
      },
    },
    { id: 'zero', label: 'Remettre à zéro', reset: true, patch: () => ({ h: 0, p: 0, b: 0, h2: 0, p2: 0, b2: 0 }) },
  ],
  layout: 'wide',

  compute(state, core) {
    const [L, R] = triples(state, core);
    const [qL, qR] = [core.eulerToQuaternion(...L), core.eulerToQuaternion(...R)];
    const lock = lockInfo(core, L);
    return {
      angle: core.quatAngle(qL, qR),
      det: lock.det,
      jump: lock.jump,
      ML: core.eulerToMatrix(...L),
      MR: core.eulerToMatrix(...R),
      target: Float64Array.from(lock.target),
    };
  },

  readouts(state, core) {
    shownWith = core;
    const c = model.compute(state, core);
    const [L, R] = triples(state, core);
    const same = c.angle < 1e-9;
    const locked = Math.abs(c.det) < LOCKED;
    const cells = (/** @type {Float64Array} */ m) => Array.from(m, (v) => fr(v, 4, { fixed: true }));
    return [
      { key: 'gauche', label: 'Gauche (h\u00a0; p\u00a0; b)', kind: 'value', text: tripleText(core, L) },
      { key: 'droite', label: 'Droite (h\u00a0; p\u00a0; b)', kind: 'value', text: tripleText(core, R) },
      { key: 'ML', label: 'M de gauche', kind: 'matrix', caption: 'M = B·P·H, lignes = axes de l’avion de gauche', cells: cells(c.ML) },
      { key: 'MR', label: 'M de droite', kind: 'matrix', caption: 'M = B·P·H, lignes = axes de l’avion de droite', cells: cells(c.MR) },
      {
        key: 'ecart',
        label: 'Angle entre les deux orientations',
        kind: 'value',
        text: `${deg(core.degrees(c.angle))}${NBSP}: ${same ? 'même orientation' : 'orientations différentes'}`,
      },
      {
        key: 'det',
        label: 'Déterminant des axes, à gauche',
        kind: 'value',
        text: `${fr(c.det, 4, { fixed: true })}${NBSP}: ${
          locked ? 'cap et roulis confondus, un degré de liberté perdu' : 'trois axes indépendants'
        }`,
      },
      lostReadout(state, c, locked, core),
    ];
  },

  describe(state, core) {
    const [L, R] = triples(state, core);
    const c = model.compute(state, core);
    return (
      `Repère main gauche du cours, y vers le haut, z vers l’avant. Deux jeux de trois anneaux de cardan portant chacun l’avion${NBSP}: ` +
      `à gauche ${tripleText(core, L)}${isLocked(core, L) ? ', bloqué' : ''}, à droite ${tripleText(core, R)}${isLocked(core, R) ? ', bloqué' : ''}${NBSP}; ` +
      `l’angle entre les deux orientations vaut ${deg(core.degrees(c.angle))}.`
    );
  },

  poster(state, core) {
    let body = '';
    triples(state, core).forEach((e, side) => {
      const project = view3d(core, { scale: 48, cx: 160 + 320 * side, cy: 150 });
      body += axes3d(project, 2.9);
      ringQuaternions(core, e).forEach((q, i) => {
        const flat = ringPoints(core, q, i, 48);
        const pts = [];
        for (let k = 0; k < flat.length; k += 3) pts.push(project([flat[k], flat[k + 1], flat[k + 2]]));
        // segments, not a polyline: the axis classes fill what they draw
        for (let k = 1; k < pts.length; k++) body += line(pts[k - 1], pts[k], `axis ${RING_CLASS[i]}`);
      });
      body += planeSvg(core, ringQuaternions(core, e)[2], project);
      body += text([160 + 320 * side - 60, 290], `${side ? 'droite' : 'gauche'} ${tripleText(core, e)}`);
    });
    return svgDocument(640, 300, model.describe(state, core), body);
  },
};

export default model;
