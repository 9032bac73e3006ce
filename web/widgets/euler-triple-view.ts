// The 3D view shared by the widgets that show Euler triples taken as they are (euler-avantages,
// alias-euler): the course's left-handed frame (y up, z forward) drawn through `at()`, a grid,
// the planes the widget keeps, a layer redrawn at each state (trails of the nose), and a legend
// in the top-left corner that says which hand and which axis is up. three.js only draws: every
// orientation and point comes from the core.
import { type Color, Scene, type Vector3 } from 'three';
import { axes, courseCamera, disposeScene, grid, lights, type Palette, tube } from './scene';
import { coursePoints, dot, Layer } from './spheres';
import type { View, ViewContext } from './types';
import { Caption } from './zup-view';

/** Where the camera looks (course frame): above the origin, so that the legend has the top of the picture. */
const TARGET: [number, number, number] = [0, 0.9, 0];

/** The first line of every legend of these views. */
export const FRAME = 'Repère main gauche\u00a0: y vers le haut, z vers l’avant';

/** What a widget adds to the shared view. */
export interface TripleParts<S> {
  /** Adds the fixed objects of a palette (the planes) to the scene. */
  build(scene: Scene, p: Palette): void;
  /** Orients the fixed objects and fills the live layer for a state. */
  draw(state: S, live: Layer, p: Palette): void;
  /** The legend's lines for a state (after FRAME); `narrow` on a phone, where the figure is small. */
  legend(state: S, narrow: boolean): string[];
}

/** A trail through course points, flat [x, y, z, …]: a tube, thicker on a projector. */
export function solidTrail(flat: ArrayLike<number>, color: Color, p: Palette): ReturnType<typeof tube> {
  return tube(color, flat, 0.03 * p.weight);
}

/** A trail of beads through course points (every `every`-th point): told apart from a tube without colour. */
export function beadTrail(flat: ArrayLike<number>, color: Color, p: Palette, every = 3): Layer {
  const g = new Layer();
  const pts: Vector3[] = coursePoints(flat);
  for (let i = 0; i < pts.length; i += every) g.add(dot(pts[i], color, 0.05 * Math.sqrt(p.weight)));
  return g;
}

/** The view: camera, frame, grid, the widget's objects, the live layer and the legend. */
export function tripleView<S>({ core, renderer, palette }: ViewContext, parts: TripleParts<S>): View<S> {
  let camera = courseCamera(core, -35, 22, 8.2, TARGET);
  let p = palette;
  let scene = new Scene();
  const live = new Layer();
  let caption: Caption | null = null;
  let captionKey = '';
  let size = { w: 1, h: 1 };
  const build = () => {
    disposeScene(scene);
    scene = new Scene();
    lights(scene);
    scene.add(grid(p), axes(p, 2.4));
    parts.build(scene, p);
    live.reset();
    scene.add(live);
    renderer.setClearColor(p.bg);
    captionKey = '';
  };
  build();
  const legend = (state: S) => {
    const lines = [FRAME, ...parts.legend(state, size.w < 480)];
    const key = lines.join('\n');
    if (key !== captionKey || !caption) {
      caption?.dispose();
      caption = new Caption(lines, p.text, 13 * (1 + (p.weight - 1) * 0.3));
      captionKey = key;
    }
    return caption;
  };
  return {
    render(state: S) {
      live.reset();
      parts.draw(state, live, p);
      renderer.setScissorTest(true);
      renderer.autoClear = false;
      renderer.setViewport(0, 0, size.w, size.h);
      renderer.setScissor(0, 0, size.w, size.h);
      renderer.clear();
      renderer.render(scene, camera);
      legend(state).render(renderer, 0, 0, size.w, size.h);
      renderer.setScissorTest(false);
    },
    resize(w, h) {
      size = { w, h };
      // a tall view steps back, so that the trails stay in the picture; a small wide one (the
      // wide layout on a phone) comes closer, so that the planes are not lost in it
      camera = courseCamera(core, -35, 22, w / h < 1 ? 11 : w < 480 ? 6.8 : 8.2, TARGET);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    },
    repaint(next: Palette) {
      p = next;
      build();
    },
    dispose() {
      caption?.dispose();
      disposeScene(scene);
    },
  };
}
