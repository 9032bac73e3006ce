// @ts-check
// nlerp: slerp and nlerp played side by side between the same two orientations, the angular
// speed of each against t, and both batches timed in the page on request. All from the core.
import { fr, frQuat } from '../format.mjs';
import { CURVE_SAMPLES, plotGeometry, samples, speeds, stepAt, timeBoth, timingText } from './nlerp-curves.mjs';
import { angleField as angle, ends } from './orientation-pair.mjs';
import { PLANE, planeOutline, planeSvg } from './plane.mjs';
import { axes3d, circle, line, polyline, svgDocument, text, view3d } from './svg.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ h0: number, p0: number, b0: number, h1: number, p1: number, b1: number, t: number, echantillons: '1000' | '10000' | '100000' }} S  angles in degrees */

/** A quaternion with exactly 4 decimals. */
const quat = (/** @type {ArrayLike<number>} */ q) => frQuat(q, 4, { fixed: true });
const deg = (/** @type {number} */ x) => `${fr(x, 2, { fixed: true })}°`;
const speed = (/** @type {number} */ x) => `${fr(x, 1, { fixed: true })}° par unité de t`;

/** Below this rotation (radians) from q0 to q1 there is no motion to compare. */
const STILL = 1e-9;

/** @type {import('./types').Model<S, { q0: Float64Array, q1: Float64Array, rotation: number, qs: Float64Array, qn: Float64Array, turnedS: number, turnedN: number, gap: number, speedS: number, speedN: number, minN: number, maxN: number }>} */
const model = {
  id: 'nlerp',
  title: 'Nlerp et slerp côte à côte',
  fields: {
    h0: angle('h₀', 0),
    p0: angle('p₀', 0, -90, 90),
    b0: angle('b₀', 0),
    h1: angle('h₁', 160),
    p1: angle('p₁', 0, -90, 90),
    b1: angle('b₁', 0),
    t: { kind: 'range', label: 't', min: 0, max: 1, step: 0.01, default: 0.25, unit: '' },
    echantillons: {
      kind: 'choice',
      label: 'Échantillons chronométrés',
      values: ['1000', '10000', '100000'],
      labels: { 1000: fr(1000, 0), 10000: fr(10000, 0), 100000: fr(100000, 0) },
      default: '100000',
    },
  },
  groups: [
    { legend: 'Orientation de départ q₀', keys: ['h0', 'p0', 'b0'] },
    { legend: 'Orientation d’arrivée q₁', keys: ['h1', 'p1', 'b1'] },
  ],
  actions: [
    {
      id: 'animer',
      label: 'Lancer l’animation (t de 0 à 1)',
      timeline: [{ ms: 4000, state: { t: [0, 1] }, steps: [0, 0.25, 0.5, 0.75, 1] }],
    },
    {
      id: 'chronometrer',
      label: 'Chronométrer slerp et nlerp',
      measure: (state, core) => timingText(timeBoth(state, core, Number(state.echantillons))),
    },
  ],
  layout: 'wide',

  /**
   * Both interpolations at t, the rotation each has done from q0 (quatAngle), the angle between
   * them, and the angular speeds on the step [t, t + 0,01] (degrees per unit of t).
   */
  compute(state, core) {
    const [q0, q1] = ends(state, core);
    const qs = core.slerp(q0, q1, state.t);
    const qn = core.nlerp(q0, q1, state.t);
    const v = speeds(state, core);
    const k = stepAt(state.t);
    return {
      q0,
      q1,
      rotation: core.degrees(core.quatAngle(q0, q1)),
      qs,
      qn,
      turnedS: core.degrees(core.quatAngle(q0, qs)),
      turnedN: core.degrees(core.quatAngle(q0, qn)),
      gap: core.degrees(core.quatAngle(qs, qn)),
      speedS: v.slerp[k],
      speedN: v.nlerp[k],
      minN: Math.min(...v.nlerp),
      maxN: Math.max(...v.nlerp),
    };
  },

  readouts(state, core) {
    const c = model.compute(state, core);
    const k = stepAt(state.t);
    const step = `de t = ${fr(k / (CURVE_SAMPLES - 1), 2, { fixed: true })} à ${fr((k + 1) / (CURVE_SAMPLES - 1), 2, { fixed: true })}`;
    const still = core.radians(c.rotation) < STILL;
    return [
      { key: 'q0', label: 'q₀', kind: 'value', text: quat(c.q0) },
      { key: 'q1', label: 'q₁', kind: 'value', text: quat(c.q1) },
      { key: 'rotation', label: 'Rotation de q₀ à q₁', kind: 'value', text: deg(c.rotation) },
      { key: 'qs', label: `slerp(q₀, q₁, ${fr(state.t, 2, { fixed: true })})`, kind: 'value', text: quat(c.qs) },
      { key: 'qn', label: `nlerp(q₀, q₁, ${fr(state.t, 2, { fixed: true })})`, kind: 'value', text: quat(c.qn) },
      { key: 'turnedS', label: 'Rotation déjà faite par slerp', kind: 'value', text: deg(c.turnedS) },
      { key: 'turnedN', label: 'Rotation déjà faite par nlerp', kind: 'value', text: deg(c.turnedN) },
      { key: 'gap', label: 'Écart entre les deux avions', kind: 'value', text: deg(c.gap) },
      { key: 'speedS', label: `Vitesse de slerp, ${step}`, kind: 'value', text: speed(c.speedS) },
      { key: 'speedN', label: `Vitesse de nlerp, ${step}`, kind: 'value', text: speed(c.speedN) },
      {
        key: 'range',
        label: 'Vitesse de nlerp, de la plus lente à la plus rapide',
        kind: 'value',
        text: still
          ? 'sans objet\u00a0: q₀ et q₁ donnent la même orientation'
          : `de ${speed(c.minN)} à ${speed(c.maxN)} (rapport ${fr(c.maxN / c.minN, 3, { fixed: true })})`,
      },
    ];
  },

  describe(state) {
    return (
      `Repère main gauche, y vers le haut, z vers l’avant. Deux avions entre les mêmes orientations q₀ et q₁, représentées en transparence\u00a0: ` +
      `à gauche slerp, à droite nlerp, à t = ${fr(state.t, 2)}. Les perles sur le chemin du nez marquent t de 0 à 1 par pas de 0,1. ` +
      'Le graphique donne la vitesse angulaire de chacun en fonction de t\u00a0: constante pour slerp, plus grande au milieu pour nlerp.'
    );
  },

  poster(state, core) {
    const [q0, q1] = ends(state, core);
    const W = 560;
    let body = '';
    const sides = /** @type {const} */ ([
      ['slerp', false, 140],
      ['nlerp', true, 420],
    ]);
    for (const [name, normalized, cx] of sides) {
      const project = view3d(core, { scale: 48, cx, cy: 135 });
      body += axes3d(project, 1.4);
      const flat = samples(state, core, normalized, 11);
      const beads = [];
      for (let i = 0; i < 11; i++)
        beads.push(project(core.quatRotateVector(flat.subarray(4 * i, 4 * i + 4), new Float64Array(PLANE.nose))));
      body += polyline(beads, 'trail') + beads.map((b) => circle(b, 3, 'dot')).join('');
      const q = normalized ? core.nlerp(q0, q1, state.t) : core.slerp(q0, q1, state.t);
      body += planeSvg(core, q0, project, 'plane ghost') + planeSvg(core, q1, project, 'plane ghost') + planeSvg(core, q, project, 'plane');
      const nose = planeOutline(core, q, project).nose;
      body += text([nose[0] + 6, nose[1] - 8], name);
      body += text([cx - 40, 28], name === 'slerp' ? 'slerp (à gauche)' : 'nlerp (à droite)');
    }
    // the speed plot, under both
    const g = plotGeometry(speeds(state, core), state.t);
    const box = { x0: 70, x1: W - 20, y0: 440, y1: 290 };
    const px = (/** @type {number[]} */ p) => [box.x0 + p[0] * (box.x1 - box.x0), box.y0 + p[1] * (box.y1 - box.y0)];
    body += polyline([px([0, 0]), px([1, 0]), px([1, 1]), px([0, 1]), px([0, 0])], 'axis');
    for (const tk of g.ticks.x) body += text([px([tk.at, 0])[0] - 10, box.y0 + 18], tk.text);
    for (const tk of g.ticks.y) body += line(px([0, tk.at]), px([1, tk.at]), 'grid') + text([8, px([0, tk.at])[1] + 4], tk.text);
    body += polyline(g.curves[0].points.map(px), 'trail') + polyline(g.curves[1].points.map(px), 'curve');
    body += line(px([g.t, 0]), px([g.t, 1]), 'guide');
    // slerp's name under its flat line in the middle, where nlerp runs above it; nlerp's above its peak
    const flat = px([0.5, g.curves[0].points[0][1]]);
    const peak = px(g.curves[1].points[g.curves[1].points.length >> 1]);
    body += text([flat[0] - 50, flat[1] + 16], 'slerp, constante') + text([peak[0] - 90, peak[1] - 8], 'nlerp, plus rapide au milieu');
    body += text([box.x0, box.y1 - 10], 'vitesse angulaire (° par unité de t) en fonction de t');
    body += text([10, 475], 'Repère main gauche, y vers le haut, z vers l’avant');
    return svgDocument(W, 490, `Slerp et nlerp à t = ${fr(state.t, 2)} entre les mêmes orientations, et leur vitesse angulaire`, body);
  },
};

export default model;
