// quaternion-rotation-vecteur: the vector v (grey), v₁ after a (dashed), v′ after b (solid), the
// arcs its tip follows under a then b, a bead at the step t, the axes of a and b as thin lines
// through the origin, and the result of the other order ab (dotted): the single product ba
// lands on v′, ab elsewhere. The course's left-handed frame (y up, z forward) through `at`;
// every vector from the core.
import { Vector3 } from 'three';
import { solve, tipArc } from './quaternion-rotation-vecteur.model.mjs';
import type { S as SandwichState } from './quaternion-rotation-vecteur.model.mjs';
import { layeredView } from './layered-stage';
import { arrow, at, axes, courseCamera, grid } from './scene';
import { coursePoints, dashed, dot, nameAt, path } from './spheres';
import type { View, ViewContext, WidgetModule } from './types';
import { mouseDrag } from './mouse-drag';

/** The length of the lines drawn along the axes of a and b, on their positive side (course units). */
const AXIS = 2.5;

function createView(ctx: ViewContext): View<SandwichState> {
  const { core } = ctx;
  return layeredView<SandwichState>(ctx, {
    camera: (c, w) => courseCamera(c, -30, 25, w < 480 ? 7.8 : 7.2, [0, w < 480 ? 0.8 : 0.4, 0]),
    titles: ({ narrow }) =>
      narrow
        ? ['main gauche, y en haut', 'v → v₁ (a) → v′ (b)']
        : ['main gauche, y vers le haut, z vers l’avant', 'v → v₁ par a, puis v₁ → v′ par b', 'v′ = (ba) p (ba)⁻¹ ; pointillé : ab'],
    build({ p, fixed }) {
      fixed.add(grid(p), axes(p, 2));
    },
    draw(state, { p, small, live }) {
      const s = solve(state, core);
      const weight = { weight: p.weight };
      const grow = (1 + (p.weight - 1) * 0.3) * small;
      // the axes of a and b: thin lines through the origin, named at their ends
      for (const [aa, name] of [
        [state.a, 'n̂a'],
        [state.b, 'n̂b'],
      ] as const) {
        const n = core.quatToAxisAngle(core.quatFromAxisAngle(new Float64Array(aa.slice(0, 3)), 1));
        // named at its positive end, set off to the right of the line so that a world axis's
        // own name (the line may run along it) stays readable
        const end = at(n).multiplyScalar(AXIS);
        live.add(dashed(end.clone().multiplyScalar(-0.8), end, p.muted, 0.01 * p.weight, 0.1));
        nameAt(live, name, p.text, end.clone().add(new Vector3(0.45 * grow, 0.1, 0)), grow, 0);
      }
      if (!s.zero) {
        const vec = (q: ArrayLike<number>) => [q[1], q[2], q[3]];
        live.add(arrow(s.v, 1, p.muted, 'v', p.text, weight));
        live.add(arrow(vec(s.p1), 1, p.accent, 'v₁', p.text, { ...weight, dash: 'dashed' }));
        live.add(arrow(vec(s.other), 1, p.muted, 'ab', p.text, { ...weight, dash: 'dotted' }));
        live.add(arrow(vec(s.p2), 1, p.accent2, 'v′', p.text, { ...weight, weight: 1.6 * p.weight }));
        const thick = 0.022 * p.weight;
        live.add(path(coursePoints(tipArc(state, core, true)), p.accent, thick));
        live.add(path(coursePoints(tipArc(state, core, false)), p.accent2, thick));
        live.add(dot(at(s.now), p.text, 0.07 * grow));
      } else {
        live.add(dot(new Vector3(), p.text, 0.07 * grow));
      }
    },
  });
}

const widget: WidgetModule<SandwichState> = {
  createView,
  // a finger scrolls the page; a mouse or a pen drags the step t
  drag: mouseDrag((host, e) => {
    const t = Math.max(0, Math.min(2, host.state.t + e.dx / 200));
    return { t: Math.round(t * 100) / 100 };
  }),
};

export default widget;
