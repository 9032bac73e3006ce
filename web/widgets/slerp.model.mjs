// slerp: two orientations q0 and q1 (given by Euler angles), the orientation slerp(q0, q1, t)
// between them, the path of the nose, the short or the long way. All from the core.
import { fr, frDeg, frQuat } from '../format.mjs';
import { planeOutline, planeSvg } from './euler-conventions.model.mjs';
import { parseState } from './state.mjs';
import { axes3d, polyline, svgDocument, text, view3d } from './svg.mjs';
import { PLANE } from './plane.mjs';

export const id = 'slerp';
export const title = 'Slerp entre deux orientations';

const angle = (label, def, min = -180, max = 180) => ({ kind: 'number', label, min, max, step: 1, default: def, unit: 'deg' });

export const fields = {
  h0: angle('h₀', 0),
  p0: angle('p₀', 0, -90, 90),
  b0: angle('b₀', 0),
  h1: angle('h₁', 150),
  p1: angle('p₁', -30, -90, 90),
  b1: angle('b₁', 60),
  t: { kind: 'number', label: 't', min: 0, max: 1, step: 0.01, default: 0.35, unit: '' },
  way: { kind: 'choice', label: 'Chemin', values: ['court', 'long'], labels: { court: 'le plus court', long: 'le plus long' }, default: 'court' },
};

export const parse = (raw) => parseState(fields, raw);

export const groups = [
  { legend: 'Orientation de départ q₀', keys: ['h0', 'p0', 'b0'] },
  { legend: 'Orientation d’arrivée q₁', keys: ['h1', 'p1', 'b1'] },
];

export const actions = [{ id: 'animer', label: 'Lancer l’animation (t de 0 à 1)' }];

export const layout = 'wide';

export function describe(state) {
  return `L’avion à t = ${fr(state.t, 2)} sur le chemin ${state.way === 'long' ? 'le plus long' : 'le plus court'} entre l’orientation de départ et celle d’arrivée, représentées en transparence\u00a0; la ligne pointillée suit le nez.`;
}

export function ends(state, core) {
  const r = (x) => core.radians(x);
  return [
    core.eulerToQuaternion(r(state.h0), r(state.p0), r(state.b0)),
    core.eulerToQuaternion(r(state.h1), r(state.p1), r(state.b1)),
  ];
}

export function at(state, core, t = state.t) {
  const [q0, q1] = ends(state, core);
  return state.way === 'long' ? core.slerpLong(q0, q1, t) : core.slerp(q0, q1, t);
}

/** The nose's path, n points (course frame), with the core's batch forms. */
export function nosePath(state, core, n = 64) {
  const [q0, q1] = ends(state, core);
  const samples = new core.Float64Buffer(4 * n);
  const points = new core.Float64Buffer(3 * n);
  try {
    core.slerpSamplesInto(q0, q1, state.way === 'long', samples);
    core.rotateVectorInto(samples, new Float64Array(PLANE.nose), points);
    return readBuffer(core, points);
  } finally {
    samples.free();
    points.free();
  }
}

/** Copies a buffer out of the wasm memory. */
function readBuffer(core, buf) {
  return Float64Array.from(new Float64Array(core.memory.buffer, buf.ptr, buf.length));
}

export function readouts(state, core) {
  const [q0, q1] = ends(state, core);
  const q = at(state, core);
  return [
    { key: 'q0', label: 'q₀', kind: 'value', text: frQuat(q0, 4) },
    { key: 'q1', label: 'q₁', kind: 'value', text: frQuat(q1, 4) },
    { key: 'dot', label: 'q₀ · q₁', kind: 'value', text: fr(core.quatDot(q0, q1), 4) },
    { key: 'angle', label: 'Rotation de q₀ à q₁', kind: 'value', text: frDeg(core.degrees(core.quatAngle(q0, q1)), 1) },
    { key: 't', label: 't', kind: 'value', text: fr(state.t, 2) },
    { key: 'q', label: `slerp(q₀, q₁, t)`, kind: 'value', text: frQuat(q, 4) },
  ];
}

export function poster(state, core) {
  const project = view3d(core, { scale: 62, cx: 170, cy: 150 });
  const [q0, q1] = ends(state, core);
  let body = axes3d(project, 1.7);
  const path = nosePath(state, core, 48);
  const pts = [];
  for (let i = 0; i < path.length; i += 3) pts.push(project([path[i], path[i + 1], path[i + 2]]));
  body += polyline(pts, 'trail');
  body += planeSvg(core, q0, project, 'plane ghost');
  body += planeSvg(core, q1, project, 'plane ghost');
  body += planeSvg(core, at(state, core), project, 'plane');
  const n0 = planeOutline(core, q0, project).nose;
  const n1 = planeOutline(core, q1, project).nose;
  body += text([n0[0] + 6, n0[1] + 14], 'q₀') + text([n1[0] + 6, n1[1] + 14], 'q₁');
  return svgDocument(340, 300, `L’avion à t = ${fr(state.t, 2)} entre les orientations q₀ et q₁, et le chemin de son nez`, body);
}
