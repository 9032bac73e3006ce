// alias-spheriques: the point P of (r ; h ; p) in the course's game frame (left-handed, y up,
// z forward, drawn with `at`), two constructions landing on it (the given triple, solid; its
// alias (r ; h + 180° ; 180° − p), dashed beads), the state of the active step of the
// canonicalization (thick), and the fan of headings at the same pitch, which closes on the
// pole when |p| = 90°.
import { Scene, Vector3 } from 'three';
import { frDeg } from '../format.mjs';
import model, { construction, fan, shownStep } from './alias-spheriques.model.mjs';
import type { S as AliasState } from './alias-spheriques.model.mjs';
import { arc } from './svg.mjs';
import { at, axes, courseCamera, disposeScene, lights, type Palette } from './scene';
import { coursePoints, dashed, dot, Layer, nameAt, narrowGrow, path, pinned } from './spheres';
import type { View, ViewContext, WidgetModule } from './types';

function createView({ core, renderer, palette }: ViewContext): View<AliasState> {
  let camera = courseCamera(core, -40, 28, 10, [0, 0.3, 0]);
  let small = 1;
  let p: Palette = palette;
  const scene = new Scene();
  const fixed = new Layer();
  const live = new Layer();
  scene.add(fixed, live);
  lights(scene);

  const build = () => {
    // the legends keep their size (the projector's weight would push them out of the view)
    const grow = Math.min(small, 1.3);
    fixed.reset();
    fixed.add(axes(p, 2.7));
    fixed.add(pinned('Repère main gauche,', p.text, camera, [-0.95, 0.9], 0.24 * grow));
    fixed.add(pinned('y vers le haut, z vers l’avant', p.text, camera, [-0.95, 0.8], 0.24 * grow));
    fixed.add(pinned('trait plein : (r ; h ; p) donné', p.accent, camera, [-0.95, -0.74], 0.22 * grow));
    fixed.add(pinned('perles : l’alias (r ; h + 180° ; 180° − p)', p.accent2, camera, [-0.95, -0.84], 0.22 * grow));
    fixed.add(pinned('trait épais : l’étape affichée', p.text, camera, [-0.95, -0.94], 0.22 * grow));
    renderer.setClearColor(p.bg);
  };
  build();

  /** A dotted path: beads along the points (never colour alone: the alias is dotted). */
  const beads = (pts: Vector3[], color: Palette['text'], size: number) => {
    const g = new Layer();
    for (let i = 0; i < pts.length; i += 2) g.add(dot(pts[i], color, size));
    return g;
  };

  return {
    render(state: AliasState) {
      const c = model.compute(state, core);
      const grow = (1 + (p.weight - 1) * 0.3) * small;
      const thin = 0.02 * p.weight;
      const r = state.r;
      const h = core.radians(state.h);
      const pitch = core.radians(state.p);
      const P = at([c.x, c.y, c.z]);
      live.reset();
      // the horizontal great circle, where every heading arc runs, and the vertical one through P
      const turn = core.radians(360);
      const [, hc] = core.cartesianToSphericalHp(c.x, c.y, c.z);
      live.add(
        path(coursePoints(arc((t) => core.sphericalHpToCartesian(Math.abs(r), core.lerp(0, turn, t), 0), 72)), p.muted, thin * 0.45),
      );
      live.add(
        path(coursePoints(arc((t) => core.sphericalHpToCartesian(Math.abs(r), hc, core.lerp(0, turn, t)), 72)), p.muted, thin * 0.45),
      );
      const given = coursePoints(construction(core, [r, h, pitch]));
      live.add(path(given, p.accent, thin));
      const alias = coursePoints(construction(core, core.sphericalHpAlias(r, h, pitch)));
      live.add(beads(alias, p.accent2, 0.045 * Math.sqrt(p.weight)));
      if (r < 0) {
        // going backwards: the direction faced, and the step back through the origin
        const faced = at(core.sphericalHpToCartesian(-r, h, pitch));
        live.add(dashed(faced, P, p.accent, thin * 0.7));
        live.add(dot(faced, p.accent, 0.07, 0.6));
        nameAt(live, 'regard', p.accent, faced, grow);
      }
      const { k, rhp } = shownStep(state, core);
      if (k > 0) {
        live.add(path(coursePoints(construction(core, rhp)), p.text, thin * 1.8));
        nameAt(live, `étape ${k}`, p.text, coursePoints(construction(core, rhp))[24] ?? P, grow);
      }
      if (state.eventail) {
        const shown = k > 0 ? rhp : new Float64Array([r, h, pitch]);
        const points = fan(core, shown).map((f) => at(f));
        for (const q of points) {
          live.add(dashed(new Vector3(), q, p.muted, thin * 0.5));
          live.add(dot(q, p.muted, 0.06));
        }
        // at a pole the 8 headings land on one point and the fan closes on the radius: the fan
        // a ninth of the way back towards the horizontal shows the headings still apart
        if (points.every((q) => q.distanceTo(points[0]) < 1e-6) && Math.abs(shown[0]) > 0.05) {
          const near = new Float64Array([shown[0], shown[1], core.lerp(shown[2], 0, 1 / 9)]);
          const open = fan(core, near).map((f) => at(f));
          for (const q of open) {
            live.add(dashed(new Vector3(), q, p.muted, thin * 0.4, 0.08));
            live.add(dot(q, p.muted, 0.05, 0.7));
          }
          // two lines under P on screen, clear of its name
          const down = new Vector3(0, -1, 0).applyQuaternion(camera.quaternion);
          const under = (k: number) => P.clone().addScaledVector(down, k);
          nameAt(live, 'au pôle, les 8 caps\u00a0: un seul point', p.text, under(0.62), grow * 0.8, 0);
          // on a phone the second line would land on the legend: the fine dashes speak for themselves
          if (small < 1.3)
            nameAt(
              live,
              `(fins pointillés\u00a0: l’éventail à p = ${frDeg(core.degrees(near[2]), 1)})`,
              p.muted,
              under(0.98),
              grow * 0.8,
              0,
            );
        }
      }
      live.add(path([new Vector3(), P], p.accent2, thin));
      live.add(dot(P, p.accent2, 0.11 * grow));
      nameAt(live, 'P', p.accent2, P, grow);
      if (given.length > 30) nameAt(live, 'donné', p.accent, given[Math.floor(given.length * 0.7)], grow);
      if (alias.length > 30) nameAt(live, 'alias', p.accent2, alias[Math.floor(alias.length * 0.7)], grow);
      renderer.render(scene, camera);
    },
    resize(w, h) {
      const aspect = w / h;
      small = narrowGrow(w);
      camera = courseCamera(core, -40, 28, aspect < 1 ? 13 : 10, [0, 0.3, 0]);
      camera.aspect = aspect;
      camera.updateProjectionMatrix();
      build();
    },
    repaint(next: Palette) {
      p = next;
      build();
    },
    dispose: () => disposeScene(scene),
  };
}

const widget: WidgetModule<AliasState> = { createView };

export default widget;
