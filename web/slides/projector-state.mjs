// @ts-check
// The projector settings: the high-contrast theme (on or off) and a brightness and contrast
// adjustment for washed-out projectors, kept in localStorage under one key and applied to the
// document's root (`data-projector="on"`, `data-projector-adjust`, two CSS variables that the
// root's CSS filter reads). web/public/theme.js applies the same before the first paint (a
// plain script: the CSP allows no inline one); tests/widgets/projector-state.test.ts checks that
// both read every stored value alike.

export const KEY = 'maths3d:projecteur';

/** The sliders' ranges, in percent. */
export const LIMITS = {
  brightness: { min: 50, max: 150, step: 5 },
  contrast: { min: 50, max: 200, step: 5 },
};

/**
 * @typedef {{ on: boolean, brightness: number, contrast: number }} ProjectorSettings
 *   brightness and contrast in percent (100: unchanged)
 */

/** @type {Readonly<ProjectorSettings>} */
export const DEFAULTS = Object.freeze({ on: false, brightness: 100, contrast: 100 });

/**
 * A percentage within its slider's range, on its step; anything else (text, NaN, out of range)
 * gives 100.
 * @param {unknown} v
 * @param {{ min: number, max: number, step: number }} range
 */
function percent(v, range) {
  if (typeof v !== 'number' || !Number.isFinite(v) || v < range.min || v > range.max) return 100;
  return Math.round(v / range.step) * range.step;
}

/**
 * The settings stored as text (localStorage's value, or null): corrupt JSON, a wrong shape or
 * values out of range fall back to the defaults, field by field, never throwing.
 * @param {string | null | undefined} raw
 * @returns {ProjectorSettings}
 */
export function readSettings(raw) {
  let v;
  try {
    v = raw ? JSON.parse(raw) : null;
  } catch {
    v = null;
  }
  if (!v || typeof v !== 'object' || Array.isArray(v)) return { ...DEFAULTS };
  return {
    on: v.on === true,
    brightness: percent(v.brightness, LIMITS.brightness),
    contrast: percent(v.contrast, LIMITS.contrast),
  };
}

/**
 * Applies settings to a root element (the document's `<html>`): the theme's attribute, and the
 * filter's variables when an adjustment is set.
 * @param {HTMLElement} root
 * @param {ProjectorSettings} s
 */
export function applySettings(root, s) {
  if (s.on) root.dataset.projector = 'on';
  else delete root.dataset.projector;
  const adjusted = s.brightness !== 100 || s.contrast !== 100;
  if (adjusted) {
    root.dataset.projectorAdjust = '';
    root.style.setProperty('--projector-brightness', String(s.brightness / 100));
    root.style.setProperty('--projector-contrast', String(s.contrast / 100));
  } else {
    delete root.dataset.projectorAdjust;
    root.style.removeProperty('--projector-brightness');
    root.style.removeProperty('--projector-contrast');
  }
}

/** A percentage the French way, for the sliders' values: « 110 % » (no-break space). */
export const percentText = (/** @type {number} */ v) => `${v}\u00a0%`;
