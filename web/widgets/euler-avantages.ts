// euler-avantages: the plane oriented by any triple (h ; p ; b), taken as it is, with its own
// axes x′, y′, z′ and the path of its nose while the three rotations are played; the legend
// gives the triple. Every orientation from the core.
import { Group } from 'three';
import { eulerTrail, tripleText } from './euler-triples.mjs';
import model, { LIMIT, radiansOf } from './euler-avantages.model.mjs';
import type { S as AvantagesState } from './euler-avantages.model.mjs';
import { solidTrail, tripleView } from './euler-triple-view';
import { PLANE } from './plane.mjs';
import { axes, orient, plane } from './scene';
import type { View, ViewContext, WidgetModule } from './types';
import { mouseDrag } from './mouse-drag';

/**
 * The plane is drawn this much larger than plane.mjs's, with thick edges, so that it reads at a
 * glance among its axes and trail (its colours, contrasted in both themes, are the widget's:
 * web/styles).
 */
const GROW = 1.25;
/** The nose, where the trail starts: plane.mjs's, on the grown plane. */
const NOSE = PLANE.nose.map((v) => v * GROW);

function createView(ctx: ViewContext): View<AvantagesState> {
  const { core } = ctx;
  let body: Group;
  return tripleView<AvantagesState>(ctx, {
    build(scene, p) {
      body = new Group();
      // its edges drawn as thick rims (as on a projector), so that it reads even seen edge-on
      const shape = plane({ ...p, weight: Math.max(p.weight, 2.5) });
      shape.scale.setScalar(GROW);
      // the plane's own axes, named x′, y′, z′, turn with it
      body.add(shape, axes(p, 1.9 * GROW, ['x′', 'y′', 'z′']));
      scene.add(body);
    },
    draw(state, live, p) {
      orient(core, body, model.compute(state, core).q);
      live.add(solidTrail(eulerTrail(core, radiansOf(state, core), NOSE), p.accent, p));
    },
    legend: (s) => [`(h\u00a0; p\u00a0; b) = ${tripleText([s.h, s.p, s.b])}`, 'trait plein\u00a0: le chemin du nez'],
  });
}

/** Within the fields' range, a whole number of degrees. */
const within = (x: number) => Math.round(Math.max(-LIMIT, Math.min(LIMIT, x)));

const widget: WidgetModule<AvantagesState> = {
  createView,
  // a mouse or a pen turns the heading (across) and the pitch (up and down); a finger scrolls
  // the page, as on every 3D figure it does not start on a handle
  drag: mouseDrag((host, e) => {
    return { h: within(host.state.h + e.dx * 0.6), p: within(host.state.p + e.dy * 0.4) };
  }),
};

export default widget;
