// slerp: two orientations, the plane at slerp(q0, q1, t), and the path of its nose along the
// arc — the short way or the long way. The path uses the core's zero-copy batch forms.
import { Scene } from 'three';
import { view as wasmView } from '../core/index';
import { PLANE } from './plane.mjs';
import { at as slerpAt, path } from './slerp.model.mjs';
import type { S as SlerpState } from './slerp.model.mjs';
import { axes, courseCamera, disposeScene, grid, lights, noseTag, orient, plane, tube, type Palette } from './scene';
import type { View, ViewContext, WidgetModule } from './types';

const SAMPLES = 96;

function createView({ core, renderer, palette }: ViewContext): View<SlerpState> {
  const camera = courseCamera(core, -35, 22, 8.2, [0, 0.6, 0]);
  const samples = new core.Float64Buffer(4 * SAMPLES);
  const points = new core.Float64Buffer(3 * SAMPLES);
  const nose = new Float64Array(PLANE.nose);
  let scene = new Scene();
  let parts: {
    ghost0: ReturnType<typeof plane>;
    ghost1: ReturnType<typeof plane>;
    body: ReturnType<typeof plane>;
    trail: ReturnType<typeof tube>;
  };
  let trailColor = palette.accent2;
  // thicker in the projector theme
  let trailRadius = 0.025 * palette.weight;
  let pathKey = '';
  const build = (p: Palette) => {
    disposeScene(scene);
    scene = new Scene();
    lights(scene);
    trailColor = p.accent2;
    trailRadius = 0.025 * p.weight;
    parts = { ghost0: plane(p, { ghost: true }), ghost1: plane(p, { ghost: true }), body: plane(p), trail: tube(p.accent2, []) };
    // the two ends named, not told apart by their place alone: q₀ and q₁ ride ahead of each
    // ghost’s nose
    for (const [ghost, name] of [
      [parts.ghost0, 'q₀'],
      [parts.ghost1, 'q₁'],
    ] as const) {
      // the same size on screen for both ends, however near the camera each one is
      noseTag(ghost, name, p.text, 0.05, 1.35);
    }
    scene.add(grid(p), axes(p, 1.6), parts.ghost0, parts.ghost1, parts.trail, parts.body);
    renderer.setClearColor(p.bg);
    pathKey = '';
  };
  build(palette);
  return {
    render(state: SlerpState) {
      // checked first: the long way between equal orientations throws here, before the core's batch forms
      const [q0, q1] = path(state, core);
      const key = `${q0.join()}|${q1.join()}|${state.way}`;
      if (key !== pathKey) {
        core.slerpSamplesInto(q0, q1, state.way === 'long', false, samples);
        core.rotateVectorInto(samples, nose, points);
        scene.remove(parts.trail);
        disposeScene(parts.trail);
        parts.trail = tube(trailColor, wasmView(core, points), trailRadius);
        scene.add(parts.trail);
        pathKey = key;
      }
      orient(core, parts.ghost0, q0);
      orient(core, parts.ghost1, q1);
      orient(core, parts.body, slerpAt(state, core));
      renderer.render(scene, camera);
    },
    resize(w, h) {
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    },
    repaint: build,
    dispose() {
      disposeScene(scene);
      samples.free();
      points.free();
    },
  };
}

const widget: WidgetModule<SlerpState> = {
  createView,
  drag(host, e) {
    if (e.first) return null;
    const t = Math.max(0, Math.min(1, host.state.t + e.dx / 300));
    return { t: Math.round(t * 100) / 100 };
  },
};

export default widget;
