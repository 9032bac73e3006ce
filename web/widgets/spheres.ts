// Drawing helpers of the spherical-coordinate widgets (spheriques-jeu, alias-spheriques,
// vecteurs-polaires): paths through points the core computed, dashed segments, dots, a faint
// sphere, titles pinned to a corner of the view, two viewports side by side. Draw only: every
// position comes from the core, in the course's frame (through `at`) or in the math frame
// (through `atZUp` of scene.ts).
import {
  type Camera,
  CatmullRomCurve3,
  type Color,
  Group,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  type PerspectiveCamera,
  type Scene,
  SphereGeometry,
  Sprite,
  TubeGeometry,
  Vector3,
  type WebGLRenderer,
} from 'three';
import { MAX_PIECES, at, atZUp, disposeScene, label, segment } from './scene';

/** Flat [x, y, z, …] course points at their three.js positions. */
export function coursePoints(flat: ArrayLike<number>): Vector3[] {
  const out: Vector3[] = [];
  for (let i = 0; i + 2 < flat.length; i += 3) out.push(at([flat[i], flat[i + 1], flat[i + 2]]));
  return out;
}

/** Flat [X, Y, Z, …] math-frame points at their three.js positions. */
export function mathPoints(flat: ArrayLike<number>): Vector3[] {
  const out: Vector3[] = [];
  for (let i = 0; i + 2 < flat.length; i += 3) out.push(atZUp([flat[i], flat[i + 1], flat[i + 2]]));
  return out;
}

/** A tube through three.js points: a line that keeps its width on any screen and on a projector. */
export function path(points: Vector3[], color: Color, radius: number, opacity = 1): Mesh {
  const distinct = points.filter((q, i) => i === 0 || q.distanceToSquared(points[i - 1]) > 1e-12);
  const material = new MeshLambertMaterial({ color, transparent: opacity < 1, opacity, depthWrite: opacity === 1 });
  if (distinct.length < 2) return new Mesh(undefined, material);
  const curve = new CatmullRomCurve3(distinct, false, 'centripetal');
  return new Mesh(new TubeGeometry(curve, Math.max(8, distinct.length * 2), radius, 6), material);
}

/** A dashed segment from a to b (three.js points): pieces of `on`, gaps of `on` × 0.8. */
export function dashed(a: Vector3, b: Vector3, color: Color, radius: number, on = 0.12, opacity = 1): Group {
  const g = new Group();
  const material = new MeshBasicMaterial({ color, transparent: opacity < 1, opacity });
  const len = a.distanceTo(b);
  if (!Number.isFinite(len)) return g;
  // at most MAX_PIECES dashes, however long the line (their length grows instead)
  const piece = Math.max(on, len / (1.8 * MAX_PIECES));
  for (let s = 0; s < len; s += piece * 1.8) {
    g.add(segment(a.clone().lerp(b, s / len), a.clone().lerp(b, Math.min(len, s + piece) / len), radius, material));
  }
  return g;
}

/** A ball at a three.js point. */
export function dot(position: Vector3, color: Color, size = 0.09, opacity = 1): Mesh {
  const m = new Mesh(new SphereGeometry(size, 18, 12), new MeshLambertMaterial({ color, transparent: opacity < 1, opacity }));
  m.position.copy(position);
  return m;
}

/** How much to enlarge the names on a small view (a phone): 1 from 480 CSS pixels wide, up to 1,8. */
export function narrowGrow(width: number): number {
  return Math.min(1.8, Math.max(1, 480 / Math.max(width, 1)));
}

/**
 * A text label pinned to a place of the view: `ndc` in normalized device coordinates (−1 … 1),
 * anchored by its left edge (`align` 0) or its right edge (1), at `depth` in front of the
 * camera (its height is in world units at that depth). The camera's matrices must be current.
 */
export function pinned(text: string, color: Color, camera: PerspectiveCamera, ndc: [number, number], height = 0.3, align = 0, depth = 6) {
  const l = label(text, color, height);
  l.center.set(align, 0.5);
  camera.updateMatrixWorld();
  const forward = camera.getWorldDirection(new Vector3());
  const ray = new Vector3(ndc[0], ndc[1], 0.5).unproject(camera).sub(camera.position).normalize();
  l.position.copy(camera.position).addScaledVector(ray, depth / ray.dot(forward));
  return l;
}

/** A name beside a three.js point, `away` further from the origin; `grow` enlarges it (projector). */
export function nameAt(layer: Group, text: string, color: Color, position: Vector3, grow = 1, away = 0.3): void {
  const l = label(text, color, 0.32 * grow);
  const out = position.clone();
  const len = out.length();
  if (len > 1e-9) out.multiplyScalar((len + away) / len);
  l.position.copy(out);
  layer.add(l);
}

/** A group that replaces its children at every render, freeing the old ones. */
export class Layer extends Group {
  reset(): this {
    for (const c of [...this.children]) {
      this.remove(c);
      disposeScene(c);
    }
    return this;
  }
}

/**
 * Renders `scenes` side by side (left to right) in the canvas of `width × height` CSS pixels,
 * each with `camera` (its aspect set for one part), a thin separator between them.
 */
export function sideBySide(
  renderer: WebGLRenderer,
  scenes: Scene[],
  camera: PerspectiveCamera,
  width: number,
  height: number,
  separator: Color,
  background: Color,
): void {
  const part = width / scenes.length;
  renderer.setScissorTest(true);
  scenes.forEach((scene, i) => {
    renderer.setViewport(i * part, 0, part, height);
    renderer.setScissor(i * part, 0, part, height);
    renderer.setClearColor(background);
    renderer.render(scene, camera as Camera);
    if (i > 0) {
      renderer.setScissor(i * part - 1, 0, 2, height);
      renderer.setClearColor(separator);
      renderer.clear(true, false, false);
    }
  });
  renderer.setClearColor(background);
  renderer.setScissorTest(false);
  renderer.setViewport(0, 0, width, height);
}

/**
 * How far to move the camera back so that a point at distance `r` from the origin stays in a
 * view framed for `framed`: 1 up to `framed`, then r / framed (a cube of ±3 reaches r ≈ 5,2).
 */
export function framing(r: number, framed = 3): number {
  return Math.max(1, r / framed);
}

/**
 * Sets every label (sprite) under `group` to `k` times the size it was made with: the names
 * keep their size on screen when the camera moves back by `k`.
 */
export function scaleLabels(group: Group, k: number): void {
  group.traverse((o) => {
    if (!(o instanceof Sprite)) return;
    if (!o.userData.baseScale) o.userData.baseScale = o.scale.clone();
    o.scale.copy(o.userData.baseScale).multiplyScalar(k);
  });
}

/** Draws a label over everything else (no depth test): a name that the axes must not hide. */
export function onTop(l: Sprite): void {
  l.material.depthTest = false;
  l.renderOrder = 10;
}

/**
 * Where to put the name of a point at three.js `position`: `away` further from the origin as
 * seen on screen (across the camera's line of sight), or below the point when it stands
 * almost in line with the origin (a point behind the origin would have its name on the axes).
 */
export function clearOf(position: Vector3, camera: Camera, away: number): Vector3 {
  const forward = camera.getWorldDirection(new Vector3());
  const across = position.clone().addScaledVector(forward, -position.dot(forward));
  const down = new Vector3(0, -1, 0).applyQuaternion(camera.quaternion);
  const dir = across.length() > 0.3 * position.length() && across.length() > 1e-6 ? across.normalize() : down;
  return position.clone().addScaledVector(dir, away);
}
