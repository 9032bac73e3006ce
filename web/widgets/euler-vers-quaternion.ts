// euler-vers-quaternion: the plane turned by q = h·p·b of the chosen angles, against its upright
// ghost, and the bars of q's components, titled with the one under focus (the shared view of
// lesson 19). A mouse or a pen turns heading (sideways) and pitch (up and down); a finger
// scrolls the page.
import { focusIndex, solve } from './euler-vers-quaternion.model.mjs';
import type { S as EulerQuatState } from './euler-vers-quaternion.model.mjs';
import { mouseDrag } from './mouse-drag';
import { PARTS } from './euler-quaternion-terms.mjs';
import { createQuaternionEulerView } from './quaternion-euler-view';
import type { ViewContext, WidgetModule } from './types';

const clamp = (x: number, lo: number, hi: number) => Math.round(Math.max(lo, Math.min(hi, x)));

const widget: WidgetModule<EulerQuatState> = {
  createView: (ctx: ViewContext) =>
    createQuaternionEulerView<EulerQuatState>(ctx, (state, core) => ({
      q: solve(state, core).q,
      title: `q = h·p·b, ${PARTS[focusIndex(state)]} suivie`,
    })),
  drag: mouseDrag((host, e) => ({ h: clamp(host.state.h + e.dx, -180, 180), p: clamp(host.state.p + e.dy, -90, 90) })),
};

export default widget;
