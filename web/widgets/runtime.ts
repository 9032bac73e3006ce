// The widget runtime: finds the widgets of the page (one host per figure, keyed by its
// instance id: a page may hold the same widget twice), restores states from the URL hash and
// keeps the hash in step with the reader's changes (state.mjs says how it is written), starts
// each widget when it nears the viewport, and keeps at most a few WebGL contexts alive
// (browsers drop contexts past about 16), releasing those that scrolled away.
import { entry } from './registry.mjs';
import { checkState, decodeHash, encodeHash, parseState, serialize } from './state.mjs';
import { Host, type Pool } from './host';

const MAX_CONTEXTS = 3;

class ContextPool implements Pool {
  live: Host[] = [];
  acquire(host: Host): void {
    if (host.isLive) return;
    while (this.live.length >= MAX_CONTEXTS) {
      // the one seen longest ago, preferably off-screen
      const victim = [...this.live].sort((a, b) => Number(a.visible) - Number(b.visible) || a.lastVisible - b.lastVisible)[0];
      this.release(victim);
    }
    if (host.attach()) this.live.push(host);
  }
  release(host: Host): void {
    host.detach();
    this.live = this.live.filter((h) => h !== host);
  }
}

/** The page's notice line; an empty message hides it. */
function pageNotice(message: string): void {
  const el = document.querySelector<HTMLElement>('.page-notice');
  if (!el) return;
  el.textContent = message;
  el.hidden = !message;
}

/**
 * Gives a host the state a link asks for, validated: keys the link does not give keep the
 * lesson's starting state; a bad link gets a French notice and the lesson's state. True if the
 * link's state was applied.
 */
export function applyLink(host: Host, params: Record<string, string>, malformed: boolean): boolean {
  const { state, errors } = parseState(host.model.fields, params);
  const given = Object.fromEntries(Object.keys(params).map((k) => [k, state[k]]));
  // typed numbers the fields refuse (not a rotation, a zero quaternion): known once the core is
  // here; a link read before it is checked by the host when it arrives (Host.start)
  if (!errors.length && host.core) errors.push(...checkState(host.model.fields, { ...host.initial, ...given }, host.core));
  if (malformed || errors.length) {
    const why = malformed ? 'le lien est mal formé' : errors.join('\u00a0; ');
    host.replace(host.initial, 'link');
    host.status(`Le lien ne décrit pas un état valide de cette figure (${why})\u00a0: l’état de départ est rétabli.`, 'link');
    return false;
  }
  host.replace({ ...host.initial, ...given }, 'link');
  return true;
}

/** The hosts of the page, by instance id, and what the URL hash says of them. */
class Page {
  readonly hosts = new Map<string, Host>();
  /** The instances whose state the hash carries (from a link, or changed by the reader). */
  private readonly linked = new Set<string>();
  private slide: number | null = null;
  private timer = 0;

  /** The states a link asks for, validated; a bad one gets a French notice and the lesson's state. */
  fromHash(): void {
    // a link wins over a reader's change still waiting to be written
    clearTimeout(this.timer);
    const target = decodeHash(location.hash);
    // a new link: the notices of the previous one go
    pageNotice('');
    for (const h of this.hosts.values()) h.clearNotice('link');
    if (!target) return;
    // `#<generateur>?graine=<n>` names an exercise of the page (web/exercises/quiz.ts), not a figure
    for (const id of target.widgets.keys())
      if (document.querySelector(`article.exercise[data-generateur="${CSS.escape(id)}"]`)) target.widgets.delete(id);
    if (!target.widgets.size && target.slide === null) return;
    this.slide = target.slide;
    const missing = [...target.widgets.keys()].filter((id) => !this.hosts.has(id));
    if (missing.length) {
      const names = missing.map((id) => `«\u00a0${id.slice(0, 40)}\u00a0»`).join(', ');
      const plural = missing.length > 1;
      const found = target.widgets.size - missing.length;
      // `#<id>?graine=…` names an exercise (web/exercises/quiz.ts), not a figure
      const exercise = missing.every((id) => 'graine' in (target.widgets.get(id) ?? {}));
      const what = exercise ? (plural ? 'des exercices' : 'un exercice') : plural ? 'des figures' : 'une figure';
      // say what really happens: the parts for the figures of this page still apply
      const rest =
        found === 0
          ? exercise
            ? 'la page garde ses exercices'
            : 'les figures de cette page gardent leur état de départ'
          : `${plural ? 'ces parties du lien sont ignorées' : 'cette partie du lien est ignorée'}, le reste s’applique`;
      pageNotice(`Le lien vise ${what} ${names} qui ${plural ? 'ne sont' : 'n’est'} pas sur cette page\u00a0: ${rest}.`);
    }
    let first: Host | undefined;
    for (const [id, params] of target.widgets) {
      const host = this.hosts.get(id);
      if (!host) continue;
      first ??= host;
      if (applyLink(host, params, target.malformed)) this.linked.add(id);
      else this.linked.delete(id);
    }
    // a figure page is the figure: scrolling it into view would scroll the page that frames it
    if (!document.body.classList.contains('figure-page')) first?.figure.scrollIntoView({ block: 'start' });
  }

  /** After a change by the reader: the hash, a moment later, holds every linked instance's state. */
  changed(id: string): void {
    this.linked.add(id);
    clearTimeout(this.timer);
    const before = location.hash;
    this.timer = window.setTimeout(() => {
      // the hash changed meanwhile (a link whose hashchange is not yet handled, an exercise's
      // seed): it is not overwritten with the states from before it
      if (location.hash !== before) return;
      const widgets = new Map<string, string>();
      for (const [i, h] of this.hosts) if (this.linked.has(i)) widgets.set(i, serialize(h.model.fields, h.state));
      history.replaceState(history.state, '', encodeHash({ slide: this.slide, widgets }) || location.pathname);
    }, 250);
  }
}

/**
 * Every host of the page, by instance id; also `window.maths3dWidgets`, for a presenter's
 * window (subscribe, set with origin `remote`, run an action by id) and for the tests.
 */
export const hosts = new Map<string, Host>();
(globalThis as { maths3dWidgets?: Map<string, Host> }).maths3dWidgets = hosts;

export interface RuntimeOptions {
  /**
   * false on the slide view: the deck owns the URL hash (`#<n>?…`), so the runtime neither
   * reads it, nor scrolls to a figure, nor rewrites it.
   */
  hash?: boolean;
}

/** Starts every widget of the page; returns the hosts by instance id. */
export function startWidgets({ hash = true }: RuntimeOptions = {}): Map<string, Host> {
  const pool = new ContextPool();
  const page = new Page();
  for (const figure of document.querySelectorAll<HTMLElement>('figure.widget[data-widget]')) {
    const e = entry(figure.dataset.widget!);
    if (!e) continue;
    const id = figure.dataset.instance ?? e.id;
    let initial: Record<string, unknown> = {};
    try {
      initial = JSON.parse(figure.dataset.state ?? '{}');
    } catch {
      /* the build wrote it; defaults if it was damaged */
    }
    const host = new Host(figure, id, e, parseState(e.model.fields, initial).state, pool);
    // an exercise's figures (data-hash="off": an answer, a comparison) stay out of the URL,
    // and no link sets them; on a slide page (hash: false) the deck owns the URL
    if (hash && figure.dataset.hash !== 'off') {
      host.subscribe((c) => {
        if ((c.origin === 'user' || c.origin === 'reset') && Object.keys(c.patch).length) page.changed(id);
      });
    }
    if (figure.dataset.hash !== 'off') page.hosts.set(id, host);
    hosts.set(id, host);
  }
  if (hash) {
    page.fromHash();
    addEventListener('hashchange', () => page.fromHash());
  }

  const byFigure = new Map([...hosts.values()].map((h) => [h.figure, h]));
  const near = new Set<Host>();

  // The WebGL view comes when the reader engages with the page (a touch, a key, a scroll),
  // or when a widget has stayed on screen for a moment; until then the core's SVG drawing
  // does the job, and the page loads light.
  let engaged = false;
  const engage = () => {
    if (engaged) return;
    engaged = true;
    for (const h of near) h.show3d();
  };
  for (const type of ['pointerdown', 'keydown', 'wheel', 'touchstart', 'scroll']) {
    addEventListener(type, engage, { once: true, passive: true, capture: true });
  }
  // A reader who moves with Tab must meet live controls wherever they are (disabled ones are
  // skipped by Tab): the first Tab brings every widget's core and controls, not only the near ones.
  const startAll = (e: KeyboardEvent) => {
    if (e.key !== 'Tab') return;
    removeEventListener('keydown', startAll, true);
    for (const h of hosts.values()) h.start().catch(() => {});
  };
  addEventListener('keydown', startAll, true);

  // near the viewport: the core, the controls, the drawing (and the 3D view if engaged)
  const nearObserver = new IntersectionObserver(
    (entries) => {
      for (const e of entries) {
        const h = byFigure.get(e.target as HTMLElement);
        if (!h) continue;
        if (e.isIntersecting) {
          near.add(h);
          h.start().then(
            () => {
              if (engaged) void h.show3d();
            },
            () => {},
          );
        } else near.delete(h);
      }
    },
    { rootMargin: '400px 0px' },
  );
  // on screen: animations run; after a moment of idle reading, the 3D view comes too
  const seen = new IntersectionObserver((entries) => {
    for (const e of entries) {
      const h = byFigure.get(e.target as HTMLElement);
      if (!h) continue;
      h.setVisible(e.isIntersecting);
      if (e.isIntersecting) {
        setTimeout(() => {
          if (!h.visible) return;
          const go = () => h.show3d();
          if ('requestIdleCallback' in window) requestIdleCallback(go, { timeout: 2000 });
          else go();
        }, 2500);
      }
    }
  });
  // far away: give the WebGL context back
  const far = new IntersectionObserver(
    (entries) => {
      for (const e of entries) {
        const h = byFigure.get(e.target as HTMLElement);
        if (h && !e.isIntersecting && h.isLive) pool.release(h);
      }
    },
    { rootMargin: '1200px 0px' },
  );
  for (const h of hosts.values()) {
    nearObserver.observe(h.figure);
    seen.observe(h.figure);
    far.observe(h.figure);
  }

  document.addEventListener('maths3d:theme', () => {
    for (const h of hosts.values()) h.repaint();
  });
  matchMedia('(prefers-color-scheme: dark)').addEventListener('change', () => {
    for (const h of hosts.values()) h.repaint();
  });
  addEventListener('beforeprint', () => {
    for (const h of hosts.values()) h.snapshot();
  });
  return hosts;
}
