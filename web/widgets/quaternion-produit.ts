// quaternion-produit: two views side by side (stacked on a narrow stage), seen from the same
// camera. Left, the plane turned by ab; right, by ba; the reference orientation as a ghost in
// both. The course's left-handed frame (y up, z forward) through `at`; orientations from the
// core (a non-unit product turns the plane as its normalized quaternion does: q p q⁻¹ does not
// see the norm).
import { Group, type PerspectiveCamera, Scene } from 'three';
import { solve } from './quaternion-produit.model.mjs';
import type { S as ProductState } from './quaternion-produit.model.mjs';
import { axes, courseCamera, disposeScene, grid, lights, orient, plane, type Palette } from './scene';
import { Layer, sideBySide } from './spheres';
import { titleLines } from './view-titles';
import type { View, ViewContext, WidgetModule } from './types';

function createView({ core, renderer, palette }: ViewContext): View<ProductState> {
  let p: Palette = palette;
  let camera: PerspectiveCamera = courseCamera(core, -35, 22, 9, [0, 0.8, 0]);
  const left = new Scene();
  const right = new Scene();
  const fixed = { left: new Layer(), right: new Layer() };
  left.add(fixed.left);
  right.add(fixed.right);
  lights(left);
  lights(right);
  let size = { w: 2, h: 1 };
  let stacked = false;
  let partHeight = 1;
  let partWidth = 2;
  let bodies = { ab: new Group(), ba: new Group() };

  const build = () => {
    fixed.left.reset();
    fixed.right.reset();
    bodies = { ab: plane(p), ba: plane(p) };
    for (const [layer, body] of [
      [fixed.left, bodies.ab],
      [fixed.right, bodies.ba],
    ] as const) {
      layer.add(grid(p), axes(p, 2.4), plane(p, { ghost: true }), body);
      // the plane's own axes turn with it
      body.add(axes(p, 1.5, ['x′', 'y′', 'z′']));
    }
    const titles = (layer: Layer, lines: string[]) => titleLines(layer, lines, p.text, camera, partHeight);
    // a part narrower than a phone's half keeps short lines, each inside its own half
    const narrow = partWidth < 340;
    titles(fixed.left, narrow ? ['ab : b puis a'] : ['ab', 'b d’abord, puis a (axes du monde)', 'main gauche, y vers le haut']);
    titles(fixed.right, narrow ? ['ba : a puis b'] : ['ba', 'a d’abord, puis b (axes du monde)', 'en transparence : la référence']);
    renderer.setClearColor(p.bg);
  };
  build();

  return {
    render(state: ProductState) {
      const s = solve(state, core);
      orient(core, bodies.ab, core.quatNormalize(s.ab));
      orient(core, bodies.ba, core.quatNormalize(s.ba));
      sideBySide(renderer, [left, right], camera, size.w, size.h, p.muted, p.bg, stacked);
    },
    resize(w, h) {
      size = { w, h };
      stacked = w / h < 1.3;
      const [pw, ph] = stacked ? [w, h / 2] : [w / 2, h];
      partHeight = ph;
      partWidth = pw;
      const next = courseCamera(core, -35, 22, stacked ? 7.4 : pw / ph < 0.75 ? 11.5 : 9, stacked ? [-1.6, 0.9, 0] : [0, 0.8, 0]);
      next.aspect = pw / ph;
      next.updateProjectionMatrix();
      camera = next;
      build();
    },
    repaint(next: Palette) {
      p = next;
      build();
    },
    dispose() {
      disposeScene(left);
      disposeScene(right);
    },
  };
}

const widget: WidgetModule<ProductState> = { createView };

export default widget;
