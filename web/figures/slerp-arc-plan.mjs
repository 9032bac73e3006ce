// @ts-check
// The figure of "Un arc sur l'hypersphère", in the plane: two unit vectors v0, v1 at an angle ω,
// the vector vt at the fraction t of the arc, and its decomposition k0 v0 + k1 v1. Every
// position comes from the core (polarToCartesian, slerpWeights).
import { fr } from '../format.mjs';
import { circle, line, polygon, polyline, svgDocument, text } from '../widgets/svg.mjs';

export const id = 'slerp-arc-plan';

/**
 * @param {import('../core/index').Core} core
 * @returns {string}
 */
export function svg(core) {
  const a0 = core.radians(15),
    a1 = core.radians(105),
    t = 0.35;
  const omega = core.wrapPi(a1 - a0);
  const [k0, k1] = core.slerpWeights(omega, t);
  const S = 150,
    C = [70, 240];
  const P = (/** @type {Float64Array | number[]} */ [x, y]) => [C[0] + S * x, C[1] - S * y];
  const at = (/** @type {number} */ r, /** @type {number} */ a) => P(core.polarToCartesian(r, a));
  const arc = (/** @type {number} */ r, /** @type {number} */ from, /** @type {number} */ to, n = 40) =>
    Array.from({ length: n + 1 }, (_, i) => at(r, core.lerp(from, to, i / n)));
  const at_t = core.lerp(a0, a1, t);
  const o = P([0, 0]);
  const tip0 = at(k0, a0);
  const tip1 = at(k1, a1);
  const vt = at(1, at_t);
  let body = polyline(arc(1, core.radians(-5), core.radians(125)), 'grid');
  body += polyline(arc(1, a0, a1), 'arc');
  body += polyline(arc(0.22, a0, a1), 'arc') + text(at(0.27, core.lerp(a0, a1, 0.7)), 'ω');
  body += polyline(arc(0.45, a0, at_t), 'radius') + text(at(0.5, core.lerp(a0, at_t, 0.45)), 'tω');
  body += polygon([o, tip0, vt, tip1], 'ghost plane');
  body += line(o, at(1, a0), 'axis axis-x') + text(at(1.08, a0), 'v₀', 'label axis-label');
  body += line(o, at(1, a1), 'axis axis-z') + text(at(1.1, a1), 'v₁', 'label axis-label');
  body += line(o, vt, 'radius') + circle(vt, 5, 'point') + text(at(1.08, at_t), 'vₜ', 'label axis-label');
  body += circle(tip0, 3.5, 'pole') + text([tip0[0] + 4, tip0[1] + 16], 'k₀ v₀');
  body += circle(tip1, 3.5, 'pole') + text([tip1[0] - 46, tip1[1] + 4], 'k₁ v₁');
  return svgDocument(
    320,
    290,
    `Deux vecteurs unitaires v₀ et v₁ séparés d’un angle ω\u00a0; le vecteur vₜ, à la fraction t = ${fr(t, 2)} de l’arc, vaut k₀ v₀ + k₁ v₁ avec k₀ = ${fr(k0, 3)} et k₁ = ${fr(k1, 3)}.`,
    body,
  );
}
