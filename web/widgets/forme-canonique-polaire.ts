// forme-canonique-polaire: the pair after the step on view of the canonicalization (from the
// core's canonicalPolarSteps), drawn as its construction, the pair before that step as a
// ghost: the point P never moves, only the way to reach it changes.
import { fr } from '../format.mjs';
import { construction, pair } from './polar-construction.mjs';
import { after, extent } from './forme-canonique-polaire.model.mjs';
import type { S } from './forme-canonique-polaire.model.mjs';
import { createSketch } from './polar-sketch';
import type { Palette } from './scene';
import type { View, ViewContext, WidgetModule } from './types';

type XY = [number, number];

/** Whether the ray from the pole along the unit vector `d` runs through the box of half sizes `hw`, `hh` centred at `k`. */
function crosses(d: ArrayLike<number>, k: XY, hw: number, hh: number): boolean {
  if (Math.abs(d[1]) < 1e-9 || Math.sign(d[1]) !== Math.sign(k[1])) return false;
  const t0 = (Math.abs(k[1]) - hh) / Math.abs(d[1]),
    t1 = (Math.abs(k[1]) + hh) / Math.abs(d[1]);
  const x0 = Math.min(d[0] * t0, d[0] * t1),
    x1 = Math.max(d[0] * t0, d[0] * t1);
  return x1 >= k[0] - hw && x0 <= k[0] + hw;
}

function createView({ core, renderer, palette }: ViewContext): View<S> {
  const sketch = createSketch();
  let p: Palette = palette;
  renderer.setClearColor(p.bg);
  return {
    render(state) {
      const E = extent(state);
      sketch.begin(p, E);
      const scale = E / 4.7;
      const opts = { arc: 0.6 * scale, growth: 0.35 * scale, reach: E - 0.4 };
      const rays: XY[] = [];
      if (state.etape > 0) {
        const before = after(state, core, state.etape - 1);
        const ghost = construction(core, before.r, before.theta, opts);
        sketch.construction(ghost, p.accent, { opacity: 0.4, width: 2 });
        rays.push(ghost.unit, [-ghost.unit[0], -ghost.unit[1]]);
      }
      const now = after(state, core);
      const c = construction(core, now.r, now.theta, opts);
      sketch.construction(c, p.accent2, { width: 3.2 });
      const grow = (1 + (p.weight - 1) * 0.3) * scale;
      sketch.disc(c.point, 0.14 * scale, p.accent2);
      const right = c.point[0] > 0;
      sketch.text('P', [c.point[0] + (right ? 0.3 : -0.3) * scale, c.point[1] + 0.32 * scale], p.accent2, 0.42 * grow);
      // the step's pair in a bottom corner, else a top one: the first that no drawn ray crosses
      const caption = `étape ${fr(state.etape)}\u00a0: ${pair(now.r, now.theta)}`;
      rays.push(c.unit, [-c.unit[0], -c.unit[1]]);
      const hw = caption.length * 0.34 * grow * 0.29,
        hh = 0.2 * grow;
      const corners: XY[] = [
        [E * 0.45, -E + 0.35 * grow],
        [-E * 0.45, -E + 0.35 * grow],
        [-E * 0.45, E - 0.35 * grow],
        [E * 0.45, E - 0.35 * grow],
      ];
      const at = corners.find((k) => !rays.some((d) => crosses(d, k, hw, hh))) ?? corners[0];
      sketch.text(caption, at, p.text, 0.34 * grow);
      renderer.render(sketch.scene, sketch.camera);
    },
    resize: (w, h) => sketch.resize(w, h),
    repaint(next) {
      p = next;
      renderer.setClearColor(p.bg);
    },
    dispose: () => sketch.dispose(),
  };
}

const widget: WidgetModule<S> = { createView };
export default widget;
