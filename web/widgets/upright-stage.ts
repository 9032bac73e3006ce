// The stage shared by the quaternion views that turn one plane against its upright ghost
// (quaternion-axe-angle, quaternion-negation-identite, quaternion-norme-conjugue,
// quaternion-log-exp-puissance): the course's axes, the ghost, the plane, the frame's titles, a
// camera aimed left of the origin so that pinned diagrams fit on the right; built on the
// two-layer shell of layered-stage.ts. The view draws the rest in `live`.
import type { Group, Object3D } from 'three';
import { layeredView, type Stage } from './layered-stage';
import { axes, courseCamera, plane, type Palette } from './scene';
import type { View, ViewContext } from './types';

type Vec3 = [number, number, number];

/** What a view draws with, each frame: the stage, the plane and its ghost. */
export interface UprightStage extends Stage {
  readonly body: Group;
  readonly ghost: Group;
}

/** The camera (distance and target, on a phone then wider), the titles, fixed extras. */
export interface UprightFrame {
  distance: [phone: number, wide: number];
  /** the camera's target on a phone (a point, or its x with y = 0,3) and wider ([1,6 ; 0,2 ; 0] by default) */
  target: [phone: Vec3 | number, wide?: Vec3];
  /** the titles on a phone and wider (by default: the frame and the ghost's meaning) */
  titles?: [phone: string[], wide: string[]];
  /** more fixed objects (a sphere…), rebuilt with the palette */
  extras?: (p: Palette) => Object3D[];
}

const TITLES: [string[], string[]] = [
  ['main gauche, y en haut'],
  ['repère main gauche, y vers le haut, z vers l’avant', 'en transparence : l’orientation de référence'],
];

/**
 * A view on the upright stage: `draw` puts the frame's state in `stage.live` (and turns
 * `stage.body`, `stage.ghost`); the stage renders after it.
 */
export function uprightView<S>(ctx: ViewContext, frame: UprightFrame, draw: (state: S, stage: UprightStage) => void): View<S> {
  const [phone, wide = [1.6, 0.2, 0]] = frame.target;
  const phoneTarget: Vec3 = typeof phone === 'number' ? [phone, 0.3, 0] : phone;
  const [phoneTitles, wideTitles] = frame.titles ?? TITLES;
  let body = plane(ctx.palette);
  let ghost = plane(ctx.palette, { ghost: true });
  const withPlanes = (stage: Stage): UprightStage => Object.assign(stage, { body, ghost });
  return layeredView<S>(ctx, {
    camera: (core, w) =>
      w < 480 ? courseCamera(core, -30, 24, frame.distance[0], phoneTarget) : courseCamera(core, -30, 24, frame.distance[1], wide),
    titles: (stage) => (stage.narrow ? phoneTitles : wideTitles),
    build(stage) {
      body = plane(stage.p);
      ghost = plane(stage.p, { ghost: true });
      stage.fixed.add(axes(stage.p, 2.4), ...(frame.extras?.(stage.p) ?? []), ghost, body);
    },
    draw: (state, stage) => draw(state, withPlanes(stage)),
  });
}
