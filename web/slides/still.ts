// A still copy of a slide, for the overview's thumbnails and the presenter's preview: every id
// (and every reference to one) removed so the page's ids stay unique, no live canvas, inert and
// hidden from screen readers; a widget shows its poster or its last snapshot.
const REFERENCES = ['id', 'for', 'name', 'aria-labelledby', 'aria-describedby', 'aria-controls', 'aria-live', 'role'];

/** A still, inert, id-free copy of a slide, wrapped in a stage of the slide's logical size. */
export function stillSlide(slide: HTMLElement): HTMLElement {
  const copy = slide.cloneNode(true) as HTMLElement;
  copy.hidden = false;
  for (const el of [copy, ...copy.querySelectorAll<HTMLElement>('*')]) {
    for (const a of REFERENCES) if (el.hasAttribute(a) && !(a === 'role' && el.closest('svg'))) el.removeAttribute(a);
    if (el instanceof HTMLInputElement || el instanceof HTMLButtonElement) el.tabIndex = -1;
  }
  for (const c of copy.querySelectorAll('canvas')) c.remove();
  for (const f of copy.querySelectorAll('figure.widget')) f.classList.remove('is-live');
  copy.removeAttribute('aria-label');
  copy.removeAttribute('aria-roledescription');
  const stage = document.createElement('div');
  stage.className = 'deck-stage deck-still';
  stage.setAttribute('aria-hidden', 'true');
  stage.inert = true;
  stage.append(copy);
  return stage;
}
