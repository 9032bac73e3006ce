// @ts-check
// quaternion-norme-conjugue: a quaternion q = k·[cos(θ/2) ; sin(θ/2) n̂] of norm k, its
// conjugate q*, its inverse q⁻¹ = q*/‖q‖² and the deck's q*/‖q‖; the one chosen, r, is applied
// after q (the product r q), and the plane is drawn by the sandwich v ↦ m v m* of what is
// applied, m = q or r q: a unit m turns the plane, a non-unit one also scales it by ‖m‖².
// Only the true inverse brings the plane back to the start whatever k. Every number from the core.
import { fr, frQuat } from '../format.mjs';
import { PLANE, outlineSvg, planeOutlineBy, planeSvg } from './plane.mjs';
import { axisField, barsSvg, chosenAxis, componentsTable } from './quaternion-parts.mjs';
import { axes3d, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ axe: import('./quaternion-parts.mjs').AxisChoice, theta: number, k: number, inverse: 'inverse' | 'conjugue' | 'diaporama', etape: 'q' | 'retour' }} S  θ in degrees */

const quat = (/** @type {ArrayLike<number>} */ q) => frQuat(q, 4, { fixed: true });
const IDENTITY = new Float64Array([1, 0, 0, 0]);
/** Closer than this to [1 (0 0 0)] (on each component's dot) counts as the identity. */
const SAME = 1e-9;

/** The names of the three candidates for the inverse, as the widget and the lesson write them. */
export const CANDIDATES = /** @type {const} */ ({
  inverse: 'q⁻¹ = q*/‖q‖²',
  conjugue: 'q*, le conjugué seul',
  diaporama: 'q*/‖q‖, la formule du diaporama',
});

/**
 * The image of the course point v by the sandwich m v m* (m any quaternion): turned by m and
 * scaled by ‖m‖²; through the core's products.
 * @param {Core} core
 * @param {Float64Array} m
 * @param {ArrayLike<number>} v
 */
export function sandwich(core, m, v) {
  const p = core.quatMultiply(core.quatMultiply(m, new Float64Array([0, v[0], v[1], v[2]])), core.quatConjugate(m));
  return p.subarray(1);
}

/**
 * q, its conjugate, its inverse, the chosen candidate r, the product r q, and m, the
 * quaternion applied at this step, with the scale ‖m‖² it gives the plane.
 * @param {S} state
 * @param {Core} core
 */
export function solve(state, core) {
  const n = chosenAxis(core, state.axe);
  const unit = core.quatFromAxisAngle(n, core.radians(state.theta));
  const q = core.quatMultiply(new Float64Array([state.k, 0, 0, 0]), unit);
  const conj = core.quatConjugate(q);
  const inv = core.quatInverse(q);
  const deck = core.quatNormalize(conj);
  const r = state.inverse === 'conjugue' ? conj : state.inverse === 'diaporama' ? deck : inv;
  const product = core.quatMultiply(r, q);
  const m = state.etape === 'retour' ? product : q;
  const scale = core.quatNorm(core.quatMultiply(m, core.quatConjugate(m)));
  return {
    n,
    q,
    conj,
    inv,
    deck,
    r,
    product,
    m,
    scale,
    back: core.quatDot(product, IDENTITY) > 1 - SAME && core.quatNorm(product) < 1 + SAME,
  };
}

/** @type {import('./types').Model<S, { q: Float64Array, inv: Float64Array, product: Float64Array, norm: number, scale: number }>} */
const model = {
  id: 'quaternion-norme-conjugue',
  title: 'Norme, conjugué et inverse d’un quaternion',
  fields: {
    axe: axisField('oblique'),
    theta: { kind: 'range', label: 'θ, angle de la rotation', min: -180, max: 180, step: 1, default: 100, unit: 'deg' },
    k: { kind: 'range', label: '‖q‖, la norme de q', min: 0.5, max: 1.5, step: 0.05, default: 1.25, unit: '' },
    inverse: {
      kind: 'choice',
      label: 'Quaternion r appliqué après q',
      values: Object.keys(CANDIDATES),
      labels: { ...CANDIDATES },
      default: 'inverse',
    },
    etape: {
      kind: 'choice',
      label: 'Ce que montre l’avion opaque',
      values: ['q', 'retour'],
      labels: { q: 'q seul', retour: 'q, puis r\u00a0: le produit r q' },
      default: 'retour',
    },
  },
  actions: [
    { id: 'unitaire', label: 'Rendre q unitaire (‖q‖ = 1)', patch: () => ({ k: 1 }) },
    { id: 'diaporama', label: 'Essayer la formule du diaporama', patch: () => ({ inverse: 'diaporama', etape: 'retour' }) },
  ],

  compute(state, core) {
    const s = solve(state, core);
    return { q: s.q, inv: s.inv, product: s.product, norm: core.quatNorm(s.q), scale: s.scale };
  },

  readouts(state, core) {
    const s = solve(state, core);
    return [
      componentsTable(
        'candidats',
        'q, son conjugué q*, son inverse q⁻¹ = q*/‖q‖² et la formule du diaporama q*/‖q‖',
        [
          ['q', s.q],
          ['q*', s.conj],
          ['q⁻¹', s.inv],
          ['q*/‖q‖', s.deck],
        ],
        state.inverse === 'conjugue' ? 1 : state.inverse === 'diaporama' ? 3 : 2,
      ),
      { key: 'norme', label: '‖q‖', kind: 'value', text: fr(core.quatNorm(s.q), 4, { fixed: true }) },
      { key: 'norme2', label: '‖q‖² = q · q', kind: 'value', text: fr(core.quatDot(s.q, s.q), 4, { fixed: true }) },
      {
        key: 'produit',
        label: 'r q, r appliqué après q',
        kind: 'value',
        text: s.back
          ? `${quat(s.product)}\u00a0: l’identité, retour au départ`
          : `${quat(s.product)}\u00a0: faux, ce n’est pas [1 (0 0 0)]`,
        flag: s.back ? '' : 'faux',
      },
      {
        key: 'echelle',
        label: 'Taille de l’avion opaque (‖m‖², m le quaternion appliqué)',
        kind: 'value',
        text: `× ${fr(s.scale, 4, { fixed: true })}`,
      },
    ];
  },

  describe(state, core) {
    const s = solve(state, core);
    const what = state.etape === 'retour' ? `q puis ${CANDIDATES[state.inverse]}` : 'q seul';
    return (
      `Repère main gauche, y vers le haut, z vers l’avant. En transparence, l’avion dans l’orientation de référence\u00a0; ` +
      `l’avion opaque montre ${what}, agrandi ${fr(s.scale, 2)} fois. ${s.back ? 'Il est revenu au départ.' : ''}`
    );
  },

  poster(state, core) {
    const s = solve(state, core);
    const project = view3d(core, { scale: 44, cx: 170, cy: 170 });
    let body = axes3d(project, 1.7);
    body += planeSvg(core, IDENTITY, project, 'plane ghost');
    body += outlineSvg(
      planeOutlineBy((v) => sandwich(core, s.m, v), project),
      s.back || state.etape === 'q' ? 'plane' : 'plane faux',
    );
    const nose = project(sandwich(core, s.m, PLANE.nose));
    body += text([nose[0] + 6, nose[1] + 14], state.etape === 'retour' ? 'r q' : 'q');
    body += barsSvg(s.m, 340, 130, 50);
    body += text([12, 312], 'Repère main gauche, y vers le haut, z vers l’avant');
    return svgDocument(460, 320, `L’avion après ${state.etape === 'retour' ? 'q puis r' : 'q'}, agrandi ${fr(s.scale, 2)} fois`, body);
  },
};

export default model;
