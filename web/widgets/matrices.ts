// matrices: the plane mapped by the matrix M (or M·Mᵀ), M's rows drawn as the object's axes
// x′, y′, z′ in front of the world's x, y, z (the course's left-handed frame, y up). A matrix
// that is no longer a rotation shears the plane: three.js only applies the core's matrix.
import { Group, Matrix4, Scene } from 'three';
import { row, shown, threeMatrix } from './matrices.model.mjs';
import type { S as MatricesState } from './matrices.model.mjs';
import { arrow, at, axes, courseCamera, disposeScene, grid, label, lights, plane, type Palette } from './scene';
import type { View, ViewContext } from './types';

/** How long the rows are drawn, in units of the plane's frame. */
const ROW = 1.9;

function createView({ core, renderer, palette }: ViewContext): View<MatricesState> {
  const camera = courseCamera(core, -35, 28, 7.6, [0, 0.2, 0]);
  let scene = new Scene();
  let p = palette;
  let body = new Group();
  let rows = new Group();
  const build = (next: Palette) => {
    p = next;
    disposeScene(scene);
    scene = new Scene();
    lights(scene);
    // the world's axes, and the frame's hand and up axis written in the figure
    // the same size on screen whatever the canvas, at the front edge of the grid
    const legend = label('repère main gauche, y vers le haut', p.text, 0.045);
    legend.material.sizeAttenuation = false;
    legend.position.copy(at([1.4, -0.05, -3.4]));
    scene.add(grid(p), axes(p, 2.6), legend);
    body = new Group();
    body.matrixAutoUpdate = false;
    body.add(plane(p));
    rows = new Group();
    scene.add(body, rows);
    renderer.setClearColor(p.bg);
  };
  build(palette);
  const frame = new Matrix4();
  return {
    render(state: MatricesState) {
      const B = shown(state, core);
      const t = threeMatrix(core, B);
      frame.set(t[0], t[1], t[2], 0, t[3], t[4], t[5], 0, t[6], t[7], t[8], 0, 0, 0, 0, 1);
      body.matrix.copy(frame);
      body.matrixWorldNeedsUpdate = true;
      scene.remove(rows);
      disposeScene(rows);
      rows = new Group();
      const colors = [p.axisX, p.axisY, p.axisZ];
      const dashes = ['solid', 'dashed', 'dotted'] as const;
      ['x′', 'y′', 'z′'].forEach((name, i) => {
        const r = row(B, i);
        // a zero row has no direction to draw
        if (r.every((x) => Math.abs(x) < 1e-9)) return;
        rows.add(arrow(r, ROW, colors[i], name, undefined, { weight: p.weight * 1.6, dash: dashes[i] }));
      });
      scene.add(rows);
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

export default { createView };
