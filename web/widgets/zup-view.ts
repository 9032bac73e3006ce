// The 3D side of the widgets drawn in the mathematicians' frame (right-handed, z up), through
// `atZUp` of scene.ts: the axes, lines through z-up points (thin tubes that keep their width,
// thicker with the projector theme's weight), dashed construction lines, a camera that the
// reader turns by dragging, and a caption written in the figure (which hand, which axis is up).
import {
  CatmullRomCurve3,
  type Color,
  Group,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  OrthographicCamera,
  type PerspectiveCamera,
  Scene,
  TubeGeometry,
  Vector3,
  type WebGLRenderer,
} from 'three';
import type { Core } from '../core/index';
import type { DragEvent, HostApi, View } from './types';
import { arrow, atZUp, courseCamera, disposeScene, label, type Palette, segment } from './scene';

/** The z-up axes x, y, z, named, x solid, y dashed, z dotted, from the origin. */
export function axesZUp(p: Palette, length = 2.6): Group {
  const g = new Group();
  const specs: [number[], Color, string, 'solid' | 'dashed' | 'dotted'][] = [
    [[1, 0, 0], p.axisX, 'x', 'solid'],
    [[0, 1, 0], p.axisY, 'y', 'dashed'],
    [[0, 0, 1], p.axisZ, 'z', 'dotted'],
  ];
  for (const [dir, color, name, dash] of specs) {
    // an arrow along the course's x, turned onto the z-up direction's place in three.js
    const a = arrow([1, 0, 0], length, color, name, undefined, { weight: p.weight, dash });
    a.quaternion.setFromUnitVectors(new Vector3(1, 0, 0), atZUp(dir).normalize());
    // the name stays upright: it is a sprite, it always faces the camera
    g.add(a);
  }
  return g;
}

/** A line through z-up points (a tube: it keeps its width on every screen). */
export function zTube(points: ArrayLike<number>[], color: Color, radius: number): Mesh {
  const pts = points.map((v) => atZUp(v));
  const geometry = new TubeGeometry(new CatmullRomCurve3(pts), Math.max(8, pts.length * 2), radius, 6);
  return new Mesh(geometry, new MeshBasicMaterial({ color }));
}

/** A dashed straight line from a to b (z-up points): pieces of `on`, gaps of `on` × 0.7. */
export function zDashed(a: ArrayLike<number>, b: ArrayLike<number>, color: Color, radius: number, on = 0.14): Group {
  const g = new Group();
  const A = atZUp(a),
    B = atZUp(b);
  const len = A.distanceTo(B);
  const material = new MeshBasicMaterial({ color });
  for (let s = 0; s < len; s += on * 1.7)
    g.add(segment(A.clone().lerp(B, s / len), A.clone().lerp(B, Math.min(len, s + on) / len), radius, material));
  return g;
}

/** A point: a small sphere-like marker (lit) at a z-up position. */
export function zMarker(v: ArrayLike<number>, color: Color, size: number, geometry: Mesh['geometry']): Mesh {
  const m = new Mesh(geometry, new MeshLambertMaterial({ color }));
  m.position.copy(atZUp(v));
  m.scale.setScalar(size);
  return m;
}

/** A text label at a z-up position. */
export function zLabel(text: string, v: ArrayLike<number>, color: Color, height = 0.3): ReturnType<typeof label> {
  const l = label(text, color, height);
  l.position.copy(atZUp(v));
  return l;
}

/**
 * The camera of a z-up view, turned by the reader: a course camera (heading, pitch, distance,
 * placed and oriented by the core) around a target given as a z-up point.
 */
export class TurnableCamera {
  camera: PerspectiveCamera;
  constructor(
    private core: Core,
    public heading: number,
    public pitch: number,
    private distance: number,
    private target: [number, number, number],
  ) {
    this.camera = this.place();
  }
  private place(): PerspectiveCamera {
    const [x, y, z] = this.target;
    // the z-up target at its place in the course's frame (the axes of atZUp, before the mirror of at())
    return courseCamera(this.core, this.heading, this.pitch, this.distance, [x, z, y]);
  }
  /** Turns by a drag of (dx, dy) CSS pixels; the pitch stays between −80° and 80°. */
  turn(dx: number, dy: number): void {
    const c = this.core;
    this.heading = c.degrees(c.wrapPi(c.radians(this.heading + dx * 0.5)));
    this.pitch = Math.max(-80, Math.min(80, this.pitch + dy * 0.4));
    const aspect = this.camera.aspect;
    this.camera = this.place();
    this.setAspect(aspect);
  }
  /** Moves the camera to `distance` from the target, looking the same way. */
  setDistance(distance: number): void {
    if (distance === this.distance) return;
    this.distance = distance;
    const aspect = this.camera.aspect;
    this.camera = this.place();
    this.setAspect(aspect);
  }
  setAspect(aspect: number): void {
    this.camera.aspect = aspect;
    this.camera.updateProjectionMatrix();
  }
}

/**
 * Lines of text pinned to the top left corner of a viewport, in CSS pixels: the frame of the
 * figure, written in it.
 */
export class Caption {
  private scene = new Scene();
  private camera = new OrthographicCamera(0, 1, 1, 0, -1, 1);
  private sprites: ReturnType<typeof label>[] = [];
  /** Each line's width over its height, as drawn. */
  private ratios: number[] = [];
  constructor(
    private lines: string[],
    color: Color,
    private px = 13,
  ) {
    this.paint(color);
  }
  paint(color: Color): void {
    disposeScene(this.scene);
    this.scene = new Scene();
    this.sprites = this.lines.map((t) => label(t, color, this.px));
    this.ratios = this.sprites.map((s) => s.scale.x / s.scale.y);
    for (const s of this.sprites) this.scene.add(s);
  }
  /** Draws over the viewport (x, y, w, h) in CSS pixels, y from the bottom. */
  render(renderer: WebGLRenderer, x: number, y: number, w: number, h: number): void {
    if (w < 24 || h < 24) return;
    // on a narrow viewport the lines shrink to fit its width
    const widest = Math.max(...this.ratios) * this.px;
    const k = Math.min(1, (w - 12) / widest);
    this.sprites.forEach((s, i) => {
      s.scale.set(this.ratios[i] * this.px * k, this.px * k, 1);
      s.position.set(6 + s.scale.x / 2, h - 6 - this.px * k * (i + 0.5) * 1.15, 0);
    });
    Object.assign(this.camera, { left: 0, right: w, top: h, bottom: 0 });
    this.camera.updateProjectionMatrix();
    renderer.setViewport(x, y, w, h);
    renderer.setScissor(x, y, w, h);
    renderer.clearDepth();
    renderer.render(this.scene, this.camera);
  }
  dispose(): void {
    disposeScene(this.scene);
  }
}

/** A z-up view the reader turns by dragging (the state stays: the same point, seen otherwise). */
export type TurnableView<S> = View<S> & { turn(dx: number, dy: number): void };

/**
 * The frame, resize, repaint and turn of a turnable z-up view, around its own drawing: `scene`
 * and `caption` are read at each frame (a theme change builds them anew), `draw` puts the
 * state's objects in the scene, `build` the palette's fixed ones; `dispose` frees the scene, the
 * caption and the view's own `disposables` (shared geometries).
 */
export function turnableView<S>(parts: {
  renderer: WebGLRenderer;
  view: TurnableCamera;
  scene(): Scene;
  caption(): Caption;
  draw(state: S): void;
  build(palette: Palette): void;
  disposables: { dispose(): void }[];
}): TurnableView<S> {
  const { renderer, view } = parts;
  let last: S | null = null;
  let size = { w: 1, h: 1 };
  const frame = () => {
    renderer.setScissorTest(true);
    renderer.autoClear = false;
    renderer.setViewport(0, 0, size.w, size.h);
    renderer.setScissor(0, 0, size.w, size.h);
    renderer.clear();
    renderer.render(parts.scene(), view.camera);
    parts.caption().render(renderer, 0, 0, size.w, size.h);
  };
  return {
    render(state) {
      last = state;
      parts.draw(state);
      frame();
    },
    resize(w, h) {
      size = { w, h };
      view.setAspect(w / h);
    },
    repaint(next) {
      parts.build(next);
      if (last) parts.draw(last);
    },
    turn(dx, dy) {
      view.turn(dx, dy);
      frame();
    },
    dispose() {
      disposeScene(parts.scene());
      parts.caption().dispose();
      for (const d of parts.disposables) d.dispose();
    },
  };
}

/** Dragging a turnable view turns it (a finger only about the vertical: its vertical moves scroll the page). */
export function turnDrag<S>(_host: HostApi<S>, e: DragEvent, view: View<S>): null {
  if (!e.first) (view as TurnableView<S>).turn(e.dx, e.pointerType === 'touch' ? 0 : e.dy);
  return null;
}
