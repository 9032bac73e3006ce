// quaternion-difference: the plane in orientations a and b (ghosts, named), the plane at the
// fraction t of the displacement (opaque), the axis of the chosen sign of d (d or −d) as an
// arrow from the origin, the arc its nose follows from a to b (solid, a bead at its end), and
// the arc of the other sign (dotted): both arcs end on b, one the short way, one the long way.
// The course's left-handed frame (y up, z forward) through `at`; every position and
// orientation from the core.
import { type Group, Vector3 } from 'three';
import { AXIS, pathOf, solve } from './quaternion-difference.model.mjs';
import type { S as DifferenceState } from './quaternion-difference.model.mjs';
import { PLANE } from './plane.mjs';
import { layeredView } from './layered-stage';
import { arrow, at, axes, courseCamera, grid, noseTag, orient, plane } from './scene';
import { coursePoints, dashed, dot, path } from './spheres';
import type { View, ViewContext, WidgetModule } from './types';
import { mouseDrag } from './mouse-drag';

function createView(ctx: ViewContext): View<DifferenceState> {
  const { core } = ctx;
  let ghostA: Group;
  let ghostB: Group;
  let body: Group;
  return layeredView<DifferenceState>(ctx, {
    // a phone's view is small: the camera steps back a little and looks higher, under the titles
    camera: (c, w) => courseCamera(c, -20, 30, w < 480 ? 9 : 8.4, [0, w < 480 ? 0.6 : 0.1, 0]),
    titles: ({ narrow }) =>
      narrow
        ? ['main gauche, y en haut', 'a, b en transparence\u00a0; n̂\u00a0: axe']
        : [
            'main gauche, y vers le haut, z vers l’avant',
            'a et b en transparence\u00a0; n̂\u00a0: l’axe du déplacement',
            'pointillé\u00a0: le chemin de l’autre signe',
          ],
    build({ p, small, fixed }) {
      fixed.add(grid(p), axes(p, 2.2));
      ghostA = plane(p, { ghost: true });
      ghostB = plane(p, { ghost: true });
      body = plane(p);
      // a and b named ahead of each ghost's nose
      noseTag(ghostA, 'a', p.text, 0.05 * (1 + (p.weight - 1) * 0.3) * small);
      noseTag(ghostB, 'b', p.text, 0.05 * (1 + (p.weight - 1) * 0.3) * small);
      fixed.add(ghostA, ghostB, body);
    },
    draw(state, { p, live }) {
      const s = solve(state, core);
      orient(core, ghostA, s.qa);
      orient(core, ghostB, s.qb);
      orient(core, body, s.qt);
      const thick = 0.03 * p.weight;
      if (!s.ofUsed.none) {
        const name = state.signe === 'moins-d' ? 'n̂ de −d' : 'n̂ de d';
        live.add(arrow(s.ofUsed.axis, AXIS, p.accent, name, p.accent, { weight: p.weight }));
        live.add(dashed(new Vector3(), at(s.ofUsed.axis).multiplyScalar(-AXIS * 0.8), p.accent, 0.012 * p.weight, 0.12));
        const nose = coursePoints(pathOf(core, s.used, s.qa, PLANE.nose));
        live.add(path(nose, p.accent2, thick), dot(nose[nose.length - 1], p.accent2, 0.08 * Math.sqrt(p.weight)));
      }
      const other = state.signe === 'moins-d' ? s.d : s.md;
      const ofOther = state.signe === 'moins-d' ? s.ofD : s.ofMd;
      if (!ofOther.none) {
        const pts = coursePoints(pathOf(core, other, s.qa, PLANE.nose, 96));
        for (let i = 0; i + 1 < pts.length; i += 3) live.add(dot(pts[i], p.muted, 0.025 * Math.sqrt(p.weight)));
      }
    },
  });
}

const widget: WidgetModule<DifferenceState> = {
  createView,
  // a finger scrolls the page; a mouse or a pen drags t along the displacement
  drag: mouseDrag((host, e) => {
    const t = Math.max(0, Math.min(1, host.state.t + e.dx / 300));
    return { t: Math.round(t * 100) / 100 };
  }),
};

export default widget;
