// alias-polaires: the point P = (r ; θ) and its aliases ((−1)ᵏ r ; θ + k·180°), each drawn as
// its own construction (turn, then walk, backwards when negative): they all land on P. The
// alias the reader puts forward is drawn in full, the others as ghosts.
import { fr } from '../format.mjs';
import { alias, aliases } from './alias-polaires.model.mjs';
import { construction, pair } from './polar-construction.mjs';
import type { S } from './alias-polaires.model.mjs';
import { createSketch } from './polar-sketch';
import type { Palette } from './scene';
import type { View, ViewContext, WidgetModule } from './types';

const EXTENT = 4.7;

function createView({ core, renderer, palette }: ViewContext): View<S> {
  const sketch = createSketch();
  let p: Palette = palette;
  renderer.setClearColor(p.bg);
  return {
    render(state) {
      sketch.begin(p, EXTENT);
      const lo = Math.min(state.kmin, state.kmax);
      const ring = (k: number) => 0.45 + 0.22 * Math.max(0, k - lo);
      const colour = (k: number) => (k % 2 === 0 ? p.accent2 : p.accent);
      for (const a of aliases(state, core)) {
        if (a.k === state.k) continue;
        sketch.construction(construction(core, a.r, a.theta, { arc: ring(a.k) }), colour(a.k), { opacity: 0.4, width: 2 });
      }
      const f = alias(state, core, state.k);
      const c = construction(core, f.r, f.theta, { arc: ring(f.k) });
      sketch.construction(c, colour(f.k), { width: 3.2 });
      const grow = 1 + (p.weight - 1) * 0.3;
      sketch.disc(c.point, 0.14, p.accent2);
      const right = c.point[0] > 0;
      sketch.text('P', [c.point[0] + (right ? 0.3 : -0.3), c.point[1] + 0.32], p.accent2, 0.42 * grow);
      // the alias on view, named at the end of its ray (inside the figure)
      const [ux, uy] = c.unit;
      sketch.text(`k = ${fr(f.k)}`, [3.7 * ux + 0.25 * uy, 3.7 * uy - 0.25 * ux + 0.2], colour(f.k), 0.32 * grow);
      sketch.text(pair(f.r, f.theta), [EXTENT * 0.45, -EXTENT + 0.35 * grow], p.text, 0.34 * grow);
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
