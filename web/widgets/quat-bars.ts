// The four components of a quaternion as bars pinned to a corner of a 3D view, facing the
// camera whatever it looks at: w, x, y, z named below their bars (never colour alone), the
// zero line and the marks ±1. Shared by the views of lesson 09. Draw only: the values come
// from the core through the models.
import {
  BoxGeometry,
  CircleGeometry,
  type Color,
  Group,
  Mesh,
  MeshBasicMaterial,
  type PerspectiveCamera,
  RingGeometry,
  Vector3,
} from 'three';
import { fr } from '../format.mjs';
import { COMPONENTS } from './quaternion-parts.mjs';
import { label, type Palette } from './scene';

/** In front of the camera, where the bars are drawn (world units). */
const DEPTH = 6;

/** Options: `ndc` the corner (normalized device coordinates of the zero line's left end), `unit` a component of 1 in CSS pixels. */
export interface BarsPlace {
  ndc: [number, number];
  unit: number;
  height: number;
  title?: string;
  /** Short names (a phone's view): ±1 for the two identities. */
  short?: boolean;
}

/**
 * A group facing `camera` (its matrices current), its origin at `place.ndc`, DEPTH in front:
 * its x and y are the screen's; `perPixel` is a CSS pixel in its units.
 */
export function pinnedGroup(camera: PerspectiveCamera, place: BarsPlace): { g: Group; perPixel: number } {
  const g = new Group();
  camera.updateMatrixWorld();
  const perPixel = (2 * DEPTH * Math.tan((camera.fov * Math.PI) / 360)) / place.height;
  const forward = camera.getWorldDirection(new Vector3());
  const ray = new Vector3(place.ndc[0], place.ndc[1], 0.5).unproject(camera).sub(camera.position).normalize();
  g.position.copy(camera.position).addScaledVector(ray, DEPTH / ray.dot(forward));
  g.quaternion.copy(camera.quaternion);
  return { g, perPixel };
}

/** A flat box (three.js units), drawn over the scene. */
export function box(w: number, h: number, color: Color): Mesh {
  const m = new Mesh(new BoxGeometry(w, Math.max(h, 1e-4), 1e-3), new MeshBasicMaterial({ color, depthTest: false }));
  m.renderOrder = 9;
  return m;
}

/**
 * The bars of `q` ([w, x, y, z]), as a group pinned in front of `camera` (its matrices current):
 * w in the accent colour, x, y, z in their axes' colours; each named and valued in French.
 */
export function quatBars(q: ArrayLike<number>, p: Palette, camera: PerspectiveCamera, place: BarsPlace): Group {
  // the last bar and its value stay inside the view: the group moves left if the view is narrow
  const reach = 2.25 * place.unit + 24 * (1 + (p.weight - 1) * 0.3);
  const right = 1 - (2 * reach) / (camera.aspect * place.height);
  const { g, perPixel } = pinnedGroup(camera, { ...place, ndc: [Math.min(place.ndc[0], right), place.ndc[1]] });
  const u = place.unit * perPixel;
  const colors = [p.accent, p.axisX, p.axisY, p.axisZ];
  const step = 0.75 * u;
  const width = 0.45 * u;
  const text = 16 * perPixel * (1 + (p.weight - 1) * 0.3);
  const line = box(4 * step, 0.012 * u * p.weight + perPixel, p.text);
  line.position.set(2 * step - step / 2, 0, 0);
  g.add(line);
  for (const s of [1, -1]) {
    const tick = box(4 * step, perPixel, p.muted);
    tick.position.set(2 * step - step / 2, s * u, 0);
    g.add(tick);
    const mark = label(s > 0 ? '1' : '−1', p.muted, text * 0.8);
    mark.center.set(1, 0.5);
    mark.position.set(-step / 2 - 2 * perPixel, s * u, 0);
    g.add(mark);
  }
  Array.from(q).forEach((v, i) => {
    const c = Math.max(-1.25, Math.min(1.25, v));
    const bar = box(width, Math.abs(c) * u, colors[i]);
    bar.position.set(i * step, (c * u) / 2, 0);
    g.add(bar);
    const name = label(COMPONENTS[i], p.text, text);
    name.position.set(i * step, -u - text * 1.7, 0);
    g.add(name);
    const value = label(fr(v, 2, { fixed: true }), p.text, text * 0.8);
    value.position.set(i * step, c >= 0 ? c * u + text * 0.6 : c * u - text * 0.6, 0);
    g.add(value);
  });
  if (place.title) {
    const t = label(place.title, p.text, text);
    t.center.set(0, 0.5);
    t.position.set(-step / 2, u + text * 1.6, 0);
    g.add(t);
  }
  return g;
}

/**
 * The circle of a quaternion's point (w ; sin(θ/2)) on the plane of [1 (0 0 0)] and
 * [0 n̂], pinned like the bars: its centre at `place.ndc`, radius `place.unit` CSS pixels; the
 * run of the point so far (`run`, flat [w, s, 0, …] from the core), the point, and the two
 * identities [1 (0 0 0)] and [−1 (0 0 0)] named.
 */
export function quatCircle(
  run: ArrayLike<number>,
  point: [number, number],
  p: Palette,
  camera: PerspectiveCamera,
  place: BarsPlace,
): Group {
  const { g, perPixel } = pinnedGroup(camera, place);
  const u = place.unit * perPixel;
  const text = 15 * perPixel * (1 + (p.weight - 1) * 0.3);
  const thin = (0.6 + 0.6 * p.weight) * perPixel;
  const ring = new Mesh(new RingGeometry(u - thin, u + thin, 96), new MeshBasicMaterial({ color: p.muted, depthTest: false }));
  ring.renderOrder = 9;
  g.add(ring);
  const axis = box(2.3 * u, thin * 1.2, p.muted);
  g.add(axis);
  for (let i = 0; i + 5 < run.length; i += 3) {
    const a = new Vector3(run[i] * u, run[i + 1] * u, 0);
    const b = new Vector3(run[i + 3] * u, run[i + 4] * u, 0);
    const d = b.clone().sub(a);
    if (d.lengthSq() === 0) continue;
    const piece = box(2.6 * thin, d.length() + thin, p.accent2);
    piece.position.copy(a).add(b).multiplyScalar(0.5);
    piece.rotation.z = Math.atan2(d.y, d.x) - Math.PI / 2;
    g.add(piece);
  }
  const dot = new Mesh(
    new CircleGeometry(6 * perPixel * Math.sqrt(p.weight), 24),
    new MeshBasicMaterial({ color: p.accent2, depthTest: false }),
  );
  dot.renderOrder = 11;
  dot.position.set(point[0] * u, point[1] * u, 0);
  g.add(dot);
  for (const [x, name, align] of [
    [1, place.short ? '+1' : '[1 (0 0 0)]', 0],
    [-1, place.short ? '−1' : '[−1 (0 0 0)]', 1],
  ] as const) {
    const l = label(name, p.text, text);
    l.center.set(align, 1.2);
    l.position.set(x * u, 0, 0);
    g.add(l);
  }
  const wName = label('w', p.text, text);
  wName.position.set(1.2 * u, text * 0.7, 0);
  const sName = label('sin(θ/2)', p.text, text);
  sName.position.set(0, u + text * 0.8, 0);
  g.add(wName, sName);
  if (place.title) {
    const t = label(place.title, p.text, text);
    t.center.set(0.5, 0.5);
    t.position.set(0, -u - text * 1.1, 0);
    g.add(t);
  }
  return g;
}
