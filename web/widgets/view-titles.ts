// Titles pinned to the top-left corner of a 3D view, sized in CSS pixels whatever the height
// of the view (a phone's short view keeps readable names): a first line, then smaller ones.
// Shared by the views of lesson 01 (orientation-direction, deplacement-angulaire).
import type { Color, Group, PerspectiveCamera } from 'three';
import { pinned } from './spheres';

/** The height of a label of the first line and of the others, in CSS pixels (the letters are about 0,6 of it). */
const TITLE = 28;
const LINE = 21;

/**
 * Adds the lines to `layer`, pinned at the top left of a view `height` CSS pixels tall seen by
 * `camera` (its matrices current); `first`: whether the first line is a title (larger).
 */
export function titleLines(layer: Group, lines: string[], color: Color, camera: PerspectiveCamera, height: number, first = true): void {
  // `pinned` sizes a label in world units at a depth of 6 in front of the camera
  const perPixel = (2 * 6 * Math.tan((camera.fov * Math.PI) / 360)) / height;
  const ndc = (px: number) => 1 - (2 * px) / height;
  // each label is placed by its centre: half its height below the previous one's lower edge
  let bottom = 4;
  lines.forEach((t, i) => {
    const size = first && i === 0 ? TITLE : LINE;
    layer.add(pinned(t, color, camera, [-0.94, ndc(bottom + size / 2)], size * perPixel));
    bottom += size * 0.8 + 3;
  });
}
