// quaternion-produit-scalaire: the plane in orientation a (ghost, named) and in orientation b
// (opaque, named), the nose's path along slerp from a to b (the short way, whatever the sign of
// a·b), and, pinned in a corner, the curve of a·b against b's angle (−360° to 360°) with the
// zero line, the marks ±1 and the current point. The course's left-handed frame (y up, z
// forward) through `at`; every number from the core through the model.
import { CircleGeometry, type Group, Mesh, MeshBasicMaterial, type PerspectiveCamera, Vector3 } from 'three';
import { curve, slerpPath, solve, SWEEP } from './quaternion-produit-scalaire.model.mjs';
import type { S as DotState } from './quaternion-produit-scalaire.model.mjs';
import { PLANE } from './plane.mjs';
import { box, pinnedGroup } from './quat-bars';
import { layeredView } from './layered-stage';
import { axes, courseCamera, grid, label, noseTag, orient, plane, type Palette } from './scene';
import { coursePoints, dot } from './spheres';
import type { View, ViewContext, WidgetModule } from './types';
import { mouseDrag } from './mouse-drag';

/** The plot of a·b against b's angle, pinned at `ndc` (its centre), `unit` CSS pixels for a·b = 1, `half` for 360°. */
function dotPlot(
  flat: ArrayLike<number>,
  current: [number, number],
  p: Palette,
  camera: PerspectiveCamera,
  place: { ndc: [number, number]; unit: number; half: number; height: number },
): Group {
  const { g, perPixel } = pinnedGroup(camera, { ndc: place.ndc, unit: place.unit, height: place.height });
  const u = place.unit * perPixel;
  const hx = place.half * perPixel;
  const text = 16 * perPixel * (1 + (p.weight - 1) * 0.3);
  const thin = (0.6 + 0.6 * p.weight) * perPixel;
  const xy = (deg: number, v: number) => new Vector3((deg / SWEEP) * hx, v * u, 0);
  const zero = box(2 * hx, thin * 1.2, p.text);
  g.add(zero);
  for (const s of [1, -1]) {
    const tick = box(2 * hx, perPixel, p.muted);
    tick.position.set(0, s * u, 0);
    const mark = label(s > 0 ? '1' : '−1', p.muted, text * 0.85);
    mark.center.set(1, 0.5);
    mark.position.set(-hx - 3 * perPixel, s * u, 0);
    g.add(tick, mark);
  }
  const mid = box(perPixel, 2 * u, p.muted);
  g.add(mid);
  for (let i = 0; i + 3 < flat.length; i += 2) {
    const a = xy(flat[i], flat[i + 1]);
    const b = xy(flat[i + 2], flat[i + 3]);
    const d = b.clone().sub(a);
    if (d.lengthSq() === 0) continue;
    const piece = box(2.6 * thin, d.length() + thin, p.accent2);
    piece.position.copy(a).add(b).multiplyScalar(0.5);
    piece.rotation.z = Math.atan2(d.y, d.x) - Math.PI / 2;
    g.add(piece);
  }
  const point = new Mesh(
    new CircleGeometry(6 * perPixel * Math.sqrt(p.weight), 24),
    new MeshBasicMaterial({ color: p.accent, depthTest: false }),
  );
  point.renderOrder = 11;
  point.position.copy(xy(current[0], current[1]));
  g.add(point);
  for (const [deg, name] of [
    [-SWEEP, '−360°'],
    [0, '0°'],
    [SWEEP, '360°'],
  ] as const) {
    const l = label(name, p.muted, text * 0.85);
    l.position.copy(xy(deg, -1)).add(new Vector3(0, -text * 0.9, 0));
    g.add(l);
  }
  const title = label(place.half < 100 ? 'a·b' : 'a·b selon l’angle de b', p.text, text);
  title.center.set(0.5, 0.5);
  title.position.set(0, u + text * 1.1, 0);
  g.add(title);
  return g;
}

function createView(ctx: ViewContext): View<DotState> {
  const { core } = ctx;
  let ghostA: Group;
  let body: Group;
  return layeredView<DotState>(ctx, {
    // wide: the planes on the left, the plot on the right; a phone: the planes above the plot
    camera: (c, w) => courseCamera(c, -25, 25, w < 480 ? 9.5 : 8, w < 480 ? [2.4, 0.2, 0] : [1.6, 0.4, 0]),
    titles: ({ narrow }) =>
      narrow
        ? ['main gauche, y en haut', 'a\u00a0: transparent\u00a0; b\u00a0: opaque']
        : ['main gauche, y vers le haut, z vers l’avant', 'a en transparence, b opaque', 'points\u00a0: le nez le long de slerp de a à b'],
    build({ p, small, fixed }) {
      fixed.add(grid(p), axes(p, 2.2));
      ghostA = plane(p, { ghost: true });
      body = plane(p);
      // a and b named ahead of each plane's nose
      noseTag(ghostA, 'a', p.text, 0.05 * (1 + (p.weight - 1) * 0.3) * small);
      noseTag(body, 'b', p.text, 0.05 * (1 + (p.weight - 1) * 0.3) * small);
      fixed.add(ghostA, body);
    },
    draw(state, { p, width, height, camera, live }) {
      const s = solve(state, core);
      orient(core, ghostA, s.qa);
      orient(core, body, core.quatNormalize(s.qb));
      const pts = coursePoints(slerpPath(core, s.qa, s.qb, PLANE.nose, 24));
      for (const pt of pts) live.add(dot(pt, p.accent2, 0.035 * Math.sqrt(p.weight)));
      // the plot at the right of the view, the planes on its left (the camera looks to their right)
      const unit = Math.min(60, height * 0.2);
      const half = Math.min(150, width * 0.2);
      const ndc: [number, number] = [1 - (2 * (half + 24)) / width, -0.3];
      live.add(dotPlot(curve(state, core), [state.tb, s.dot], p, camera, { ndc, unit, half, height }));
    },
  });
}

const widget: WidgetModule<DotState> = {
  createView,
  // a finger scrolls the page; a mouse or a pen turns b
  drag: mouseDrag((host, e) => {
    const tb = Math.max(-SWEEP, Math.min(SWEEP, host.state.tb + e.dx));
    return { tb: Math.round(tb) };
  }),
};

export default widget;
