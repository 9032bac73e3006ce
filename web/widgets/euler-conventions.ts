// euler-conventions: heading, pitch and bank of a plane, in the course's convention; the
// three rotations played one by one with the plane's own axes moving; M and q beside.
import { Scene } from 'three';
import { conventionAxes } from './convention-switcher';
import { partial, radiansOf } from './euler-conventions.model.mjs';
import type { S as EulerState } from './euler-conventions.model.mjs';
import { PLANE } from './plane.mjs';
import { axes, courseCamera, disposeScene, grid, lights, orient, plane, tube, type Palette } from './scene';
import type { Pose, View, ViewContext, WidgetModule } from './types';

function createView({ core, renderer, palette }: ViewContext): View<EulerState> {
  const camera = courseCamera(core, -35, 22, 8.2, [0, 0.6, 0]);
  let scene = new Scene();
  let body: ReturnType<typeof plane>;
  let marker: ReturnType<typeof tube> | null = null;
  let markerColor = palette.accent;
  let markerRadius = 0.035 * palette.weight;
  const switcher = conventionAxes();
  const build = (p: Palette) => {
    markerColor = p.accent;
    markerRadius = 0.035 * p.weight;
    marker = null;
    disposeScene(scene);
    scene = new Scene();
    lights(scene);
    scene.add(grid(p), axes(p, 2.4));
    body = plane(p);
    // the plane's own axes, named x′, y′, z′, turn with it
    body.add(axes(p, 1.9, ['x′', 'y′', 'z′']));
    scene.add(body);
    scene.add(switcher.build(p));
    renderer.setClearColor(p.bg);
  };
  build(palette);
  return {
    render(state: EulerState, pose: Pose | null) {
      const q = pose ? partial(state, core, pose.stage, pose.s) : core.eulerToQuaternion(...radiansOf(state, core));
      orient(core, body, q);
      switcher.show(state);
      if (marker) {
        scene.remove(marker);
        disposeScene(marker);
        marker = null;
      }
      if (pose && pose.s > 0) {
        // the angle swept so far: the path of the nose (heading, pitch) or of the right wing tip (bank)
        const ref = new Float64Array(pose.stage === 2 ? PLANE.rightWingTip : PLANE.nose);
        const n = 24;
        const pts = new Float64Array(3 * (n + 1));
        for (let i = 0; i <= n; i++)
          pts.set(core.quatRotateVector(partial(state, core, pose.stage, core.lerp(0, pose.s, i / n)), ref), 3 * i);
        marker = tube(markerColor, pts, markerRadius);
        scene.add(marker);
      }
      renderer.render(scene, camera);
    },
    resize(w, h) {
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    },
    repaint: build,
    dispose: () => disposeScene(scene),
  };
}

const widget: WidgetModule<EulerState> = {
  createView,
  drag(host, e) {
    if (e.first) return null;
    const c = host.core;
    const h = Math.round(c.degrees(c.wrapPi(c.radians(host.state.h + e.dx * 0.6))));
    const p = Math.max(-90, Math.min(90, Math.round(host.state.p + e.dy * 0.4)));
    return { h: h === -180 ? 180 : h, p };
  },
};

export default widget;
