// polaire-vers-cartesien: the point P, its projections onto the two axes (x = r cos θ and
// y = r sin θ, dashed lines from P, the segments along the axes named with their values), the
// radius r and the arc θ; both ways on the same figure, the computed numbers in colour. Drag P.
import { fr } from '../format.mjs';
import { arcPoints } from './polaire-2d.model.mjs';
import { fromPlane, point } from './polaire-vers-cartesien.model.mjs';
import type { S } from './polaire-vers-cartesien.model.mjs';
import { createPlane2D, type Plane2D, TOUCH_REACH, touchHandle } from './plan-cartesien';
import type { Palette } from './scene';
import type { View, ViewContext, WidgetModule } from './types';

type PvcView = View<S> & { plane: Plane2D };

function createView({ core, renderer, canvas, palette }: ViewContext): PvcView {
  const plane = createPlane2D(renderer, palette);
  const handle = touchHandle(canvas);
  return {
    plane,
    render(state: S) {
      const p: Palette = plane.palette();
      const { r, theta, x, y } = point(state, core);
      const toPolar = state.sens === 'cartesien';
      plane.begin();
      // the projections, dashed, then the two coordinates along their axes
      plane.band(
        'proj-x',
        [
          [x, y],
          [x, 0],
        ],
        p.muted,
        1,
        [0.16, 0.1],
      );
      plane.band(
        'proj-y',
        [
          [x, y],
          [0, y],
        ],
        p.muted,
        1,
        [0.16, 0.1],
      );
      plane.band(
        'seg-x',
        [
          [0, 0],
          [x, 0],
        ],
        p.axisX,
        toPolar ? 3 : 4.5,
      );
      plane.band(
        'seg-y',
        [
          [0, 0],
          [0, y],
        ],
        p.axisY,
        toPolar ? 3 : 4.5,
      );
      const xColor = toPolar ? p.text : p.axisX,
        yColor = toPolar ? p.text : p.axisY;
      // each coordinate's name at the foot of its projection, on the side away from P (the arc
      // θ stays near the pole); a foot close to O slides along its axis, clear of « O » (below
      // left of the pole), of P and of the arc (above the x axis when x < 0)
      const xa = x >= 0 ? Math.max(x, 1) : Math.min(x, -1.35);
      const ya = Math.abs(y) >= 0.4 ? y : x < 0 ? -0.4 : 0.4;
      plane.tagBeside('x', `x = ${fr(x, 2)}`, [xa, 0], [1, 0], y >= 0 ? -1 : 1, xColor, 0.95);
      plane.tagBeside('y', `y = ${fr(y, 2)}`, [0, ya], [0, 1], x >= 0 ? 1 : -1, yColor, 0.95);
      // the hypotenuse r and the arc θ: thicker when they are what the core computes
      plane.band(
        'radius',
        [
          [0, 0],
          [x, y],
        ],
        p.accent2,
        toPolar ? 3.5 : 2.2,
      );
      if (r > 0) {
        const arc = arcPoints(core.degrees(theta), core, 0.9).map(([ax, ay]: number[]) => [ax, ay]);
        plane.band('arc', arc, p.accent, toPolar ? 3.5 : 2.2);
        // θ's name on the bisector of the angle, far enough out that the wedge between the x
        // axis and the radius holds it (a label about 1,6 × 0,4 units), yet short of P
        const [ux, uy] = core.polarToCartesian(1, theta);
        const half = Math.abs(core.polarToCartesian(1, core.lerp(0, theta, 0.5))[1]);
        const need = (0.8 * Math.abs(uy) + 0.2 * Math.abs(ux) + 0.1) / Math.max(half, 0.05);
        const [bx, ly] = core.polarToCartesian(Math.max(1.35, Math.min(r - 0.6, need)), core.lerp(0, theta, 0.5));
        // near ±180° the bisector runs up the y axis: the name steps right of it
        const lx = Math.abs(bx) < 0.85 ? 0.85 : bx;
        if (Math.abs(theta) > core.radians(6))
          plane.tag('theta', `θ = ${fr(core.degrees(theta), 1)}°`, [lx, ly], toPolar ? p.accent : p.text, 0.9);
        // r’s name beside the radius, on its left (away from the arc): three fifths out on a steep
        // radius (clear of the y bar), halfway on a flat one (clear of x’s name)
        if (r > 1)
          plane.tagBeside(
            'r',
            `r = ${fr(r, 2)}`,
            core.polarToCartesian(Math.abs(uy) > 0.5 ? r * 0.6 : r / 2, theta),
            core.polarToCartesian(1, theta),
            1,
            toPolar ? p.accent2 : p.text,
            0.9,
          );
      }
      plane.dot('P', [x, y], 0.13, p.accent2);
      handle.place(x, y, plane.camera);
      // P's name across the radius from r's
      if (r > 0) plane.tagBeside('P', 'P', core.polarToCartesian(r + 0.2, theta), core.polarToCartesian(1, theta), -1, p.accent2, 1.15);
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

const widget: WidgetModule<S> = {
  createView,
  drag(host, e, view) {
    const [px, py] = (view as PvcView).plane.pointer(e.x, e.y);
    // a finger must start on P to drag it: elsewhere a touch is a tap or a swipe
    if (e.first && e.pointerType === 'touch') {
      const { x, y } = point(host.state, host.core);
      if (host.core.cartesianToPolar(px - x, py - y)[0] > TOUCH_REACH) return false;
    }
    return fromPlane(host.state, host.core, px, py);
  },
};

export default widget;
