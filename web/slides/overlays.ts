// What opens over the slides: the overview grid, the list of shortcuts with the switch for
// single-character ones (remembered), the blackout, and fullscreen.
import { deckNotice, type Deck } from './deck';
import { stillSlide } from './still';

const LETTERS_KEY = 'maths3d:diapos-raccourcis';

/** The reader's choice for single-character shortcuts; a missing or corrupt value means on. */
export function lettersOn(): boolean {
  try {
    return localStorage.getItem(LETTERS_KEY) !== 'non';
  } catch {
    return true;
  }
}

function rememberLetters(on: boolean): void {
  try {
    localStorage.setItem(LETTERS_KEY, on ? 'oui' : 'non');
  } catch {
    /* storage unavailable: the choice lasts for this page */
  }
}

/** The overview: every slide's number, title and a still thumbnail; Enter or a click opens one. */
function setupOverview(deck: Deck): void {
  const dialog = document.querySelector<HTMLDialogElement>('.deck-overview')!;
  const list = dialog.querySelector<HTMLOListElement>('.deck-overview-list')!;
  const open = () => {
    list.replaceChildren(
      ...deck.slides.map((slide, i) => {
        const n = i + 1;
        const li = document.createElement('li');
        const b = document.createElement('button');
        b.type = 'button';
        b.className = 'deck-thumb';
        if (n === deck.current) b.setAttribute('aria-current', 'true');
        const thumb = document.createElement('span');
        thumb.className = 'deck-thumb-art';
        thumb.append(stillSlide(slide));
        const label = document.createElement('span');
        label.className = 'deck-thumb-label';
        label.textContent = `${n}. ${slide.dataset.title ?? ''}${slide.querySelector('.slide-continued') ? ' (suite)' : ''}`;
        b.append(thumb, label);
        b.addEventListener('click', () => {
          dialog.close();
          deck.go(n);
        });
        li.append(b);
        return li;
      }),
    );
    dialog.showModal();
    list.querySelector<HTMLElement>('[aria-current="true"]')?.focus();
  };
  // the thumbnails go with the dialog: the page keeps one copy of each slide
  dialog.addEventListener('close', () => {
    // (the event comes a moment after close(): the overview may have been opened again since)
    if (!dialog.open) list.replaceChildren();
  });
  // arrows move between thumbnails (up and down by a row of the grid), Home and End to the ends
  list.addEventListener('keydown', (e) => {
    const thumbs = [...list.querySelectorAll<HTMLElement>('.deck-thumb')];
    const i = thumbs.indexOf(document.activeElement as HTMLElement);
    if (i < 0 || e.ctrlKey || e.altKey || e.metaKey) return;
    const top = thumbs[0].offsetTop;
    const columns = Math.max(1, thumbs.filter((t) => t.offsetTop === top).length);
    const step: Record<string, number> = { ArrowRight: 1, ArrowLeft: -1, ArrowDown: columns, ArrowUp: -columns };
    let j: number | null = null;
    if (e.key in step) j = Math.min(thumbs.length - 1, Math.max(0, i + step[e.key]));
    else if (e.key === 'Home') j = 0;
    else if (e.key === 'End') j = thumbs.length - 1;
    if (j === null) return;
    e.preventDefault();
    e.stopPropagation();
    thumbs[j].focus();
  });
  deck.handlers.set('overview', () => (dialog.open ? dialog.close() : open()));
}

/** The list of shortcuts, and the switch that turns single-character ones off. */
function setupHelp(deck: Deck): void {
  const dialog = document.querySelector<HTMLDialogElement>('.deck-help')!;
  const toggle = dialog.querySelector<HTMLInputElement>('#deck-letters')!;
  const show = () => {
    toggle.checked = deck.letters;
    document.body.classList.toggle('deck-no-letters', !deck.letters);
  };
  deck.letters = lettersOn();
  show();
  toggle.addEventListener('change', () => {
    deck.letters = toggle.checked;
    rememberLetters(deck.letters);
    show();
  });
  deck.handlers.set('help', () => dialog.showModal());
}

/** The blackout: `b` or `.`; any key or a click brings the slide back (and does nothing else). */
function setupBlackout(deck: Deck): void {
  const veil = document.querySelector<HTMLElement>('.deck-blackout')!;
  const announce = (t: string) => {
    const el = document.querySelector<HTMLElement>('.deck-announce');
    if (el) el.textContent = t;
  };
  const off = () => {
    veil.hidden = true;
    document.body.classList.remove('deck-blacked-out');
    announce('Diapositive de nouveau visible.');
  };
  deck.handlers.set('blackout', () => {
    veil.hidden = false;
    document.body.classList.add('deck-blacked-out');
    announce('Écran noir. Une touche ou un clic rend la diapositive.');
  });
  addEventListener(
    'keydown',
    (e) => {
      if (veil.hidden || ['Shift', 'Control', 'Alt', 'Meta'].includes(e.key)) return;
      e.preventDefault();
      e.stopImmediatePropagation();
      off();
    },
    true,
  );
  veil.addEventListener('click', off);
}

/** Fullscreen on `f` and the toolbar's button (pressed while the page is fullscreen). */
function setupFullscreen(deck: Deck): void {
  const buttons = document.querySelectorAll<HTMLButtonElement>('[data-deck="fullscreen"]');
  document.addEventListener('fullscreenchange', () => {
    for (const b of buttons) b.setAttribute('aria-pressed', String(!!document.fullscreenElement));
  });
  deck.handlers.set('fullscreen', () => {
    if (document.fullscreenElement) void document.exitFullscreen();
    else if (document.fullscreenEnabled)
      document.documentElement.requestFullscreen().catch(() => deckNotice('Le navigateur a refusé le plein écran.'));
    else deckNotice('Le plein écran n’est pas disponible ici (une page intégrée, ou un navigateur qui ne le permet pas).');
  });
}

/** Every overlay of the deck. */
export function setupOverlays(deck: Deck): void {
  setupOverview(deck);
  setupHelp(deck);
  setupBlackout(deck);
  setupFullscreen(deck);
  for (const d of document.querySelectorAll<HTMLDialogElement>('dialog')) {
    d.querySelector('[data-close]')?.addEventListener('click', () => d.close());
    // focus comes back to the deck, never stays on a closed dialog's button
    d.addEventListener('close', () => {
      const a = document.activeElement;
      if (!a || a === document.body || d.contains(a)) deck.root.focus({ preventScroll: true });
    });
    // a click on the backdrop closes too
    d.addEventListener('click', (e) => {
      if (e.target === d) d.close();
    });
  }
}
