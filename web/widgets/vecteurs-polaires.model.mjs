// @ts-check
// vecteurs-polaires: a vector given by its length and its direction, against its Cartesian
// components. In the plane: length L and angle θ from the x axis (counterclockwise), then
// (x ; y) = (L cos θ ; L sin θ). In space, the course's game frame (left-handed, y up, z
// forward): length L, heading h and pitch p (positive down), then (x ; y ; z) =
// (L cos p sin h ; −L sin p ; L cos p cos h). Every number from the core.
import { fr, frDeg, frTuple } from '../format.mjs';
import { hpArcs } from './game-frame.mjs';
import { AXIS_DASH, axes3d, circle, line, polyline, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ dim: 'plan' | 'espace', L: number, theta: number, h: number, p: number }} S  angles in degrees */

/**
 * The vector of the state, in the course's frame [x, y, z] (z = 0 in the plane).
 * @param {S} state
 * @param {Core} core
 */
export function vector(state, core) {
  if (state.dim === 'plan') {
    const [x, y] = core.polarToCartesian(state.L, core.radians(state.theta));
    return new Float64Array([x, y, 0]);
  }
  return core.sphericalHpToCartesian(state.L, core.radians(state.h), core.radians(state.p));
}

/**
 * The path of the components, tip to tail: along x, then (in space) along z, then along y.
 * Course points [from, to] for each axis present.
 * @param {S} state
 * @param {ArrayLike<number>} v
 */
export function componentSteps(state, v) {
  const [x, y, z] = [v[0], v[1], v[2]];
  if (state.dim === 'plan') {
    return /** @type {const} */ ([
      ['x', [0, 0, 0], [x, 0, 0]],
      ['y', [x, 0, 0], [x, y, 0]],
    ]);
  }
  return /** @type {const} */ ([
    ['x', [0, 0, 0], [x, 0, 0]],
    ['z', [x, 0, 0], [x, 0, z]],
    ['y', [x, 0, z], [x, y, z]],
  ]);
}

const deg = (/** @type {Core} */ core, /** @type {number} */ rad) => frDeg(core.degrees(rad), 1);

/** @type {import('./types').Model<S, { x: number, y: number, z: number, L: number }>} */
const model = {
  id: 'vecteurs-polaires',
  title: 'Un vecteur\u00a0: longueur et direction, ou composantes',
  fields: {
    dim: {
      kind: 'choice',
      label: 'Où est le vecteur\u00a0?',
      values: ['plan', 'espace'],
      labels: { plan: 'dans le plan (L\u00a0; θ)', espace: 'dans l’espace (L\u00a0; h\u00a0; p)' },
      default: 'espace',
    },
    L: { kind: 'range', label: 'L, longueur', min: 0, max: 4, step: 0.1, default: 3, unit: '' },
    theta: { kind: 'range', label: 'θ, angle depuis l’axe des x (plan)', min: -180, max: 180, step: 1, default: 30, unit: 'deg' },
    h: { kind: 'range', label: 'h, cap (espace)', min: -180, max: 180, step: 1, default: 40, unit: 'deg' },
    p: { kind: 'range', label: 'p, tangage, positif vers le bas (espace)', min: -90, max: 90, step: 1, default: -25, unit: 'deg' },
  },

  compute(state, core) {
    const v = vector(state, core);
    return { x: v[0], y: v[1], z: v[2], L: state.L };
  },

  readouts(state, core) {
    const v = vector(state, core);
    const plane = state.dim === 'plan';
    const back = plane ? core.cartesianToPolar(v[0], v[1]) : core.cartesianToSphericalHp(v[0], v[1], v[2]);
    return [
      {
        key: 'formules',
        label: 'Formules',
        kind: 'value',
        text: plane ? 'x = L cos θ, y = L sin θ' : 'x = L cos p sin h, y = −L sin p, z = L cos p cos h',
      },
      {
        key: 'composantes',
        label: 'Composantes cartésiennes',
        kind: 'value',
        text: frTuple(plane ? v.slice(0, 2) : v, 3, { fixed: true }),
      },
      {
        key: 'retour',
        label: 'Retour à la longueur et à la direction (forme canonique)',
        kind: 'value',
        text: plane
          ? `(${fr(back[0], 3, { fixed: true })}\u00a0; ${deg(core, back[1])})`
          : `(${fr(back[0], 3, { fixed: true })}\u00a0; ${deg(core, back[1])}\u00a0; ${deg(core, back[2])})`,
      },
    ];
  },

  describe(state, core) {
    const v = vector(state, core);
    return state.dim === 'plan'
      ? `Dans le plan, x vers la droite et y vers le haut\u00a0: le vecteur de longueur ${fr(state.L, 2)} à l’angle ${frDeg(state.theta, 0)} a pour composantes ${frTuple(v.slice(0, 2), 3)}, dessinées le long des axes.`
      : `Dans le repère main gauche du cours, y vers le haut et z vers l’avant\u00a0: le vecteur de longueur ${fr(state.L, 2)}, au cap ${frDeg(state.h, 0)} et au tangage ${frDeg(state.p, 0)}, a pour composantes ${frTuple(v, 3)}, dessinées bout à bout le long de x, de z puis de y.`;
  },

  poster(state, core) {
    const plane = state.dim === 'plan';
    const project = view3d(core, plane ? { heading: 0, pitch: 0, scale: 55, cx: 170, cy: 165 } : { scale: 55, cx: 170, cy: 170 });
    const v = vector(state, core);
    let body = axes3d(project, 2.6);
    for (const [name, a, b] of componentSteps(state, v)) {
      const dash = AXIS_DASH[name];
      body += line(project(a), project(b), `axis axis-${name}`).replace(
        '/>',
        dash ? ` stroke-dasharray="${dash}" stroke-linecap="round"/>` : '/>',
      );
    }
    if (!plane) {
      const { heading, pitch } = hpArcs(core, core.radians(state.h), core.radians(state.p), 0.8);
      for (const flat of [heading, pitch]) {
        const pts = [];
        for (let i = 0; i < flat.length; i += 3) pts.push(project([flat[i], flat[i + 1], flat[i + 2]]));
        body += polyline(pts, 'arc');
      }
    }
    const tip = project(v);
    body += line(project([0, 0, 0]), tip, 'radius') + circle(tip, 4, 'point');
    body += text([12, 22], plane ? 'Plan\u00a0: x vers la droite, y vers le haut' : 'Repère main gauche, y vers le haut, z vers l’avant');
    return svgDocument(340, 320, `Le vecteur de longueur ${fr(state.L, 2)} et ses composantes`, body);
  },
};

export default model;
