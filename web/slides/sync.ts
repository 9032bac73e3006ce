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

/** Only the keys of `patch` that are valid values of the host's fields (another window is outside input too). */
function validPatch(host: Host, patch: Record<string, unknown>): State {
  const out: State = {};
  for (const [k, v] of Object.entries(patch ?? {})) {
    const { state, errors } = parseState(host.model.fields, { [k]: v });
    if (!errors.length) out[k] = state[k];
  }
  return out;
}

export class DeckSync {
  private readonly channel: BroadcastChannel | null;

  constructor(
    lesson: string,
    private readonly deck: Deck,
    private readonly hosts: Map<string, Host>,
    { quiet = false } = {},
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
    this.channel.onmessage = (e) => this.receive(e.data as Message);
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
  }

  /** False when the browser cannot link windows. */
  get available(): boolean {
    return this.channel !== null;
  }

  private send(m: Message): void {
    this.channel?.postMessage(m);
  }

  private receive(m: Message): void {
    if (!m || typeof m !== 'object') return;
    if (m.type === 'hello') {
      const widgets: Record<string, State> = {};
      for (const [id, h] of this.hosts) widgets[id] = { ...h.state };
      this.send({ type: 'state', slide: this.deck.current, widgets });
    } else if (m.type === 'state') {
      for (const [id, state] of Object.entries(m.widgets ?? {})) this.applyState(id, state);
      this.slide(m.slide);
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

  private applyState(id: string, patch: State): void {
    const host = this.hosts.get(id);
    if (host) host.set(validPatch(host, patch), 'remote');
  }
}
