// usages-polaires: one canvas, three viewports. Left, above: a small scene (boxes on a grid, the
// target T) seen from aside, with the orbit camera drawn as a camera (body and frustum), its line
// of sight and its orbit at its height; left, below: what that camera sees. Right: a globe and
// the point at a latitude and longitude, the globe turned so that the point faces the reader.
// The scene is in the course's frame (left-handed, y up: `at`), the globe in the z-up frame
// (right-handed: `atZUp`). Dragging the scene turns the camera; dragging the globe moves the point.
import {
  BoxGeometry,
  type Color,
  EdgesGeometry,
  GridHelper,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  type PerspectiveCamera,
  Scene,
  SphereGeometry,
  Vector3,
  type WebGLRenderer,
} from 'three';
import model, { BOXES, GROUND, TARGET, globe, orbit } from './usages-polaires.model.mjs';
import type { S as UsageState } from './usages-polaires.model.mjs';
import { at, axes, courseCamera, disposeScene, label, lights, orient, type Palette, segment, tube } from './scene';
import type { View, ViewContext, WidgetModule } from './types';
import { arc } from './zup.mjs';
import { axesZUp, Caption, zLabel, zMarker, zTube } from './zup-view';

type Rect = { x: number; y: number; w: number; h: number };
/** The view, and which half the current drag started on: the camera's or the globe's. */
type UsageView = View<UsageState> & { dragging: 'camera' | 'globe' };

/** The globe's radius in the view (the readouts are in kilometres). */
const R = 1.5;

/** The camera as an object: a body and its frustum, looking along the course's +z. */
function cameraGlyph(p: Palette): Group {
  const g = new Group();
  const body = new Mesh(new BoxGeometry(0.34, 0.26, 0.4), new MeshLambertMaterial({ color: p.planeFill }));
  body.position.copy(at([0, 0, -0.2]));
  g.add(body);
  const m = new MeshBasicMaterial({ color: p.accent2 });
  const r = 0.014 * p.weight;
  const apex = at([0, 0, 0]);
  const corners = [
    [-0.5, -0.36, 1],
    [0.5, -0.36, 1],
    [0.5, 0.36, 1],
    [-0.5, 0.36, 1],
  ].map((c) => at(c));
  corners.forEach((c, i) => {
    g.add(segment(apex, c, r, m), segment(c, corners[(i + 1) % 4], r, m));
  });
  // a small triangle on the top edge: which way is up for the camera
  g.add(segment(at([-0.15, 0.4, 1]), at([0, 0.55, 1]), r, m), segment(at([0, 0.55, 1]), at([0.15, 0.4, 1]), r, m));
  return g;
}

/** A dashed straight line between two course points. */
function dashedCourse(a: ArrayLike<number>, b: ArrayLike<number>, color: Color, radius: number): Group {
  const g = new Group();
  const A = at(a),
    B = at(b);
  const len = A.distanceTo(B);
  const m = new MeshBasicMaterial({ color });
  for (let s = 0; s < len; s += 0.3)
    g.add(segment(A.clone().lerp(B, s / len), A.clone().lerp(B, Math.min(len, s + 0.18) / len), radius, m));
  return g;
}

function createView({ core, renderer, palette }: ViewContext): UsageView {
  let p: Palette = palette;
  let world = new Scene();
  let earth = new Scene();
  let moving = new Group();
  let marks = new Group();
  let glyph = new Group();
  let captions: Caption[] = [];
  let last: UsageState | null = null;
  let size = { w: 1, h: 1 };
  let overview: PerspectiveCamera = courseCamera(core, -40, 30, 17, [0, 0.5, 0]);
  let eye: PerspectiveCamera = courseCamera(core, 0, 0, 5);
  let globeCam: PerspectiveCamera = courseCamera(core, 0, 0, 6);
  const dot = new SphereGeometry(1, 20, 14);

  const build = (next: Palette) => {
    p = next;
    disposeScene(world);
    disposeScene(earth);
    for (const c of captions) c.dispose();
    world = new Scene();
    lights(world);
    const ground = new GridHelper(10, 10, p.grid, p.grid);
    ground.position.y = GROUND;
    world.add(ground);
    for (const b of BOXES) {
      const geo = new BoxGeometry(b.s[0], b.s[1], b.s[2]);
      const box = new Mesh(geo, new MeshLambertMaterial({ color: p.planeFill }));
      box.position.copy(at(b.c));
      const edges = new LineSegments(new EdgesGeometry(geo), new LineBasicMaterial({ color: p.plane }));
      edges.position.copy(box.position);
      world.add(box, edges);
    }
    const target = new Mesh(dot, new MeshLambertMaterial({ color: p.accent }));
    target.scale.setScalar(0.09);
    target.position.copy(at(TARGET));
    const tLabel = label('T', p.accent, 0.4);
    tLabel.position.copy(at(TARGET)).add(new Vector3(0.25, 0.3, 0));
    world.add(target, tLabel);
    // the course frame at the target (left-handed, y up), z named as the heading h = 0: h turns from it, p from the horizontal
    world.add(axes(p, 2.4, ['x', 'y', 'z (h = 0)']));
    glyph = cameraGlyph(p);
    moving = new Group();
    world.add(glyph, moving);

    earth = new Scene();
    lights(earth);
    earth.add(
      new Mesh(
        new SphereGeometry(R, 48, 32),
        new MeshLambertMaterial({ color: p.planeFill, transparent: true, opacity: 0.55, depthWrite: false }),
      ),
    );
    const w = p.weight;
    for (let k = -150; k <= 180; k += 30) {
      const t = core.radians(k);
      earth.add(
        zTube(
          arc(core, (s: number) => core.sphericalToCartesian(R, t, s), 0, Math.PI, 32),
          k === 0 ? p.text : p.grid,
          (k === 0 ? 0.01 : 0.006) * w,
        ),
      );
    }
    for (let k = 30; k <= 150; k += 30) {
      const f = core.radians(k);
      earth.add(
        zTube(
          arc(core, (s: number) => core.sphericalToCartesian(R, s, f), -Math.PI, Math.PI, 64),
          k === 90 ? p.text : p.grid,
          (k === 90 ? 0.01 : 0.006) * w,
        ),
      );
    }
    earth.add(axesZUp(p, 2.4));
    earth.add(zLabel('N', [0, 0, R + 0.2], p.text, 0.3), zLabel('S', [0, 0, -R - 0.2], p.text, 0.3));
    earth.add(zLabel('méridien origine', core.sphericalToCartesian(R + 0.15, 0, core.radians(120)), p.muted, 0.2));
    marks = new Group();
    earth.add(marks);
    // larger with the projector theme's thick lines
    const grow = 1 + (p.weight - 1) * 0.3;
    captions = [
      new Caption(['Caméra orbitale autour de T', 'main gauche, y vers le haut'], p.text, 12 * grow),
      new Caption(['Ce que voit la caméra'], p.text, 12 * grow),
      new Caption(['Globe\u00a0: main droite,', 'z vers le pôle Nord'], p.text, 12 * grow),
    ];
  };
  build(palette);

  const drawState = (state: UsageState) => {
    const c = core;
    const [h, pitch] = [c.radians(state.h), c.radians(state.p)];
    const { C } = orbit(state, core);
    glyph.position.copy(at(C));
    glyph.scale.setScalar(0.9 + 0.12 * state.d);
    orient(core, glyph, core.eulerToQuaternion(h, pitch, 0));
    world.remove(moving);
    disposeScene(moving);
    moving = new Group();
    // the orbit at the camera's height: every heading, the same pitch and distance
    const ring: number[] = [];
    for (const v of arc(core, (s: number) => core.sphericalHpToCartesian(state.d, s, pitch), -Math.PI, Math.PI, 64)) {
      ring.push(TARGET[0] - v[0], TARGET[1] - v[1], TARGET[2] - v[2]);
    }
    moving.add(tube(p.muted, ring, 0.012 * p.weight), dashedCourse(C, TARGET, p.accent2, 0.016 * p.weight));
    world.add(moving);
    eye = courseCamera(core, state.h, state.p, state.d, [...TARGET], 50);
    // far enough aside to hold the whole orbit, however long the distance
    overview = courseCamera(core, -40, 30, 7 + 1.7 * state.d, [0, 0.5, 0]);

    earth.remove(marks);
    disposeScene(marks);
    marks = new Group();
    const { unit } = globe(state, core);
    const lon = c.radians(state.lon);
    const phi = c.radians(90 - state.lat);
    const point = c.sphericalToCartesian(R, lon, phi);
    marks.add(
      zTube(
        arc(core, (s: number) => c.sphericalToCartesian(R * 1.005, lon, s), 0, Math.PI, 48),
        p.accent2,
        0.016 * p.weight,
      ),
    );
    if (Math.abs(state.lat) < 89.5) {
      marks.add(
        zTube(
          arc(core, (s: number) => c.sphericalToCartesian(R * 1.005, s, phi), -Math.PI, Math.PI, 64),
          p.accent,
          0.016 * p.weight,
        ),
      );
    }
    marks.add(zTube([[0, 0, 0], point], p.accent2, 0.014 * p.weight), zMarker(point, p.accent2, 0.1, dot));
    marks.add(zLabel('P', c.sphericalToCartesian(R + 0.35, lon, phi), p.accent2, 0.34));
    earth.add(marks);
    // the globe seen from the point's side: the camera looks back along −P (course frame)
    const [, gh, gp] = c.cartesianToSphericalHp(-unit[0], -unit[2], -unit[1]);
    const pitchDeg = Math.max(-50, Math.min(50, c.degrees(gp)));
    globeCam = courseCamera(core, c.degrees(gh) + 25, pitchDeg, 7.2, [0, 0, 0], 45);
  };

  const regions = () => {
    const half = Math.floor(size.w / 2);
    const top = Math.round(size.h * 0.58);
    return {
      scene: { x: 0, y: size.h - top, w: half - 1, h: top - 1 },
      eye: { x: 0, y: 0, w: half - 1, h: size.h - top - 1 },
      globe: { x: half, y: 0, w: size.w - half, h: size.h },
    };
  };

  const draw = (r: WebGLRenderer) => {
    if (size.w < 8 || size.h < 8) return;
    r.autoClear = false;
    r.setScissorTest(true);
    r.setViewport(0, 0, size.w, size.h);
    r.setScissor(0, 0, size.w, size.h);
    r.setClearColor(p.grid);
    r.clear();
    const g = regions();
    const pass = (rect: Rect, scene: Scene, camera: PerspectiveCamera, caption: Caption, showRig: boolean) => {
      r.setViewport(rect.x, rect.y, rect.w, rect.h);
      r.setScissor(rect.x, rect.y, rect.w, rect.h);
      r.setClearColor(p.bg);
      r.clear();
      camera.aspect = rect.w / Math.max(1, rect.h);
      camera.updateProjectionMatrix();
      glyph.visible = moving.visible = showRig;
      r.render(scene, camera);
      caption.render(r, rect.x, rect.y, rect.w, rect.h);
    };
    pass(g.scene, world, overview, captions[0], true);
    pass(g.eye, world, eye, captions[1], false);
    pass(g.globe, earth, globeCam, captions[2], true);
    glyph.visible = moving.visible = true;
  };

  return {
    render(state) {
      last = state;
      drawState(state);
      draw(renderer);
    },
    resize(w, h) {
      size = { w, h };
    },
    repaint(next) {
      build(next);
      if (last) drawState(last);
    },
    dragging: 'camera',
    dispose() {
      disposeScene(world);
      disposeScene(earth);
      for (const c of captions) c.dispose();
      dot.dispose();
    },
  };
}

const widget: WidgetModule<UsageState> = {
  createView,
  drag(host, e, view) {
    const v = view as UsageView;
    if (e.first) {
      v.dragging = e.x < 0 ? 'camera' : 'globe';
      return null;
    }
    const c = host.core;
    const s = host.state;
    const vertical = e.pointerType === 'touch' ? 0 : e.dy;
    const clamp = (v: number, lo: number, hi: number) => Math.max(lo, Math.min(hi, v));
    const wrap = (deg: number) => {
      const w = c.degrees(c.wrapPi(c.radians(deg)));
      return w === -180 ? 180 : w;
    };
    const f = model.fields as Record<string, { min: number; max: number }>;
    if (v.dragging === 'camera') {
      return { h: Math.round(wrap(s.h + e.dx * 0.5)), p: clamp(Math.round(s.p + vertical * 0.4), f.p.min, f.p.max) };
    }
    return {
      lon: Math.round(wrap(s.lon - e.dx * 0.4) * 10) / 10,
      lat: clamp(Math.round((s.lat + vertical * 0.3) * 10) / 10, f.lat.min, f.lat.max),
    };
  },
};

export default widget;
