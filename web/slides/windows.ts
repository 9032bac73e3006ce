// Both windows of a lecture: the deck, its overlays, its URL, its live widgets, its sync; and
// the link to the other window (`s`), opened beside this one and kept pointing at the current
// slide.
import { registerServiceWorker } from '../scripts/offline';
import { keyboardScrollableMath } from '../scripts/scrollable';
import { Deck, deckNotice } from './deck';
import { DeckLink } from './link';
import { liveWidgets } from './live';
import { setupOverlays } from './overlays';
import { DeckSync } from './sync';

/** Starts a deck window; `name` is the other window's (`window.open` target). */
export function startDeckWindow(other: string): { deck: Deck; sync: DeckSync } {
  registerServiceWorker();
  keyboardScrollableMath();
  const root = document.querySelector<HTMLElement>('main.deck')!;
  const deck = new Deck(root);
  setupOverlays(deck);
  const hosts = liveWidgets(deck);
  const link = new DeckLink(deck, hosts);
  link.read();
  const sync = new DeckSync(document.body.dataset.lesson ?? '', deck, hosts, { quiet: document.body.dataset.view === 'audience' });

  const otherLink = root.querySelector<HTMLAnchorElement>('[data-deck="other"]')!;
  const base = otherLink.getAttribute('href')!;
  const point = () => (otherLink.href = new URL(`${base}#${deck.current}`, location.href).href);
  deck.onChange(point);
  point();
  const open = () => {
    if (!sync.available)
      deckNotice('Ce navigateur ne sait pas relier deux fenêtres (BroadcastChannel)\u00a0: l’autre fenêtre ne suivra pas celle-ci.');
    return window.open(otherLink.href, other, 'popup');
  };
  otherLink.addEventListener('click', (e) => {
    if (open()) e.preventDefault();
  });
  deck.handlers.set('other', () => {
    if (!open()) location.href = otherLink.href;
  });
  // for the tests and for an instructor's own tooling, as `window.maths3dWidgets`
  (globalThis as { maths3dDeck?: Deck }).maths3dDeck = deck;
  return { deck, sync };
}
