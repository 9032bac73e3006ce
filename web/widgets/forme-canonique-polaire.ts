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
      if (state.etape > 0) {
        const before = after(state, core, state.etape - 1);
        sketch.construction(construction(core, before.r, before.theta, opts), p.accent, { opacity: 0.4, width: 2 });
      }
      const now = after(state, core);
      const c = construction(core, now.r, now.theta, opts);
      sketch.construction(c, p.accent2, { width: 3.2 });
      const grow = (1 + (p.weight - 1) * 0.3) * scale;
      sketch.disc(c.point, 0.14 * scale, p.accent2);
      const right = c.point[0] > 0;
      sketch.text('P', [c.point[0] + (right ? 0.3 : -0.3) * scale, c.point[1] + 0.32 * scale], p.accent2, 0.42 * grow);
      sketch.text(`étape ${fr(state.etape)}\u00a0: ${pair(now.r, now.theta)}`, [E * 0.45, -E + 0.35 * grow], p.text, 0.34 * grow);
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
