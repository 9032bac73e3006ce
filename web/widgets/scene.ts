// Scene helpers shared by every widget: the renderer, the course's left-handed frame drawn in
// three.js's right-handed one (the course's (x, y, z) is drawn at (x, y, −z); rotations go
// through the core's toThreeQuaternion), labelled axes, a grid, a plane with an obvious nose,
// lines and text labels. three.js only draws: every position and orientation comes from the
// core.
import {
  BufferAttribute,
  BufferGeometry,
  BoxGeometry,
  CatmullRomCurve3,
  TubeGeometry,
  CanvasTexture,
  CylinderGeometry,
  Color,
  ConeGeometry,
  DirectionalLight,
  DoubleSide,
  EdgesGeometry,
  GridHelper,
  Group,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  type OrthographicCamera,
  MeshBasicMaterial,
  MeshLambertMaterial,
  type Object3D,
  PerspectiveCamera,
  Quaternion,
  type Scene,
  SphereGeometry,
  Sprite,
  SpriteMaterial,
  SRGBColorSpace,
  Vector3,
  WebGLRenderer,
} from 'three';
import type { Core } from '../core/index';
import { PLANE } from './plane.mjs';

export type Palette = Record<
  'bg' | 'text' | 'muted' | 'axisX' | 'axisY' | 'axisZ' | 'plane' | 'planeFill' | 'accent' | 'accent2' | 'grid',
  Color
> & {
  /**
   * How thick lines are drawn: 1 in the reading themes (thin GL lines), more in the projector
   * theme (`--line-weight`, web/styles/projector.css), where every line becomes a mesh: WebGL
   * ignores a line's width.
   */
  weight: number;
};

/** The theme's colours and line weight, read from the CSS variables of the figure. */
export function palette(el: Element): Palette {
  const cs = getComputedStyle(el);
  const c = (name: string) => new Color(cs.getPropertyValue(name).trim() || '#888');
  const weight = Number.parseFloat(cs.getPropertyValue('--line-weight'));
  return {
    weight: Number.isFinite(weight) ? Math.min(4, Math.max(1, weight)) : 1,
    bg: c('--bg'),
    text: c('--text'),
    muted: c('--muted'),
    axisX: c('--axis-x'),
    axisY: c('--axis-y'),
    axisZ: c('--axis-z'),
    plane: c('--plane'),
    planeFill: c('--plane-fill'),
    accent: c('--accent'),
    accent2: c('--accent-2'),
    grid: c('--grid'),
  };
}

/** Throws when WebGL is unavailable; the caller shows the French fallback. */
export function createRenderer(canvas: HTMLCanvasElement): WebGLRenderer {
  const renderer = new WebGLRenderer({ canvas, antialias: true, powerPreference: 'low-power' });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.outputColorSpace = SRGBColorSpace;
  return renderer;
}

/** A course point [x, y, z] at its three.js position (x, y, −z). */
export function at(v: ArrayLike<number>): Vector3 {
  return new Vector3(v[0], v[1], -v[2]);
}

/**
 * A point of a right-handed frame with z up (the mathematicians' convention of the cylindrical
 * and spherical coordinates: x = r sin φ cos θ, y = r sin φ sin θ, z = r cos φ) at its three.js
 * position. three.js is right-handed too, but with y up: the same hand, other axes, so the
 * change is a rotation of the axes for display only, (x, y, z) → (x, z, −y): z up becomes
 * three.js's up, and y goes into the screen. No mirror: a counterclockwise turn about z seen
 * from above stays counterclockwise. (The course's left-handed frame goes through `at()`.)
 */
export function atZUp(v: ArrayLike<number>): Vector3 {
  return new Vector3(v[0], v[2], -v[1]);
}

/**
 * Fits an orthographic camera to a w × h view so that the square [−half, half]² stays whole:
 * the longer side of the view shows more of the plane, never less.
 */
export function fitOrtho(camera: OrthographicCamera, half: number, w: number, h: number): void {
  const a = w / h;
  if (a >= 1) Object.assign(camera, { left: -half * a, right: half * a, top: half, bottom: -half });
  else Object.assign(camera, { left: -half, right: half, top: half / a, bottom: -half / a });
  camera.updateProjectionMatrix();
}

/** Sets an object's orientation from a course quaternion [w, x, y, z], through the core. */
export function orient(core: Core, object: Object3D, q: Float64Array): void {
  const [x, y, z, w] = core.toThreeQuaternion(q);
  object.quaternion.set(x, y, z, w);
}

/**
 * A camera placed and oriented by the core: heading and pitch (degrees) in the course's
 * convention, looking at `target` (course frame) from `distance`.
 */
export function courseCamera(
  core: Core,
  heading: number,
  pitch: number,
  distance: number,
  target: [number, number, number] = [0, 0, 0],
  fov = 40,
): PerspectiveCamera {
  const camera = new PerspectiveCamera(fov, 1, 0.1, 100);
  const q = core.eulerToQuaternion(core.radians(heading), core.radians(pitch), 0);
  const [x, y, z, w] = core.toThreeQuaternion(q);
  camera.quaternion.copy(new Quaternion(x, y, z, w));
  camera.position.copy(at(target).add(at(core.quatRotateVector(q, new Float64Array([0, 0, -distance])))));
  return camera;
}

export function lights(scene: Scene): void {
  scene.add(new HemisphereLight(0xffffff, 0x667788, 2.2));
  const sun = new DirectionalLight(0xffffff, 1.4);
  sun.position.set(2, 4, 3);
  scene.add(sun);
}

/** A text label that always faces the camera. */
export function label(text: string, color: Color, height = 0.28): Sprite {
  const canvas = document.createElement('canvas');
  const px = 64;
  const ctx = canvas.getContext('2d')!;
  ctx.font = `700 ${px}px system-ui, sans-serif`;
  const w = Math.ceil(ctx.measureText(text).width) + 16;
  canvas.width = w;
  canvas.height = px + 16;
  ctx.font = `700 ${px}px system-ui, sans-serif`;
  ctx.fillStyle = `#${color.getHexString()}`;
  ctx.textBaseline = 'middle';
  ctx.fillText(text, 8, canvas.height / 2);
  const texture = new CanvasTexture(canvas);
  texture.colorSpace = SRGBColorSpace;
  const sprite = new Sprite(new SpriteMaterial({ map: texture, depthTest: false, transparent: true }));
  sprite.scale.set((height * w) / canvas.height, height, 1);
  sprite.renderOrder = 10;
  return sprite;
}

/** How an axis is drawn besides its colour and name: x solid, y dashed, z dotted (as the posters, svg.mjs). */
export type Dash = 'solid' | 'dashed' | 'dotted';

const UP = new Vector3(0, 1, 0);

/** A cylinder from a to b (three.js coordinates): a line that keeps its width on any screen. */
export function segment(a: Vector3, b: Vector3, radius: number, material: MeshBasicMaterial | MeshLambertMaterial): Mesh {
  const d = b.clone().sub(a);
  const m = new Mesh(new CylinderGeometry(radius, radius, Math.max(d.length(), 1e-6), 8), material);
  m.position.copy(a).add(b).multiplyScalar(0.5);
  if (d.lengthSq() > 0) m.quaternion.setFromUnitVectors(UP, d.normalize());
  return m;
}

/** The most pieces a dashed or dotted line is drawn with, however long it is. */
export const MAX_PIECES = 400;

/** The shaft of an arrow from the origin to `end`: solid, dashed (long pieces) or dotted (beads). */
function shaft(end: Vector3, radius: number, material: MeshLambertMaterial, dash: Dash): Group {
  const g = new Group();
  const len = end.length();
  const dir = end.clone().normalize();
  const point = (s: number) => dir.clone().multiplyScalar(s);
  if (dash === 'solid') {
    g.add(segment(point(0), point(len), radius, material));
    return g;
  }
  // pieces sized from the radius, so that the pattern reads at every thickness; at most
  // MAX_PIECES of them (a link's 10⁶-long row made millions and froze the page)
  if (!Number.isFinite(len)) return g;
  const stretch = Math.max(1, len / (MAX_PIECES * (dash === 'dashed' ? 1.7 * Math.max(0.1, 5 * radius) : Math.max(0.07, 5 * radius))));
  const on = dash === 'dashed' ? Math.max(0.1, 5 * radius) * stretch : 0;
  const period = dash === 'dashed' ? on * 1.7 : Math.max(0.07, 5 * radius) * stretch;
  const bead = new SphereGeometry(radius * 1.5, 10, 8);
  for (let s = 0; s < len; s += period) {
    if (dash === 'dashed') g.add(segment(point(s), point(Math.min(len, s + on)), radius, material));
    else {
      const m = new Mesh(bead, material);
      m.position.copy(point(s + period / 2));
      g.add(m);
    }
  }
  return g;
}

/**
 * An arrow from the origin along a course direction, with its name at the tip; `weight` (the
 * palette's) thickens it, `dash` tells it apart from the others without colour.
 */
export function arrow(
  dir: ArrayLike<number>,
  length: number,
  color: Color,
  name?: string,
  labelColor?: Color,
  { weight = 1, dash = 'solid' as Dash } = {},
): Group {
  const g = new Group();
  const end = at(dir).multiplyScalar(length);
  const material = new MeshLambertMaterial({ color });
  g.add(shaft(end.clone().multiplyScalar(0.86), 0.012 * length * weight, material, dash));
  const cone = new Mesh(new ConeGeometry(0.045 * length * Math.sqrt(weight), 0.14 * length, 16), material);
  cone.position.copy(end.clone().multiplyScalar(0.92));
  cone.quaternion.setFromUnitVectors(new Vector3(0, 1, 0), end.clone().normalize());
  g.add(cone);
  if (name) {
    const l = label(name, labelColor ?? color, 0.28 * (1 + (weight - 1) * 0.3));
    l.position.copy(end.clone().multiplyScalar(1.08));
    g.add(l);
  }
  return g;
}

/** The course's axes x, y, z, each coloured, named, and drawn solid, dashed and dotted. */
export function axes(p: Palette, length = 1.8, names = ['x', 'y', 'z']): Group {
  const g = new Group();
  const weight = p.weight;
  g.add(arrow([1, 0, 0], length, p.axisX, names[0], undefined, { weight, dash: 'solid' }));
  g.add(arrow([0, 1, 0], length, p.axisY, names[1], undefined, { weight, dash: 'dashed' }));
  g.add(arrow([0, 0, 1], length, p.axisZ, names[2], undefined, { weight, dash: 'dotted' }));
  return g;
}

export function grid(p: Palette, size = 6): GridHelper {
  const g = new GridHelper(size, size, p.grid, p.grid);
  g.position.y = -0.001;
  return g;
}

function triangles(points: number[][], faces: number[][]): BufferGeometry {
  const pos: number[] = [];
  for (const f of faces) for (const i of f) pos.push(points[i][0], points[i][1], -points[i][2]);
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(new Float32Array(pos), 3));
  g.computeVertexNormals();
  return g;
}

/**
 * Names a plane (a ghost, an end of an interpolation) with a label carried ahead of its nose:
 * `ahead` times the nose of plane.mjs, raised by `dy` (course units), the same size on screen
 * however near the camera it is (`size`: the sprite's height without attenuation).
 */
export function noseTag(g: Group, name: string, color: Color, size: number, ahead = 1.3, dy = 0.25): void {
  const tag = label(name, color, size);
  tag.material.sizeAttenuation = false;
  const [nx, ny, nz] = PLANE.nose;
  // the course's +z is drawn at three.js −z
  tag.position.set(nx * ahead, ny * ahead + dy, -nz * ahead);
  g.add(tag);
}

/** The plane of plane.mjs: wings, fin, body, and a coloured nose. */
export function plane(p: Palette, { ghost = false } = {}): Group {
  const g = new Group();
  const fill = new MeshLambertMaterial({
    color: p.planeFill,
    side: DoubleSide,
    transparent: ghost,
    opacity: ghost ? 0.35 : 1,
    depthWrite: !ghost,
  });
  const edge = new LineBasicMaterial({ color: p.plane, transparent: ghost, opacity: ghost ? 0.5 : 1 });
  const wings = triangles(PLANE.wings, [
    [0, 1, 3],
    [3, 1, 2],
  ]);
  const fin = triangles(PLANE.fin, [[0, 1, 2]]);
  // thin GL lines in the reading themes; cylinders in the projector theme (WebGL ignores lineWidth)
  const thick = p.weight > 1;
  const rim = new MeshBasicMaterial({ color: p.plane, transparent: ghost, opacity: ghost ? 0.5 : 1 });
  const r = 0.011 * p.weight;
  for (const geo of [wings, fin]) {
    g.add(new Mesh(geo, fill));
    const edges = new EdgesGeometry(geo);
    if (!thick) g.add(new LineSegments(edges, edge));
    else {
      const pos = edges.getAttribute('position');
      for (let i = 0; i + 1 < pos.count; i += 2) {
        g.add(segment(new Vector3().fromBufferAttribute(pos, i), new Vector3().fromBufferAttribute(pos, i + 1), r, rim));
      }
      edges.dispose();
    }
  }
  if (thick) g.add(segment(at(PLANE.tail), at(PLANE.nose), r, rim));
  else g.add(new Line(new BufferGeometry().setFromPoints([at(PLANE.tail), at(PLANE.nose)]), edge));
  const nose = new Mesh(
    new SphereGeometry(0.09, 16, 12),
    new MeshLambertMaterial({ color: p.accent2, transparent: ghost, opacity: ghost ? 0.4 : 1 }),
  );
  nose.position.copy(at(PLANE.nose));
  g.add(nose);
  // the right wing tip is marked, so that a roll is never ambiguous
  const tip = new Mesh(
    new BoxGeometry(0.16, 0.05, 0.16),
    new MeshLambertMaterial({ color: p.axisX, transparent: ghost, opacity: ghost ? 0.4 : 1 }),
  );
  tip.position.copy(at(PLANE.rightWingTip));
  g.add(tip);
  return g;
}

/** A tube through course points given flat [x, y, z, …]: a trail that reads on a projector. */
export function tube(color: Color, flat: ArrayLike<number>, radius = 0.025): Mesh {
  const pts: Vector3[] = [];
  for (let i = 0; i + 2 < flat.length; i += 3) pts.push(at([flat[i], flat[i + 1], flat[i + 2]]));
  const geometry =
    pts.length >= 2 ? new TubeGeometry(new CatmullRomCurve3(pts), Math.max(8, pts.length * 2), radius, 6) : new BufferGeometry();
  return new Mesh(geometry, new MeshLambertMaterial({ color }));
}

/**
 * A flat band of half-width `half` along a polyline of the z = 0 plane (three.js coordinates):
 * a thick line for the 2D views' orthographic camera; `dash` = [on, off] lengths cuts it into
 * pieces (a straight line only).
 */
export function ribbon(points: Vector3[], half: number, dash?: [number, number]): BufferGeometry {
  let pts = points;
  const pieces: Vector3[][] = [];
  if (dash && pts.length === 2) {
    const [a, b] = pts;
    const len = a.distanceTo(b);
    for (let s = 0; s < len; s += dash[0] + dash[1]) {
      pieces.push([a.clone().lerp(b, s / len), a.clone().lerp(b, Math.min(len, s + dash[0]) / len)]);
    }
  } else pieces.push(pts);
  const pos: number[] = [];
  for (pts of pieces) {
    for (let i = 0; i + 1 < pts.length; i++) {
      const a = pts[i],
        b = pts[i + 1];
      const n = new Vector3(a.y - b.y, b.x - a.x, 0);
      if (n.lengthSq() === 0) continue;
      n.normalize().multiplyScalar(half);
      // a little past each end, so that joints have no gap
      const t = b
        .clone()
        .sub(a)
        .normalize()
        .multiplyScalar(half * 0.5);
      const a0 = a.clone().sub(t),
        b0 = b.clone().add(t);
      const q = [a0.clone().add(n), a0.clone().sub(n), b0.clone().add(n), b0.clone().sub(n)];
      for (const k of [0, 1, 2, 2, 1, 3]) pos.push(q[k].x, q[k].y, 0);
    }
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(new Float32Array(pos), 3));
  return g;
}

/** Frees every geometry, material and texture of a scene. */
export function disposeScene(root: Object3D): void {
  root.traverse((o) => {
    const m = o as Mesh;
    m.geometry?.dispose();
    const mats = Array.isArray(m.material) ? m.material : m.material ? [m.material] : [];
    for (const mat of mats) {
      (mat as SpriteMaterial).map?.dispose();
      mat.dispose();
    }
  });
}
