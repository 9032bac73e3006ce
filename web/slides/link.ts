// The slide view's URL: `#<n>` for slide n, `#<n>?clé=valeur&…` with the state of that slide's
// widget (state.mjs writes and reads it). A link opens that slide in that state; a bad state
// gets the French notice and the lesson's state, a slide that does not exist slide 1 and a
// notice. Older forms still land somewhere sensible: a section's anchor opens its slide, a
// widget's link (`#slerp?t=0.5`) opens the widget's slide.
import type { Host } from '../widgets/host';
import { decodeHash, encodeHash, serialize } from '../widgets/state.mjs';
import { deckNotice, type Deck } from './deck';

const WRITE_DELAY = 250;

/** A short, safe echo of what a link said (shown as text, never as HTML). */
const echo = (s: string) => `«\u00a0${s.slice(0, 40)}\u00a0»`;

/** The runtime's way of giving a host a link's state (web/widgets/runtime.ts, loaded on demand). */
export type ApplyLink = (host: Host, params: Record<string, string>, malformed: boolean) => boolean;

export class DeckLink {
  private timer = 0;
  private hosts = new Map<string, Host>();
  private apply: ApplyLink | null = null;
  /** A link's widget states, read before the widgets run; applied by attach() if its slide is still shown. */
  private pending: (() => void)[] = [];
  /** The slide the last link opened. */
  private linkSlide = 0;

  constructor(private readonly deck: Deck) {
    deck.onChange(() => this.write());
    addEventListener('hashchange', () => this.read());
  }

  /** Once the widgets run: the link's states apply, and their changes go to the URL. */
  attach(hosts: Map<string, Host>, apply: ApplyLink): void {
    this.hosts = hosts;
    this.apply = apply;
    for (const host of hosts.values()) {
      host.subscribe(() => {
        if (host.id === this.instance(this.deck.current)) this.writeSoon();
      });
    }
    const jobs = this.deck.current === this.linkSlide ? this.pending : [];
    this.pending = [];
    for (const job of jobs) job();
    this.write();
  }

  /** Runs a link's state change now, or once the widgets run. */
  private later(job: () => void): void {
    if (this.apply) job();
    else this.pending.push(job);
  }

  private instance(n: number): string | undefined {
    return this.deck.slide(n)?.dataset.instance;
  }

  /** Opens what the URL's hash says: a slide, and maybe a widget's state. */
  read(): void {
    this.pending = [];
    deckNotice('');
    for (const h of this.hosts.values()) h.clearNotice('link');
    const raw = location.hash.slice(1);
    const target = decodeHash(location.hash);
    if (!raw) this.deck.go(1, 'link');
    else if (!target) this.toAnchor(raw);
    else if (target.slide !== null) {
      const n = target.slide;
      if (!Number.isInteger(n) || n < 1 || n > this.deck.total) {
        this.missing(raw.split(/[?&]/)[0]);
      } else {
        this.deck.go(n, 'link');
        if (target.params) this.applyToSlide(n, target.params, target.malformed);
        for (const [id, params] of target.widgets) this.applyTo(id, params, target.malformed);
      }
    } else {
      const ids = [...target.widgets.keys()];
      const n = this.deck.slides.findIndex((s) => s.dataset.instance && ids.includes(s.dataset.instance)) + 1;
      // a figure not in this lesson: slide 1 (applyTo says which part of the link is ignored)
      this.deck.go(n || 1, 'link');
      for (const [id, params] of target.widgets) this.applyTo(id, params, target.malformed);
    }
    this.linkSlide = this.deck.current;
    this.write();
  }

  private toAnchor(raw: string): void {
    let id = raw;
    try {
      id = decodeURIComponent(raw);
    } catch {
      /* shown as it came */
    }
    const n = this.deck.slides.findIndex((s) => s.dataset.href?.endsWith(`#${id}`)) + 1;
    if (n) this.deck.go(n, 'link');
    else this.missing(id);
  }

  private missing(what: string): void {
    deckNotice(
      `Il n’y a pas de diapositive ${echo(what)} dans cette leçon (diapositives 1 à ${this.deck.total})\u00a0: voici la première.`,
    );
    this.deck.go(1, 'link');
  }

  private applyToSlide(n: number, params: Record<string, string>, malformed: boolean): void {
    const id = this.instance(n);
    if (!id) deckNotice(`La diapositive ${n} n’a pas de figure\u00a0: l’état donné par le lien est ignoré.`);
    else this.applyTo(id, params, malformed);
  }

  private applyTo(id: string, params: Record<string, string>, malformed: boolean): void {
    if (!this.deck.slides.some((s) => s.dataset.instance === id)) {
      // no slide shows it: say so now, not once the widgets run (they may never, on a text slide)
      deckNotice(`Le lien vise une figure ${echo(id)} qui n’est pas dans cette leçon : cette partie du lien est ignorée.`);
      return;
    }
    this.later(() => {
      const host = this.hosts.get(id);
      if (host) this.apply!(host, params, malformed);
      else deckNotice(`Le lien vise une figure ${echo(id)} qui n’est pas dans cette leçon\u00a0: cette partie du lien est ignorée.`);
    });
  }

  /** The hash now: the slide, and its widget's state when it differs from the lesson's. */
  hash(): string {
    const host = this.hosts.get(this.instance(this.deck.current) ?? '');
    const changed = host && JSON.stringify(host.state) !== JSON.stringify({ ...host.state, ...host.initial });
    return encodeHash({ slide: this.deck.current, params: changed ? serialize(host.model.fields, host.state) : null });
  }

  private write(): void {
    clearTimeout(this.timer);
    if (!this.apply) {
      // before the widgets run, a link's widget state stays in the URL until it is applied,
      // unless the reader has already moved to another slide
      if (this.deck.current !== this.linkSlide) {
        this.pending = [];
        history.replaceState(history.state, '', `#${this.deck.current}`);
      }
      return;
    }
    const hash = this.hash();
    if (hash !== location.hash) history.replaceState(history.state, '', hash);
    document.dispatchEvent(new CustomEvent('maths3d:deck-hash', { detail: hash }));
  }

  private writeSoon(): void {
    clearTimeout(this.timer);
    this.timer = window.setTimeout(() => this.write(), WRITE_DELAY);
  }
}
