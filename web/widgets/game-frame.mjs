// @ts-check
// The course's game frame (left-handed, y up, z forward), shared by the widgets that draw
// heading and pitch (spheriques-jeu, vecteurs-polaires): the arcs of (h ; p), from the core.
import { arc } from './svg.mjs';

/** @typedef {import('./types').Core} Core */

/**
 * The heading arc (horizontal, from +z to h) and the pitch arc (from the horizontal to p) of
 * (h ; p), radius `radius`, game frame; angles in radians.
 * @param {Core} core
 * @param {number} h
 * @param {number} p
 * @param {number} radius
 */
export function hpArcs(core, h, p, radius) {
  return {
    heading: arc((t) => core.sphericalHpToCartesian(radius, core.lerp(0, h, t), 0)),
    pitch: arc((t) => core.sphericalHpToCartesian(radius, h, core.lerp(0, p, t))),
  };
}
