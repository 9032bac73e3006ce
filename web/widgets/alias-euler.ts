// alias-euler: two ghost planes, A and B, each oriented by its own Euler triple, with the path
// its nose follows while the triple's three rotations are played (A a solid tube, B beads).
// Aliases take two routes to one orientation: the ghosts lie exactly on each other. The
// state after the step on view of the canonical form (always the same orientation) is the
// solid plane. Every orientation from the core.
import { eulerTrail, tripleRadians, tripleText } from './euler-triples.mjs';
import model, { after, triple } from './alias-euler.model.mjs';
import type { S as AliasState } from './alias-euler.model.mjs';
import { beadTrail, solidTrail, tripleView } from './euler-triple-view';
import { PLANE } from './plane.mjs';
import { orient, plane } from './scene';
import type { View, ViewContext, WidgetModule } from './types';

function createView(ctx: ViewContext): View<AliasState> {
  const { core } = ctx;
  let ghostA: ReturnType<typeof plane>;
  let ghostB: ReturnType<typeof plane>;
  let shown: ReturnType<typeof plane>;
  return tripleView<AliasState>(ctx, {
    build(scene, p) {
      ghostA = plane(p, { ghost: true });
      ghostB = plane(p, { ghost: true });
      shown = plane(p);
      // the step on view is drawn smaller, inside the ghosts: three planes, one orientation
      shown.scale.setScalar(0.55);
      scene.add(shown, ghostA, ghostB);
    },
    draw(state, live, p) {
      const { qA, qB } = model.compute(state, core);
      orient(core, ghostA, qA);
      orient(core, ghostB, qB);
      const [h, pitch, b] = after(state, core);
      orient(core, shown, core.eulerToQuaternion(h, pitch, b));
      const trail = (which: string) => eulerTrail(core, tripleRadians(core, triple(state, which)), PLANE.nose);
      live.add(solidTrail(trail('A'), p.accent, p));
      live.add(beadTrail(trail('B'), p.accent2, p));
    },
    legend: (s, narrow) =>
      narrow
        ? ['A\u00a0: trait plein, B\u00a0: perles']
        : [
            `A = ${tripleText(triple(s, 'A'))}\u00a0: trait plein`,
            `B = ${tripleText(triple(s, 'B'))}\u00a0: perles`,
            `petit avion\u00a0: ${s.qui} à l’étape ${s.etape}`,
          ],
  });
}

const widget: WidgetModule<AliasState> = { createView };

export default widget;
