// vecteurs-polaires: the vector as an arrow from the origin, its components drawn tip to tail
// along the axes (x solid, z dotted, y dashed, as the axes), its angle arcs, and the value of
// each component beside it. In the plane the camera looks straight at the xy plane (x right,
// y up); in space it looks at the course's game frame (left-handed, y up, z forward).
import { MeshLambertMaterial, Scene, Vector3 } from 'three';
import { fr } from '../format.mjs';
import { hpArcs } from './game-frame.mjs';
import { arc } from './svg.mjs';
import { componentSteps, vector } from './vecteurs-polaires.model.mjs';
import type { S as VectorState } from './vecteurs-polaires.model.mjs';
import { arrow, at, axes, courseCamera, disposeScene, lights, type Palette, segment } from './scene';
import { coursePoints, dashed, Layer, nameAt, narrowGrow, path, pinned } from './spheres';
import type { View, ViewContext, WidgetModule } from './types';

type Dim = VectorState['dim'];

function createView({ core, renderer, palette }: ViewContext): View<VectorState> {
  let p: Palette = palette;
  let aspect = 1;
  let dim: Dim | null = null;
  let camera = courseCamera(core, -40, 28, 9);
  let small = 1;
  const scene = new Scene();
  const fixed = new Layer();
  const live = new Layer();
  scene.add(fixed, live);
  lights(scene);

  const place = (d: Dim) => {
    const far = aspect < 1 ? 1.25 : 1;
    // framed for the longest vector (L = 4) in every direction, with its name beyond the tip,
    // the origin a little below the middle so that a vector up stays under the title
    camera = d === 'plan' ? courseCamera(core, 0, 0, 16 * far, [0, 0.8, 0]) : courseCamera(core, -40, 28, 15 * far, [0, 1.2, 0]);
    camera.aspect = aspect;
    camera.updateProjectionMatrix();
  };
  const build = (d: Dim) => {
    dim = d;
    place(d);
    fixed.reset();
    // the titles keep their size on a phone and on a projector (they would not fit); the names in the scene grow
    const grow = 1;
    if (d === 'plan') {
      // the plane's two axes only: z would point straight at the reader
      const both = axes(p, 3);
      const z = both.children[2];
      both.remove(z);
      disposeScene(z);
      fixed.add(both);
      fixed.add(pinned('Plan : x vers la droite,', p.text, camera, [-0.94, 0.9], 0.26 * grow));
      fixed.add(pinned('y vers le haut', p.text, camera, [-0.94, 0.79], 0.26 * grow));
    } else {
      fixed.add(axes(p, 3));
      fixed.add(pinned('Repère main gauche,', p.text, camera, [-0.94, 0.9], 0.26 * grow));
      fixed.add(pinned('y vers le haut, z vers l’avant', p.text, camera, [-0.94, 0.79], 0.26 * grow));
    }
    renderer.setClearColor(p.bg);
  };

  return {
    render(state: VectorState) {
      if (state.dim !== dim) build(state.dim);
      const grow = (1 + (p.weight - 1) * 0.3) * small;
      const thin = 0.02 * p.weight;
      const v = vector(state, core);
      live.reset();
      const colour = { x: p.axisX, y: p.axisY, z: p.axisZ };
      for (const [name, a, b] of componentSteps(state, v)) {
        const A = at(a);
        const B = at(b);
        if (A.distanceTo(B) < 1e-6) continue;
        const c = colour[name];
        if (name === 'x') live.add(segment(A, B, thin * 1.6, new MeshLambertMaterial({ color: c })));
        else if (name === 'y') live.add(dashed(A, B, c, thin * 1.6, 0.16));
        else live.add(dotted(A, B, c, thin * 2.2));
        const k = name === 'x' ? 0 : name === 'y' ? 1 : 2;
        const mid = A.clone().lerp(B, 0.5);
        // beside its segment, away from the axis of the same name
        // y's name on the far side of its segment from the origin: the vector's line runs on the near side
        const out = A.x < -1e-9 ? -1 : 1;
        const shift = name === 'x' ? new Vector3(-0.3, -0.4, 0) : name === 'z' ? new Vector3(0.9, -0.1, 0) : new Vector3(0.95 * out, 0, 0);
        nameAt(live, `${name} = ${fr(v[k], 2)}`, c, mid.add(shift), grow, 0);
      }
      // the arrow along the unit direction (the same state with L = 1), as long as the vector
      if (state.L > 0) live.add(arrow(vector({ ...state, L: 1 }, core), state.L, p.accent2, undefined, undefined, { weight: p.weight }));
      nameAt(live, `L = ${fr(state.L, 2)}`, p.accent2, at(v), grow, 0.45);
      if (state.dim === 'plan') {
        const pts = coursePoints(
          arc((t) => {
            const [x, y] = core.polarToCartesian(0.9, core.lerp(0, core.radians(state.theta), t));
            return [x, y, 0];
          }),
        );
        live.add(path(pts, p.accent, thin));
        if (Math.abs(state.theta) > 8) nameAt(live, 'θ', p.accent, pts[16], grow, 0.3);
      } else {
        const { heading, pitch } = hpArcs(core, core.radians(state.h), core.radians(state.p), 0.9);
        const hp = coursePoints(heading);
        const pp = coursePoints(pitch);
        live.add(path(hp, p.accent, thin), path(pp, p.accent, thin));
        if (Math.abs(state.h) > 8) nameAt(live, 'h', p.accent, hp[16], grow, 0.3);
        if (Math.abs(state.p) > 8) nameAt(live, 'p', p.accent, pp[16], grow, 0.3);
        // the foot of the vector in the horizontal plane
        live.add(dashed(new Vector3(), at([v[0], 0, v[2]]), p.muted, thin * 0.6));
      }
      renderer.render(scene, camera);
    },
    resize(w, h) {
      aspect = w / h;
      small = narrowGrow(w);
      if (dim) build(dim);
    },
    repaint(next: Palette) {
      p = next;
      if (dim) build(dim);
    },
    dispose: () => disposeScene(scene),
  };
}

/** A dotted segment: beads from a to b (the z axis's style). */
function dotted(a: Vector3, b: Vector3, color: Palette['text'], radius: number) {
  const g = new Layer();
  const material = new MeshLambertMaterial({ color });
  const len = a.distanceTo(b);
  const step = Math.max(0.12, radius * 5);
  for (let s = step / 2; s < len; s += step)
    g.add(segment(a.clone().lerp(b, s / len), a.clone().lerp(b, Math.min(len, s + radius) / len), radius * 1.3, material));
  return g;
}

const widget: WidgetModule<VectorState> = { createView };

export default widget;
