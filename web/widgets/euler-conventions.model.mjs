// euler-conventions: heading, pitch, bank in the course's convention (left-handed, h about y,
// p about x, b about z, applied h then p then b), with the matrix M = B·P·H and the
// quaternion q = h·p·b beside, from the core.
import { fr, frDeg, frQuat } from '../format.mjs';
import { PLANE } from './plane.mjs';
import { parseState } from './state.mjs';
import { axes3d, circle, line, polygon, svgDocument, text, view3d } from './svg.mjs';

export const id = 'euler-conventions';
export const title = 'Cap, tangage, roulis : les trois rotations d’Euler';

export const fields = {
  h: { kind: 'number', label: 'h, cap (autour de y)', min: -180, max: 180, step: 1, default: 30, unit: 'deg' },
  p: { kind: 'number', label: 'p, tangage (autour de x)', min: -90, max: 90, step: 1, default: 45, unit: 'deg' },
  b: { kind: 'number', label: 'b, roulis (autour de z)', min: -180, max: 180, step: 1, default: 60, unit: 'deg' },
};

export const parse = (raw) => parseState(fields, raw);

export const actions = [
  { id: 'jouer', label: 'Jouer les trois rotations' },
  { id: 'zero', label: 'Remettre à zéro' },
];

export function describe(state) {
  return `L’avion et ses axes x′, y′, z′ après un cap de ${frDeg(state.h, 0)}, un tangage de ${frDeg(state.p, 0)} et un roulis de ${frDeg(state.b, 0)}, devant les axes x, y, z du monde.`;
}

export function radiansOf(state, core) {
  return [core.radians(state.h), core.radians(state.p), core.radians(state.b)];
}

/** The orientation after the first `stage` rotations, the last one done at fraction s. */
export function partial(state, core, stage, s = 1) {
  const [h, p, b] = radiansOf(state, core);
  const f = (k, a) => (stage > k ? a : stage === k ? core.lerp(0, a, s) : 0);
  return core.eulerToQuaternion(f(0, h), f(1, p), f(2, b));
}

export function readouts(state, core) {
  const [h, p, b] = radiansOf(state, core);
  const m = core.eulerToMatrix(h, p, b);
  const q = core.eulerToQuaternion(h, p, b);
  return [
    { key: 'angles', label: '(h\u00a0; p\u00a0; b)', kind: 'value', text: `(${frDeg(state.h, 0)}\u00a0; ${frDeg(state.p, 0)}\u00a0; ${frDeg(state.b, 0)})` },
    { key: 'M', label: 'M = B·P·H', kind: 'matrix', caption: 'Matrice objet vers monde, lignes = axes de l’objet', cells: Array.from(m, (v) => fr(v, 4, { fixed: true })) },
    { key: 'q', label: 'q = h·p·b', kind: 'value', text: frQuat(q, 4) },
  ];
}

/** The plane's outline rotated by q, projected. */
export function planeOutline(core, q, project) {
  const rot = (v) => project(core.quatRotateVector(q, new Float64Array(v)));
  return {
    wings: PLANE.wings.map(rot),
    fin: PLANE.fin.map(rot),
    nose: rot(PLANE.nose),
    tail: rot(PLANE.tail),
  };
}

export function planeSvg(core, q, project, cls = 'plane') {
  const o = planeOutline(core, q, project);
  return (
    polygon(o.wings, `${cls} wing`) +
    line(o.tail, o.nose, `${cls} body`) +
    polygon(o.fin, `${cls} fin`) +
    circle(o.nose, 4, `${cls} nose`)
  );
}

export function poster(state, core) {
  const project = view3d(core, { scale: 70, cx: 170, cy: 150 });
  const [h, p, b] = radiansOf(state, core);
  const q = core.eulerToQuaternion(h, p, b);
  let body = axes3d(project, 1.7);
  body += planeSvg(core, q, project);
  const nose = planeOutline(core, q, project).nose;
  body += text([nose[0] + 6, nose[1] - 6], 'nez');
  return svgDocument(
    340,
    300,
    `L’avion orienté par h = ${frDeg(state.h, 0)}, p = ${frDeg(state.p, 0)}, b = ${frDeg(state.b, 0)}`,
    body,
  );
}
