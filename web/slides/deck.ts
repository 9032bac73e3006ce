// The deck: which slide is shown, moving between slides (keys, toolbar, swipe), the stage's
// scale and each slide's fit, the screen readers' announcement. Listeners hear every change
// with its origin (`user`: this window's reader; `remote`: the other window; `link`: the URL).
import { fitSlide, scaleStage } from './fit';
import { commandOf, leavesKey, type Command } from './keys';
import { encodeHash, serialize } from '../widgets/state.mjs';
import type { Host } from '../widgets/host';

export type SlideOrigin = 'user' | 'remote' | 'link';
export type SlideListener = (n: number, origin: SlideOrigin) => void;

/** The page's notice line (French); an empty message hides it. */
export function deckNotice(message: string): void {
  const el = document.querySelector<HTMLElement>('.deck-notice');
  if (!el) return;
  el.textContent = message;
  el.hidden = !message;
}

export class Deck {
  readonly slides: HTMLElement[];
  readonly total: number;
  current = 0;
  /** Single-character shortcuts on (WCAG 2.1.4: the reader may turn them off). */
  letters = true;
  /** Commands the deck does not handle itself (overview, help, blackout…), by name. */
  readonly handlers = new Map<string, () => void>();
  private readonly listeners = new Set<SlideListener>();
  private readonly box: HTMLElement;
  private readonly stage: HTMLElement;
  private typed = '';
  private typedTimer = 0;

  constructor(readonly root: HTMLElement) {
    this.box = root.querySelector<HTMLElement>('.deck-viewport')!;
    this.stage = root.querySelector<HTMLElement>('.deck-stage')!;
    this.slides = [...this.stage.querySelectorAll<HTMLElement>(':scope > .slide')];
    this.total = this.slides.length;
    document.body.classList.add('deck-ready');
    new ResizeObserver(() => this.rescale()).observe(this.box);
    // a slide measured before its fonts (KaTeX's) arrived is measured again
    document.fonts?.addEventListener('loadingdone', () => {
      for (const s of this.slides) delete s.dataset.zoom;
      this.refit();
    });
    this.bindToolbar();
    this.bindSwipe();
    document.addEventListener('keydown', (e) => this.onKey(e));
  }

  /** Calls `fn` after every change of slide; returns the unsubscribe function. */
  onChange(fn: SlideListener): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /** The slide element of number n (from 1). */
  slide(n: number): HTMLElement | undefined {
    return this.slides[n - 1];
  }

  /** Shows slide n (clamped to 1…total); listeners hear it unless it was already shown. */
  go(n: number, origin: SlideOrigin = 'user'): void {
    const target = Math.min(this.total, Math.max(1, Math.round(n) || 1));
    if (target === this.current) return;
    // the first time, slide 1 (visible without JavaScript) may not be the one to show
    for (const s of this.current ? [this.slide(this.current)!] : this.slides) s.hidden = true;
    this.current = target;
    const now = this.slide(target)!;
    now.hidden = false;
    fitSlide(now);
    this.showPosition();
    this.announce(
      `Diapositive ${target} sur ${this.total}\u00a0: ${now.dataset.title ?? ''}${now.querySelector('.slide-continued') ? ' (suite)' : ''}`,
    );
    for (const fn of this.listeners) fn(target, origin);
  }

  next(): void {
    this.go(this.current + 1);
  }

  previous(): void {
    this.go(this.current - 1);
  }

  /** Fits the current slide again (its content changed size: fonts, a folded caption). */
  refit(): void {
    const s = this.slide(this.current);
    if (s) fitSlide(s, true);
  }

  private rescale(): void {
    scaleStage(this.box, this.stage);
  }

  private announce(text: string): void {
    const el = document.querySelector<HTMLElement>('.deck-announce');
    if (el) el.textContent = text;
  }

  private showPosition(): void {
    for (const el of document.querySelectorAll('.deck-current')) el.textContent = String(this.current);
    const href = this.slide(this.current)?.dataset.href;
    if (href) for (const a of document.querySelectorAll<HTMLAnchorElement>('a.deck-lesson')) a.href = href;
    for (const b of document.querySelectorAll<HTMLButtonElement>('[data-deck="previous"]')) b.disabled = this.current <= 1;
    for (const b of document.querySelectorAll<HTMLButtonElement>('[data-deck="next"]')) b.disabled = this.current >= this.total;
  }

  /** Runs a command by name: the deck's own, or a handler registered by the page. */
  run(command: Exclude<Command, { digit: string }>): void {
    if (command === 'next') this.next();
    else if (command === 'previous') this.previous();
    else if (command === 'first') this.go(1);
    else if (command === 'last') this.go(this.total);
    else this.handlers.get(command)?.();
  }

  private onKey(e: KeyboardEvent): void {
    if (e.defaultPrevented || document.querySelector('dialog[open]')) return;
    if (leavesKey(e.target, e.key)) return;
    const cmd = commandOf(e, this.letters);
    if (!cmd) return;
    if (typeof cmd === 'object') {
      this.type(this.typed.length < 4 ? this.typed + cmd.digit : cmd.digit);
    } else if (cmd === 'enter') {
      if (!this.typed) return;
      const n = Number(this.typed);
      this.type('');
      this.go(n);
    } else if (cmd === 'escape') {
      if (!this.typed) return;
      this.type('');
    } else {
      this.type('');
      this.run(cmd);
    }
    e.preventDefault();
  }

  /** The number being typed for a jump, shown in a corner until Enter (or 3 s of nothing). */
  private type(value: string): void {
    this.typed = value;
    clearTimeout(this.typedTimer);
    const el = document.querySelector<HTMLElement>('.deck-typed');
    if (el) {
      el.textContent = value ? `Aller à la diapositive ${value}\u2026 (Entrée)` : '';
      el.hidden = !value;
    }
    if (value) this.typedTimer = window.setTimeout(() => this.type(''), 3000);
  }

  private bindToolbar(): void {
    for (const b of document.querySelectorAll<HTMLElement>('.deck-toolbar [data-deck]')) {
      const cmd = b.dataset.deck as Exclude<Command, { digit: string }>;
      if (b instanceof HTMLButtonElement) b.addEventListener('click', () => this.run(cmd));
    }
    // the handout prints the widgets as they are now: their changed states go in its link
    for (const a of document.querySelectorAll<HTMLAnchorElement>('a[data-deck-handout]')) {
      const base = a.getAttribute('href')!.split('#')[0];
      const point = () => {
        const hosts = (globalThis as { maths3dWidgets?: Map<string, Host> }).maths3dWidgets ?? new Map<string, Host>();
        const widgets = new Map<string, string>();
        for (const [id, h] of hosts) {
          if (JSON.stringify(h.state) !== JSON.stringify(h.initial)) widgets.set(id, serialize(h.model.fields, h.state));
        }
        a.href = base + encodeHash({ widgets });
      };
      a.addEventListener('pointerdown', point);
      a.addEventListener('focus', point);
      a.addEventListener('click', point);
    }
    // on a projector the toolbar hides until the mouse moves (Tab reaches it all the same)
    let timer = 0;
    addEventListener('pointermove', (e) => {
      if (e.pointerType === 'touch') return; // a finger shows it by a tap (bindSwipe)
      document.body.classList.add('deck-pointer');
      clearTimeout(timer);
      timer = window.setTimeout(() => document.body.classList.remove('deck-pointer'), 2500);
    });
  }

  /** A horizontal swipe on the slide (not starting on a widget's view or controls). */
  private bindSwipe(): void {
    let start: { x: number; y: number; id: number } | null = null;
    this.box.addEventListener('pointerdown', (e) => {
      const t = e.target as Element;
      start =
        e.pointerType === 'touch' && !t.closest('.widget-stage, .widget-controls, input, button, a, summary')
          ? { x: e.clientX, y: e.clientY, id: e.pointerId }
          : null;
    });
    this.box.addEventListener('pointerup', (e) => {
      if (!start || e.pointerId !== start.id) return;
      const dx = e.clientX - start.x;
      const dy = e.clientY - start.y;
      start = null;
      // a tap on the slide shows or hides the toolbar (a phone has no mouse to bring it)
      if (Math.abs(dx) < 10 && Math.abs(dy) < 10) {
        document.body.classList.toggle('deck-pointer');
        return;
      }
      if (Math.abs(dx) < 50 || Math.abs(dx) < 1.5 * Math.abs(dy)) return;
      if (dx < 0) this.next();
      else this.previous();
    });
    this.box.addEventListener('pointercancel', () => (start = null));
  }
}
