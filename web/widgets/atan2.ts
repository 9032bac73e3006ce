// atan2: drag P through the four quadrants and onto the axes. atan2(y, x) is drawn as a solid
// ray with its arc; arctan(y/x) as a dashed ray, in red and named « faux » when it misses P.
// The axes are neutral here: red means « faux ». The pointer snaps onto the axes near them, so
// that the table's rows x = 0 and y = 0 are reachable by hand.
import { fr } from '../format.mjs';
import { angles, caseOf } from './atan2.model.mjs';
import type { S } from './atan2.model.mjs';
import { createPlane2D, type Plane2D, TOUCH_REACH, touchHandle } from './plan-cartesien';
import { arcPoints } from './polaire-2d.model.mjs';
import type { View, ViewContext, WidgetModule } from './types';

type Atan2View = View<S> & { plane: Plane2D };

/** Within this distance of an axis (plane units), the dragged point lands on it. */
const SNAP = 0.2;

function createView({ core, renderer, canvas, palette }: ViewContext): Atan2View {
  const plane = createPlane2D(renderer, palette, (p) => [p.text, p.text]);
  const handle = touchHandle(canvas);
  return {
    plane,
    render(state: S) {
      const p = plane.palette();
      const { x, y } = state;
      const { atan2, arctan, wrong } = angles(state, core);
      const origin = caseOf(x, y) === 0;
      plane.begin();
      // each quadrant's name in its corner, or nearer an axis when a ray would run through it
      const rays = arctan === null ? [atan2] : [atan2, arctan];
      const hit = (at: number[], within = 14) =>
        rays.some((t) => {
          const d = Math.abs(core.degrees(core.cartesianToPolar(at[0], at[1])[1] - t)) % 360;
          return Math.min(d, 360 - d) < within;
        });
      // « O » below left of the pole, or in the first free corner round it
      const corners = [
        [-0.28, -0.3],
        [0.28, -0.3],
        [-0.28, 0.3],
      ];
      plane.origin(origin ? corners[0] : (corners.find((c) => !hit(c, 25)) ?? corners[0]));
      for (const [q, at, aside] of [
        ['I', [3.3, 3.5], [3.9, 1.5]],
        ['II', [-3.3, 3.5], [-3.9, 1.5]],
        ['III', [-3.3, -3.5], [-3.9, -1.5]],
        ['IV', [3.3, -3.5], [3.9, -1.5]],
      ] as [string, number[], number[]][])
        plane.tag(`q${q}`, q, hit(at) ? aside : at, p.muted, 1.1);
      // atan2: solid ray, arc, name at the end of the ray
      // the rays reach P even in a corner of the grid
      const r = core.cartesianToPolar(x, y)[0];
      const reach = Math.max(4.1, r);
      const end = core.polarToCartesian(reach, atan2);
      plane.band('atan2', [[0, 0], end], p.accent, 3);
      if (!origin) {
        plane.band('arc', arcPoints(core.degrees(atan2), core, 0.75), p.accent, 3);
        plane.tagBeside(
          'atan2',
          `atan2 = ${fr(core.degrees(atan2), 1)}°`,
          core.polarToCartesian(2.3, atan2),
          core.polarToCartesian(1, atan2),
          1,
          p.accent,
          0.9,
        );
      } else plane.tag('atan2', 'atan2(0, 0) = 0', [2.6, 0.5], p.accent, 0.9);
      // arctan(y/x): dashed, red and named « faux » when it misses P
      if (arctan !== null) {
        const color = wrong ? p.axisX : p.accent2;
        plane.band('arctan', [[0, 0], core.polarToCartesian(reach, arctan)], color, wrong ? 3 : 2, [0.2, 0.13]);
        const name = wrong ? 'arctan(y/x)\u00a0: faux' : 'arctan(y/x)\u00a0: juste';
        plane.tagBeside('arctan', name, core.polarToCartesian(2.6, arctan), core.polarToCartesian(1, arctan), -1, color, 0.9);
      } else {
        plane.tag('arctan', 'arctan(y/x)\u00a0: indéfini', origin ? [-2.3, -1] : [2.1, y > 0 ? -0.45 : 0.45], p.axisX, 0.9);
      }
      plane.dot('P', [x, y], 0.13, p.accent2);
      handle.place(x, y, plane.camera);
      // P's name across atan2's ray from atan2's name
      if (!origin) plane.tagBeside('P', 'P', core.polarToCartesian(r + 0.2, atan2), core.polarToCartesian(1, atan2), -1, p.accent2, 1.15);
      else plane.tag('P', 'P', [0.3, 0.32], p.accent2, 1.15);
      plane.legend(['x vers la droite', 'y vers le haut']);
      plane.end();
    },
    resize: plane.resize,
    repaint: plane.repaint,
    dispose() {
      handle.dispose();
      plane.dispose();
    },
  };
}

/** A coordinate from the pointer: onto the axis within SNAP, else rounded to the sliders' 0,1 step. */
const snap = (v: number) => (Math.abs(v) < SNAP ? 0 : Math.round(Math.min(4, Math.max(-4, v)) * 10) / 10);

const widget: WidgetModule<S> = {
  createView,
  drag(host, e, view) {
    const [px, py] = (view as Atan2View).plane.pointer(e.x, e.y);
    // a finger must start on P to drag it: elsewhere a touch is a tap or a swipe
    if (e.first && e.pointerType === 'touch' && host.core.cartesianToPolar(px - host.state.x, py - host.state.y)[0] > TOUCH_REACH)
      return false;
    return { x: snap(px), y: snap(py) };
  },
};

export default widget;
