// The stage: a fixed logical size (1280 × 720), scaled to its box and centred (letterboxed);
// a slide whose content still overflows after the splitter's estimate gets its type shrunk, by
// steps, down to a floor (CSS `zoom` on the slide's body, which shrinks the widgets' controls
// with the text).
export const STAGE_W = 1280;
export const STAGE_H = 720;

/** Scales the stage to fit its box; returns the scale. */
export function scaleStage(box: HTMLElement, stage: HTMLElement): number {
  const r = box.getBoundingClientRect();
  const s = Math.max(0.05, Math.min(r.width / STAGE_W, r.height / STAGE_H));
  const x = (r.width - STAGE_W * s) / 2;
  const y = (r.height - STAGE_H * s) / 2;
  stage.style.transform = `translate(${x}px, ${y}px) scale(${s})`;
  return s;
}

/** Elements that scroll on their own in a lesson (wide formulas, tables). */
const SCROLLERS = '.katex-display, .table-scroll, pre';

/**
 * True when something of the slide's body lies outside it, or scrolls. A formula and a drawing
 * count as wholes: KaTeX positions its inner struts beyond the glyphs on purpose, and an SVG
 * clips its own shapes.
 */
export function overflows(body: HTMLElement): boolean {
  if (body.scrollHeight > body.clientHeight + 1 || body.scrollWidth > body.clientWidth + 1) return true;
  const box = body.getBoundingClientRect();
  // strict: the stage may be shown larger than where it was measured (a fit is kept across sizes)
  const tol = 0;
  // depth first, a formula or a drawing measured whole (their insides are not visited)
  const stack = [...body.children];
  while (stack.length) {
    const el = stack.pop()!;
    const r = el.getBoundingClientRect();
    if (
      (r.width || r.height) &&
      (r.bottom > box.bottom + tol || r.right > box.right + tol || r.left < box.left - tol || r.top < box.top - tol)
    )
      return true;
    if (!el.matches('.katex, svg')) stack.push(...el.children);
  }
  for (const el of body.querySelectorAll<HTMLElement>(SCROLLERS)) if (el.scrollWidth > el.clientWidth + 1) return true;
  return false;
}

/** The zoom a slide starts from, and the smallest one it may get. */
function zoomRange(slide: HTMLElement): [number, number] {
  return slide.classList.contains('slide-figure') ? [1.05, 0.62] : [1.5, 0.8];
}

/**
 * Gives a shown slide the largest zoom (from its kind's start, by steps of 6 %, down to the
 * floor) at which its body fits the stage. The stage's logical size never changes, so the zoom
 * found is kept (`data-zoom`) and reused, unless `force` (new fonts, a caption unfolded).
 * Returns the zoom.
 */
export function fitSlide(slide: HTMLElement, force = false): number {
  const body = slide.querySelector<HTMLElement>('.slide-body');
  if (!body || slide.hidden) return 1;
  if (!force && slide.dataset.zoom) return Number(slide.dataset.zoom);
  const [start, floor] = zoomRange(slide);
  let zoom = start;
  body.style.setProperty('zoom', String(zoom));
  while (zoom > floor && overflows(body)) {
    zoom = Math.max(floor, Math.round(zoom * 0.94 * 1000) / 1000);
    body.style.setProperty('zoom', String(zoom));
  }
  slide.dataset.zoom = String(zoom);
  return zoom;
}
