// slerp: two orientations, the plane at slerp(q0, q1, t), and the path of its nose along the
// arc — the short way or the long way. The path uses the core's zero-copy batch forms.
import { Scene } from 'three';
import { view as wasmView } from '../core/index';
import type { State } from './controls';
import { PLANE } from './plane.mjs';
import { at as slerpAt, ends } from './slerp.model.mjs';
import { axes, courseCamera, disposeScene, grid, lights, orient, plane, polyline, setPoints, type Palette } from './scene';
import type { HostApi, View, ViewContext, WidgetModule } from './types';
import { fr } from '../format.mjs';

const SAMPLES = 96;

function createView({ core, renderer, palette }: ViewContext): View {
  const camera = courseCamera(core, -35, 22, 8);
  const samples = new core.Float64Buffer(4 * SAMPLES);
  const points = new core.Float64Buffer(3 * SAMPLES);
  const nose = new Float64Array(PLANE.nose);
  let scene = new Scene();
  let parts: { ghost0: ReturnType<typeof plane>; ghost1: ReturnType<typeof plane>; body: ReturnType<typeof plane>; trail: ReturnType<typeof polyline> };
  let pathKey = '';
  const build = (p: Palette) => {
    disposeScene(scene);
    scene = new Scene();
    lights(scene);
    parts = { ghost0: plane(p, { ghost: true }), ghost1: plane(p, { ghost: true }), body: plane(p), trail: polyline(p.accent2, SAMPLES, true) };
    scene.add(grid(p), axes(p, 2.2), parts.ghost0, parts.ghost1, parts.trail, parts.body);
    renderer.setClearColor(p.bg);
    pathKey = '';
  };
  build(palette);
  return {
    render(state: State) {
      const [q0, q1] = ends(state, core);
      const key = `${q0.join()}|${q1.join()}|${state.way}`;
      if (key !== pathKey) {
        core.slerpSamplesInto(q0, q1, state.way === 'long', samples);
        core.rotateVectorInto(samples, nose, points);
        setPoints(parts.trail, wasmView(core, points));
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

const widget: WidgetModule = {
  createView,
  groups: [
    { legend: 'Orientation de départ q₀', keys: ['h0', 'p0', 'b0'] },
    { legend: 'Orientation d’arrivée q₁', keys: ['h1', 'p1', 'b1'] },
  ],
  actions: (host: HostApi) => [
    {
      label: 'Lancer l’animation (t de 0 à 1)',
      run: async () => {
        await host.animate(
          3000,
          (s) => {
            host.set({ t: Math.round(s * 100) / 100 });
            return {};
          },
          [0, 0.25, 0.5, 0.75, 1],
        );
      },
    },
  ],
  drag(host, e) {
    if (e.first) return null;
    const t = Math.max(0, Math.min(1, (host.state.t as number) + e.dx / 300));
    return { t: Math.round(t * 100) / 100 };
  },
  describe(state) {
    return `L’avion à t = ${fr(state.t as number, 2)} sur le chemin ${state.way === 'long' ? 'le plus long' : 'le plus court'} entre l’orientation de départ et celle d’arrivée, représentées en transparence ; la ligne pointillée suit le nez.`;
  },
};

export default widget;
