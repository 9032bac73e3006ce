// orientation-direction: two views side by side, seen from the same camera. Left, an arrow
// along the direction (h ; p), twisted by b about its own axis: it looks the same whatever b.
// Right, the plane along the same direction, twisted by the same b: its wings turn (the
// untwisted plane stays as a ghost). The twist arc rides on the axis in both. The course's
// left-handed frame (y up, z forward) is drawn through `at`; orientations through the core.
import { Group, type PerspectiveCamera, Scene } from 'three';
import { ARROW, orientationsOf, twistOf } from './orientation-direction.model.mjs';
import type { S as TwistState } from './orientation-direction.model.mjs';
import { arrow, axes, courseCamera, disposeScene, grid, lights, orient, plane, type Palette } from './scene';
import { coursePoints, dot, Layer, nameAt, narrowGrow, path, sideBySide } from './spheres';
import { titleLines } from './view-titles';
import type { View, ViewContext, WidgetModule } from './types';

function createView({ core, renderer, palette }: ViewContext): View<TwistState> {
  let p: Palette = palette;
  let camera: PerspectiveCamera = courseCamera(core, -35, 22, 9, [0, 1, 0]);
  const left = new Scene();
  const right = new Scene();
  const fixed = { left: new Layer(), right: new Layer() };
  const live = { left: new Layer(), right: new Layer() };
  left.add(fixed.left, live.left);
  right.add(fixed.right, live.right);
  lights(left);
  lights(right);
  let size = { w: 2, h: 1 };
  let small = 1;
  // a narrow stage (a phone) stacks the two views, one above the other
  let stacked = false;
  let partHeight = 1;
  // the arrow and the planes, rebuilt on a theme change, oriented at each render
  let shaft = new Group();
  let body = new Group();
  let ghost = new Group();

  const build = () => {
    fixed.left.reset();
    fixed.right.reset();
    fixed.left.add(grid(p), axes(p, 2.4));
    fixed.right.add(grid(p), axes(p, 2.4));
    shaft = new Group();
    // thick, so that it reads as a solid arrow: symmetric about its axis, it cannot show a twist
    shaft.add(arrow([0, 0, 1], ARROW, p.accent2, undefined, undefined, { weight: 2.5 * p.weight }));
    fixed.left.add(shaft);
    ghost = plane(p, { ghost: true });
    body = plane(p);
    // the plane's own axes turn with it: the twist moves x′ and y′, not z′
    body.add(axes(p, 1.7, ['x′', 'y′', 'z′']));
    fixed.right.add(ghost, body);
    const titles = (layer: Layer, lines: string[]) => titleLines(layer, lines, p.text, camera, partHeight);
    titles(
      fixed.left,
      stacked
        ? ['Flèche : 2 nombres', 'main gauche, y en haut']
        : ['Une flèche', 'une direction : 2 nombres (h ; p)', 'main gauche, y vers le haut'],
    );
    titles(
      fixed.right,
      stacked
        ? ['Avion : 3 nombres', 'en transparence : b = 0°']
        : ['Un avion', 'une orientation : 3 nombres (h ; p ; b)', 'en transparence : b = 0°'],
    );
    renderer.setClearColor(p.bg);
  };
  build();

  return {
    render(state: TwistState) {
      const { q, untwisted } = orientationsOf(state, core);
      orient(core, shaft, q);
      orient(core, body, q);
      orient(core, ghost, untwisted);
      const thick = 0.045 * p.weight;
      const grow = (1 + (p.weight - 1) * 0.3) * small;
      const twist = coursePoints(twistOf(state, core));
      const circle = coursePoints(twistOf(state, core, true));
      for (const layer of [live.left, live.right]) {
        layer.reset();
        // every twist lies on this circle about the axis; the arc is the one applied
        layer.add(path(circle, p.muted, thick * 0.3));
        layer.add(path(twist, p.accent, thick));
        layer.add(dot(twist[twist.length - 1], p.accent, 0.07 * grow));
        if (Math.abs(state.b) >= 10) nameAt(layer, 'b', p.accent, twist[20], grow, 0.3);
      }
      sideBySide(renderer, [left, right], camera, size.w, size.h, p.muted, p.bg, stacked);
    },
    resize(w, h) {
      size = { w, h };
      stacked = w / h < 1.3;
      const [pw, ph] = stacked ? [w, h / 2] : [w / 2, h];
      partHeight = ph;
      small = narrowGrow(pw);
      // stacked: the origin sits low and right of centre, so that the y axis and its name rise clear
      // of the two title lines at the top left
      const next = courseCamera(core, -35, 22, stacked ? 7.4 : pw / ph < 0.75 ? 11.5 : 9, stacked ? [-2, 1.15, 0] : [0, 1, 0]);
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

const widget: WidgetModule<TwistState> = { createView };

export default widget;
