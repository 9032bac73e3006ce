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
import { decodeHash } from '../widgets/state.mjs';

/** Starts a deck window; `other` names the other window (`window.open` target). */
export function startDeckWindow(other: string): { deck: Deck; ready: Promise<DeckSync | null> } {
  registerServiceWorker();
  keyboardScrollableMath();
  const root = document.querySelector<HTMLElement>('main.deck')!;
  const deck = new Deck(root);
  setupOverlays(deck);
  const link = new DeckLink(deck);
  // what the link at opening sets (a slide and a widget's state) wins over the other window's
  const opened = decodeHash(location.hash);
  const linkedIds = opened ? [...opened.widgets.keys()] : [];
  link.read();
  const slideWidget = opened?.params ? deck.slide(deck.current)?.dataset.instance : undefined;
  if (slideWidget) linkedIds.push(slideWidget);
  const linked = linkedIds.length ? { ids: linkedIds } : null;
  const lesson = document.body.dataset.lesson ?? '';
  const quiet = document.body.dataset.view === 'audience';
  let sync: DeckSync | null = null;
  const ready = liveWidgets(deck).then(
    ({ hosts, applyLink }) => {
      link.attach(hosts, applyLink);
      sync = new DeckSync(lesson, deck, hosts, { quiet, linked });
      return sync;
    },
    () => {
      deckNotice('Les figures interactives n’ont pas pu se charger\u00a0: voici leur état de départ, calculé à la construction du site.');
      sync = new DeckSync(lesson, deck, new Map(), { quiet });
      return sync;
    },
  );

  const otherLink = root.querySelector<HTMLAnchorElement>('[data-deck="other"]')!;
  const base = otherLink.getAttribute('href')!;
  const point = () => (otherLink.href = new URL(`${base}#${deck.current}`, location.href).href);
  deck.onChange(point);
  point();
  const open = () => {
    if (sync && !sync.available)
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
  return { deck, ready };
}
