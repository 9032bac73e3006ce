// @ts-check
// usages-polaires: two everyday uses of 3D polar coordinates side by side.
// - An orbit camera, as games drive it: it looks at a target T with a heading h and a pitch p
//   (the course's convention: left-handed, y up, p > 0 looks down) from a distance d. It looks
//   along u(h ; p) = sphericalHpToCartesian(1, h, p), so it stands at C = T − d·u(h ; p).
// - A globe (right-handed, z up through the North Pole, x towards latitude 0 and longitude 0):
//   a point at a latitude and a longitude, at sphericalToCartesian(R, longitude, 90° − latitude).
import { fr, frTuple } from '../format.mjs';
import { circle, line, polygon, polyline, svgDocument, text, view3d } from './svg.mjs';
import { arc, projectZUp } from './zup.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {{ h: number, p: number, d: number, lat: number, lon: number }} S  angles in degrees */

/** The camera's target, course frame: the origin, the centre of the middle box. */
export const TARGET = /** @type {const} */ ([0, 0, 0]);

/** The height of the ground (course frame): the boxes stand on it. */
export const GROUND = -0.5;

/** The Earth's mean radius, in kilometres. */
export const EARTH_KM = 6371;

/** The boxes of the little scene (course frame): centre and size. */
export const BOXES = /** @type {const} */ ([
  { c: [0, 0, 0], s: [1, 1, 1] },
  { c: [2, -0.15, 1.2], s: [0.7, 0.7, 0.7] },
  { c: [-1.6, 0.1, -1.4], s: [0.8, 1.2, 0.8] },
]);

/** The camera frame's state from the model's: C, the direction u of the gaze, and the target. */
export function orbit(/** @type {S} */ state, /** @type {Core} */ core) {
  const u = core.sphericalHpToCartesian(state.d, core.radians(state.h), core.radians(state.p));
  const C = TARGET.map((t, i) => t - u[i]);
  return { C, u };
}

/** The globe's point: on the unit sphere, and in kilometres. */
export function globe(/** @type {S} */ state, /** @type {Core} */ core) {
  const unit = core.sphericalToCartesian(1, core.radians(state.lon), core.radians(90 - state.lat));
  const km = core.sphericalToCartesian(EARTH_KM, core.radians(state.lon), core.radians(90 - state.lat));
  return { unit, km };
}

const deg0 = (/** @type {number} */ x) => `${fr(x, 1)}°`;

/** @type {import('./types').Model<S, { C: Float64Array, G: Float64Array }>} */
const model = {
  id: 'usages-polaires',
  title: 'Une caméra orbitale et un globe\u00a0: deux usages des coordonnées polaires en 3D',
  layout: 'wide',
  fields: {
    h: { kind: 'range', label: 'h, cap de la caméra', min: -180, max: 180, step: 1, default: 30, unit: 'deg' },
    p: {
      kind: 'range',
      label: 'p, tangage de la caméra (positif\u00a0: elle regarde vers le bas)',
      // −3° at least: the camera stays above the ground (y = −0,5) at every distance up to 9,
      // since C is at the height d sin p above T and 9 sin 3° ≈ 0,47
      min: -3,
      max: 85,
      step: 1,
      default: 30,
      unit: 'deg',
    },
    d: { kind: 'range', label: 'd, distance à la cible T', min: 2, max: 9, step: 0.1, default: 6, unit: '' },
    lat: { kind: 'range', label: 'Latitude (positive au nord)', min: -90, max: 90, step: 0.1, default: 48.9, unit: 'deg' },
    lon: { kind: 'range', label: 'Longitude (positive à l’est)', min: -180, max: 180, step: 0.1, default: 2.4, unit: 'deg' },
  },
  groups: [
    { legend: 'La caméra orbitale (repère du cours, main gauche, y vers le haut)', keys: ['h', 'p', 'd'] },
    { legend: 'Le point du globe (main droite, z vers le pôle Nord)', keys: ['lat', 'lon'] },
  ],

  compute(state, core) {
    return { C: Float64Array.from(orbit(state, core).C), G: globe(state, core).km };
  },

  readouts(state, core) {
    const { C, G } = model.compute(state, core);
    return [
      { key: 'camera', label: 'Caméra C = T − d·u(h\u00a0; p)', kind: 'value', text: frTuple(C, 3, { fixed: true }) },
      { key: 'target', label: 'Cible T', kind: 'value', text: frTuple(TARGET, 0) },
      {
        key: 'globe',
        label: `Point du globe (x\u00a0; y\u00a0; z), en km (R = ${fr(EARTH_KM, 0)} km)`,
        kind: 'value',
        text: frTuple(G, 0),
      },
      { key: 'latlon', label: '(latitude\u00a0; longitude)', kind: 'value', text: `(${deg0(state.lat)}\u00a0; ${deg0(state.lon)})` },
    ];
  },

  describe(state, core) {
    const { C, G } = model.compute(state, core);
    return `À gauche, une caméra orbitale de cap ${deg0(state.h)} et de tangage ${deg0(state.p)} regarde la cible T depuis la distance ${fr(state.d, 1)}\u00a0: elle est en ${frTuple(C, 2)} (repère du cours, main gauche, y vers le haut)\u00a0; en dessous, ce qu’elle voit. À droite, un globe (main droite, z vers le pôle Nord) porte le point de latitude ${deg0(state.lat)} et de longitude ${deg0(state.lon)}, en ${frTuple(G, 0)} km.`;
  },

  poster(state, core) {
    // left: the scene from above and aside, the camera and its line of sight
    const L = view3d(core, { heading: -30, pitch: 35, scale: 17, cx: 120, cy: 170 });
    const { C } = orbit(state, core);
    let body = '';
    for (let k = -4; k <= 4; k++) {
      body += line(L([k, GROUND, -4]), L([k, GROUND, 4]), 'grid');
      body += line(L([-4, GROUND, k]), L([4, GROUND, k]), 'grid');
    }
    for (const b of BOXES) {
      const [x, y, z] = b.c;
      const [sx, sy, sz] = b.s.map((s) => s / 2);
      body += polygon(
        [L([x - sx, y + sy, z - sz]), L([x + sx, y + sy, z - sz]), L([x + sx, y + sy, z + sz]), L([x - sx, y + sy, z + sz])],
        'plane',
      );
      body += line(L([x - sx, y - sy, z - sz]), L([x - sx, y + sy, z - sz]), 'plane');
      body += line(L([x + sx, y - sy, z - sz]), L([x + sx, y + sy, z - sz]), 'plane');
    }
    body += line(L(C), L(TARGET), 'trail');
    body += circle(L(TARGET), 4, 'pole');
    body += circle(L(C), 6, 'point');
    body += text([L(C)[0] + 8, L(C)[1] - 6], 'caméra C');
    body += text([L(TARGET)[0] + 6, L(TARGET)[1] + 14], 'T');
    body += text([8, 16], 'Caméra orbitale\u00a0: main gauche, y vers le haut');
    // right: the globe, its equator and prime meridian, the point
    const G = projectZUp(core, { scale: 80, cx: 370, cy: 160 });
    const { unit } = globe(state, core);
    // the globe's outline: the unit sphere seen from afar is a disc of radius `scale`
    body += circle(G([0, 0, 0]), 80, 'grid').replace('/>', ' fill="none"/>');
    body += polyline(arc(core, (s) => core.sphericalToCartesian(1, s, Math.PI / 2), -Math.PI, Math.PI, 48).map(G), 'grid');
    body += polyline(arc(core, (s) => core.sphericalToCartesian(1, 0, s), 0, Math.PI, 32).map(G), 'grid');
    body += polyline(arc(core, (s) => core.sphericalToCartesian(1, core.radians(state.lon), s), 0, Math.PI, 32).map(G), 'trail');
    body += line(G([0, 0, 0]), G([0, 0, 1.35]), 'axis axis-z');
    body += text(G([0, 0, 1.45]), 'z (pôle Nord)', 'label axis-label axis-z');
    body += circle(G(unit), 6, 'point');
    body += text([300, 16], 'Globe\u00a0: main droite, z vers le haut');
    return svgDocument(
      480,
      300,
      `Une caméra orbitale de cap ${deg0(state.h)} et de tangage ${deg0(state.p)} autour de la cible T, et un globe avec le point de latitude ${deg0(state.lat)} et de longitude ${deg0(state.lon)}`,
      body,
    );
  },
};

export default model;
