// The presenter window: the deck (live, in step with the slide view), plus the next slide as a
// still preview, the current slide's notes, the elapsed time and the clock.
import { fitSlide, scaleStage } from './fit';
import { stillSlide } from './still';
import { Timer } from './timer';
import { startDeckWindow } from './windows';

const { deck } = startDeckWindow('maths3d-public');
const timer = new Timer(document.querySelector<HTMLElement>('.presenter-time')!);
const preview = document.querySelector<HTMLElement>('.presenter-preview')!;

/** The next slide, still: fitted first (shown, invisible, for a moment) so it looks as it will. */
function showNext(n: number): void {
  const next = deck.slide(n + 1);
  if (!next) {
    const end = document.createElement('p');
    end.className = 'presenter-end';
    end.textContent = 'Fin de la présentation.';
    preview.replaceChildren(end);
    return;
  }
  next.classList.add('slide-measure');
  next.hidden = false;
  fitSlide(next);
  next.hidden = true;
  next.classList.remove('slide-measure');
  const still = stillSlide(next);
  preview.replaceChildren(still);
  scaleStage(preview, still);
}

function showNotes(n: number): void {
  for (const note of document.querySelectorAll<HTMLElement>('.presenter-note')) note.hidden = note.dataset.n !== String(n);
}

let pendingPreview = 0;
deck.onChange((n, origin) => {
  // the preview waits for the current slide to be shown (and the other window told)
  clearTimeout(pendingPreview);
  pendingPreview = window.setTimeout(() => showNext(deck.current), 0);
  showNotes(n);
  // the talk starts with the first move away from the title slide
  if (origin !== 'link' && !timer.started) timer.start();
});
showNext(deck.current);
showNotes(deck.current);
document.fonts?.addEventListener('loadingdone', () => showNext(deck.current));
new ResizeObserver(() => {
  const still = preview.querySelector<HTMLElement>('.deck-still');
  if (still) scaleStage(preview, still);
}).observe(preview);
