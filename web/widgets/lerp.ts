// lerp: the segment from a to b, the frames of the 2 s animation as small dots (every one the
// core's lerpFrames), and the point l = lerp(a, b, β) on it. Draw only.
import { compute } from './lerp.model.mjs';
import type { S } from './lerp.model.mjs';
import { createPlane2D } from './plan-cartesien';
import type { View, ViewContext, WidgetModule } from './types';

function createView({ core, renderer, palette }: ViewContext): View<S> {
  const plane = createPlane2D(renderer, palette);
  return {
    render(state: S) {
      const p = plane.palette();
      const c = compute(state, core);
      plane.begin();
      plane.band('segment', [c.a, c.b], p.muted, 1.4, [0.16, 0.1]);
      // the frames: small dots, the one nearest β ringed
      for (let i = 0; i < c.count; i++) {
        plane.dot(`f${i}`, [c.frames[3 * i], c.frames[3 * i + 1]], i + 1 === c.frame ? 0.09 : 0.05, p.accent);
      }
      plane.dot('a', c.a, 0.12, p.text);
      plane.dot('b', c.b, 0.12, p.text);
      plane.dot('l', c.l, 0.15, p.accent2);
      // each name beside its point, across the segment (its direction from the core)
      const dir = core.cartesianToPolar(c.b[0] - c.a[0], c.b[1] - c.a[1]);
      const u = core.polarToCartesian(1, dir[1]);
      plane.tagBeside('a', 'a', c.a, u, -1, p.text, 1.1);
      plane.tagBeside('b', 'b', c.b, u, -1, p.text, 1.1);
      plane.tagBeside('l', 'l', c.l, u, 1, p.accent2, 1.15);
      plane.legend(['x vers la droite', 'y vers le haut', `• ${c.count} images en 2 s`]);
      plane.end();
    },
    resize: plane.resize,
    repaint: plane.repaint,
    dispose: plane.dispose,
  };
}

const widget: WidgetModule<S> = { createView };

export default widget;
