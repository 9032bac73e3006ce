// The plane of the polar widgets (alias-polaires, forme-canonique-polaire) drawn with three.js:
// an orthographic camera on the z = 0 plane, the grid, the polar axis (x, to the right) and the
// y axis (up), and the construction of a polar pair (the ray turned by θ, the turning spiral,
// the walk of r, dashed when it goes backwards, with its arrowhead). Every stroke is a flat band
// (scene.ts's ribbon) whose width follows the palette's weight, so the projector theme's thick
// lines need nothing more. The geometry comes from the models (the core); this only draws.
import {
  BufferAttribute,
  BufferGeometry,
  CircleGeometry,
  type Color,
  DoubleSide,
  Group,
  Mesh,
  MeshBasicMaterial,
  OrthographicCamera,
  Scene,
  Vector3,
} from 'three';
import type { construction } from './polar-construction.mjs';
import { disposeScene, label, ribbon, type Palette } from './scene';

type XY = ArrayLike<number>;
type Construction = ReturnType<typeof construction>;

const v3 = (p: XY) => new Vector3(p[0], p[1], 0);

/** A drawing redone at each render: strokes, discs, arrowheads and labels, in plane units. */
export interface Sketch {
  scene: Scene;
  camera: OrthographicCamera;
  /** Starts a new drawing, the plane seen to ±`extent` units around the pole. */
  begin(p: Palette, extent: number): void;
  /** A line through `pts`; `dash` [on, off] for a straight dashed one; `opacity` < 1 for a ghost. */
  stroke(pts: XY[], color: Color, width: number, o?: { dash?: [number, number]; opacity?: number }): void;
  disc(at: XY, radius: number, color: Color, opacity?: number): void;
  text(s: string, at: XY, color: Color, height?: number): void;
  /** The construction of a polar pair (see the model's `construction`). */
  construction(c: Construction, color: Color, o?: { opacity?: number; width?: number }): void;
  resize(w: number, h: number): void;
  dispose(): void;
}

export function createSketch(): Sketch {
  const scene = new Scene();
  const camera = new OrthographicCamera(-5, 5, 5, -5, -10, 10);
  camera.position.z = 5;
  const group = new Group();
  scene.add(group);
  const materials = new Map<string, MeshBasicMaterial>();
  const labels = new Map<string, ReturnType<typeof label>>();
  const used = new Set<string>();
  let p: Palette;
  let extent = 5;
  let aspect = 1;
  let order = 0;
  /** Labels grow on a small canvas (a phone), so that they stay readable: 1 from 520 px wide, at most 1,7. */
  let zoom = 1;

  const material = (color: Color, opacity = 1) => {
    const key = `${color.getHexString()}/${opacity}`;
    let m = materials.get(key);
    if (!m) {
      m = new MeshBasicMaterial({ color: color.clone(), transparent: opacity < 1, opacity, depthTest: false, side: DoubleSide });
      materials.set(key, m);
    }
    return m;
  };
  const add = (g: BufferGeometry, m: MeshBasicMaterial) => {
    const mesh = new Mesh(g, m);
    mesh.renderOrder = order++;
    group.add(mesh);
  };
  /** Line widths are given in pixels-ish units: a band of `width` × weight, scaled to the view. */
  const half = (width: number) => (width * p.weight * extent) / 420;

  const frame = () => {
    if (aspect >= 1) Object.assign(camera, { left: -extent * aspect, right: extent * aspect, top: extent, bottom: -extent });
    else Object.assign(camera, { left: -extent, right: extent, top: extent / aspect, bottom: -extent / aspect });
    camera.updateProjectionMatrix();
  };

  const sketch: Sketch = {
    scene,
    camera,
    begin(palette, e) {
      p = palette;
      extent = e;
      frame();
      for (const o of [...group.children]) {
        group.remove(o);
        (o as Mesh).geometry.dispose();
      }
      used.clear();
      order = 0;
      // the grid, then the axes: y up (dashed, as everywhere in the course), the polar axis (x) to the right
      const g = Math.floor(e - 0.3);
      for (let k = -g; k <= g; k++) {
        sketch.stroke(
          [
            [k, -g],
            [k, g],
          ],
          p.grid,
          1,
        );
        sketch.stroke(
          [
            [-g, k],
            [g, k],
          ],
          p.grid,
          1,
        );
      }
      sketch.stroke(
        [
          [0, -e + 0.3],
          [0, e - 0.3],
        ],
        p.axisY,
        2,
        { dash: [0.22, 0.14] },
      );
      sketch.stroke(
        [
          [-e + 0.3, 0],
          [e - 0.35, 0],
        ],
        p.axisX,
        2.4,
      );
      const tip = e - 0.15;
      const s = 0.18 * (1 + (p.weight - 1) * 0.3) * (e / 4.7);
      add(triangle([tip, 0], [tip - 2 * s, s], [tip - 2 * s, -s]), material(p.axisX));
      sketch.disc([0, 0], 0.08 * (e / 4.7), p.text);
      const grow = (1 + (p.weight - 1) * 0.3) * (e / 4.7);
      sketch.text('axe polaire (x)', [e - 1.5 * grow, -0.35 * grow], p.axisX, 0.3 * grow);
      sketch.text('y', [0.3 * grow, e - 0.4 * grow], p.axisY, 0.36 * grow);
      sketch.text('O', [-0.3 * grow, -0.32 * grow], p.text, 0.36 * grow);
    },
    stroke(pts, color, width, { dash, opacity = 1 } = {}) {
      add(ribbon(pts.map(v3), half(width), dash), material(color, opacity));
    },
    disc(at, radius, color, opacity = 1) {
      const g = new CircleGeometry(radius, 24);
      g.translate(at[0], at[1], 0);
      add(g, material(color, opacity));
    },
    text(s, at, color, height = 0.36) {
      const h = height * zoom;
      const key = `${s}/${color.getHexString()}/${h.toFixed(3)}`;
      let l = labels.get(key);
      if (!l) {
        l = label(s, color, h);
        labels.set(key, l);
        scene.add(l);
      }
      l.position.set(at[0], at[1], 0);
      l.renderOrder = 1000;
      used.add(key);
    },
    construction(c, color, { opacity = 1, width = 2.5 } = {}) {
      sketch.stroke(c.ray, p.muted, 1.2, { opacity: opacity * 0.8 });
      sketch.stroke(c.spiral, color, width * 0.8, { opacity });
      sketch.stroke([[0, 0], c.point], color, width, { opacity, ...(c.backwards ? { dash: [0.2, 0.13] } : {}) });
      // the arrowhead at the end of the walk, pointing the way the walker moves
      const s = 0.16 * (1 + (p.weight - 1) * 0.3) * (extent / 4.7);
      const [hx, hy] = c.heading;
      const [tx, ty] = c.point;
      if (tx * tx + ty * ty > 1e-12) {
        add(
          triangle([tx, ty], [tx - 2 * s * hx - s * hy, ty - 2 * s * hy + s * hx], [tx - 2 * s * hx + s * hy, ty - 2 * s * hy - s * hx]),
          material(color, opacity),
        );
      }
    },
    resize(w, h) {
      aspect = w / h;
      zoom = Math.min(1.7, Math.max(1, 520 / w));
      frame();
    },
    dispose() {
      disposeScene(scene);
      for (const m of materials.values()) m.dispose();
    },
  };
  // labels not drawn in this frame are hidden when the scene renders
  scene.onBeforeRender = () => {
    for (const [k, l] of labels) l.visible = used.has(k);
  };
  return sketch;
}

/** A filled triangle of the z = 0 plane. */
function triangle(a: XY, b: XY, c: XY): BufferGeometry {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(new Float32Array([a[0], a[1], 0, b[0], b[1], 0, c[0], c[1], 0]), 3));
  return g;
}
