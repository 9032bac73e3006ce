// One widget instance on the page: its state, its controls, its readouts, and its view.
//
// It comes alive in two stages. First the core (24 KiB of wasm): the controls, the readouts and
// a live SVG drawing of the state, enough to use the widget fully. Then, once the reader
// engages (touches the page, or the widget has been on screen a moment), the WebGL view: the
// widget's module and three.js, and a WebGL context that the pool may take back when the
// widget scrolls far away. Without WebGL, the SVG drawing simply stays.
//
// The state is observable: `subscribe` listeners hear every change with its origin (`user`,
// `remote`, `link`, `animation`, `reset`), so a presenter's window and a student's moves can be
// told apart. The model's actions (a patch, or a timeline) run here, without three.js.
import type { WebGLRenderer } from 'three';
import { loadCore, type Core } from '../core/index';
import { bindControls, type Controls } from './controls';
import { escapeHtml } from '../html.mjs';
import { checkState, encodeHash, serialize } from './state.mjs';
import { svgDocument, text } from './svg.mjs';
import type {
  Action,
  Change,
  Copied,
  DragEvent,
  Entry,
  HostApi,
  Model,
  Origin,
  Pose,
  Readout,
  Segment,
  State,
  View,
  WidgetModule,
} from './types';

const FALLBACK_WEBGL =
  'La vue 3D n’est pas disponible ici (WebGL est désactivé ou non pris en charge)\u00a0: le dessin ci-contre suit l’état, et les valeurs restent calculées en direct.';

export interface Pool {
  acquire(host: Host): void;
  release(host: Host): void;
}

/** What a status line says, and why: a later good state clears only an `error` notice, a good link only a `link` one. */
type NoticeKind = 'info' | 'link' | 'error';

/** Lets the browser paint and handle input between two pieces of work. */
const yieldToBrowser = () => new Promise<void>((r) => setTimeout(r, 0));

/**
 * The French notice for a state the widget cannot show: the core's sentence without the name of
 * its function (« orthonormalize : » means nothing to a reader).
 */
const drawError = (e: unknown) =>
  `Cet état ne peut pas être dessiné (${String((e as Error)?.message ?? e).replace(/^[A-Za-z][A-Za-z0-9]*\u00a0: /, '')})\u00a0; la figure reprendra dès que l’état le permettra.`;

/** How many decimals a slider's step has (0,1 → 1; 1 → 0). */
const stepDecimals = (step: number) => (String(step).split('.')[1] ?? '').length;

/** The value of a field after an animation step: rounded to the field's step (no 0,35000000000000003). */
function onStep(model: Model, key: string, x: number): number {
  const f = model.fields[key];
  if (f?.kind !== 'range') return x;
  return Number((Math.round(x / f.step) * f.step).toFixed(stepDecimals(f.step)));
}

/** `x` rounded one decimal finer than `step` (step 0,1 → 2 decimals; step 1 → 1). */
const finer = (step: number, x: number) => Number(x.toFixed(stepDecimals(step) + 1));

export class Host implements HostApi {
  core!: Core;
  state: State;
  reducedMotion = matchMedia('(prefers-reduced-motion: reduce)').matches;
  visible = false;
  lastVisible = 0;
  readonly model: Model;
  // biome-ignore lint/suspicious/noExplicitAny: a host serves every widget, whose state shapes differ; the model validates the state
  private module?: WidgetModule<any>;
  private scene?: typeof import('./scene');
  private controls?: Controls;
  private renderer?: WebGLRenderer;
  private canvas?: HTMLCanvasElement;
  // biome-ignore lint/suspicious/noExplicitAny: as above: the view of whichever widget this host runs
  private view?: View<any>;
  private pose: Pose | null = null;
  private frame = 0;
  private posterFrame = 0;
  private animation?: { cancel: () => void };
  private starting?: Promise<void>;
  private loading3d?: Promise<boolean>;
  private webglFailed = false;
  private drawn = false;
  /** The last draw threw: the view is rebuilt before the next one. */
  private broken = false;
  private noticeKind: NoticeKind | null = null;
  private resizeObserver?: ResizeObserver;
  private readonly listeners = new Set<(c: Change) => void>();
  private readonly stage: HTMLElement;
  private readonly poster: HTMLElement;
  private readonly statusEl: HTMLElement;
  private readonly readoutsEl: HTMLElement;

  constructor(
    readonly figure: HTMLElement,
    /** This figure's instance id: the widget's id, or `<id>-2`, `<id>-3`… (from the build). */
    readonly id: string,
    readonly entry: Entry,
    /** The lesson's starting state, restored when a link is bad. */
    readonly initial: State,
    private readonly pool: Pool,
  ) {
    this.model = entry.model;
    this.state = { ...initial };
    this.stage = figure.querySelector('.widget-stage')!;
    this.poster = figure.querySelector('.widget-poster')!;
    this.statusEl = figure.querySelector('.widget-status')!;
    this.readoutsEl = figure.querySelector('.widget-readouts')!;
    matchMedia('(prefers-reduced-motion: reduce)').addEventListener('change', (e) => (this.reducedMotion = e.matches));
  }

  /** Shows a French message in the widget's status line (an empty message clears it). */
  status(message: string, kind: NoticeKind = 'info'): void {
    this.statusEl.textContent = message;
    this.noticeKind = message ? kind : null;
  }

  /** Clears the status line if it holds a notice of this kind. */
  clearNotice(kind: NoticeKind): void {
    if (this.noticeKind === kind) this.status('');
  }

  /** Calls `fn` on every change of state from now on; returns the unsubscribe function. */
  subscribe(fn: (change: Change) => void): () => void {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  private emit(patch: State, origin: Origin, action?: string): void {
    const change: Change = { state: { ...this.state }, patch, origin, ...(action ? { action } : {}) };
    for (const fn of this.listeners) fn(change);
  }

  // ——— stage 1: the core, the controls, the readouts, the SVG drawing ———

  /** Loads the core, builds the controls. Safe to call many times. */
  start(): Promise<void> {
    this.starting ??= (async () => {
      try {
        this.core = await loadCore();
      } catch (e) {
        this.starting = undefined;
        this.status(
          `Le moteur de calcul n’a pas pu se charger (${(e as Error).message})\u00a0: la figure montre son état de départ, calculé à la construction du site.`,
        );
        throw e;
      }
      this.refuseUnchecked();
      this.bindControls();
      this.update();
    })();
    return this.starting;
  }

  /**
   * A state given before the core arrived (a link) whose typed numbers their fields refuse (a
   * matrix that is not a rotation, a zero quaternion) gives way to the lesson's state, said in
   * French, as a link refused at once would.
   */
  private refuseUnchecked(): void {
    const errors = checkState(this.model.fields, this.state, this.core);
    if (!errors.length) return;
    this.replace(this.initial, 'link');
    this.status(
      `Le lien ne décrit pas un état valide de cette figure (${errors.join('\u00a0; ')})\u00a0: l’état de départ est rétabli.`,
      'link',
    );
  }

  private bindControls(): void {
    this.controls = bindControls(
      this.figure.querySelector<HTMLElement>('.widget-controls')!,
      this.model.fields,
      this.core,
      (key, value) => {
        this.set({ [key]: value }, 'user');
        this.reveal({ [key]: value });
      },
      (id) => (id === 'copier-lien' ? this.copyLink() : id === 'copier-integration' ? this.copyEmbed() : void this.run(id)),
      () => this.model.angleUnit?.(this.state) ?? 'deg',
    );
  }

  /**
   * Brings the readout that shows the effect of a reader's change on screen (the model's
   * `reveal`), only if it is not wholly visible: the least scroll that shows it, smooth unless
   * the reader asked for reduced motion.
   */
  private reveal(patch: State): void {
    const key = this.model.reveal?.(patch);
    const target = key ? this.readoutsEl.querySelector<HTMLElement>(`[data-key="${key}"]`) : null;
    if (!target) return;
    const r = target.getBoundingClientRect();
    if (r.top >= 0 && r.bottom <= innerHeight) return;
    target.scrollIntoView({ block: 'nearest', behavior: this.reducedMotion ? 'auto' : 'smooth' });
  }

  /** Shows the state everywhere: controls, readouts, description, view or drawing. */
  private update(): void {
    if (!this.core) return;
    this.controls?.show(this.state);
    try {
      this.updateReadouts();
      if (this.canvas) this.canvas.setAttribute('aria-label', this.model.describe(this.state, this.core));
      this.clearNotice('error');
    } catch (e) {
      this.fail(e, true);
    }
    if (this.view) this.invalidate();
    else this.redrawPoster();
    // a long computation running elsewhere: show the state again once it is done
    this.model.pending?.(this.state, this.core)?.then(
      () => this.update(),
      (e) => this.fail(e, true),
    );
  }

  /**
   * A state the model or the view cannot show: a French notice, a drawing that says so in place
   * of the figure (never the image of another state), and dashes for values that could not be
   * computed.
   */
  private fail(e: unknown, values = false): void {
    this.status(drawError(e), 'error');
    if (values) for (const el of this.readoutsEl.querySelectorAll<HTMLElement>('dd[data-key], td')) el.textContent = '—';
    const doc = new DOMParser().parseFromString(
      svgDocument(340, 300, 'Cet état ne peut pas être dessiné', text([60, 155], 'Cet état ne peut pas être dessiné.')),
      'image/svg+xml',
    );
    this.poster.replaceChildren(document.importNode(doc.documentElement, true));
    this.figure.classList.remove('is-live', 'has-snapshot');
    this.drawn = false;
  }

  private updateReadouts(): void {
    for (const r of this.model.readouts(this.state, this.core)) {
      const target = this.readoutsEl.querySelector<HTMLElement>(`[data-key="${r.key}"]`);
      if (!target) continue;
      // a label may follow the state too (« M telle que saisie » / « M réparée… »): plain text
      const dt = target.closest('.readout')?.querySelector<HTMLElement>(':scope > dt');
      if (dt && dt.textContent !== r.label) dt.textContent = r.label;
      if (r.kind === 'matrix') target.querySelectorAll<HTMLElement>('td').forEach((td, i) => (td.textContent = r.cells![i]));
      else if (r.kind === 'table') this.updateTable(target, r);
      else {
        if (target.textContent !== r.text) target.textContent = r.text!;
        if (r.flag) target.dataset.flag = r.flag;
        else delete target.dataset.flag;
      }
      // the step on view of an algorithm shown step by step: marked for everyone, not by colour alone
      if (r.current === true) target.parentElement?.setAttribute('aria-current', 'step');
      else if (r.current === false) target.parentElement?.removeAttribute('aria-current');
    }
  }

  /** A `table` readout: its cells' text, and its active row (aria-current). */
  private updateTable(table: HTMLElement, r: Readout): void {
    table.querySelectorAll<HTMLElement>('tbody tr').forEach((tr, i) => {
      tr.querySelectorAll<HTMLElement>('td').forEach((td, j) => {
        const text = r.rows?.[i]?.[j] ?? '';
        if (td.textContent !== text) td.textContent = text;
      });
      if (i === r.active) tr.setAttribute('aria-current', 'true');
      else tr.removeAttribute('aria-current');
    });
  }

  /** The SVG drawing of the state (the model's poster), redrawn at most once a frame. */
  private redrawPoster(): void {
    if (this.posterFrame) return;
    this.posterFrame = requestAnimationFrame(() => {
      this.posterFrame = 0;
      let svg: string;
      try {
        svg = this.model.poster(this.state, this.core);
      } catch (e) {
        return this.fail(e);
      }
      // built by the model from the core's numbers and escaped text; parsed, never innerHTML
      const doc = new DOMParser().parseFromString(svg, 'image/svg+xml');
      this.poster.replaceChildren(document.importNode(doc.documentElement, true));
      this.figure.classList.remove('has-snapshot');
    });
  }

  /**
   * Changes some keys of the state; listeners hear it with its origin. A change by the reader
   * stops a running animation.
   */
  set(patch: State, origin: Origin = 'user', action?: string): void {
    if (origin === 'user' && this.model.carry && this.core) patch = { ...this.carried(patch), ...patch };
    const changed: State = {};
    for (const [k, v] of Object.entries(patch)) {
      if (!(k in this.model.fields)) continue;
      if (JSON.stringify(this.state[k]) !== JSON.stringify(v)) {
        this.state[k] = v;
        changed[k] = v;
      }
    }
    if (origin === 'user' || origin === 'remote') this.stop();
    if (Object.keys(changed).length || action) {
      this.update();
      this.emit(changed, origin, action);
    }
  }

  /**
   * The model's carried keys for a reader's patch, each within its field's bounds and rounded one
   * decimal finer than its step (the carried point moves by less than a slider's notch).
   */
  private carried(patch: State): State {
    const extra = this.model.carry!(patch, { ...this.state }, this.core) as State;
    const out: State = {};
    for (const [k, v] of Object.entries(extra)) {
      const f = this.model.fields[k];
      if (f?.kind === 'range' && typeof v === 'number') out[k] = Math.min(f.max, Math.max(f.min, finer(f.step, v)));
      else if (f) out[k] = v;
    }
    return out;
  }

  /** Replaces the whole state (from a link, or a reset to the lesson's state). */
  replace(state: State, origin: Origin = 'link'): void {
    this.stop();
    const patch: State = {};
    for (const k of Object.keys(this.model.fields)) if (JSON.stringify(this.state[k]) !== JSON.stringify(state[k])) patch[k] = state[k];
    this.state = { ...state };
    this.update();
    this.emit(patch, origin);
  }

  /**
   * Runs the model's action `id`: a patch (origin `reset` if the action is one, else `origin`)
   * or a timeline. Resolves when it is over (false if it was cancelled or is unknown).
   */
  async run(id: string, origin: Origin = 'user'): Promise<boolean> {
    const action = this.model.actions?.find((a) => a.id === id);
    if (!action) return false;
    await this.start();
    if ('patch' in action) {
      this.stop();
      this.set(action.patch(this.state, this.core) as State, action.reset ? 'reset' : origin, id);
      return true;
    }
    if ('copy' in action) {
      await this.copy(action.copy(this.state, this.core));
      return true;
    }
    if ('measure' in action) {
      this.status(action.measure(this.state, this.core));
      return true;
    }
    return this.play(action, origin);
  }

  private async play(action: Extract<Action, { timeline: Segment[] }>, origin: Origin): Promise<boolean> {
    this.stop();
    this.emit({}, origin, action.id);
    for (const segment of action.timeline) {
      if (segment.status) this.status(segment.status(this.state));
      if (!(await this.animate(segment))) return false;
    }
    if (action.done) this.status(action.done(this.state));
    return true;
  }

  // ——— stage 2: the WebGL view ———

  /** Loads the view's module and three.js (once); false without WebGL or on failure. */
  boot3d(): Promise<boolean> {
    this.loading3d ??= (async () => {
      try {
        await this.start();
      } catch {
        // the core did not load: start() has said so; a later attempt may succeed
        this.loading3d = undefined;
        return false;
      }
      if (this.webglFailed) return false;
      try {
        const [mod, scene] = await Promise.all([this.entry.load(), import('./scene')]);
        this.module = mod.default;
        this.scene = scene;
      } catch {
        this.loading3d = undefined;
        this.status('La vue 3D n’a pas pu se charger\u00a0: le dessin ci-contre suit l’état.');
        return false;
      }
      await yieldToBrowser();
      this.pool.acquire(this);
      return !!this.view;
    })();
    return this.loading3d;
  }

  /** The WebGL view, now (loading it if needed, taking a context back if it was released). */
  async show3d(): Promise<void> {
    await this.boot3d();
    if (!this.view && !this.webglFailed && this.module) this.pool.acquire(this);
  }

  /** Called by the pool: creates the renderer and the view. */
  attach(): boolean {
    if (this.view) return true;
    if (this.webglFailed || !this.module || !this.scene) return false;
    const canvas = document.createElement('canvas');
    canvas.setAttribute('role', 'img');
    // a state the model cannot describe (its notice is up) must not keep the view from attaching
    let name = this.model.title;
    try {
      name = this.model.describe(this.state, this.core);
    } catch {}
    canvas.setAttribute('aria-label', name);
    this.stage.append(canvas);
    let renderer: WebGLRenderer;
    try {
      renderer = this.scene.createRenderer(canvas);
    } catch {
      canvas.remove();
      this.webglFailed = true;
      this.status(FALLBACK_WEBGL);
      return false;
    }
    this.canvas = canvas;
    this.renderer = renderer;
    // a released canvas reports its (forced) loss later, maybe after a new canvas has drawn:
    // only the current canvas speaks for the figure
    canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();
      if (canvas === this.canvas) this.figure.classList.remove('is-live');
    });
    canvas.addEventListener('webglcontextrestored', () => {
      if (canvas !== this.canvas) return;
      this.figure.classList.add('is-live');
      this.invalidate();
    });
    this.view = this.module.createView({ core: this.core, renderer, canvas, palette: this.scene.palette(this.figure) });
    this.observeSize();
    this.listenPointer(canvas);
    // shown once the first frame is drawn, so the drawing never blinks
    this.invalidate();
    return true;
  }

  repaint(): void {
    if (this.view?.repaint && this.scene) {
      this.view.repaint(this.scene.palette(this.figure));
      this.invalidate();
    }
  }

  private observeSize(): void {
    this.resizeObserver = new ResizeObserver(() => {
      const w = this.stage.clientWidth,
        h = this.stage.clientHeight;
      if (!w || !h || !this.renderer || !this.view) return;
      this.renderer.setSize(w, h, false);
      this.view.resize(w, h);
      this.draw();
    });
    this.resizeObserver.observe(this.stage);
  }

  /** Frees the WebGL context; a still image of the last frame stays in its place. */
  detach(): void {
    if (!this.view || !this.renderer || !this.canvas) return;
    this.snapshot();
    this.stopLoop();
    cancelAnimationFrame(this.frame);
    this.frame = 0;
    this.resizeObserver?.disconnect();
    this.view.dispose();
    this.renderer.dispose();
    this.renderer.forceContextLoss();
    this.canvas.remove();
    this.view = undefined;
    this.renderer = undefined;
    this.canvas = undefined;
    this.drawn = false;
    this.figure.classList.remove('is-live');
  }

  /** Keeps the current frame as an image (for a released context, and for printing). */
  snapshot(): void {
    if (!this.canvas || !this.view) return;
    this.draw();
    let url: string;
    try {
      url = this.canvas.toDataURL('image/png');
    } catch {
      return;
    }
    let holder = this.stage.querySelector<HTMLElement>('.widget-snapshot');
    if (!holder) {
      holder = document.createElement('div');
      holder.className = 'widget-snapshot';
      holder.setAttribute('aria-hidden', 'true');
      holder.append(document.createElement('img'));
      this.stage.prepend(holder);
    }
    const img = holder.querySelector('img')!;
    img.alt = '';
    img.src = url;
    this.figure.classList.add('has-snapshot');
  }

  get isLive(): boolean {
    return !!this.view;
  }

  invalidate(): void {
    if (!this.view || this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.draw();
    });
  }

  /**
   * Draws now. A draw that throws leaves a French notice, and the view is rebuilt before the
   * next draw (a throw may leave it half-updated, or a core buffer borrowed): the next good
   * state draws again.
   */
  private draw(): void {
    if (!this.view || !this.renderer) return;
    try {
      if (this.broken) this.rebuildView();
      this.view.render(this.state, this.pose);
    } catch (e) {
      this.broken = true;
      this.fail(e);
      return;
    }
    if (!this.drawn) {
      this.drawn = true;
      this.figure.classList.add('is-live');
    }
  }

  private rebuildView(): void {
    try {
      this.view!.dispose();
    } catch {
      // a buffer the failed draw left borrowed cannot be freed: it is dropped with the view
    }
    this.view = this.module!.createView({
      core: this.core,
      renderer: this.renderer!,
      canvas: this.canvas!,
      palette: this.scene!.palette(this.figure),
    });
    this.view.resize(this.stage.clientWidth || 1, this.stage.clientHeight || 1);
    this.broken = false;
  }

  private stopLoop(): void {
    if (this.frame) cancelAnimationFrame(this.frame);
    this.frame = 0;
  }

  setVisible(v: boolean): void {
    this.visible = v;
    if (v) this.lastVisible = performance.now();
  }

  // ——— animations ———

  /**
   * Plays one stretch of a timeline (see `Segment`): pose keys go to the view, state keys to
   * the state (origin `animation`). Off-screen, time stands still. Under reduced motion, a few
   * still fractions one after the other. Resolves true at the end, false if cancelled.
   */
  private animate(segment: Segment): Promise<boolean> {
    const at = (s: number) => {
      const lerp = (k: string, [a, b]: [number, number]) => [k, this.core.lerp(a, b, s)] as const;
      if (segment.state) {
        const patch = Object.fromEntries(Object.entries(segment.state).map(([k, r]) => [k, onStep(this.model, k, lerp(k, r)[1])]));
        this.set(patch, 'animation');
      }
      this.pose = segment.pose ? Object.fromEntries(Object.entries(segment.pose).map(([k, r]) => lerp(k, r))) : null;
    };
    this.stop();
    return new Promise((resolve) => {
      let cancelled = false;
      const finish = (done: boolean) => {
        this.pose = null;
        this.animation = undefined;
        this.invalidate();
        resolve(done);
      };
      this.animation = {
        cancel: () => {
          cancelled = true;
          finish(false);
        },
      };
      if (this.reducedMotion) {
        const steps = segment.steps ?? [0.5, 1];
        let i = 0;
        const next = () => {
          if (cancelled) return;
          if (i >= steps.length) return finish(true);
          at(steps[i++]);
          this.invalidate();
          setTimeout(next, 900);
        };
        next();
        return;
      }
      let elapsed = 0;
      let last = performance.now();
      const tick = (now: number) => {
        if (cancelled) return;
        if (this.visible) elapsed += Math.min(now - last, 100);
        last = now;
        const s = Math.min(elapsed / segment.ms, 1);
        at(s);
        this.draw();
        if (s >= 1) finish(true);
        else requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
  }

  /** Stops a running animation; the step it was announcing is no longer true: its status goes. */
  stop(): void {
    if (!this.animation) return;
    this.animation.cancel();
    this.clearNotice('info');
  }

  // ——— pointer ———

  private listenPointer(canvas: HTMLCanvasElement): void {
    let last: { x: number; y: number } | null = null;
    const toEvent = (e: PointerEvent, first: boolean): DragEvent => {
      const r = canvas.getBoundingClientRect();
      const ev = {
        dx: last ? e.clientX - last.x : 0,
        dy: last ? e.clientY - last.y : 0,
        x: ((e.clientX - r.left) / r.width) * 2 - 1,
        y: 1 - ((e.clientY - r.top) / r.height) * 2,
        first,
        pointerType: e.pointerType,
      };
      last = { x: e.clientX, y: e.clientY };
      return ev;
    };
    canvas.addEventListener('pointerdown', (e) => {
      if (!this.module?.drag || !this.view) return;
      canvas.setPointerCapture(e.pointerId);
      this.stop();
      last = null;
      const patch = this.module.drag(this, toEvent(e, true), this.view);
      if (patch === false) {
        // the view declined this gesture (a touch away from what it drags)
        last = null;
        canvas.releasePointerCapture(e.pointerId);
        return;
      }
      if (patch) this.set(patch as State, 'user');
    });
    canvas.addEventListener('pointermove', (e) => {
      if (!last || !canvas.hasPointerCapture(e.pointerId) || !this.module?.drag || !this.view) return;
      const patch = this.module.drag(this, toEvent(e, false), this.view);
      if (patch) this.set(patch as State, 'user');
    });
    const end = (e: PointerEvent) => {
      last = null;
      if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    };
    canvas.addEventListener('pointerup', end);
    canvas.addEventListener('pointercancel', end);
  }

  // ——— sharing ———

  /** A model's text on the clipboard, with its French status (the text itself if refused). */
  private async copy(c: Copied): Promise<void> {
    try {
      await navigator.clipboard.writeText(c.text);
      this.status(c.done);
    } catch {
      this.status(c.refused);
    }
  }

  private async copyLink(): Promise<void> {
    const hash = encodeHash({ widgets: new Map([[this.id, serialize(this.model.fields, this.state)]]) });
    const url = `${location.origin}${location.pathname}${hash}`;
    try {
      await navigator.clipboard.writeText(url);
      this.status('Lien copié\u00a0: il rouvre la figure dans cet état.');
    } catch {
      this.status(`Copiez ce lien pour rouvrir la figure dans cet état\u00a0: ${url}`);
    }
  }

  /**
   * Copies the HTML that puts this widget, in its current state, in another site's page: an
   * <iframe> of its figure page (/figure/<id>/, base path included), with its state in the
   * single-widget hash form. Without clipboard access, the status line shows the code to copy.
   */
  private async copyEmbed(): Promise<void> {
    const code = embedCode(this.model, serialize(this.model.fields, this.state));
    try {
      await navigator.clipboard.writeText(code);
      this.status(
        'Code d’intégration copié\u00a0: collez-le dans une page web, un cours Moodle ou une présentation pour y montrer la figure dans cet état.',
      );
    } catch {
      this.status(`Copiez ce code pour intégrer la figure dans cet état à une autre page\u00a0: ${code}`);
    }
  }
}

/** The size an embed asks for: room for the figure and its controls side by side. */
const EMBED_SIZE = { normal: [800, 500], wide: [960, 760] } as const;

/**
 * The <iframe> code of a widget's figure page in a state (`params`: serialize()'s `k=v&…`).
 * The figure page holds one instance, named after the widget: `#<id>?k=v&…`.
 */
export function embedCode(model: Model, params: string): string {
  const base = document.body.dataset.base ?? '/';
  const src = `${location.origin}${base}figure/${model.id}/${encodeHash({ widgets: new Map([[model.id, params]]) })}`;
  const [width, height] = EMBED_SIZE[model.layout === 'wide' ? 'wide' : 'normal'];
  return `<iframe src="${escapeHtml(src)}" title="${escapeHtml(model.title)}" width="${width}" height="${height}" loading="lazy" style="border:0;max-width:100%"></iframe>`;
}
