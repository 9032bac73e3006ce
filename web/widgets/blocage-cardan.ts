// blocage-cardan: two gimbals side by side, each three nested rings (outer = heading, about y;
// middle = pitch, about the outer ring's x; inner = bank, about the middle ring's z) carrying
// the plane. Each ring is oriented by the core's quaternion of the rotations done so far
// (gimbal.mjs); at the lock, the lost axis is drawn and the two coplanar rings are named.
import { type Color, Group, Mesh, MeshLambertMaterial, type PerspectiveCamera, Scene, Sprite, SpriteMaterial, TorusGeometry } from 'three';
import { isLocked, triples } from './blocage-cardan.model.mjs';
import type { S as GimbalState } from './blocage-cardan.model.mjs';
import { lockInfo, RINGS, ringQuaternions } from './gimbal.mjs';
import { arrow, at, axes, courseCamera, disposeScene, label, lights, orient, plane, segment, type Palette } from './scene';
import { Layer, narrowGrow, pinned, sideBySide } from './spheres';
import type { View, ViewContext, WidgetModule } from './types';

/** The outer ring's pivots reach this far (course units), the axes a little further. */
const STAND = 2.95;

/** One gimbal: its scene, its three ring groups and the plane, and a layer for the lock's marks. */
interface Gimbal {
  scene: Scene;
  rings: Group[];
  body: Group;
  fixed: Layer;
  marks: Layer;
}

/**
 * A label on a patch of the background: the rings and axes that cross it stay behind, so that
 * a ring's name reads even where the rings crowd (a phone's half is some 170 pixels wide).
 */
function padded(text: string, color: Color, bg: Color, height: number): Group {
  const g = new Group();
  const name = label(text, color, height);
  const pad = new Sprite(new SpriteMaterial({ color: bg, depthTest: false, transparent: true, opacity: 0.85 }));
  pad.scale.set(name.scale.x * 0.96, name.scale.y * 0.78, 1);
  pad.renderOrder = 9;
  g.add(pad, name);
  return g;
}

function createView({ core, renderer, palette }: ViewContext): View<GimbalState> {
  let p: Palette = palette;
  let camera: PerspectiveCamera = courseCamera(core, -30, 18, 10.5);
  let size = { w: 2, h: 1 };
  let small = 1;
  const gimbals: Gimbal[] = [0, 1].map(() => ({
    scene: new Scene(),
    rings: [],
    body: new Group(),
    fixed: new Layer(),
    marks: new Layer(),
  }));

  /** Ring i in its own frame: a torus whose plane has the ring's normal, its pivots, its name. */
  const ring = (i: number) => {
    const r = RINGS[i];
    const color = [p.axisY, p.axisX, p.axisZ][i];
    const material = new MeshLambertMaterial({ color });
    const g = new Group();
    const torus = new TorusGeometry(r.radius, 0.045 * Math.sqrt(p.weight), 10, 96);
    // three.js's torus lies in its xy plane: turn it so that its normal is the ring's (course z is three.js −z)
    if (r.normal[1]) torus.rotateX(Math.PI / 2);
    if (r.normal[0]) torus.rotateY(Math.PI / 2);
    g.add(new Mesh(torus, material));
    // the pivots on the ring's axis, out to the ring around it (or the stand)
    const outer = i === 0 ? STAND : RINGS[i - 1].radius;
    for (const s of [1, -1]) {
      const dir = r.axis.map((v) => v * s);
      g.add(segment(at(dir.map((v) => v * r.radius)), at(dir.map((v) => v * outer)), 0.03 * p.weight, material));
    }
    // the name, on the ring between two pivots
    const where = core.quatRotateVector(
      core.quatFromAxisAngle(new Float64Array(r.normal), core.radians(i === 2 ? 135 : 45)),
      new Float64Array(r.start),
    );
    const name = padded(r.name, color, p.bg, 0.3 * small);
    name.position.copy(at(Array.from(where, (v) => v * (r.radius + 0.25))));
    g.add(name);
    return g;
  };

  const build = () => {
    gimbals.forEach((g, side) => {
      disposeScene(g.scene);
      g.scene = new Scene();
      lights(g.scene);
      g.fixed = new Layer();
      g.marks = new Layer();
      g.fixed.add(axes(p, STAND + 0.35));
      const narrow = small > 1.5;
      const titles = side
        ? ['À droite']
        : narrow
          ? ['À gauche', 'main gauche', 'y en haut']
          : // short lines: the world's y axis and its name rise just right of them
            ['À gauche', 'main gauche,', 'y vers le haut,', 'z vers l’avant'];
      // the titles keep their size on a projector (they would leave the view); a phone's half gets them larger
      const grow = Math.min(small, 1.5);
      const step = 0.085 * grow;
      titles.forEach((t, k) =>
        g.fixed.add(pinned(t, p.text, camera, [-0.92, 0.88 - (k ? step * (k + 0.5) : 0)], (k ? 0.15 : 0.22) * grow)),
      );
      g.rings = [0, 1, 2].map(ring);
      g.body = plane(p);
      g.rings[2].add(g.body);
      g.scene.add(g.fixed, g.marks, ...g.rings);
    });
    renderer.setClearColor(p.bg);
  };
  build();

  /** The lock's marks on gimbal g: the lost axis (dashed), and the two rings that share a plane. */
  const mark = (g: Gimbal, e: [number, number, number]) => {
    g.marks.reset();
    if (!isLocked(core, e)) return;
    const { lost } = lockInfo(core, e);
    const reach = STAND - 0.35;
    g.marks.add(arrow(lost, reach, p.accent, undefined, undefined, { weight: p.weight, dash: 'dashed' }));
    // a phone's half is some 170 pixels wide: there the arrow's name joins the note pinned under
    // the rings, clear of the rings' names and the axes' (it crowded them beside the arrow)
    const narrow = small > 1.5;
    if (!narrow) {
      const name = padded('axe perdu', p.text, p.bg, 0.26);
      // under the arrow, short of its tip: the world's z axis and its name may run along it
      name.position.copy(at(Array.from(lost, (v) => v * reach * 0.75))).add(at([0, -0.38, 0]));
      g.marks.add(name);
    }
    const lines = narrow
      ? ['tirets\u00a0: l’axe perdu', 'cap et tangage\u00a0: même plan']
      : ['anneaux du cap et du tangage\u00a0: un même plan'];
    lines.forEach((t, k) => {
      const note = pinned(t, p.text, camera, [-0.92, -0.9 + 0.12 * (lines.length - 1 - k)], narrow ? 0.2 : 0.12);
      g.marks.add(note);
    });
  };

  return {
    render(state: GimbalState) {
      triples(state, core).forEach((e, side) => {
        const g = gimbals[side];
        ringQuaternions(core, e).forEach((q, i) => orient(core, g.rings[i], q));
        mark(g, e);
      });
      sideBySide(
        renderer,
        gimbals.map((g) => g.scene),
        camera,
        size.w,
        size.h,
        p.muted,
        p.bg,
      );
    },
    resize(w, h) {
      size = { w, h };
      small = narrowGrow(w / 2);
      const aspect = w / 2 / h;
      camera = courseCamera(core, -30, 18, Math.min(18, 10.5 * Math.max(1, 0.95 / aspect)), [0, 0.45, 0]);
      camera.aspect = aspect;
      camera.updateProjectionMatrix();
      build();
    },
    repaint(next: Palette) {
      p = next;
      build();
    },
    dispose() {
      for (const g of gimbals) disposeScene(g.scene);
    },
  };
}

const widget: WidgetModule<GimbalState> = { createView };

export default widget;
