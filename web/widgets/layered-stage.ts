// The shell of a 3D view in two layers: a `fixed` layer rebuilt when the size or the palette
// changes (axes, grid, ghosts, the frame's titles) and a `live` layer redrawn at each state;
// the camera follows the size, and the view renders only when asked. A view gives its camera,
// its titles, what it builds in the fixed layer and what it draws in the live one; the shell
// does the resize / repaint / dispose every 3D view of the course repeats.
import { type PerspectiveCamera, Scene } from 'three';
import { disposeScene, lights, type Palette } from './scene';
import { Layer, narrowGrow } from './spheres';
import type { Core, View, ViewContext } from './types';
import { titleLines } from './view-titles';

/** Below this width (CSS px) a view is drawn for a phone. */
export const NARROW = 480;

/** What a view builds and draws with: palette, size, camera, the two layers. */
export interface Stage {
  readonly p: Palette;
  readonly width: number;
  readonly height: number;
  /** width < NARROW: the phone's titles, camera and label sizes */
  readonly narrow: boolean;
  /** the labels' growth on a small view (narrowGrow) */
  readonly small: number;
  readonly camera: PerspectiveCamera;
  readonly fixed: Layer;
  readonly live: Layer;
}

export interface StageSpec<S> {
  /** The camera for a view of w × h CSS pixels (aspect set by the shell). */
  camera(core: Core, w: number, h: number): PerspectiveCamera;
  /** The lines pinned at the top left, the first a title only if `firstIsTitle`. */
  titles(stage: Stage): string[];
  /** Fills the fixed layer (emptied before): called at creation, on resize and on repaint. */
  build(stage: Stage): void;
  /** Draws a state into the live layer (emptied before); the shell renders after it. */
  draw(state: S, stage: Stage): void;
}

/** A view on a two-layer stage (see the file's comment). */
export function layeredView<S>({ core, renderer, palette }: ViewContext, spec: StageSpec<S>): View<S> {
  const cameraFor = (w: number, h: number): PerspectiveCamera => {
    const c = spec.camera(core, w, h);
    c.aspect = w / h;
    c.updateProjectionMatrix();
    return c;
  };
  const scene = new Scene();
  const fixed = new Layer();
  const live = new Layer();
  scene.add(fixed, live);
  lights(scene);
  const stage = { p: palette, width: 2, height: 1, narrow: true, small: narrowGrow(2), camera: cameraFor(2, 1), fixed, live };
  const build = () => {
    fixed.reset();
    spec.build(stage);
    titleLines(fixed, spec.titles(stage), stage.p.text, stage.camera, stage.height, false);
    renderer.setClearColor(stage.p.bg);
  };
  build();
  return {
    render(state: S) {
      live.reset();
      spec.draw(state, stage);
      renderer.render(scene, stage.camera);
    },
    resize(w, h) {
      Object.assign(stage, { width: w, height: h, narrow: w < NARROW, small: narrowGrow(w), camera: cameraFor(w, h) });
      build();
    },
    repaint(next: Palette) {
      stage.p = next;
      build();
    },
    dispose() {
      disposeScene(scene);
    },
  };
}
