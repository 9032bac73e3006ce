// @ts-check
// quaternion-avantages: the quaternions' five strengths and four weaknesses, each a one-click
// demonstration run by the core in two panels, the quaternion on the left and the other form on
// the right. A choice field names the demonstration (a button sets it to its telling state), and
// one slider s (0 to 100) drives it: the fraction t of an interpolation, a turn away from the
// pole, an angle, a drift. The readouts say in French what the demonstration shows; every number
// comes from the core (web/core), the operation counts are stated, not timed.
import { fr } from '../format.mjs';
import { agree, num4, quat4, scaled, tuple4 } from './quaternion-products.mjs';
import { PLANE, planeSvg } from './plane.mjs';
import { axes3d, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ demo: string, s: number }} S  the demonstration and its slider (0 to 100) */

/** The demonstrations: id, button label, short name, and the slider value that tells the most. */
export const DEMOS = /** @type {const} */ ([
  ['interpolation', 'Force\u00a0: interpolation lisse', 'interpolation lisse', 50],
  ['cardan', 'Force\u00a0: pas de blocage de cardan', 'pas de blocage', 20],
  ['composition', 'Force\u00a0: composition en un produit', 'composition', 50],
  ['renormalisation', 'Force\u00a0: dérive réparée', 'renormalisation', 60],
  ['stockage', 'Force\u00a0: quatre nombres', 'stockage', 75],
  ['lisibilite', 'Faiblesse\u00a0: illisible', 'illisible', 60],
  ['double', 'Faiblesse\u00a0: q et −q', 'q et −q', 50],
  ['unitaire', 'Faiblesse\u00a0: normaliser avant usage', 'normaliser', 40],
  ['point', 'Faiblesse\u00a0: tourner un point coûte plus', 'un point', 50],
]);

/** The ends of the interpolation demo, in degrees: from the upright orientation to this triple. */
export const TARGET = [120, 60, 150];
/** A fixed orientation for the storage and double-cover demos, heading set by s: (h ; 45° ; 60°). */
const PITCH_BANK = [45, 60];

/** q = h·p·b for angles in degrees. */
const euler = (/** @type {Core} */ core, /** @type {ArrayLike<number>} */ e) =>
  core.eulerToQuaternion(core.radians(e[0]), core.radians(e[1]), core.radians(e[2]));
/** Angles in degrees with one decimal: (120,0° ; 60,0° ; 150,0°). */
const degrees3 = (/** @type {ArrayLike<number>} */ e) => `(${Array.from(e, (x) => `${fr(x, 1, { fixed: true })}°`).join('\u00a0; ')})`;
/** An Euler triple in radians shown in degrees with one decimal. */
const tripleDeg = (/** @type {Core} */ core, /** @type {ArrayLike<number>} */ e) => degrees3(Array.from(e, (x) => core.degrees(x)));
/** An angle in degrees with one decimal: `58,0°`. */
const deg1 = (/** @type {number} */ x) => `${fr(x, 1, { fixed: true })}°`;
/** A heading from s: −180° at 0, 180° at 100. */
const headingOf = (/** @type {number} */ s) => s * 3.6 - 180;
/** The largest |a − b| over the entries of two arrays of core numbers: a comparison, no formula. */
const gap = (/** @type {ArrayLike<number>} */ a, /** @type {ArrayLike<number>} */ b) =>
  Math.max(...Array.from(a, (x, i) => Math.abs(x - b[i])));

/**
 * What a demonstration computes: the two panels' quaternions (and a scale), and its readouts.
 * @typedef {{ left: Float64Array, right: Float64Array, scale: number, titles: [string, string, string, string], rows: [string, string, string][] }} Demo
 * Each demonstration has four rows and a summary, in this order (the readouts' keys r1…r4, bilan).
 */

/** @type {Record<string, (s: number, core: Core) => Demo>} */
const RUN = {
  interpolation(s, core) {
    const t = s / 100;
    const q0 = new Float64Array([1, 0, 0, 0]);
    const q1 = euler(core, TARGET);
    const e1 = new Float64Array(TARGET.map((x) => core.radians(x)));
    const qs = core.slerp(q0, q1, t);
    const eT = core.lerpEuler(new Float64Array(3), e1, t, false);
    const qe = core.eulerToQuaternion(eT[0], eT[1], eT[2]);
    const whole = core.quatAngle(q0, q1);
    const turnedS = core.quatAngle(q0, qs);
    const turnedE = core.quatAngle(q0, qe);
    const share = (/** @type {number} */ a) => `${fr((100 * a) / whole, 1, { fixed: true })}\u00a0% du trajet`;
    return {
      left: qs,
      right: qe,
      scale: 1,
      titles: ['slerp', 'l’arc le plus court, vitesse constante', 'Euler interpolés', 'angle par angle'],
      rows: [
        ['t', 't = s/100', fr(t, 2, { fixed: true })],
        ['total', 'rotation totale, de l’orientation de référence à (120°\u00a0; 60°\u00a0; 150°)', deg1(core.degrees(whole))],
        ['slerp', 'slerp\u00a0: rotation faite depuis le départ', `${deg1(core.degrees(turnedS))}, ${share(turnedS)}`],
        ['euler', 'Euler interpolés\u00a0: rotation faite', `${deg1(core.degrees(turnedE))}, ${share(turnedE)}`],
        [
          'bilan',
          'Ce que montre la démonstration',
          `slerp a fait la fraction t du trajet de ${deg1(core.degrees(whole))}, à vitesse constante\u00a0; les angles d’Euler interpolés ne suivent ni la même vitesse ni le même chemin`,
        ],
      ],
    };
  },
  cardan(s, core) {
    const eps = s / 10;
    const pole = euler(core, [0, 90, 0]);
    // pitch 90°, then a small turn about the world's z axis: « a puis b » is the product b·a
    const q = core.quatMultiply(core.quatFromAxisAngle(new Float64Array([0, 0, 1]), core.radians(eps)), pole);
    const e = core.quaternionToEuler(q);
    return {
      left: q,
      right: core.eulerToQuaternion(e[0], e[1], e[2]),
      scale: 1,
      titles: ['quaternion', 'varie peu, continûment', 'angles d’Euler', 'le cap saute'],
      rows: [
        ['turn', 'Rotation ajoutée autour de z du monde, après un tangage de 90°', deg1(eps)],
        ['q', 'q\u00a0: ses quatre nombres', quat4(q)],
        ['moved', 'écart de q au départ (angle de rotation)', deg1(core.degrees(core.quatAngle(pole, q)))],
        ['e', 'angles d’Euler canoniques (h\u00a0; p\u00a0; b)', tripleDeg(core, e)],
        [
          'bilan',
          'Ce que montre la démonstration',
          eps === 0
            ? 'au pôle, h et b tournent autour du même axe\u00a0: réglez s pour quitter le pôle'
            : 'un petit pas de q fait sauter le cap et le roulis de 0° à ±90°\u00a0: le quaternion ne connaît pas de pôle',
        ],
      ],
    };
  },
  composition(s, core) {
    const tb = s * 1.8;
    const a = core.quatFromAxisAngle(new Float64Array([0, 1, 0]), core.radians(90));
    const b = core.quatFromAxisAngle(new Float64Array([1, 0, 0]), core.radians(tb));
    const ba = core.quatMultiply(b, a);
    const M = core.matrixMultiply(core.quaternionToMatrix(a), core.quaternionToMatrix(b));
    return {
      left: ba,
      right: core.matrixToQuaternion(M),
      scale: 1,
      titles: ['quaternion b·a', '16 multiplications, 12 additions', 'matrice Ma·Mb', '27 multiplications, 18 additions'],
      rows: [
        ['ab', 'a\u00a0: 90° autour de y\u00a0; b\u00a0: autour de x', deg1(tb)],
        ['q', '«\u00a0a puis b\u00a0»\u00a0: le produit b·a', quat4(ba)],
        [
          'M',
          '«\u00a0a puis b\u00a0»\u00a0: Ma·Mb, ligne par ligne',
          Array.from({ length: 3 }, (_, i) => tuple4(M.subarray(3 * i, 3 * i + 3))).join(' '),
        ],
        ['agree', 'écart maximal entre la matrice de b·a et Ma·Mb', fr(gap(core.quaternionToMatrix(ba), M), 4, { fixed: true })],
        [
          'bilan',
          'Ce que montre la démonstration',
          'même orientation\u00a0; le quaternion la compose avec 16 multiplications au lieu de 27, et stocke le résultat en 4 nombres au lieu de 9',
        ],
      ],
    };
  },
  renormalisation(s, core) {
    const drift = s / 1000;
    const q = euler(core, [30, 45, 60]);
    const bad = scaled(core, 1 + drift, q);
    const fixed = core.quatNormalize(bad);
    const M = core.quaternionToMatrix(q);
    const badM = core.matrixMultiply(M, new Float64Array([1 + drift, 0, 0, 0, 1, 0, 0, 0, 1 - drift]));
    return {
      left: fixed,
      right: core.matrixToQuaternion(core.orthonormalize(badM)),
      scale: 1,
      titles: ['quaternion réparé', 'q/‖q‖\u00a0: une division', 'matrice réparée', 'Gram-Schmidt'],
      rows: [
        ['norme', 'norme du quaternion dérivé, puis réparé', `${num4(core.quatNorm(bad))} → ${num4(core.quatNorm(fixed))}`],
        ['angle', 'rotation entre q réparé et q d’origine', `${fr(core.degrees(core.quatAngle(fixed, q)), 2, { fixed: true })}°`],
        ['cout', 'ce que coûte la réparation du quaternion', '4 carrés, 3 additions, une racine carrée, 4 divisions'],
        [
          'matrice',
          'écart à l’orthonormalité de la matrice dérivée, puis réparée',
          `${num4(core.matrixOrthonormalityError(badM))} → ${num4(core.matrixOrthonormalityError(core.orthonormalize(badM)))}`,
        ],
        [
          'bilan',
          'Ce que montre la démonstration',
          'un quaternion dérivé se répare par une division par sa norme, sans changer la rotation\u00a0; une matrice demande une réorthonormalisation, qui choisit quel axe garder',
        ],
      ],
    };
  },
  stockage(s, core) {
    const e = [headingOf(s), ...PITCH_BANK];
    const q = euler(core, e);
    const M = core.quaternionToMatrix(q);
    return {
      left: q,
      right: core.matrixToQuaternion(M),
      scale: 1,
      titles: ['quaternion', '4 nombres', 'matrice', '9 nombres'],
      rows: [
        ['euler', 'angles d’Euler\u00a0: 3 nombres', degrees3(e)],
        ['q', 'quaternion\u00a0: 4 nombres, une contrainte ‖q‖ = 1', quat4(q)],
        ['M', 'matrice\u00a0: 9 nombres, six contraintes MᵀM = I', Array.from(M, num4).join('\u00a0; ')],
        ['octets', 'en nombres flottants de 4 octets', '12 octets, 16 octets, 36 octets'],
        [
          'bilan',
          'Ce que montre la démonstration',
          'la même orientation en 4 nombres au lieu de 9\u00a0: un tiers de plus que les angles d’Euler, moins de la moitié d’une matrice',
        ],
      ],
    };
  },
  lisibilite(s, core) {
    const h = headingOf(s);
    const q = euler(core, [h, 0, 0]);
    const aa = core.quatToAxisAngle(q);
    return {
      left: q,
      right: q,
      scale: 1,
      titles: ['quaternion', '[cos h/2\u00a0; 0\u00a0; sin h/2\u00a0; 0]', 'angles d’Euler', '(h\u00a0; 0°\u00a0; 0°)'],
      rows: [
        ['euler', 'angles d’Euler\u00a0: le cap se lit', degrees3([h, 0, 0])],
        ['q', 'quaternion du même cap', quat4(q)],
        ['quelconque', '(30°\u00a0; 45°\u00a0; 60°) en quaternion', quat4(euler(core, [30, 45, 60]))],
        ['axe', 'ce qu’il faut calculer pour le lire\u00a0: axe et angle', `${tuple4(aa.subarray(0, 3))}, ${deg1(core.degrees(aa[3]))}`],
        [
          'bilan',
          'Ce que montre la démonstration',
          'le cap est un nombre dans le triplet\u00a0; dans q il est caché dans un cosinus et un sinus de sa moitié',
        ],
      ],
    };
  },
  double(s, core) {
    const q = euler(core, [headingOf(s), ...PITCH_BANK]);
    const minus = core.quatNegate(q);
    return {
      left: q,
      right: minus,
      scale: 1,
      titles: ['q', '', '−q', 'la même orientation'],
      rows: [
        ['q', 'q', quat4(q)],
        ['moins', '−q', quat4(minus)],
        ['dot', 'produit scalaire q·(−q)', num4(core.quatDot(q, minus))],
        [
          'matrices',
          'écart maximal entre leurs matrices',
          fr(gap(core.quaternionToMatrix(q), core.quaternionToMatrix(minus)), 4, { fixed: true }),
        ],
        [
          'bilan',
          'Ce que montre la démonstration',
          'deux quaternions opposés pour une seule orientation\u00a0: comparer deux orientations demande de comparer au signe près',
        ],
      ],
    };
  },
  unitaire(s, core) {
    const k = 1 + s / 500;
    const q = euler(core, [30, 0, 0]);
    const bad = scaled(core, k, q);
    const v = new Float64Array(PLANE.nose);
    const star = core.quatMultiply(core.quatMultiply(bad, new Float64Array([0, ...v])), core.quatConjugate(bad));
    const inverse = core.quatRotateVector(bad, v);
    const n = core.quatNorm(bad);
    const length = (/** @type {ArrayLike<number>} */ u) => num4(core.quatNorm(new Float64Array([0, u[0], u[1], u[2]])));
    return {
      left: bad,
      right: bad,
      scale: core.quatDot(bad, bad),
      titles: ['q p q⁻¹', 'la norme s’annule', 'q p q*', 'l’objet grandit de ‖q‖²'],
      rows: [
        ['norme', 'norme de q (non unitaire)', num4(n)],
        ['star', 'nez par q p q* (q* pris pour q⁻¹)', tuple4(star.subarray(1))],
        [
          'longueurs',
          'longueur du nez\u00a0: avant, par q p q⁻¹, par q p q*',
          `${length(v)}\u00a0; ${length(inverse)}\u00a0; ${length(star.subarray(1))}`,
        ],
        ['facteur', 'le facteur ‖q‖²', num4(core.quatDot(bad, bad))],
        [
          'bilan',
          'Ce que montre la démonstration',
          n === 1
            ? 'q est unitaire\u00a0: q* = q⁻¹\u00a0; réglez s pour le faire dériver'
            : 'une formule écrite pour un quaternion unitaire (q* au lieu de q⁻¹) déforme l’objet\u00a0: il faut normaliser avant',
        ],
      ],
    };
  },
  point(s, core) {
    const q = euler(core, [headingOf(s), 30, 0]);
    const M = core.quaternionToMatrix(q);
    const v = new Float64Array(PLANE.nose);
    const byQ = core.quatRotateVector(q, v);
    const byM = core.matrixApply(M, v);
    return {
      left: q,
      right: core.matrixToQuaternion(M),
      scale: 1,
      titles: ['q p q⁻¹', '15 multiplications', 'v·M', '9 multiplications, 6 additions'],
      rows: [
        ['q', 'q', quat4(q)],
        ['byQ', 'nez par q p q⁻¹', tuple4(byQ)],
        ['byM', 'nez par v·M', tuple4(byM)],
        ['agree', 'les deux résultats', agree(byQ, byM, 1e-12) ? 'égaux à 10⁻¹² près' : `écart ${fr(gap(byQ, byM), 4)}`],
        [
          'bilan',
          'Ce que montre la démonstration',
          'même point\u00a0; pour tourner beaucoup de points, on convertit q en matrice une fois, puis 9 multiplications par point',
        ],
      ],
    };
  },
};

/** The demonstration of the state (an unknown id, from a hand-made link, falls back on the first). */
export function runDemo(/** @type {S} */ state, /** @type {Core} */ core) {
  const run = RUN[state.demo] ?? RUN.interpolation;
  return run(Math.min(100, Math.max(0, state.s)), core);
}

/** @type {import('./types').Model<S, { left: Float64Array, right: Float64Array, scale: number }>} */
const model = {
  id: 'quaternion-avantages',
  title: 'Forces et faiblesses des quaternions, en direct',
  fields: {
    demo: {
      kind: 'choice',
      label: 'La démonstration',
      values: DEMOS.map((d) => d[0]),
      labels: Object.fromEntries(DEMOS.map((d) => [d[0], d[2]])),
      default: 'interpolation',
    },
    s: { kind: 'range', label: 's, le réglage de la démonstration, de 0 à 100', min: 0, max: 100, step: 1, default: 50, integer: true },
  },
  actions: [
    ...DEMOS.map(([id, label, , s]) => ({ id, label, patch: () => ({ demo: id, s }) })),
    { id: 'jouer', label: 'Jouer s de 0 à 100', timeline: [{ ms: 3000, state: { s: [0, 100] }, steps: [0, 0.25, 0.5, 0.75, 1] }] },
  ],

  compute(state, core) {
    const { left, right, scale } = runDemo(state, core);
    return { left, right, scale };
  },

  readouts(state, core) {
    // a fixed shape for every demonstration (the page updates its readouts by key): four rows, then the summary
    const rows = runDemo(state, core).rows;
    return rows.map(([, label, text], i) => ({
      key: i === rows.length - 1 ? 'bilan' : `r${i + 1}`,
      label,
      kind: /** @type {const} */ ('value'),
      text,
    }));
  },

  describe(state, core) {
    const d = runDemo(state, core);
    const name = DEMOS.find((x) => x[0] === state.demo)?.[2] ?? DEMOS[0][2];
    return `Démonstration «\u00a0${name}\u00a0»\u00a0: à gauche l’avion tourné par le ${d.titles[0]}, à droite par ${d.titles[2]}. ${d.rows[d.rows.length - 1][2]}.`;
  },

  poster(state, core) {
    const d = runDemo(state, core);
    const left = view3d(core, { scale: 48, cx: 95, cy: 150 });
    const right = view3d(core, { scale: 48, cx: 285, cy: 150 });
    let body = axes3d(left, 1.5) + axes3d(right, 1.5);
    body += planeSvg(core, core.quatNormalize(d.left), left);
    body += planeSvg(core, core.quatNormalize(d.right), right);
    body += text([10, 24], d.titles[0]) + text([200, 24], d.titles[2]);
    body += text([10, 290], 'Repère main gauche, y vers le haut');
    return svgDocument(380, 300, `Démonstration\u00a0: ${d.titles[0]} contre ${d.titles[2]}`, body);
  },
};

export default model;
