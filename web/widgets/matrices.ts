// matrices: the plane mapped by the matrix M (or M·Mᵀ), M's rows drawn as the object's axes
// x′, y′, z′ in front of the world's x, y, z (the course's left-handed frame, y up). A matrix
// that is no longer a rotation shears the plane: three.js only applies the core's matrix; the
// rotation Gram-Schmidt makes of it is drawn faint behind, so that the shear shows at a glance.
import { type Group as G, Group, Matrix4, type Material, Mesh, type PerspectiveCamera, Scene } from 'three';
import { ghost, row, shown, threeMatrix } from './matrices.model.mjs';
import type { S as MatricesState } from './matrices.model.mjs';
import { arrow, axes, courseCamera, disposeScene, grid, lights, plane, type Palette } from './scene';
import { Layer, pinned } from './spheres';
import type { View, ViewContext } from './types';

/** How long the rows are drawn, in units of the plane's frame. */
const ROW = 1.9;
const DASHES = ['solid', 'dashed', 'dotted'] as const;

/** Makes every mesh of `g` see-through (the faint rotation behind a sheared matrix). */
function fade(g: G, opacity: number): G {
  g.traverse((o) => {
    if (o instanceof Mesh) Object.assign(o.material as Material, { transparent: true, opacity, depthWrite: false });
  });
  return g;
}

/** The height of a note's label in CSS pixels (its letters are 0,8 of it: 12,8 px). */
const NOTE_PX = 16;

/**
 * The notes, pinned at the bottom left of a view `w` × `h` CSS pixels seen by `camera` (its
 * matrices current), clear of the world's y axis and its name at the top; shorter on a phone.
 */
function addNotes(layer: Layer, p: Palette, camera: PerspectiveCamera, w: number, h: number, faint: boolean): void {
  const narrow = w < 520;
  const lines = [narrow ? 'main gauche, y en haut' : 'repère main gauche, y vers le haut'];
  if (faint) lines.push(narrow ? 'pâle\u00a0: M réparée' : 'en transparence\u00a0: la rotation que Gram-Schmidt en tire');
  // `pinned` sizes a label in world units at a depth of 6 in front of the camera
  const perPixel = (2 * 6 * Math.tan((camera.fov * Math.PI) / 360)) / h;
  lines.forEach((t, i) => {
    const fromBottom = 6 + (lines.length - 1 - i) * (NOTE_PX + 2) + NOTE_PX / 2;
    layer.add(pinned(t, p.text, camera, [-1 + (2 * 8) / w, -1 + (2 * fromBottom) / h], NOTE_PX * perPixel));
  });
}

/** A 3×3 matrix of the core (three.js frame, row-major) as a Matrix4. */
const matrix4 = (t: ArrayLike<number>) => new Matrix4().set(t[0], t[1], t[2], 0, t[3], t[4], t[5], 0, t[6], t[7], t[8], 0, 0, 0, 0, 1);

function createView({ core, renderer, palette }: ViewContext): View<MatricesState> {
  // the target above the origin and a step back: the world's y axis and its name stay in view
  // (a phone's stage, some 330 pixels wide, comes closer: the figure is not lost in it)
  const place = (w: number) => courseCamera(core, -35, 26, w < 520 ? 7 : 8.4, [0, 0.55, 0]);
  let camera = place(800);
  let scene = new Scene();
  let p = palette;
  let body = new Group();
  let shadow = new Group();
  let rows = new Group();
  // the frame's hand and up axis, and what the faint plane is, at the top left in CSS pixels
  let notes = new Layer();
  let size = { w: 2, h: 1 };
  const build = (next: Palette) => {
    p = next;
    disposeScene(scene);
    scene = new Scene();
    lights(scene);
    // the world's axes
    notes = new Layer();
    scene.add(grid(p), axes(p, 2.6), notes);
    body = new Group();
    body.matrixAutoUpdate = false;
    body.add(plane(p));
    shadow = new Group();
    shadow.matrixAutoUpdate = false;
    shadow.add(plane(p, { ghost: true }));
    rows = new Group();
    scene.add(body, shadow, rows);
    renderer.setClearColor(p.bg);
  };
  build(palette);
  /** M's rows as arrows, named (the matrix) or faint and unnamed (the rotation behind it). */
  const drawRows = (B: ArrayLike<number>, faint: boolean) => {
    const colors = [p.axisX, p.axisY, p.axisZ];
    ['x′', 'y′', 'z′'].forEach((name, i) => {
      const r = row(B, i);
      // a zero row has no direction to draw
      if (r.every((x) => Math.abs(x) < 1e-9)) return;
      const a = arrow(r, ROW, colors[i], faint ? undefined : name, undefined, { weight: p.weight * (faint ? 1 : 1.6), dash: DASHES[i] });
      rows.add(faint ? fade(a, 0.35) : a);
    });
  };
  return {
    render(state: MatricesState) {
      const B = shown(state, core);
      body.matrix.copy(matrix4(threeMatrix(core, B)));
      body.matrixWorldNeedsUpdate = true;
      const R = ghost(state, core);
      shadow.visible = R !== null;
      notes.reset();
      addNotes(notes, p, camera, size.w, size.h, R !== null);
      if (R) {
        shadow.matrix.copy(matrix4(threeMatrix(core, R)));
        shadow.matrixWorldNeedsUpdate = true;
      }
      scene.remove(rows);
      disposeScene(rows);
      rows = new Group();
      if (R) drawRows(R, true);
      drawRows(B, false);
      scene.add(rows);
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

export default { createView };
