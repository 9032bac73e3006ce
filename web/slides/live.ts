// The widgets of the slides: the runtime, told that the deck owns the URL hash; the current
// slide's widget comes alive at once (core, controls, then the WebGL view), the others stay
// hidden (display: none), so the runtime's observers give their WebGL contexts back and their
// animations stand still; each keeps its state for when its slide comes back. A long caption is
// folded to two lines, with a button that unfolds it.
import type { Host } from '../widgets/host';
import type { Deck } from './deck';
import type { ApplyLink } from './link';

/** Captions longer than this are folded on a slide. */
const LONG_CAPTION = 160;

function foldCaptions(deck: Deck): void {
  for (const cap of deck.root.querySelectorAll<HTMLElement>('.deck-stage > .slide figure.widget > figcaption')) {
    if ((cap.textContent ?? '').length <= LONG_CAPTION || !cap.id) continue;
    const figure = cap.parentElement!;
    figure.classList.add('caption-folded');
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'caption-toggle';
    b.setAttribute('aria-controls', cap.id);
    b.setAttribute('aria-expanded', 'false');
    b.textContent = 'Lire toute la légende';
    b.addEventListener('click', () => {
      const open = figure.classList.toggle('caption-open');
      b.setAttribute('aria-expanded', String(open));
      b.textContent = open ? 'Replier la légende' : 'Lire toute la légende';
      deck.refit();
    });
    cap.after(b);
  }
  // the buttons take room: a fit measured without them (a slide shown before the runtime came)
  // no longer holds
  for (const s of deck.root.querySelectorAll<HTMLElement>('.deck-stage > .slide[data-zoom]')) delete s.dataset.zoom;
  deck.refit();
}

/**
 * Starts the slides' widgets (the runtime is loaded here, on demand, as on lesson pages);
 * resolves to the hosts by instance id and the runtime's way to apply a link's state.
 */
export async function liveWidgets(deck: Deck): Promise<{ hosts: Map<string, Host>; applyLink: ApplyLink }> {
  foldCaptions(deck);
  const { startWidgets, applyLink } = await import('../widgets/runtime');
  const hosts = startWidgets({ hash: false });
  const wake = (n: number) => {
    const host = hosts.get(deck.slide(n)?.dataset.instance ?? '');
    host?.start().then(
      () => host.show3d(),
      () => {},
    );
  };
  deck.onChange(wake);
  if (deck.current) wake(deck.current);
  return { hosts, applyLink };
}
