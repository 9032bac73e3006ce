// @ts-check
// orientation-direction: an arrow and the plane side by side, both pointing along the
// direction (h ; p) of the course's game frame (left-handed, y up, z forward), both twisted by
// the same angle b about their own axis (a bank). The arrow does not change (a direction:
// 2 numbers), the plane does (an orientation: 3 numbers). Every number from the core.
import { frDeg, frTuple } from '../format.mjs';
import { flatPolyline, quatOfDegrees, twistArc } from './orientations.mjs';
import { planeOutline, planeSvg } from './plane.mjs';
import { axes3d, circle, line, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ h: number, p: number, b: number }} S  heading, pitch, twist (bank) in degrees */

/** The arrow's length, and where the twist arc rides on the axis (course units). */
export const ARROW = 2.4;
export const TWIST = { radius: 0.75, along: 1.4 };

const deg = (/** @type {number} */ x) => frDeg(x, 0);
const tuple = (/** @type {ArrayLike<number>} */ v) => frTuple(v, 4, { fixed: true });
const X = new Float64Array([1, 0, 0]);
const Y = new Float64Array([0, 1, 0]);
const Z = new Float64Array([0, 0, 1]);

/**
 * The orientation (h ; p ; b) and what it does: the arrow's tip (the image of +z: the twist
 * does not move it), the same tip untwisted, and the plane's three axes (rows of M).
 * @param {S} state
 * @param {Core} core
 */
function solve(state, core) {
  const q = quatOfDegrees(core, state.h, state.p, state.b);
  const untwisted = quatOfDegrees(core, state.h, state.p, 0);
  return {
    q,
    untwisted,
    tip: core.quatRotateVector(q, Z),
    tip0: core.quatRotateVector(untwisted, Z),
    wing: core.quatRotateVector(q, X),
    back: core.quatRotateVector(q, Y),
    wing0: core.quatRotateVector(untwisted, X),
  };
}

/** @type {import('./types').Model<S, { q: Float64Array, tip: Float64Array, wing: Float64Array, back: Float64Array, turn: number }>} */
const model = {
  id: 'orientation-direction',
  title: 'Une direction ou une orientation\u00a0: la flèche et l’avion',
  fields: {
    h: { kind: 'range', label: 'h, cap de la direction (autour de y)', min: -180, max: 180, step: 1, default: 30, unit: 'deg' },
    p: { kind: 'range', label: 'p, tangage de la direction (positif vers le bas)', min: -90, max: 90, step: 1, default: -20, unit: 'deg' },
    b: { kind: 'range', label: 'b, torsion autour de l’axe propre (roulis)', min: -180, max: 180, step: 1, default: 60, unit: 'deg' },
  },
  groups: [
    { legend: 'La direction commune (2 nombres)', keys: ['h', 'p'] },
    { legend: 'La torsion (le 3ᵉ nombre)', keys: ['b'] },
  ],
  actions: [
    {
      id: 'tordre',
      label: 'Tordre d’un tour complet (b de −180° à 180°)',
      timeline: [{ ms: 4000, state: { b: [-180, 180] }, steps: [0, 0.25, 0.5, 0.75, 1] }],
      done: () => 'Un tour complet de torsion\u00a0: la flèche n’a jamais changé, l’avion a fait un tour sur lui-même.',
    },
    { id: 'sans-torsion', label: 'Torsion nulle', reset: true, patch: () => ({ b: 0 }) },
  ],
  layout: 'wide',

  compute(state, core) {
    const s = solve(state, core);
    // the angle the twist turned the plane by: the one between the twisted and untwisted orientations
    return { q: s.q, tip: s.tip, wing: s.wing, back: s.back, turn: core.quatAngle(s.q, s.untwisted) };
  },

  readouts(state, core) {
    const s = solve(state, core);
    const turn = core.quatAngle(s.q, s.untwisted);
    const moved = tuple(s.wing) !== tuple(s.wing0);
    return [
      { key: 'fleche', label: 'Flèche, tordue de b\u00a0: sa pointe', kind: 'value', text: tuple(s.tip) },
      { key: 'fleche0', label: 'La même flèche sans torsion (b = 0°)', kind: 'value', text: tuple(s.tip0) },
      { key: 'nez', label: 'Avion\u00a0: le nez (axe z′, ligne 3 de M)', kind: 'value', text: tuple(s.tip) },
      { key: 'aile', label: 'Avion\u00a0: l’aile droite (axe x′, ligne 1 de M)', kind: 'value', text: tuple(s.wing) },
      { key: 'dos', label: 'Avion\u00a0: le dos (axe y′, ligne 2 de M)', kind: 'value', text: tuple(s.back) },
      {
        key: 'torsion',
        label: 'Ce que change la torsion',
        kind: 'value',
        text: moved
          ? `la flèche, rien\u00a0; l’avion a tourné de ${frDeg(core.degrees(turn), 1)} autour de son nez`
          : 'rien, ni pour la flèche ni pour l’avion (b = 0°)',
      },
      {
        key: 'nombres',
        label: 'Nombres nécessaires',
        kind: 'value',
        text: `flèche\u00a0: 2, (h\u00a0; p) = (${deg(state.h)}\u00a0; ${deg(state.p)})\u00a0; avion\u00a0: 3, (h\u00a0; p\u00a0; b) = (${deg(state.h)}\u00a0; ${deg(state.p)}\u00a0; ${deg(state.b)})`,
      },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    return (
      `Repère main gauche, y vers le haut, z vers l’avant. À gauche, une flèche pointée vers ${tuple(s.tip)} (cap ${deg(state.h)}, tangage ${deg(state.p)}) ` +
      `et tordue de ${deg(state.b)} autour d’elle-même\u00a0: elle reste identique à la flèche sans torsion. ` +
      `À droite, l’avion dont le nez suit la même direction, tourné de ${deg(state.b)} autour de son nez\u00a0: son aile droite pointe vers ${tuple(s.wing)}, ` +
      `alors que sans torsion elle pointerait vers ${tuple(s.wing0)}, position dessinée en transparence.`
    );
  },

  poster(state, core) {
    const s = solve(state, core);
    let body = '';
    const arcFlat = twistArc(core, state.h, state.p, state.b, TWIST.radius, TWIST.along);
    for (const dx of [0, 340]) {
      const project = view3d(core, { scale: 58, cx: 170 + dx, cy: 170 });
      body += axes3d(project, 1.8);
      body += flatPolyline(project, arcFlat, 'arc');
      if (dx === 0) {
        const o = project([0, 0, 0]);
        const tip = project(Array.from(s.tip, (v) => v * ARROW));
        body += line(o, tip, 'radius') + circle(tip, 5, 'point');
        body += text([tip[0] + 8, tip[1] - 8], 'flèche');
        body += text([12, 22], 'Flèche\u00a0: 2 nombres (h\u00a0; p)');
      } else {
        body += planeSvg(core, s.untwisted, project, 'plane ghost') + planeSvg(core, s.q, project);
        const nose = planeOutline(core, s.q, project).nose;
        body += text([nose[0] + 6, nose[1] - 6], 'nez');
        body += text([352, 22], 'Avion\u00a0: 3 nombres (h\u00a0; p\u00a0; b)');
      }
      const end = project(arcFlat.slice(-3));
      if (Math.abs(state.b) >= 10) body += text([end[0] + 6, end[1] + 14], 'b');
    }
    body += text([12, 318], 'Repère main gauche, y vers le haut, z vers l’avant', 'label');
    return svgDocument(
      680,
      330,
      `La flèche et l’avion pointés vers (h\u00a0; p) = (${deg(state.h)}\u00a0; ${deg(state.p)}), tordus de b = ${deg(state.b)}\u00a0: la flèche ne change pas, l’avion si`,
      body,
    );
  },
};

/** The twist arc of a state (course points), for the view; `whole`: the full circle of every twist. */
export const twistOf = (/** @type {S} */ state, /** @type {Core} */ core, whole = false) =>
  twistArc(core, state.h, state.p, whole ? 360 : state.b, TWIST.radius, TWIST.along);

/** The orientations of the view: twisted and untwisted. */
export const orientationsOf = (/** @type {S} */ state, /** @type {Core} */ core) => {
  const s = solve(state, core);
  return { q: s.q, untwisted: s.untwisted };
};

export default model;
