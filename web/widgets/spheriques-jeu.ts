// spheriques-jeu: the point P on its sphere, twice, side by side and seen from the same camera.
// Left, the course's game frame (left-handed, y up, z forward, drawn with `at`): the heading
// arc h in the horizontal xz plane, the pitch arc p down from it. Right, the mathematicians'
// frame (right-handed, Z up, drawn with `atZUp`): the azimuth arc θ in the XY plane from X, the
// zenith arc φ from Z. The same spot of space in both: (X ; Y ; Z) = (x ; z ; y).
import { type PerspectiveCamera, Scene, Vector3 } from 'three';
import model, { toMathFrame } from './spheriques-jeu.model.mjs';
import { arc } from './svg.mjs';
import type { S as GameState } from './spheriques-jeu.model.mjs';
import { arrow, at, atZUp, axes, courseCamera, disposeScene, lights, type Palette } from './scene';
import {
  coursePoints,
  dashed,
  dot,
  framing,
  Layer,
  mathPoints,
  nameAt,
  narrowGrow,
  path,
  pinned,
  scaleLabels,
  sideBySide,
} from './spheres';
import type { View, ViewContext, WidgetModule } from './types';

const ARC = 0.8;

function createView({ core, renderer, palette }: ViewContext): View<GameState> {
  let camera: PerspectiveCamera = courseCamera(core, -40, 28, 9.5, [0, 1.3, 0]);
  let p: Palette = palette;
  const game = new Scene();
  const math = new Scene();
  const gameLayer = new Layer();
  const mathLayer = new Layer();
  const fixed = { game: new Layer(), math: new Layer() };
  game.add(fixed.game, gameLayer);
  math.add(fixed.math, mathLayer);
  lights(game);
  lights(math);
  let size = { w: 2, h: 1 };
  // how far the camera stands back: 1 for r ≤ 3, more for the corners of the Cartesian cube;
  // the view then looks lower, to the middle of the larger sphere (a P far below stays in sight)
  let zoom = 1;
  const place = () => {
    const next = courseCamera(core, -40, 28, (camera.aspect < 0.75 ? 12 : 9.5) * zoom, [0, Math.max(0, 1.3 * (2 - zoom)), 0]);
    next.aspect = camera.aspect;
    next.updateProjectionMatrix();
    camera = next;
  };

  let small = 1;
  const build = () => {
    fixed.game.reset();
    fixed.math.reset();
    fixed.game.add(axes(p, 2.7 * zoom));
    // the math frame's axes, named X, Y, Z: X to the right, Y forward, Z up (right-handed)
    const w = { weight: p.weight };
    // arrow() takes a course direction (drawn through at()): the one that at() puts where atZUp puts v
    const dir = (v: number[]) => [atZUp(v).x, atZUp(v).y, -atZUp(v).z];
    fixed.math.add(arrow(dir([1, 0, 0]), 2.7 * zoom, p.axisX, 'X', undefined, { ...w, dash: 'solid' }));
    fixed.math.add(arrow(dir([0, 1, 0]), 2.7 * zoom, p.axisY, 'Y', undefined, { ...w, dash: 'dashed' }));
    fixed.math.add(arrow(dir([0, 0, 1]), 2.7 * zoom, p.axisZ, 'Z', undefined, { ...w, dash: 'dotted' }));
    // the titles: shorter on a narrow half (a phone), where each view is under 300 pixels wide
    const narrow = small > 1.5;
    // the titles do not grow with the projector's line weight: they would leave the view
    const titleGrow = narrow ? 1.4 : 1;
    const step = narrow ? 0.19 : 0.13;
    const lines = (layer: Layer, texts: string[]) =>
      texts.forEach((t, i) =>
        layer.add(pinned(t, p.text, camera, [-0.94, 0.88 - (i ? step * (i + 0.2) : 0)], (i ? 0.22 : 0.3) * titleGrow)),
      );
    for (const axis of [...fixed.game.children, ...fixed.math.children]) scaleLabels(axis as Layer, zoom);
    lines(fixed.game, narrow ? ['Jeux', 'main gauche', 'y en haut'] : ['Jeux (le cours)', 'main gauche, y vers le haut', 'z vers l’avant']);
    lines(
      fixed.math,
      narrow ? ['Maths', 'main droite', 'Z en haut'] : ['Mathématiciens', 'main droite, Z vers le haut', '(X ; Y ; Z) = (x ; z ; y)'],
    );
  };
  build();

  return {
    render(state: GameState) {
      const c = model.compute(state, core);
      const z = framing(c.r);
      if (z !== zoom) {
        zoom = z;
        place();
        build();
      }
      const thick = 0.022 * p.weight * zoom;
      const grow = (1 + (p.weight - 1) * 0.3) * small * zoom;
      const v = [c.x, c.y, c.z];
      const P = at(v);
      const foot = at([c.x, 0, c.z]);
      // left: the game frame
      gameLayer.reset();
      // the horizontal great circle and the vertical one through P, on the sphere of radius r
      const circle = (f: (t: number) => ArrayLike<number>) => arc(f, 72);
      const turn = core.radians(360);
      gameLayer.add(path(coursePoints(circle((t) => core.sphericalHpToCartesian(c.r, core.lerp(0, turn, t), 0))), p.muted, thick * 0.45));
      gameLayer.add(path(coursePoints(circle((t) => core.sphericalHpToCartesian(c.r, c.h, core.lerp(0, turn, t)))), p.muted, thick * 0.45));
      gameLayer.add(path([new Vector3(), P], p.accent2, thick));
      gameLayer.add(dashed(P, foot, p.muted, thick * 0.7));
      gameLayer.add(dashed(new Vector3(), foot, p.muted, thick * 0.7));
      const heading = coursePoints(arc((t) => core.sphericalHpToCartesian(ARC * 1.3 * zoom, core.lerp(0, c.h, t), 0)));
      const pitch = coursePoints(arc((t) => core.sphericalHpToCartesian(ARC * zoom, c.h, core.lerp(0, c.p, t))));
      gameLayer.add(path(heading, p.accent, thick), path(pitch, p.accent, thick));
      gameLayer.add(dot(P, p.accent2, 0.11 * grow));
      nameAt(gameLayer, 'P', p.accent2, P, grow);
      if (Math.abs(c.h) > 0.15) nameAt(gameLayer, 'h', p.accent, heading[16], grow, 0.25);
      if (Math.abs(c.p) > 0.15) nameAt(gameLayer, 'p', p.accent, pitch[16], grow, 0.25);
      // right: the same point, math frame
      const m = toMathFrame(v);
      const Pm = atZUp(m);
      const footM = atZUp([m[0], m[1], 0]);
      mathLayer.reset();
      mathLayer.add(
        path(mathPoints(circle((t) => core.sphericalToCartesian(c.r, core.lerp(0, turn, t), core.radians(90)))), p.muted, thick * 0.45),
      );
      mathLayer.add(path(mathPoints(circle((t) => core.sphericalToCartesian(c.r, c.theta, core.lerp(0, turn, t)))), p.muted, thick * 0.45));
      mathLayer.add(path([new Vector3(), Pm], p.accent2, thick));
      mathLayer.add(dashed(Pm, footM, p.muted, thick * 0.7));
      mathLayer.add(dashed(new Vector3(), footM, p.muted, thick * 0.7));
      const theta = mathPoints(arc((t) => core.sphericalToCartesian(ARC * 1.3 * zoom, core.lerp(0, c.theta, t), core.radians(90))));
      const phi = mathPoints(arc((t) => core.sphericalToCartesian(ARC * zoom, c.theta, core.lerp(0, c.phi, t))));
      mathLayer.add(path(theta, p.accent, thick), path(phi, p.accent, thick));
      mathLayer.add(dot(Pm, p.accent2, 0.11 * grow));
      nameAt(mathLayer, 'P', p.accent2, Pm, grow);
      if (Math.abs(c.theta) > 0.15) nameAt(mathLayer, 'θ', p.accent, theta[16], grow, 0.25);
      if (c.phi > 0.15) nameAt(mathLayer, 'φ', p.accent, phi[16], grow, 0.25);
      sideBySide(renderer, [game, math], camera, size.w, size.h, p.muted, p.bg);
    },
    resize(w, h) {
      size = { w, h };
      small = narrowGrow(w / 2);
      camera.aspect = w / 2 / h;
      // a narrow half (a phone) needs the camera further back to keep the sphere in sight
      place();
      build();
    },
    repaint(next: Palette) {
      p = next;
      build();
    },
    dispose() {
      disposeScene(game);
      disposeScene(math);
    },
  };
}

const widget: WidgetModule<GameState> = { createView };

export default widget;
