// interpolation-euler: three views side by side, one per way (naive Euler lerp, lerp after
// wrapPi, slerp), each with the course's axes, a faint sphere through the nose, the start and
// end planes as ghosts, the plane at t, and the nose's path on the sphere (the visual language
// of the slerp widget). Draw only: every orientation and point comes from the model (the core).
import { Mesh, MeshBasicMaterial, PerspectiveCamera, Quaternion, Scene, SphereGeometry, type Sprite } from 'three';
import { METHODS, ends, orientation, pathOf, viewPitch } from './interpolation-euler.model.mjs';
import type { S } from './interpolation-euler.model.mjs';
import { PLANE } from './plane.mjs';
import { at, axes, disposeScene, lights, noseTag, orient, plane, tube, type Palette } from './scene';
import { pinned, sideBySide } from './spheres';
import type { View, ViewContext, WidgetModule } from './types';

/** What must stay in view around the centre: the sphere, the axes and their names. */
const REACH = 2.05;
/** The length of the drawn axes, just past the sphere. */
const AXES = 1.8;
/** The titles' height on screen, in CSS pixels (times the projector's growth). */
const TITLE_PX = 17;

interface Part {
  scene: Scene;
  ghost0: ReturnType<typeof plane>;
  ghost1: ReturnType<typeof plane>;
  body: ReturnType<typeof plane>;
  trail: Mesh;
  title: Sprite | null;
  /** The frame's legend (first view only): the hand, the up axis, where the camera is. */
  legend: Sprite[];
  key: string;
}

function createView({ core, renderer, palette }: ViewContext): View<S> {
  const camera = new PerspectiveCamera(40, 1, 0.1, 100);
  let p: Palette = palette;
  let width = 1,
    height = 1;
  let parts: Part[] = [];
  // the sphere the nose moves on: its radius is the nose's distance to the centre (the core's)
  const radius = core.cartesianToSphericalHp(PLANE.nose[0], PLANE.nose[1], PLANE.nose[2])[0];

  // the camera's pitch (degrees): from above (22°), or facing the pole the noses are near
  let pitch = 22;
  const place = () => {
    // the course camera (heading −35°), moved back until the axes fit a narrow part
    const q = core.eulerToQuaternion(core.radians(-35), core.radians(pitch), 0);
    const [x, y, z, w] = core.toThreeQuaternion(q);
    camera.quaternion.copy(new Quaternion(x, y, z, w));
    const halfV = (camera.fov * Math.PI) / 360;
    const halfH = Math.atan(Math.tan(halfV) * Math.min(1, camera.aspect));
    const distance = REACH / Math.sin(halfH);
    camera.position.copy(at(core.quatRotateVector(q, new Float64Array([0, -0.1, -distance]))));
    camera.updateProjectionMatrix();
  };

  const build = (next: Palette) => {
    p = next;
    for (const part of parts) disposeScene(part.scene);
    parts = METHODS.map(() => {
      const scene = new Scene();
      lights(scene);
      const sphere = new Mesh(
        new SphereGeometry(radius, 40, 24),
        new MeshBasicMaterial({ color: p.grid, wireframe: true, transparent: true, opacity: 0.35 }),
      );
      const part: Part = {
        scene,
        ghost0: plane(p, { ghost: true }),
        ghost1: plane(p, { ghost: true }),
        body: plane(p),
        trail: tube(p.accent2, []),
        title: null,
        legend: [],
        key: '',
      };
      // the two ends named (never told apart by their place alone), one below and one above
      // its nose, so that two close ends keep their names apart
      for (const [ghost, name, dy] of [
        [part.ghost0, 't = 0', -0.32],
        [part.ghost1, 't = 1', 0.32],
      ] as const) {
        noseTag(ghost, name, p.text, 0.032 * (1 + (p.weight - 1) * 0.3), 1.15, dy);
      }
      scene.add(sphere, axes(p, AXES), part.ghost0, part.ghost1, part.trail, part.body);
      return part;
    });
    titles();
  };

  const titles = () => {
    // a fixed size on screen: the world height at depth 8 of TITLE_PX pixels
    const depth = 8;
    // smaller on a narrow view (a phone), so that « Euler + wrapPi » fits its part
    const narrow = Math.max(0.62, Math.min(1, width / METHODS.length / 230));
    const px = TITLE_PX * narrow * (1 + (p.weight - 1) * 0.3);
    const size = (px / Math.max(height, 1)) * 2 * depth * Math.tan((camera.fov * Math.PI) / 360);
    METHODS.forEach(({ name }, i) => {
      const part = parts[i];
      if (part.title) {
        part.scene.remove(part.title);
        disposeScene(part.title);
      }
      part.title = pinned(name, p.text, camera, [-0.9, 0.88], size, 0, depth);
      part.scene.add(part.title);
      for (const l of part.legend) {
        part.scene.remove(l);
        disposeScene(l);
      }
      part.legend = [];
    });
    const lines = ['main gauche', 'y vers le haut'];
    if (pitch < 0) lines.push('vue d’en dessous');
    else if (pitch > 30) lines.push('vue d’au-dessus');
    lines.forEach((text, k) => {
      // one line above the other: 1,15 times the text's height apart, in device coordinates
      const step = (2 * 1.15 * 0.8 * px) / Math.max(height, 1);
      const l = pinned(text, p.muted, camera, [-0.9, -0.92 + step * (lines.length - 1 - k)], size * 0.8, 0, depth);
      parts[0].legend.push(l);
      parts[0].scene.add(l);
    });
  };

  build(palette);
  return {
    render(state: S) {
      const [e0, e1] = ends(state, core);
      const wanted = viewPitch(pathOf('slerp', state, core).nose, radius);
      if (wanted !== pitch) {
        pitch = wanted;
        place();
        titles();
      }
      METHODS.forEach(({ id }, i) => {
        const part = parts[i];
        const { nose } = pathOf(id, state, core);
        const key = `${state.h0}|${state.p0}|${state.b0}|${state.h1}|${state.p1}|${state.b1}`;
        if (key !== part.key) {
          part.scene.remove(part.trail);
          disposeScene(part.trail);
          part.trail = tube(p.accent2, nose, 0.025 * p.weight);
          part.scene.add(part.trail);
          part.key = key;
        }
        orient(core, part.ghost0, orientation(id, e0, e1, 0, core));
        orient(core, part.ghost1, orientation(id, e0, e1, 1, core));
        orient(core, part.body, orientation(id, e0, e1, state.t, core));
      });
      sideBySide(
        renderer,
        parts.map((part) => part.scene),
        camera,
        width,
        height,
        p.muted,
        p.bg,
      );
    },
    resize(w, h) {
      width = w;
      height = h;
      camera.aspect = w / METHODS.length / h;
      place();
      titles();
    },
    repaint(next) {
      build(next);
      place();
    },
    dispose() {
      for (const part of parts) disposeScene(part.scene);
    },
  };
}

const widget: WidgetModule<S> = {
  createView,
  drag(host, e) {
    // a horizontal drag scrubs t; a touch must move sideways (a vertical swipe scrolls)
    if (e.first) return null;
    if (e.pointerType === 'touch' && Math.abs(e.dy) > Math.abs(e.dx)) return null;
    const t = Math.max(0, Math.min(1, host.state.t + e.dx / 300));
    return { t: Math.round(t * 100) / 100 };
  },
};

export default widget;
