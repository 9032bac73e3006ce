// The view piece of the convention switcher (euler-systems.mjs): the axes of the chosen
// convention's frame, named as that library names them, beside the course's. Any Euler view
// opts in with `const axes = conventionAxes()`, `scene.add(axes.build(palette))` when it
// builds its scene, and `axes.show(state)` when it renders.
import { Group } from 'three';
import { FRAMES, systemOf } from './euler-systems.mjs';
import { arrow, at, disposeScene, label, type Palette } from './scene';

/** Where the chosen frame's axes stand, in the course's frame: beside the plane, on the floor. */
const AT: [number, number, number] = [-4, 0, 1.5];

/** The chosen system's axes (course frame directions from FRAMES), rebuilt when it changes. */
export function conventionAxes() {
  let root = new Group();
  let palette: Palette | null = null;
  let shown = '';
  const draw = (id: string) => {
    if (!palette) return;
    const p = palette;
    disposeScene(root);
    root.clear();
    const frame = FRAMES[systemOf(id).frame];
    const colors = [p.axisX, p.axisY, p.axisZ];
    const dashes = ['solid', 'dashed', 'dotted'] as const;
    // capitals tell the library's axes from the course's x, y, z; the name says whose they are
    frame.axes.forEach((dir, i) => {
      root.add(arrow(dir, 1.1, colors[i], 'XYZ'[i], p.text, { weight: p.weight, dash: dashes[i] }));
    });
    const title = label(`axes de ${systemOf(id).name.split(',')[0]}`, p.text, 0.24);
    title.position.copy(at([0, 1.5, 0]));
    root.add(title);
    shown = id;
  };
  return {
    /** A new group for a (re)built scene, in this palette. */
    build(p: Palette): Group {
      palette = p;
      root = new Group();
      root.position.copy(at(AT));
      const id = shown || 'threejs';
      shown = '';
      draw(id);
      return root;
    },
    /** Shows the axes of the state's system (a no-op when it has not changed). */
    show(state: { systeme?: unknown }): void {
      const id = systemOf(String(state.systeme ?? '')).id;
      if (id !== shown) draw(id);
    },
  };
}
