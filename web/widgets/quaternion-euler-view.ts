// The 3D view lesson 19's two conversions share (euler-vers-quaternion, quaternion-vers-euler):
// on the upright stage (the course's left-handed frame, y up, its hand written in the figure;
// the upright ghost), the plane turned by the unit quaternion of the state and the bars of its
// four components, titled with what the widget follows. Draw only: every number from the core.
import { quatBars } from './quat-bars';
import { orient } from './scene';
import type { Core, State, View, ViewContext } from './types';
import { uprightView } from './upright-stage';

/** What a conversion to or from a quaternion shows of a state: the unit q and the bars' title. */
export interface QuaternionFrame {
  q: Float64Array;
  title: string;
}

/** A view of the plane turned by `frame(state).q`, its components as bars on the right (`narrow`: a phone's view, short titles). */
export function createQuaternionEulerView<S extends State>(
  ctx: ViewContext,
  frame: (state: S, core: Core, narrow: boolean) => QuaternionFrame,
): View<S> {
  const { core } = ctx;
  return uprightView<S>(ctx, { distance: [10.5, 9.2], target: [2.6] }, (state, { p, width, height, narrow, camera, body, live }) => {
    const { q, title } = frame(state, core, narrow);
    orient(core, body, q);
    const unit = Math.min(70, 0.22 * height, 0.11 * width);
    live.add(quatBars(q, p, camera, { ndc: narrow ? [0.25, -0.1] : [0.5, -0.05], unit, height, title }));
  });
}
