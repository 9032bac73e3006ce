// derive-matrices: the error curves of the core's drift experiment on a log scale, and the f32
// and f64 frames whose right angle closes by the matrices' error (magnified), drawn flat with
// an orthographic camera. Lines are bands (ribbons) whose width follows the palette's weight,
// as in the projector theme; every position comes from drift-plot.mjs and the core.
import { type Color, Group, Mesh, MeshBasicMaterial, OrthographicCamera, Scene, Vector3 } from 'three';
import { figure } from './derive-matrices.model.mjs';
import type { S as DriftState } from './derive-matrices.model.mjs';
import { BOX, PLOT } from './drift-plot.mjs';
import { disposeScene, label, ribbon, type Palette } from './scene';
import type { View, ViewContext } from './types';

const v3 = (p: ArrayLike<number>) => new Vector3(p[0] - BOX.w / 2, p[1] - BOX.h / 2, 0);

function createView({ core, renderer, palette }: ViewContext): View<DriftState> {
  const scene = new Scene();
  const camera = new OrthographicCamera(-BOX.w / 2, BOX.w / 2, BOX.h / 2, -BOX.h / 2, -10, 10);
  camera.position.z = 5;
  let p = palette;
  let layer = new Group();
  /** labels grow a little on a small canvas (a phone), so that their text stays readable */
  let grow = 1;

  const band = (pts: ArrayLike<number>[], color: Color, width = 1, dash?: [number, number]) => {
    const m = new Mesh(ribbon(Array.from(pts, v3), 0.012 * width * p.weight, dash), new MeshBasicMaterial({ color }));
    layer.add(m);
  };
  const tag = (text: string, at: ArrayLike<number>, color: Color, size = 0.42, anchor: 'start' | 'middle' | 'end' = 'start') => {
    const s = label(text, color, size * grow * (1 + (p.weight - 1) * 0.3));
    const w = s.scale.x;
    s.position.copy(v3(at)).add(new Vector3(anchor === 'start' ? w / 2 : anchor === 'end' ? -w / 2 : 0, 0, 0.1));
    layer.add(s);
  };

  return {
    render(state: DriftState) {
      const fig = figure(state, core);
      scene.remove(layer);
      disposeScene(layer);
      layer = new Group();
      const frame: number[][] = [
        [PLOT.x0, PLOT.y0],
        [PLOT.x1, PLOT.y0],
        [PLOT.x1, PLOT.y1],
        [PLOT.x0, PLOT.y1],
        [PLOT.x0, PLOT.y0],
      ];
      band(frame, p.text, 0.8);
      for (const t of fig.ticks.y) {
        band(
          [
            [PLOT.x0 - 0.15, t.at],
            [PLOT.x0, t.at],
          ],
          p.text,
          0.8,
        );
        band(
          [
            [PLOT.x0, t.at],
            [PLOT.x1, t.at],
          ],
          p.grid,
          0.6,
        );
        tag(t.text, [PLOT.x0 - 0.25, t.at], p.text, 0.4, 'end');
      }
      for (const t of fig.ticks.x) {
        band(
          [
            [t.at, PLOT.y0],
            [t.at, PLOT.y0 - 0.15],
          ],
          p.text,
          0.8,
        );
        tag(t.text, [t.at, PLOT.y0 - 0.45], p.text, 0.4, 'middle');
      }
      tag('produits effectués (échelle linéaire)', [(PLOT.x0 + PLOT.x1) / 2, PLOT.y0 - 1.05], p.text, 0.4, 'middle');
      tag(fig.yTitle, [PLOT.x0, PLOT.y1 + 0.35], p.text, 0.4);
      for (const c of fig.curves) {
        const old = c.cls.includes('curve-old');
        const color = old ? p.muted : c.cls.includes('matrix') ? p.accent : p.accent2;
        const thin = c.cls.includes('curve-64');
        band(c.points, color, thin ? 1.6 : 3);
      }
      for (const t of fig.tags) tag(t.text, [t.at[0], t.at[1] + 0.15], p.text, 0.4);
      for (const f of fig.frames) {
        band([f.o, f.x, f.xy, f.y, f.o], p.plane, 1);
        band([f.o, f.x], p.axisX, 2.5);
        band([f.o, f.y], p.axisY, 2.5, [0.2, 0.12]);
        tag('x′', [f.x[0] + 0.1, f.x[1]], p.axisX, 0.42);
        tag('y′', [f.y[0] - 0.1, f.y[1] + 0.3], p.axisY, 0.42, 'end');
        tag(f.name, [f.o[0], f.o[1] - 0.45], p.text, 0.4);
      }
      // on a phone the legend's lines would not fit at a readable size: the caption says them
      if (grow === 1) fig.legend.forEach((l, i) => tag(l, [0.3, BOX.h - 0.4 - 0.48 * i], p.text, 0.36));
      scene.add(layer);
      renderer.setClearColor(p.bg);
      renderer.render(scene, camera);
    },
    resize(w, h) {
      // the whole box in view, centred, whatever the canvas's shape
      const a = w / h;
      const half = a >= BOX.w / BOX.h ? { x: (BOX.h / 2) * a, y: BOX.h / 2 } : { x: BOX.w / 2, y: BOX.w / 2 / a };
      Object.assign(camera, { left: -half.x, right: half.x, top: half.y, bottom: -half.y });
      camera.updateProjectionMatrix();
      grow = w < 520 ? 1.35 : 1;
    },
    repaint(next: Palette) {
      p = next;
    },
    dispose: () => disposeScene(scene),
  };
}

export default { createView };
