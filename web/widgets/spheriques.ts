// spheriques: the point P = (r ; θ ; φ) on its sphere (translucent), with the meridian through
// P (θ constant) and its parallel (φ constant), the equator, the angles θ (in the xy plane) and
// φ (from the z axis), and P's shadow on the xy plane. Right-handed, z up, drawn through atZUp;
// drag to turn the view.
import { DoubleSide, GridHelper, Group, Mesh, MeshLambertMaterial, Scene, SphereGeometry } from 'three';
import model from './spheriques.model.mjs';
import type { S as SphState } from './spheriques.model.mjs';
import { atZUp, disposeScene, lights, type Palette } from './scene';
import type { ViewContext, WidgetModule } from './types';
import { FRAME, VIEW, arc } from './zup.mjs';
import { clearOf, framing, onTop, scaleLabels } from './spheres';
import { axesZUp, Caption, TurnableCamera, turnableView, turnDrag, type TurnableView, zDashed, zLabel, zMarker, zTube } from './zup-view';

const HALF_PI = Math.PI / 2;

function createView({ core, renderer, palette }: ViewContext): TurnableView<SphState> {
  const view = new TurnableCamera(core, VIEW.heading, VIEW.pitch, 9.6, [0, 0, 0.2]);
  let p: Palette = palette;
  let scene = new Scene();
  let dynamic = new Group();
  let axes = new Group();
  let caption = new Caption([FRAME, 'méridien (θ fixe) et parallèle (φ fixe) de P'], p.text);
  const dot = new SphereGeometry(1, 20, 14);

  const build = (next: Palette) => {
    p = next;
    disposeScene(scene);
    scene = new Scene();
    lights(scene);
    axes = axesZUp(p, 3);
    scene.add(new GridHelper(6, 6, p.grid, p.grid), axes);
    dynamic = new Group();
    scene.add(dynamic);
    caption.dispose();
    // larger with the projector theme's thick lines
    caption = new Caption([FRAME, 'méridien (θ fixe) et parallèle (φ fixe) de P'], p.text, 13 * (1 + (p.weight - 1) * 0.3));
    renderer.setClearColor(p.bg);
  };
  build(palette);

  const draw = (state: SphState) => {
    const c = model.compute(state, core);
    scene.remove(dynamic);
    disposeScene(dynamic);
    dynamic = new Group();
    // the camera stands back for the corners of the Cartesian cube (r up to 5,2), and the
    // lines and names grow with it so that they keep their size on screen
    const k = framing(c.r);
    view.setDistance(9.6 * k);
    scaleLabels(axes, k);
    const w = p.weight * k;
    const on = (r: number, t: number, f: number) => core.sphericalToCartesian(r, t, f);
    if (c.r > 0.05) {
      const ball = new Mesh(
        new SphereGeometry(c.r, 48, 32),
        new MeshLambertMaterial({ color: p.accent, transparent: true, opacity: 0.12, side: DoubleSide, depthWrite: false }),
      );
      dynamic.add(ball);
      dynamic.add(
        zTube(
          arc(core, (s: number) => on(c.r, s, HALF_PI), -Math.PI, Math.PI, 72),
          p.muted,
          0.01 * w,
        ),
      );
      // the meridian through P, from pole to pole, and the parallel of P
      dynamic.add(
        zTube(
          arc(core, (s: number) => on(c.r, c.theta, s), 0, Math.PI, 48),
          p.accent2,
          0.016 * w,
        ),
      );
      if (c.phi > 0.02 && c.phi < Math.PI - 0.02)
        dynamic.add(
          zTube(
            arc(core, (s: number) => on(c.r, s, c.phi), -Math.PI, Math.PI, 72),
            p.accent,
            0.016 * w,
          ),
        );
    }
    const P = [c.x, c.y, c.z];
    const shadow = [c.x, c.y, 0];
    dynamic.add(zTube([[0, 0, 0], P], p.accent2, 0.02 * w));
    dynamic.add(zDashed(P, shadow, p.muted, 0.012 * w), zDashed([0, 0, 0], shadow, p.muted, 0.012 * w));
    if (Math.abs(c.theta) > 0.05) {
      dynamic.add(
        zTube(
          arc(core, (s: number) => on(0.8 * k, s, HALF_PI), 0, c.theta, 24),
          p.accent,
          0.018 * w,
        ),
      );
      dynamic.add(zLabel('θ', on(1.1 * k, c.theta / 2, HALF_PI), p.accent, 0.36 * k));
    }
    if (c.phi > 0.05 && c.r > 0.05) {
      dynamic.add(
        zTube(
          arc(core, (s: number) => on(k, c.theta, s), 0, c.phi, 24),
          p.accent,
          0.018 * w,
        ),
      );
      dynamic.add(zLabel('φ', on(1.3 * k, c.theta, c.phi / 2), p.accent, 0.36 * k));
    }
    dynamic.add(zMarker(P, p.accent2, 0.12 * k, dot));
    const tag = zLabel('P', P, p.accent2, 0.42 * k);
    // beyond P as seen on screen (below it when P is behind the origin), drawn over the axes
    tag.position.copy(clearOf(atZUp(P), view.camera, 0.45 * k));
    onTop(tag);
    dynamic.add(tag);
    scene.add(dynamic);
  };

  return turnableView<SphState>({
    renderer,
    view,
    scene: () => scene,
    caption: () => caption,
    draw,
    build,
    disposables: [dot],
  });
}

// dragging turns the view (the state does not change: it is the same point, seen otherwise)
const widget: WidgetModule<SphState> = { createView, drag: turnDrag };

export default widget;
