// @ts-check
// euler-conventions: heading, pitch, bank in the course's convention (left-handed, h about y,
// p about x, b about z, applied h then p then b), with the matrix M = B·P·H and the
// quaternion q = h·p·b beside, from the core; and the convention switcher (euler-systems.mjs):
// the same orientation's three numbers in three.js, glam, Unity and Blender.
import { fr, frDeg, frQuat } from '../format.mjs';
import { withConventions } from './euler-systems.mjs';
import { planeOutline, planeSvg } from './plane.mjs';
import { axes3d, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ h: number, p: number, b: number, systeme?: string, ordre?: string }} S  heading, pitch, bank in degrees; the convention read */

/** (h, p, b) in radians. */
export function radiansOf(/** @type {S} */ state, /** @type {Core} */ core) {
  return /** @type {[number, number, number]} */ ([state.h, state.p, state.b].map((d) => core.radians(d)));
}

/**
 * The orientation after the first `stage` rotations (0, 1 or 2 done), the next one done at
 * fraction s ∈ [0, 1]: q = h·p·b with the later angles still 0.
 * @param {S} state
 * @param {Core} core
 * @param {number} stage
 */
export function partial(state, core, stage, s = 1) {
  const [h, p, b] = radiansOf(state, core);
  const f = (/** @type {number} */ k, /** @type {number} */ a) => (stage > k ? a : stage === k ? core.lerp(0, a, s) : 0);
  return core.eulerToQuaternion(f(0, h), f(1, p), f(2, b));
}

const deg = (/** @type {number} */ x) => frDeg(x, 0);

/**
 * The stretch of the animation that plays rotation `stage` (0 heading, 1 pitch, 2 bank).
 * @param {0 | 1 | 2} stage
 * @param {string} text  its status line, `@` standing for the angle
 * @returns {import('./types').Segment<S>}
 */
const rotation = (stage, text) => ({
  ms: 1300,
  pose: { stage: [stage, stage], s: [0, 1] },
  status: (s) => text.replace('@', deg([s.h, s.p, s.b][stage])),
});

/** @type {import('./types').Model<S, { h: number, p: number, b: number, M: Float64Array, q: Float64Array }>} */
const model = {
  id: 'euler-conventions',
  title: 'Cap, tangage, roulis\u00a0: les trois rotations d’Euler',
  fields: {
    h: { kind: 'range', label: 'h, cap (autour de y)', min: -180, max: 180, step: 1, default: 30, unit: 'deg' },
    p: { kind: 'range', label: 'p, tangage (autour de x)', min: -90, max: 90, step: 1, default: 45, unit: 'deg' },
    b: { kind: 'range', label: 'b, roulis (autour de z)', min: -180, max: 180, step: 1, default: 60, unit: 'deg' },
  },
  actions: [
    {
      id: 'jouer',
      label: 'Jouer les trois rotations',
      timeline: [
        rotation(0, 'Étape 1 sur 3\u00a0: cap h = @, autour de l’axe y.'),
        rotation(1, 'Étape 2 sur 3\u00a0: tangage p = @, autour du nouvel axe x′ de l’avion.'),
        rotation(2, 'Étape 3 sur 3\u00a0: roulis b = @, autour du nouvel axe z′ de l’avion.'),
      ],
      done: () => 'Les trois rotations sont faites\u00a0: c’est l’orientation (h\u00a0; p\u00a0; b).',
    },
    { id: 'zero', label: 'Remettre à zéro', reset: true, patch: () => ({ h: 0, p: 0, b: 0 }) },
  ],

  compute(state, core) {
    const [h, p, b] = radiansOf(state, core);
    return { h, p, b, M: core.eulerToMatrix(h, p, b), q: core.eulerToQuaternion(h, p, b) };
  },

  readouts(state, core) {
    const { M, q } = model.compute(state, core);
    return [
      {
        key: 'angles',
        label: '(h\u00a0; p\u00a0; b)',
        kind: 'value',
        text: `(${deg(state.h)}\u00a0; ${deg(state.p)}\u00a0; ${deg(state.b)})`,
      },
      {
        key: 'M',
        label: 'M = B·P·H',
        kind: 'matrix',
        caption: 'Matrice objet vers monde, lignes = axes de l’objet',
        cells: Array.from(M, (v) => fr(v, 4, { fixed: true })),
      },
      { key: 'q', label: 'q = h·p·b', kind: 'value', text: frQuat(q, 4, { fixed: true }) },
    ];
  },

  describe(state) {
    return `L’avion et ses axes x′, y′, z′ après un cap de ${deg(state.h)}, un tangage de ${deg(state.p)} et un roulis de ${deg(state.b)}, devant les axes x, y, z du monde.`;
  },

  poster(state, core) {
    const project = view3d(core, { scale: 70, cx: 170, cy: 150 });
    const q = model.compute(state, core).q;
    let body = axes3d(project, 1.7);
    body += planeSvg(core, q, project);
    const nose = planeOutline(core, q, project).nose;
    body += text([nose[0] + 6, nose[1] - 6], 'nez');
    return svgDocument(340, 300, `L’avion orienté par h = ${deg(state.h)}, p = ${deg(state.p)}, b = ${deg(state.b)}`, body);
  },
};

export default withConventions(model, (state, core) => model.compute(state, core).M);
