// nlerp: two planes between the same orientations, slerp on the left and nlerp on the right,
// beads on the nose's path at t = 0, 0,1 … 1 (even for slerp, bunched at the ends for nlerp),
// and the speed plot of both beside (a wide canvas) or under (a phone) the 3D part, drawn flat
// with an orthographic camera. Samples from the core's batch form slerpSamplesInto, in its
// slerp and nlerp modes; every number from the core (nlerp-curves.mjs).
import { type Color, Group, Mesh, MeshBasicMaterial, MeshLambertMaterial, OrthographicCamera, Scene, SphereGeometry, Vector3 } from 'three';
import { view as wasmView } from '../core/index';
import { plotGeometry, speeds } from './nlerp-curves.mjs';
import type { S as NlerpState } from './nlerp.model.mjs';
import { ends } from './orientation-pair.mjs';
import { PLANE } from './plane.mjs';
import { at, axes, courseCamera, disposeScene, label, lights, orient, type Palette, plane, ribbon, tube } from './scene';
import type { View, ViewContext, WidgetModule } from './types';
import { mouseDrag } from './mouse-drag';

const TRAIL = 64;
const BEADS = 11;
/** The least height of a label in CSS pixels. */
const LABEL_PX = 15;
/** Where each side's plane sits (three.js x). */
const SIDE_X = 2.1;
/** The width (course units) the 3D part must show: both planes, their wings, a margin. */
const SPAN = 8.2;
/** The camera: heading and pitch (degrees), looking at the middle of both planes. */
const LOOK = { heading: -20, pitch: 26, target: [0, 0.2, 0] as [number, number, number] };

type Side = { root: Group; ghost0: Group; ghost1: Group; body: Group; extras: Group };

function createView({ core, renderer, palette }: ViewContext): View<NlerpState> {
  let camera = courseCamera(core, LOOK.heading, LOOK.pitch, 10, LOOK.target);
  const flat = new OrthographicCamera(-1, 1, 1, -1, -10, 10);
  flat.position.z = 5;
  const trailQ = new core.Float64Buffer(4 * TRAIL);
  const trailP = new core.Float64Buffer(3 * TRAIL);
  const beadQ = new core.Float64Buffer(4 * BEADS);
  const beadP = new core.Float64Buffer(3 * BEADS);
  const nose = new Float64Array(PLANE.nose);
  let p = palette;
  let scene = new Scene();
  const plotScene = new Scene();
  let plot = new Group();
  let sides: Side[] = [];
  let key = '';
  let size = { w: 1, h: 1 };
  /** the 3D part and the plot part of the canvas, CSS pixels from the bottom left */
  let parts = { view: [0, 0, 1, 1], plot: [0, 0, 1, 1] };

  const build = (next: Palette) => {
    p = next;
    disposeScene(scene);
    scene = new Scene();
    lights(scene);
    sides = (['slerp', 'nlerp'] as const).map((name, i) => {
      const root = new Group();
      root.position.x = (i === 0 ? -1 : 1) * SIDE_X;
      const side = { root, ghost0: plane(p, { ghost: true }), ghost1: plane(p, { ghost: true }), body: plane(p), extras: new Group() };
      const tag = label(name, p.text, 0.05);
      tag.material.sizeAttenuation = false;
      tag.position.set(0, 1.9, 0);
      root.add(axes(p, 1.3), side.ghost0, side.ghost1, side.body, side.extras, tag);
      scene.add(root);
      return side;
    });
    renderer.setClearColor(p.bg);
    key = '';
  };

  /** The nose's path (the same for both) and each side's beads, when the ends change. */
  const paths = (state: NlerpState) => {
    const [q0, q1] = ends(state, core);
    const k = `${q0.join()}|${q1.join()}`;
    if (k === key) return;
    key = k;
    core.slerpSamplesInto(q0, q1, false, false, trailQ);
    core.rotateVectorInto(trailQ, nose, trailP);
    sides.forEach((side, i) => {
      side.root.remove(side.extras);
      disposeScene(side.extras);
      side.extras = new Group();
      side.extras.add(tube(p.accent2, wasmView(core, trailP), 0.02 * p.weight));
      core.slerpSamplesInto(q0, q1, false, i === 1, beadQ);
      core.rotateVectorInto(beadQ, nose, beadP);
      const pts = wasmView(core, beadP);
      const material = new MeshLambertMaterial({ color: p.accent });
      for (let b = 0; b < BEADS; b++) {
        const bead = new Mesh(new SphereGeometry(0.07 * Math.sqrt(p.weight), 12, 8), material);
        bead.position.copy(at([pts[3 * b], pts[3 * b + 1], pts[3 * b + 2]]));
        side.extras.add(bead);
      }
      side.root.add(side.extras);
    });
  };

  /** The speed plot, in a box of `bw` × `bh` units; one unit is one CSS pixel of its part. */
  const drawPlot = (state: NlerpState) => {
    plotScene.remove(plot);
    disposeScene(plot);
    plot = new Group();
    const [, , bw, bh] = parts.plot;
    const m = { l: bw < 400 ? 50 : 62, r: 14, b: 44, t: 30 };
    const X = (x: number) => m.l + x * (bw - m.l - m.r) - bw / 2;
    const Y = (y: number) => m.b + y * (bh - m.b - m.t) - bh / 2;
    const band = (pts: number[][], color: Color, width: number, dash?: [number, number]) =>
      plot.add(
        new Mesh(
          ribbon(
            pts.map(([x, y]) => new Vector3(X(x), Y(y), 0)),
            (width * p.weight) / 2,
            dash,
          ),
          new MeshBasicMaterial({ color }),
        ),
      );
    const tag = (text: string, x: number, y: number, color: Color, anchor: 'start' | 'middle' | 'end' = 'middle') => {
      const s = label(text, color, LABEL_PX * (1 + (p.weight - 1) * 0.3));
      s.position.set(x + (anchor === 'start' ? s.scale.x / 2 : anchor === 'end' ? -s.scale.x / 2 : 0), y, 0.1);
      plot.add(s);
    };
    const g = plotGeometry(speeds(state, core), state.t);
    for (const tk of g.ticks.y) {
      band(
        [
          [0, tk.at],
          [1, tk.at],
        ],
        p.grid,
        1,
      );
      tag(tk.text, X(0) - 6, Y(tk.at), p.text, 'end');
    }
    for (const tk of g.ticks.x) tag(tk.text, X(tk.at), Y(0) - 14, p.text);
    band(
      [
        [0, 0],
        [1, 0],
        [1, 1],
        [0, 1],
        [0, 0],
      ],
      p.text,
      1,
    );
    band(
      [
        [g.t, 0],
        [g.t, 1],
      ],
      p.muted,
      1.5,
      [6, 5],
    );
    band(g.curves[0].points, p.accent2, 3);
    band(g.curves[1].points, p.accent, 3);
    // slerp's name under its flat line in the middle, where nlerp runs above it; nlerp's above its peak
    const flatY = g.curves[0].points[0][1];
    const peak = g.curves[1].points[g.curves[1].points.length >> 1];
    tag('slerp, constante', X(0.5), Y(flatY) - 13, p.text);
    tag('nlerp, plus rapide au milieu', X(0.5), Y(Math.min(peak[1], 0.9)) + 14, p.text);
    tag('t', X(1), Y(0) - 30, p.text, 'end');
    tag('vitesse angulaire (° par unité de t)', X(0) - 50, Y(1) + 16, p.text, 'start');
    plotScene.add(plot);
  };

  build(palette);
  return {
    render(state: NlerpState) {
      paths(state);
      const [q0, q1] = ends(state, core);
      for (const [i, side] of sides.entries()) {
        orient(core, side.ghost0, q0);
        orient(core, side.ghost1, q1);
        orient(core, side.body, i === 0 ? core.slerp(q0, q1, state.t) : core.nlerp(q0, q1, state.t));
      }
      drawPlot(state);
      renderer.setScissorTest(true);
      for (const [[x, y, w, h], s, c] of [
        [parts.view, scene, camera],
        [parts.plot, plotScene, flat],
      ] as const) {
        renderer.setViewport(x, y, w, h);
        renderer.setScissor(x, y, w, h);
        renderer.render(s, c);
      }
      renderer.setScissorTest(false);
      renderer.setViewport(0, 0, size.w, size.h);
    },
    resize(w, h) {
      size = { w, h };
      // a wide canvas: the planes on the left, the plot on the right; a phone: the plot under them
      const wide = w / h >= 1.25;
      const split = Math.round((wide ? w : h) * (wide ? 0.58 : 0.5));
      parts = wide
        ? { view: [0, 0, split, h], plot: [split, 0, w - split, h] }
        : { view: [0, h - split, w, split], plot: [0, 0, w, h - split] };
      // far enough for both planes to fit the 3D part's width (fov 40° vertical)
      const aspect = parts.view[2] / parts.view[3];
      const distance = Math.max(8, SPAN / (2 * aspect * Math.tan((20 * Math.PI) / 180)));
      camera = courseCamera(core, LOOK.heading, LOOK.pitch, distance, LOOK.target);
      camera.aspect = aspect;
      camera.updateProjectionMatrix();
      const [, , pw, ph] = parts.plot;
      Object.assign(flat, { left: -pw / 2, right: pw / 2, top: ph / 2, bottom: -ph / 2 });
      flat.updateProjectionMatrix();
      key = '';
    },
    repaint: build,
    dispose() {
      disposeScene(scene);
      disposeScene(plot);
      for (const b of [trailQ, trailP, beadQ, beadP]) b.free();
    },
  };
}

const widget: WidgetModule<NlerpState> = {
  createView,
  // a finger on the figure scrolls the page (the slider moves t); a mouse or a pen drags t
  drag: mouseDrag((host, e) => {
    const t = Math.max(0, Math.min(1, host.state.t + e.dx / 300));
    return { t: Math.round(t * 100) / 100 };
  }),
};

export default widget;
