// @ts-check
// Escaping text for HTML and SVG markup written by the build (and the live SVG drawing).
/**
 * @param {unknown} s any value: written as `String(s)` gives it
 * @returns {string}
 */
export const escapeHtml = (s) =>
  String(s).replace(
    /[&<>"']/g,
    (c) => /** @type {Record<string, string>} */ ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c],
  );
