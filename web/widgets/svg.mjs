// @ts-check
// Drawing helpers for the posters: the still image of a widget, rendered at build time (and
// printed). Coordinates come from the core; this only maps them to the SVG canvas.
import { escapeHtml } from '../html.mjs';

/** @typedef {ArrayLike<number>} Point  x, y on the canvas (then, for view3d, the depth) */

/**
 * An SVG document of `width × height` drawing units, with a title for screen readers.
 * @param {number} width
 * @param {number} height
 * @param {string} title
 * @param {string} body
 */
export function svgDocument(width, height, title, body) {
  return (
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${width} ${height}" role="img" ` +
    `aria-label="${escapeHtml(title)}" class="poster-svg"><title>${escapeHtml(title)}</title>${body}</svg>`
  );
}

const xy = (/** @type {Point} */ p) => `${p[0].toFixed(1)},${p[1].toFixed(1)}`;

export const line = (/** @type {Point} */ a, /** @type {Point} */ b, /** @type {string} */ cls) =>
  `<line x1="${a[0].toFixed(1)}" y1="${a[1].toFixed(1)}" x2="${b[0].toFixed(1)}" y2="${b[1].toFixed(1)}" class="${cls}"/>`;
export const polyline = (/** @type {Point[]} */ pts, /** @type {string} */ cls) =>
  `<polyline points="${pts.map(xy).join(' ')}" class="${cls}"/>`;
export const polygon = (/** @type {Point[]} */ pts, /** @type {string} */ cls) =>
  `<polygon points="${pts.map(xy).join(' ')}" class="${cls}"/>`;
export const circle = (/** @type {Point} */ c, /** @type {number} */ r, /** @type {string} */ cls) =>
  `<circle cx="${c[0].toFixed(1)}" cy="${c[1].toFixed(1)}" r="${r}" class="${cls}"/>`;
export const text = (/** @type {Point} */ p, /** @type {string} */ s, cls = 'label') =>
  `<text x="${p[0].toFixed(1)}" y="${p[1].toFixed(1)}" class="${cls}">${escapeHtml(s)}</text>`;

/**
 * A view of the course's 3D frame: points are expressed in the camera's frame with the core
 * (v · Mᵀ, M the camera's orientation), then scaled onto the canvas. x right, y up.
 */
/**
 * @param {import('./types').Core} core
 * @returns {(v: ArrayLike<number>) => number[]}
 */
export function view3d(core, { heading = -35, pitch = 22, scale = 60, cx = 160, cy = 130 } = {}) {
  const mt = core.matrixTranspose(core.eulerToMatrix(core.radians(heading), core.radians(pitch), 0));
  return (/** @type {ArrayLike<number>} */ v) => {
    const c = core.matrixApply(mt, new Float64Array(v));
    return [cx + scale * c[0], cy - scale * c[1], c[2]];
  };
}

/**
 * How the axes differ besides their colour and their name: x solid, y dashed, z dotted (the
 * same in the 3D views, scene.ts). SVG dash lengths, in drawing units; the projector theme
 * lengthens them with its thicker strokes (web/styles/projector.css).
 */
export const AXIS_DASH = /** @type {const} */ ({ x: '', y: '7 4', z: '0.1 5' });

/** The course's axes, labelled and dashed differently (never colour alone). */
export function axes3d(/** @type {(v: ArrayLike<number>) => number[]} */ project, length = 1.6) {
  let out = '';
  for (const [v, name] of /** @type {[number[], 'x' | 'y' | 'z'][]} */ ([
    [[length, 0, 0], 'x'],
    [[0, length, 0], 'y'],
    [[0, 0, length], 'z'],
  ])) {
    const o = project([0, 0, 0]);
    const e = project(v);
    const dash = AXIS_DASH[name] ? ` stroke-dasharray="${AXIS_DASH[name]}" stroke-linecap="round"` : '';
    out += line(o, e, `axis axis-${name}`).replace('/>', `${dash}/>`);
    out += text([e[0] + 4, e[1] - 4], name, `label axis-label axis-${name}`);
  }
  return out;
}

/**
 * Points of the arc traced by `f(t)` (a 3D point, from the core) for t from 0 to 1, flat
 * [x, y, z, …], n + 1 of them.
 * @param {(t: number) => ArrayLike<number>} f
 */
export function arc(f, n = 32) {
  const out = new Float64Array(3 * (n + 1));
  for (let i = 0; i <= n; i++) out.set(f(i / n), 3 * i);
  return out;
}
