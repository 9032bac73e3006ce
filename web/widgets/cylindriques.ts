// cylindriques: the point P = (r ; θ ; z) on its cylinder r = const (translucent, with its two
// rims), and the construction: the polar point (r ; θ) of the xy plane, then up by z (dashed).
// The mathematicians' frame, right-handed, z up, drawn through atZUp; drag to turn the view.
import { CylinderGeometry, DoubleSide, GridHelper, Group, Mesh, MeshLambertMaterial, Scene, SphereGeometry } from 'three';
import model from './cylindriques.model.mjs';
import type { S as CylState } from './cylindriques.model.mjs';
import { atZUp, disposeScene, lights, type Palette } from './scene';
import type { ViewContext, WidgetModule } from './types';
import { clearOf, framing, onTop, scaleLabels } from './spheres';
import { FRAME, VIEW, arc } from './zup.mjs';
import { axesZUp, Caption, TurnableCamera, turnableView, turnDrag, type TurnableView, zDashed, zLabel, zMarker, zTube } from './zup-view';

function createView({ core, renderer, palette }: ViewContext): TurnableView<CylState> {
  const view = new TurnableCamera(core, VIEW.heading, VIEW.pitch, 9.6, [0, 0, 0]);
  let p: Palette = palette;
  let scene = new Scene();
  let dynamic = new Group();
  let axes = new Group();
  let caption = new Caption([FRAME], p.text);
  const dot = new SphereGeometry(1, 20, 14);

  const build = (next: Palette) => {
    p = next;
    disposeScene(scene);
    scene = new Scene();
    lights(scene);
    // the xy plane's grid: three.js's horizontal plane is the z-up frame's xy plane
    const grid = new GridHelper(6, 6, p.grid, p.grid);
    axes = axesZUp(p);
    scene.add(grid, axes);
    dynamic = new Group();
    scene.add(dynamic);
    caption.dispose();
    // larger with the projector theme's thick lines
    caption = new Caption([FRAME], p.text, 13 * (1 + (p.weight - 1) * 0.3));
    renderer.setClearColor(p.bg);
  };
  build(palette);

  const draw = (state: CylState) => {
    const { r, theta, z } = model.compute(state, core);
    scene.remove(dynamic);
    disposeScene(dynamic);
    dynamic = new Group();
    // the camera stands back for the corners of the retour square (r up to 4,2, beyond the
    // grid), and the lines and names grow with it so that they keep their size on screen
    const k = framing(Math.hypot(r, z), 3);
    view.setDistance(9.6 * k);
    scaleLabels(axes, k);
    const w = p.weight * k;
    // the cylinder r = const, from the xy plane to the point's height
    if (r > 0.02 && Math.abs(z) > 0.02) {
      const shell = new Mesh(
        new CylinderGeometry(r, r, Math.abs(z), 48, 1, true),
        new MeshLambertMaterial({ color: p.accent, transparent: true, opacity: 0.16, side: DoubleSide, depthWrite: false }),
      );
      shell.position.set(0, z / 2, 0);
      dynamic.add(shell);
    }
    if (r > 0.02) {
      const ring = (h: number) => arc(core, (s: number) => core.cylindricalToCartesian(r, s, h), -Math.PI, Math.PI, 64);
      dynamic.add(zTube(ring(0), p.muted, 0.012 * w), zTube(ring(z), p.accent, 0.014 * w));
    }
    const foot = core.cylindricalToCartesian(r, theta, 0);
    const P = core.cylindricalToCartesian(r, theta, z);
    dynamic.add(zDashed([0, 0, 0], foot, p.accent2, 0.018 * w), zDashed(foot, P, p.accent2, 0.018 * w));
    if (r > 0.3 && Math.abs(theta) > 0.05) {
      dynamic.add(
        zTube(
          arc(core, (s: number) => core.cylindricalToCartesian(0.7 * k, s, 0), 0, theta, 24),
          p.accent,
          0.016 * w,
        ),
      );
      dynamic.add(zLabel('θ', core.cylindricalToCartesian(0.45 * k, theta / 2, 0), p.accent, 0.3 * k));
    }
    dynamic.add(zMarker(foot, p.muted, 0.06 * k, dot), zMarker(P, p.accent2, 0.12 * k, dot));
    // P's name beyond the point as seen on screen (below it when P is behind the origin), drawn over the axes
    const tag = zLabel('P', P, p.accent2, 0.4 * k);
    tag.position.copy(clearOf(atZUp(P), view.camera, 0.5 * k));
    onTop(tag);
    dynamic.add(tag);
    // r's name beside its segment, z's beside the vertical, each turned off the radius (a radius
    // seen end on would pile them up with P's)
    const beside = (rad: number) => theta + (0.45 * k) / Math.max(rad, 0.6);
    if (r > 0.4) dynamic.add(zLabel('r', core.cylindricalToCartesian(r * 0.6, beside(r * 0.6), 0), p.accent2, 0.32 * k));
    if (Math.abs(z) > 0.4) dynamic.add(zLabel('z', core.cylindricalToCartesian(r, beside(r), z / 2), p.accent2, 0.32 * k));
    scene.add(dynamic);
  };

  return turnableView<CylState>({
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
const widget: WidgetModule<CylState> = { createView, drag: turnDrag };

export default widget;
