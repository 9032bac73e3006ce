// The stage shared by the quaternion views that turn one plane against its upright ghost
// (quaternion-negation-identite, quaternion-norme-conjugue): the course's axes, the ghost, the
// plane, the frame's titles, a camera aimed left of the origin so that pinned diagrams fit on the
// right, and the resize / repaint / dispose a view needs. The view draws the rest in `live`.
import { type Group, type PerspectiveCamera, Scene } from 'three';
import { axes, courseCamera, disposeScene, lights, plane, type Palette } from './scene';
import { Layer } from './spheres';
import type { View, ViewContext } from './types';
import { titleLines } from './view-titles';

/** What a view draws with, each frame: its palette, size, camera, the plane and the live layer. */
export interface UprightStage {
  readonly p: Palette;
  readonly width: number;
  readonly height: number;
  readonly narrow: boolean;
  readonly camera: PerspectiveCamera;
  readonly body: Group;
  readonly live: Layer;
}

/** Camera distance on a phone (< 480 px) and wider; its target on a phone (x), wider 1,6. */
export interface UprightFrame {
  distance: [phone: number, wide: number];
  targetX: number;
}

/**
 * A view on the upright stage: `draw` puts the frame's state in `stage.live` (and turns
 * `stage.body`); the stage renders after it.
 */
export function uprightView<S>(
  { core, renderer, palette }: ViewContext,
  frame: UprightFrame,
  draw: (state: S, stage: UprightStage) => void,
): View<S> {
  const cameraFor = (w: number, h: number): PerspectiveCamera => {
    const narrow = w < 480;
    const c = courseCamera(core, -30, 24, narrow ? frame.distance[0] : frame.distance[1], narrow ? [frame.targetX, 0.3, 0] : [1.6, 0.2, 0]);
    c.aspect = w / h;
    c.updateProjectionMatrix();
    return c;
  };
  const scene = new Scene();
  const fixed = new Layer();
  const live = new Layer();
  scene.add(fixed, live);
  lights(scene);
  const stage = { p: palette, width: 2, height: 1, narrow: true, camera: cameraFor(2, 1), body: plane(palette), live };
  const build = () => {
    fixed.reset();
    stage.body = plane(stage.p);
    fixed.add(axes(stage.p, 2.4), plane(stage.p, { ghost: true }), stage.body);
    titleLines(
      fixed,
      stage.narrow
        ? ['main gauche, y en haut']
        : ['repère main gauche, y vers le haut, z vers l’avant', 'en transparence : l’orientation de référence'],
      stage.p.text,
      stage.camera,
      stage.height,
      false,
    );
    renderer.setClearColor(stage.p.bg);
  };
  build();
  return {
    render(state: S) {
      live.reset();
      draw(state, stage);
      renderer.render(scene, stage.camera);
    },
    resize(w, h) {
      Object.assign(stage, { width: w, height: h, narrow: w < 480, camera: cameraFor(w, h) });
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
