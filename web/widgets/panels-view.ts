// Two or three planes side by side (stacked on a narrow stage), seen from the same camera, one
// panel per representation of lesson 16 (quaternion-avantages: the quaternion against another
// form; comparaison: matrix, Euler angles, quaternion). Each panel: the course's axes
// (left-handed, y up, z forward, through `at`), the upright ghost, the plane turned by its
// quaternion (from the core), optionally scaled (a non-unit quaternion used without its
// inverse), and its titles. The view draws only: the panels come from the model.
import { Group, type PerspectiveCamera, Scene } from 'three';
import { axes, courseCamera, disposeScene, lights, orient, plane, type Palette } from './scene';
import { Layer, sideBySide } from './spheres';
import type { Core, View, ViewContext } from './types';
import { titleLines } from './view-titles';

/** One panel: its titles (long and short), the quaternion that turns its plane, a scale. */
export interface Panel {
  title: string;
  note: string;
  short: string;
  q: Float64Array;
  scale?: number;
}

/** A view of the panels `panels(state, core)` returns (always the same count for one widget). */
export function panelsView<S>({ core, renderer, palette }: ViewContext, panels: (state: S, core: Core) => Panel[]): View<S> {
  let p: Palette = palette;
  let scenes: Scene[] = [];
  let layers: Layer[] = [];
  let bodies: Group[] = [];
  let size = { w: 2, h: 1 };
  let stacked = false;
  let part = { w: 2, h: 1 };
  let camera: PerspectiveCamera = courseCamera(core, -35, 22, 9, [0, 0.6, 0]);
  let shown: Panel[] = [];

  const build = (list: Panel[]) => {
    for (const s of scenes) disposeScene(s);
    scenes = [];
    layers = [];
    bodies = [];
    const narrow = part.w < 340;
    for (const panel of list) {
      const scene = new Scene();
      const layer = new Layer();
      lights(scene);
      const body = new Group();
      body.add(plane(p), axes(p, 1.5, ['x′', 'y′', 'z′']));
      layer.add(axes(p, 2.4), plane(p, { ghost: true }), body);
      titleLines(layer, narrow ? [panel.short] : [panel.title, panel.note], p.text, camera, part.h);
      scene.add(layer);
      scenes.push(scene);
      layers.push(layer);
      bodies.push(body);
    }
    if (list.length > 0) {
      // the frame's hand and its up axis, once, under the last panel's titles
      titleLines(
        layers[layers.length - 1],
        narrow ? ['', 'main gauche, y en haut'] : ['', '', 'main gauche, y vers le haut'],
        p.text,
        camera,
        part.h,
      );
    }
    renderer.setClearColor(p.bg);
  };

  const sameTitles = (a: Panel[], b: Panel[]) => a.length === b.length && a.every((x, i) => x.title === b[i].title && x.note === b[i].note);

  const frame = () => {
    const n = Math.max(1, shown.length);
    // side by side, except two panels on a stage taller than wide
    stacked = n === 2 && size.w < size.h;
    part = stacked ? { w: size.w, h: size.h / n } : { w: size.w / n, h: size.h };
    // a sphere of radius 2,6 about the target (the plane and its axes) fits the narrower side
    const distance = 2.6 / Math.tan((20 * Math.PI) / 180) / Math.min(1, part.w / part.h);
    camera = courseCamera(core, -35, 22, distance, [0, 0.4, 0]);
    camera.aspect = part.w / part.h;
    camera.updateProjectionMatrix();
  };

  return {
    render(state: S) {
      const list = panels(state, core);
      if (!sameTitles(list, shown)) {
        shown = list;
        frame();
        build(list);
      }
      list.forEach((panel, i) => {
        orient(core, bodies[i], core.quatNormalize(panel.q));
        bodies[i].scale.setScalar(panel.scale ?? 1);
      });
      sideBySide(renderer, scenes, camera, size.w, size.h, p.muted, p.bg, stacked);
    },
    resize(w, h) {
      size = { w, h };
      frame();
      build(shown);
    },
    repaint(next: Palette) {
      p = next;
      build(shown);
    },
    dispose() {
      for (const s of scenes) disposeScene(s);
    },
  };
}
