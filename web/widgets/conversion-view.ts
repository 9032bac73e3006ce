// The 3D view the conversion widgets share: the plane turned by a rotation M (through the core's
// quaternion of M), M's rows drawn as the object's axes x′, y′, z′ in front of the world's x, y, z
// (the course's left-handed frame, y up), and each highlighted cell m_ij drawn as the dashed drop
// from the tip of row i to its component on the world's axis j, a ball there named m_ij. The
// frame's hand and up axis are written in the figure. Draw only: every number from the core.
import { Group, type PerspectiveCamera, Scene } from 'three';
import { quatBars } from './quat-bars';
import { CELL_NAMES, cellGeometry, matrixRow, ROW_LENGTH } from './conversion.mjs';
import { arrow, at, axes, courseCamera, disposeScene, grid, lights, orient, plane, type Palette } from './scene';
import { dashed, dot, Layer, nameAt, narrowGrow, pinned } from './spheres';
import type { Core, State, View, ViewContext } from './types';

/**
 * What a conversion widget shows of a state: the rotation M (row-major), the cells to mark, and
 * optionally a quaternion drawn as four bars in a corner (w, x, y, z, named and valued).
 */
export interface ConversionFrame {
  M: Float64Array;
  cells: number[];
  bars?: { q: ArrayLike<number>; title: string };
}

const DASHES = ['solid', 'dashed', 'dotted'] as const;

/** The note on the frame, pinned at the bottom left of a view `w` × `h` CSS pixels. */
function addNote(layer: Layer, p: Palette, camera: PerspectiveCamera, w: number, h: number): void {
  const px = 16;
  const perPixel = (2 * 6 * Math.tan((camera.fov * Math.PI) / 360)) / h;
  const note = w < 520 ? 'main gauche, y en haut' : 'repère main gauche, y vers le haut';
  layer.add(pinned(note, p.text, camera, [-1 + 16 / w, -1 + (2 * (6 + px / 2)) / h], px * perPixel));
}

/** M's rows as arrows named x′, y′, z′; the rows of the marked cells drawn thicker. */
function addRows(layer: Layer, p: Palette, M: Float64Array, thick: Set<number>): void {
  const colors = [p.axisX, p.axisY, p.axisZ];
  ['x′', 'y′', 'z′'].forEach((name, i) => {
    const weight = p.weight * (thick.has(i) ? 2.2 : 1.2);
    layer.add(arrow(matrixRow(M, i), ROW_LENGTH, colors[i], name, undefined, { weight, dash: DASHES[i] }));
  });
}

/** Each marked cell: the drop from its row's tip to the world axis, a ball, its name. */
function addCells(layer: Layer, p: Palette, M: Float64Array, cells: number[], grow: number): void {
  for (const c of cells) {
    const g = cellGeometry(M, c);
    const foot = at(g.foot);
    layer.add(dashed(at(g.tip), foot, p.accent2, 0.018 * p.weight));
    layer.add(dot(foot, p.accent2, 0.08 * Math.sqrt(p.weight)));
    nameAt(layer, CELL_NAMES[c], p.accent2, foot.clone().add(at([0, -0.25, 0])), grow, 0);
  }
}

/** A conversion widget's view: `frame` says, for a state, which rotation and which cells. */
export function createConversionView<S extends State>(
  { core, renderer, palette }: ViewContext,
  frame: (state: S, core: Core) => ConversionFrame,
): View<S> {
  const place = (w: number) => courseCamera(core, -35, 24, w < 520 ? 7.8 : 8.4, [0, 0.35, 0]);
  let camera = place(800);
  let scene = new Scene();
  let p = palette;
  let body = new Group();
  let layer = new Layer();
  let size = { w: 2, h: 1 };
  const build = (next: Palette) => {
    p = next;
    disposeScene(scene);
    scene = new Scene();
    lights(scene);
    layer = new Layer();
    body = plane(p);
    scene.add(grid(p), axes(p, 2.6), body, layer);
    renderer.setClearColor(p.bg);
  };
  build(palette);
  return {
    render(state: S) {
      const { M, cells, bars } = frame(state, core);
      orient(core, body, core.matrixToQuaternion(M));
      layer.reset();
      addRows(layer, p, M, new Set(cells.map((c) => Math.floor(c / 3))));
      addCells(layer, p, M, cells, narrowGrow(size.w) * (1 + (p.weight - 1) * 0.3));
      addNote(layer, p, camera, size.w, size.h);
      // on a phone the bars would cover the plane: the readouts give the same four numbers
      if (bars && size.w >= 520) {
        const unit = Math.min(56, 0.2 * size.h, 0.1 * size.w);
        layer.add(quatBars(bars.q, p, camera, { ndc: [0.55, 0.5], unit, height: size.h, title: bars.title }));
      }
      renderer.render(scene, camera);
    },
    resize(w, h) {
      size = { w, h };
      camera = place(w);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    },
    repaint: build,
    dispose: () => disposeScene(scene),
  };
}
