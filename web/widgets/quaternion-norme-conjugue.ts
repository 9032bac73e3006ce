// quaternion-norme-conjugue: the plane in the upright orientation (ghost) and after what is
// applied, m = q or r q (opaque): turned by m and scaled by ‖m‖², the sandwich m v m*; the
// bars of m's components. The course's left-handed frame (y up, z forward) through `at`; every
// number from the core (the scale too).
import { type PerspectiveCamera, Scene } from 'three';
import { solve } from './quaternion-norme-conjugue.model.mjs';
import type { S as NormState } from './quaternion-norme-conjugue.model.mjs';
import { quatBars } from './quat-bars';
import { axes, courseCamera, disposeScene, lights, orient, plane, type Palette } from './scene';
import { Layer } from './spheres';
import type { View, ViewContext, WidgetModule } from './types';
import { titleLines } from './view-titles';

/** The camera, aimed left of the origin so that the bars fit on the right. */
function cameraFor(core: ViewContext['core'], w: number, h: number): PerspectiveCamera {
  const narrow = w < 480;
  const c = courseCamera(core, -30, 24, narrow ? 10.5 : 9.2, narrow ? [2.6, 0.3, 0] : [1.6, 0.2, 0]);
  c.aspect = w / h;
  c.updateProjectionMatrix();
  return c;
}

function createView({ core, renderer, palette }: ViewContext): View<NormState> {
  let p: Palette = palette;
  let width = 2;
  let height = 1;
  let camera = cameraFor(core, width, height);
  const scene = new Scene();
  const fixed = new Layer();
  const live = new Layer();
  scene.add(fixed, live);
  lights(scene);
  let body = plane(p);

  const build = () => {
    fixed.reset();
    body = plane(p);
    fixed.add(axes(p, 2.4), plane(p, { ghost: true }), body);
    const narrow = width < 480;
    titleLines(
      fixed,
      narrow
        ? ['main gauche, y en haut']
        : ['repère main gauche, y vers le haut, z vers l’avant', 'en transparence : l’orientation de référence'],
      p.text,
      camera,
      height,
      false,
    );
    renderer.setClearColor(p.bg);
  };
  build();

  return {
    render(state: NormState) {
      const s = solve(state, core);
      orient(core, body, core.quatNormalize(s.m));
      body.scale.setScalar(s.scale);
      live.reset();
      const narrow = width < 480;
      const unit = Math.min(70, 0.22 * height, 0.11 * width);
      live.add(
        quatBars(s.m, p, camera, {
          ndc: narrow ? [0.25, -0.1] : [0.5, -0.05],
          unit,
          height,
          title: state.etape === 'retour' ? 'r q = [w (x y z)]' : 'q = [w (x y z)]',
        }),
      );
      renderer.render(scene, camera);
    },
    resize(w, h) {
      width = w;
      height = h;
      camera = cameraFor(core, w, h);
      build();
    },
    repaint(next: Palette) {
      p = next;
      build();
    },
    dispose() {
      disposeScene(scene);
    },
  };
}

const widget: WidgetModule<NormState> = {
  createView,
  drag(host, e) {
    // a finger scrolls the page; a mouse or a pen turns θ
    if (e.first) return e.pointerType === 'touch' ? false : null;
    return { theta: Math.round(Math.max(-180, Math.min(180, host.state.theta + e.dx))) };
  },
};

export default widget;
