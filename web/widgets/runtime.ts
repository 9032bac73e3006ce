// The widget runtime: finds the widgets of the page, restores a state from the URL hash,
// starts each widget when it nears the viewport, and keeps at most a few WebGL contexts alive
// (browsers drop contexts past about 16), releasing those that scrolled away.
import { MODELS } from './models.mjs';
import { parseHash } from './state.mjs';
import { Host, type Pool } from './host';
import type { Model } from './types';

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

function pageNotice(message: string): void {
  const el = document.querySelector<HTMLElement>('.page-notice');
  if (!el) return;
  el.textContent = message;
  el.hidden = false;
}

/** The state a link asks for, validated; a bad link gets a French notice and the default. */
function fromHash(hosts: Map<string, Host>): void {
  const target = parseHash(location.hash);
  if (!target) return;
  const host = hosts.get(target.id);
  if (!host) {
    pageNotice(`Le lien vise une figure «\u00a0${target.id.slice(0, 40)}\u00a0» qui n’est pas sur cette page : les figures gardent leur état de départ.`);
    return;
  }
  const { state, errors } = host.model.parse(target.params);
  if (target.malformed || errors.length) {
    const why = target.malformed ? 'le lien est mal formé' : errors.join('\u00a0; ');
    host.status(`Le lien ne décrit pas un état valide de cette figure (${why}) : l’état de départ est rétabli.`);
    host.replace(host.initial);
  } else {
    host.replace(state);
  }
  host.figure.scrollIntoView({ block: 'start' });
}

export function startWidgets(): void {
  const pool = new ContextPool();
  const hosts = new Map<string, Host>();
  for (const figure of document.querySelectorAll<HTMLElement>('figure.widget[data-widget]')) {
    const model = (MODELS as Record<string, Model>)[figure.dataset.widget!];
    if (!model) continue;
    let initial: Record<string, unknown> = {};
    try {
      initial = JSON.parse(figure.dataset.state ?? '{}');
    } catch {
      /* the build wrote it; defaults if it was damaged */
    }
    hosts.set(model.id, new Host(figure, model, model.parse(initial).state, pool));
  }
  fromHash(hosts);
  addEventListener('hashchange', () => fromHash(hosts));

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
}
