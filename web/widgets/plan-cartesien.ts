// A 2D Cartesian plane for the views of polaire-vers-cartesien and atan2: an orthographic
// camera over x ∈ [−4,7 ; 4,7] (more along the longer side), a grid, the x axis to the right and
// the y axis up with arrows and names, and every line drawn as a flat band (ribbon) whose width
// follows the palette's weight, so that the projector theme's thick lines need no second path.
// Labels are sprites redrawn only when their text or colour changes. Draw only: every
// coordinate comes from the core, through the callers.
import {
  BufferGeometry,
  CircleGeometry,
  type Color,
  ConeGeometry,
  Mesh,
  MeshBasicMaterial,
  OrthographicCamera,
  Scene,
  type Sprite,
  Vector3,
  type WebGLRenderer,
} from 'three';
import { disposeScene, fitOrtho, label, ribbon, type Palette } from './scene';

/** Half the extent of the shorter side of the view, in plane units. */
export const HALF = 4.7;
/** Where the axes end (their arrows), in plane units. */
const AXIS = 4.4;

export interface Plane2D {
  scene: Scene;
  camera: OrthographicCamera;
  /** The palette in use (it changes with the theme). */
  palette(): Palette;
  /** A band along `points` (plane coordinates), `width` in units of a thin line, dashed or not. */
  band(key: string, points: ArrayLike<number>[], color: Color, width?: number, dash?: [number, number]): void;
  /** A filled disc (a point). */
  dot(key: string, at: ArrayLike<number>, radius: number, color: Color): void;
  /** A text label centred at `at` (plane coordinates); `size` scales its height. */
  tag(key: string, text: string, at: ArrayLike<number>, color: Color, size?: number): void;
  /**
   * A label beside a line through `at` of unit direction `dir` (from the core), on the side
   * `side` (+1: to the left of `dir`, −1: to the right), just far enough not to cross it.
   */
  tagBeside(key: string, text: string, at: ArrayLike<number>, dir: ArrayLike<number>, side: 1 | -1, color: Color, size?: number): void;
  /** Moves the pole’s name « O » (drawn at (−0,28 ; −0,3)) to `at` for this frame, out of a line’s way (after `begin`). */
  origin(at: ArrayLike<number>): void;
  /** The frame's legend in the top-left corner, one line under the other, at the same size in every theme. */
  legend(lines: string[]): void;
  /** Hides everything drawn with `band`, `dot` and `tag` that the next frame does not draw again. */
  begin(): void;
  end(): void;
  /** Recolours the background, the grid and the axes for a theme change. */
  repaint(next: Palette): void;
  resize(width: number, height: number): void;
  /** The plane point under a pointer given in normalized device coordinates. */
  pointer(ndcX: number, ndcY: number): [number, number];
  dispose(): void;
}

const v3 = (p: ArrayLike<number>) => new Vector3(p[0], p[1], 0);

/**
 * The plane with its grid and axes. `axisColors` chooses the axes' colours from the palette
 * (the course's red x and green y, or neutral ones where red means « faux »).
 */
export function createPlane2D(
  renderer: WebGLRenderer,
  palette: Palette,
  axisColors: (p: Palette) => [Color, Color] = (p) => [p.axisX, p.axisY],
): Plane2D {
  const scene = new Scene();
  const camera = new OrthographicCamera(-HALF, HALF, HALF, -HALF, -10, 10);
  camera.position.z = 5;
  let p = palette;
  const bands = new Map<string, Mesh<BufferGeometry, MeshBasicMaterial>>();
  const dots = new Map<string, Mesh<CircleGeometry, MeshBasicMaterial>>();
  const tags = new Map<string, { sprite: Sprite; text: string; color: string; size: number }>();
  const used = new Set<string>();
  /** labels grow on a small canvas (a phone), so that their text stays readable */
  let grow = 1;
  /** half the width of a thin line, in plane units */
  const thin = () => 0.011 * p.weight;

  const band: Plane2D['band'] = (key, points, color, width = 1, dash) => {
    used.add(`b:${key}`);
    let m = bands.get(key);
    if (!m) {
      m = new Mesh(new BufferGeometry(), new MeshBasicMaterial());
      bands.set(key, m);
      scene.add(m);
    }
    m.geometry.dispose();
    m.geometry = ribbon(
      Array.from(points, v3),
      thin() * width,
      dash && ([dash[0] * Math.sqrt(p.weight), dash[1] * Math.sqrt(p.weight)] as [number, number]),
    );
    m.material.color.copy(color);
    m.visible = true;
  };

  const dot: Plane2D['dot'] = (key, at, radius, color) => {
    used.add(`d:${key}`);
    let m = dots.get(key);
    if (!m) {
      m = new Mesh(new CircleGeometry(1, 28), new MeshBasicMaterial());
      m.renderOrder = 5;
      dots.set(key, m);
      scene.add(m);
    }
    m.position.set(at[0], at[1], 0.01);
    m.scale.setScalar(radius * (1 + (p.weight - 1) * 0.3));
    m.material.color.copy(color);
    m.visible = true;
  };

  const tag: Plane2D['tag'] = (key, text, at, color, size = 1) => {
    used.add(`t:${key}`);
    const hex = color.getHexString();
    let t = tags.get(key);
    const sized = p.weight * grow;
    if (!t || t.text !== text || t.color !== hex || t.size !== sized) {
      if (t) {
        scene.remove(t.sprite);
        disposeScene(t.sprite);
      }
      // larger names with the projector theme's thick lines
      t = { sprite: label(text, color, 0.42 * size * grow * (1 + (p.weight - 1) * 0.3)), text, color: hex, size: sized };
      tags.set(key, t);
      scene.add(t.sprite);
    }
    t.sprite.position.set(at[0], at[1], 0.02);
    t.sprite.visible = true;
  };

  const tagBeside: Plane2D['tagBeside'] = (key, text, at, dir, side, color, size = 1) => {
    tag(key, text, at, color, size);
    const sprite = tags.get(key)!.sprite;
    const w = sprite.scale.x / 2,
      h = sprite.scale.y / 2;
    // the box's extent across the line, plus a small gap
    const n = w * Math.abs(dir[1]) + h * Math.abs(dir[0]) + 0.06;
    sprite.position.set(at[0] - side * dir[1] * n, at[1] + side * dir[0] * n, 0.02);
  };

  const legend: Plane2D['legend'] = (lines) => {
    // the projector theme grows labels; the legend stays small, one line under the other, left-aligned
    let top = camera.top - 0.04;
    lines.forEach((text, i) => {
      tag(`legend-${i}`, text, [0, 0], p.muted, 0.8 / (1 + (p.weight - 1) * 0.3));
      const sprite = tags.get(`legend-${i}`)!.sprite;
      sprite.position.set(camera.left + sprite.scale.x / 2 + 0.08, top - sprite.scale.y / 2, 0.02);
      top -= sprite.scale.y * 0.8;
    });
  };

  const frame = () => {
    for (let k = -4; k <= 4; k++) {
      band(
        `grid-v${k}`,
        [
          [k, -4],
          [k, 4],
        ],
        p.grid,
        0.6,
      );
      band(
        `grid-h${k}`,
        [
          [-4, k],
          [4, k],
        ],
        p.grid,
        0.6,
      );
    }
    const [cx, cy] = axisColors(p);
    band(
      'axis-x',
      [
        [-AXIS, 0],
        [AXIS, 0],
      ],
      cx,
      1.6,
    );
    band(
      'axis-y',
      [
        [0, -AXIS],
        [0, AXIS],
      ],
      cy,
      1.6,
      [0.22, 0.12],
    );
    tag('axis-x', 'x', [AXIS + 0.05, -0.32], cx, 1.1);
    tag('axis-y', 'y', [0.3, AXIS + 0.05], cy, 1.1);
    tag('origin', 'O', [-0.28, -0.3], p.text);
  };
  const heads = [
    new Mesh(new ConeGeometry(0.09, 0.3, 12), new MeshBasicMaterial()),
    new Mesh(new ConeGeometry(0.09, 0.3, 12), new MeshBasicMaterial()),
  ];
  heads[0].position.set(AXIS + 0.1, 0, 0);
  heads[0].rotation.z = -Math.PI / 2;
  heads[1].position.set(0, AXIS + 0.1, 0);
  scene.add(...heads);

  const paintFixed = () => {
    const [cx, cy] = axisColors(p);
    heads[0].material.color.copy(cx);
    heads[1].material.color.copy(cy);
    for (const h of heads) h.scale.setScalar(p.weight > 1 ? 1.4 : 1);
    renderer.setClearColor(p.bg);
  };
  paintFixed();

  return {
    scene,
    camera,
    palette: () => p,
    band,
    dot,
    tag,
    tagBeside,
    legend,
    begin() {
      used.clear();
      frame();
    },
    end() {
      for (const [k, m] of bands) m.visible = used.has(`b:${k}`);
      for (const [k, m] of dots) m.visible = used.has(`d:${k}`);
      for (const [k, t] of tags) t.sprite.visible = used.has(`t:${k}`);
      renderer.render(scene, camera);
    },
    repaint(next) {
      p = next;
      paintFixed();
    },
    resize(w, h) {
      grow = Math.min(1.35, Math.max(1, 460 / Math.min(w, h)));
      fitOrtho(camera, HALF, w, h);
    },
    origin(at) {
      tags.get('origin')?.sprite.position.set(at[0], at[1], 0);
    },
    pointer(x, y) {
      return [x * camera.right, y * camera.top];
    },
    dispose() {
      disposeScene(scene);
    },
  };
}

/** How far from the point (plane units) a finger may land and still grab it. */
export const TOUCH_REACH = 0.8;

/** Where a touch handle sits and how wide it reaches. */
export interface TouchHandle {
  /** Centres the handle on the plane point (`x`, `y`) seen through `camera`, `reach` plane units around it. */
  place(x: number, y: number, camera: OrthographicCamera, reach?: number): void;
  dispose(): void;
}

/**
 * The touch rule of the draggable 2D figures (atan2, polaire-vers-cartesien, unites-angles):
 * the browser decides before a gesture whether a finger scrolls the page (touch-action), so
 * the stage keeps `pan-y` (a swipe over the figure scrolls, which matters on a phone where the
 * figure is pinned above the controls) and a transparent disc with `touch-action: none` sits
 * over the draggable point: a finger that lands on it drags the point in any direction. The
 * disc passes its pointerdown to the canvas, whose host captures the pointer and drags.
 */
export function touchHandle(canvas: HTMLCanvasElement): TouchHandle {
  const el = document.createElement('div');
  el.className = 'touch-handle';
  el.setAttribute('aria-hidden', 'true');
  el.addEventListener('pointerdown', (e) => {
    e.preventDefault();
    canvas.dispatchEvent(new PointerEvent('pointerdown', e));
  });
  canvas.after(el);
  return {
    place(x, y, camera, reach = TOUCH_REACH) {
      const w = camera.right - camera.left,
        h = camera.top - camera.bottom;
      Object.assign(el.style, {
        left: `${((x - camera.left - reach) / w) * 100}%`,
        top: `${((camera.top - y - reach) / h) * 100}%`,
        width: `${((2 * reach) / w) * 100}%`,
        height: `${((2 * reach) / h) * 100}%`,
      });
    },
    dispose() {
      el.remove();
    },
  };
}
