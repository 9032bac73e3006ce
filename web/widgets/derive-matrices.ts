// derive-matrices: the error curves of the core's drift experiment on a log scale, and the f32
// and f64 frames whose right angle closes by the matrices' error (magnified), drawn flat with
// an orthographic camera. Lines are bands (ribbons) whose width follows the palette's weight,
// as in the projector theme; every position comes from drift-plot.mjs and the core.
import { type Color, Group, Mesh, MeshBasicMaterial, OrthographicCamera, Scene, Vector3 } from 'three';
import { figure } from './derive-matrices.model.mjs';
import type { S as DriftState } from './derive-matrices.model.mjs';
import { type Layout, NARROW, WIDE } from './drift-plot.mjs';
import { disposeScene, label, ribbon, type Palette } from './scene';
import type { View, ViewContext } from './types';

/** The least height of a label's sprite in CSS pixels: its glyphs are 0.8 of it (≥ 12 px). */
const MIN_LABEL_PX = 15;

function createView({ core, renderer, palette }: ViewContext): View<DriftState> {
  const scene = new Scene();
  const camera = new OrthographicCamera(-WIDE.box.w / 2, WIDE.box.w / 2, WIDE.box.h / 2, -WIDE.box.h / 2, -10, 10);
  camera.position.z = 5;
  let p = palette;
  let layer = new Group();
  /** a tall canvas (a phone) gets the narrow layout, the frames above the plot */
  let lay: Layout = WIDE;
  /** the height of a label, box units: the layout's, never under MIN_LABEL_PX on screen */
  let size = WIDE.text;
  const v3 = (q: ArrayLike<number>) => new Vector3(q[0] - lay.box.w / 2, q[1] - lay.box.h / 2, 0);

  const band = (pts: ArrayLike<number>[], color: Color, width = 1, dash?: [number, number]) => {
    const m = new Mesh(ribbon(Array.from(pts, v3), 0.012 * width * p.weight, dash), new MeshBasicMaterial({ color }));
    layer.add(m);
  };
  const tag = (text: string, at: ArrayLike<number>, color: Color, anchor: 'start' | 'middle' | 'end' = 'start', scale = 1) => {
    const s = label(text, color, scale * size * (1 + (p.weight - 1) * 0.3));
    const w = s.scale.x;
    s.position.copy(v3(at)).add(new Vector3(anchor === 'start' ? w / 2 : anchor === 'end' ? -w / 2 : 0, 0, 0.1));
    layer.add(s);
  };

  return {
    render(state: DriftState) {
      const fig = figure(state, core, lay);
      const P = lay.plot;
      scene.remove(layer);
      disposeScene(layer);
      layer = new Group();
      const frame: number[][] = [
        [P.x0, P.y0],
        [P.x1, P.y0],
        [P.x1, P.y1],
        [P.x0, P.y1],
        [P.x0, P.y0],
      ];
      band(frame, p.text, 0.8);
      for (const t of fig.ticks.y) {
        band(
          [
            [P.x0 - 0.15, t.at],
            [P.x0, t.at],
          ],
          p.text,
          0.8,
        );
        band(
          [
            [P.x0, t.at],
            [P.x1, t.at],
          ],
          p.grid,
          0.6,
        );
        tag(t.text, [P.x0 - 0.25, t.at], p.text, 'end');
      }
      // the x ticks' labels under the axis, the axis's title under them, a label's height apart
      const tickY = P.y0 - 0.25 - size / 2;
      for (const t of fig.ticks.x) {
        band(
          [
            [t.at, P.y0],
            [t.at, P.y0 - 0.15],
          ],
          p.text,
          0.8,
        );
        tag(t.text, [t.at, tickY], p.text, 'middle');
      }
      tag('produits effectués (échelle linéaire)', [(P.x0 + P.x1) / 2, tickY - size - 0.05], p.text, 'middle');
      tag(fig.yTitle, [P.x0, P.y1 + 0.35], p.text);
      for (const c of fig.curves) {
        const old = c.cls.includes('curve-old');
        const color = old ? p.muted : c.cls.includes('matrix') ? p.accent : p.accent2;
        const thin = c.cls.includes('curve-64');
        band(c.points, color, thin ? 1.6 : 3);
      }
      for (const t of fig.tags) tag(t.text, [t.at[0], t.at[1] + 0.15], p.text);
      for (const f of fig.frames) {
        band([f.o, f.x, f.xy, f.y, f.o], p.plane, 1);
        band([f.o, f.x], p.axisX, 2.5);
        band([f.o, f.y], p.axisY, 2.5, [0.2, 0.12]);
        tag('x′', [f.x[0] + 0.1, f.x[1]], p.axisX);
        tag('y′', [f.y[0] - 0.1, f.y[1] + 0.3], p.axisY, 'end');
        tag(f.name, [f.o[0], f.o[1] - 0.45], p.text);
      }
      // the narrow layout has no room for the legend's lines: the caption says them
      if (lay === WIDE) fig.legend.forEach((l, i) => tag(l, [0.3, lay.box.h - 0.4 - 0.48 * i], p.text, 'start', 0.9));
      scene.add(layer);
      renderer.setClearColor(p.bg);
      renderer.render(scene, camera);
    },
    resize(w, h) {
      // the stage's shape (web/styles: taller on a phone) picks the layout; the whole box in
      // view, centred, whatever the canvas's shape
      const a = w / h;
      lay = a < 1.2 ? NARROW : WIDE;
      const { box } = lay;
      const half = a >= box.w / box.h ? { x: (box.h / 2) * a, y: box.h / 2 } : { x: box.w / 2, y: box.w / 2 / a };
      Object.assign(camera, { left: -half.x, right: half.x, top: half.y, bottom: -half.y });
      camera.updateProjectionMatrix();
      size = Math.max(lay.text, (MIN_LABEL_PX * 2 * half.x) / w);
    },
    repaint(next: Palette) {
      p = next;
    },
    dispose: () => disposeScene(scene),
  };
}

export default { createView };
