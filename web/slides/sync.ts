// The presenter's window and the audience's, in step over a BroadcastChannel (one per lesson):
// a change of slide, a change of a widget by the reader (origin `user` or `reset`), and an
// animation started by the reader (its action id: each window plays it) are sent; what comes in
// is applied with origin `remote`, so it is never sent back. A window opened late says hello and
// gets the current slide and every widget's state. Without BroadcastChannel each window works
// alone, and says so.
import type { Host } from '../widgets/host';
import type { State } from '../widgets/types';
import { parseState } from '../widgets/state.mjs';
import { deckNotice, type Deck } from './deck';

type Message =
  | { type: 'hello' }
  | { type: 'state'; slide: number; widgets: Record<string, State> }
  | { type: 'slide'; n: number }
  | { type: 'widget'; id: string; patch: State }
  | { type: 'action'; id: string; action: string };

/** The channel's name for a lesson (`chapitre-2/slerp`). */
export const channelName = (lesson: string) => `maths3d-diapos:${lesson}`;

/** A value another window may send for a field: a number, a string, a boolean, or numbers for a field whose value is a list. */
function plain(v: unknown, listField: boolean): boolean {
  if (typeof v === 'number' || typeof v === 'string' || typeof v === 'boolean') return true;
  return listField && Array.isArray(v) && v.length <= 16 && v.every((x) => typeof x === 'number');
}

/**
 * Only the keys of `patch` that are the host's fields with valid values (another window is
 * outside input too): read field by field, so a huge patch costs no more than a small one.
 */
function validPatch(host: Host, patch: unknown): State {
  const out: State = {};
  if (!patch || typeof patch !== 'object') return out;
  for (const [k, f] of Object.entries(host.model.fields)) {
    if (!Object.hasOwn(patch, k)) continue;
    const v = (patch as Record<string, unknown>)[k];
    if (!plain(v, Array.isArray(f.default))) continue;
    const { state, errors } = parseState(host.model.fields, { [k]: v });
    if (!errors.length) out[k] = state[k];
  }
  return out;
}

export class DeckSync {
  private readonly channel: BroadcastChannel | null;
  private queue: Message[] = [];

  constructor(
    lesson: string,
    private readonly deck: Deck,
    private readonly hosts: Map<string, Host>,
    {
      quiet = false,
      linked = null,
    }: {
      quiet?: boolean;
      /** what this window's link set (its slide, its widgets): it wins over the other window's state */
      linked?: { ids: string[] } | null;
    } = {},
  ) {
    if (typeof BroadcastChannel !== 'function') {
      this.channel = null;
      if (!quiet)
        deckNotice(
          'Ce navigateur ne sait pas relier deux fenêtres (BroadcastChannel)\u00a0: chaque fenêtre fonctionne seule, sans suivre l’autre.',
        );
      return;
    }
    this.channel = new BroadcastChannel(channelName(lesson));
    this.channel.onmessage = (e) => this.enqueue(e.data as Message);
    deck.onChange((n, origin) => {
      if (origin !== 'remote') this.send({ type: 'slide', n });
    });
    for (const [id, host] of hosts) {
      host.subscribe((c) => {
        if (c.origin !== 'user' && c.origin !== 'reset') return;
        if (c.action && Object.keys(c.patch).length === 0) this.send({ type: 'action', id, action: c.action });
        else if (Object.keys(c.patch).length) this.send({ type: 'widget', id, patch: { ...c.patch } });
      });
    }
    this.send({ type: 'hello' });
    if (linked) {
      // opened on a link (`#7?t=0.8`): the link is what the instructor asked for; the other
      // window's answer to hello gives the rest, not these
      this.linked = new Set(linked.ids);
      this.keepSlide = true;
      this.send({ type: 'slide', n: deck.current });
      for (const id of linked.ids) {
        const h = hosts.get(id);
        if (h) this.send({ type: 'widget', id, patch: { ...h.state } });
      }
    }
  }

  /** The widgets (and the slide) this window's link set: the first answer to hello leaves them. */
  private linked = new Set<string>();
  private keepSlide = false;

  /** False when the browser cannot link windows. */
  get available(): boolean {
    return this.channel !== null;
  }

  private send(m: Message): void {
    this.channel?.postMessage(m);
  }

  /**
   * Messages wait a moment and are applied together: of a burst, the last slide and each
   * widget's merged patch only (a flood of messages costs one update, not one each).
   */
  private enqueue(m: Message): void {
    if (!m || typeof m !== 'object') return;
    this.queue.push(m);
    if (this.queue.length === 1) setTimeout(() => this.flush(), 0);
  }

  private flush(): void {
    const batch = this.queue;
    this.queue = [];
    let slide: unknown;
    const patches = new Map<string, Record<string, unknown>>();
    const flushPatches = () => {
      for (const [id, patch] of patches) this.applyState(id, patch);
      patches.clear();
    };
    for (const m of batch) {
      if (m.type === 'slide') slide = m.n;
      else if (m.type === 'widget' && typeof m.id === 'string' && m.patch && typeof m.patch === 'object') {
        if (this.hosts.has(m.id)) patches.set(m.id, { ...patches.get(m.id), ...validPatch(this.hosts.get(m.id)!, m.patch) });
      } else {
        // a hello, a whole state or an action: in order, after the changes before it
        flushPatches();
        if (slide !== undefined) this.slide(slide);
        slide = undefined;
        this.receive(m);
      }
    }
    flushPatches();
    if (slide !== undefined) this.slide(slide);
  }

  private receive(m: Message): void {
    if (!m || typeof m !== 'object') return;
    if (m.type === 'hello') {
      const widgets: Record<string, State> = {};
      for (const [id, h] of this.hosts) widgets[id] = { ...h.state };
      this.send({ type: 'state', slide: this.deck.current, widgets });
    } else if (m.type === 'state') {
      const widgets: unknown = m.widgets;
      if (widgets && typeof widgets === 'object') {
        for (const id of this.hosts.keys()) {
          if (Object.hasOwn(widgets, id) && !this.linked.has(id)) this.applyState(id, (widgets as Record<string, unknown>)[id]);
        }
      }
      if (!this.keepSlide) this.slide(m.slide);
      this.linked.clear();
      this.keepSlide = false;
    } else if (m.type === 'slide') this.slide(m.n);
    else if (m.type === 'widget') this.applyState(m.id, m.patch);
    else if (m.type === 'action') {
      const host = this.hosts.get(m.id);
      if (host && typeof m.action === 'string') void host.run(m.action, 'remote');
    }
  }

  private slide(n: unknown): void {
    if (typeof n === 'number' && Number.isInteger(n) && n >= 1 && n <= this.deck.total) this.deck.go(n, 'remote');
  }

  private applyState(id: string, patch: unknown): void {
    const host = this.hosts.get(id);
    if (host) host.set(validPatch(host, patch), 'remote');
  }
}
