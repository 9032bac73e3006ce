// The contracts between the runtime, the widgets' models and their views.
import type { WebGLRenderer } from 'three';
import type { Core } from '../core/index';
import type { Field, State, Value } from './fields.mjs';
import type { Palette } from './scene';

export type { Core, Field, State, Value };

/**
 * Where a change of state comes from: the reader (`user`: a control, a drag), a presenter's
 * window (`remote`), a link (`link`: the URL hash), a running animation (`animation`), a reset
 * action (`reset`). Only `user` and `reset` changes are written to the URL.
 */
export type Origin = 'user' | 'remote' | 'link' | 'animation' | 'reset';

/** What a `Host.subscribe` listener receives: the new state, what changed, and why. */
export interface Change {
  state: Readonly<State>;
  patch: Readonly<State>;
  origin: Origin;
  /** Set when the change starts an action (a replay in another window runs it by id). */
  action?: string;
}

/** A transient pose of an animation (seen only by the view: not the state, not in the URL). */
export type Pose = Record<string, number>;

/**
 * One stretch of an animation: over `ms`, each listed key goes linearly from its first number
 * to its second. `state` keys are state fields (the controls and readouts follow; the values
 * are rounded to the field's step; the URL does not change); `pose` keys are the view's
 * transient pose. Under reduced motion, the stretch shows the still fractions `steps`
 * (default ½ then 1) instead.
 */
export interface Segment<S = State> {
  ms: number;
  state?: Record<string, [number, number]>;
  pose?: Record<string, [number, number]>;
  steps?: number[];
  /** A French sentence shown while the stretch plays. */
  status?(state: S): string;
}

/**
 * A button of the widget. Either a pure patch of the state (a reset, a random pick; `reset`
 * makes its origin `reset`), or a timeline, or a text to copy (a line of code); the runtime
 * runs them all, without the 3D view.
 */
export type Action<S = State> =
  | { id: string; label: string; patch(state: S, core: Core): Partial<S>; reset?: boolean }
  | { id: string; label: string; timeline: Segment<S>[]; done?(state: S): string }
  | { id: string; label: string; copy(state: S, core: Core): Copied }
  /** A measurement run when the reader asks (a timing): its French result goes to the status line. */
  | { id: string; label: string; measure(state: S, core: Core): string };

/**
 * What a copy action puts on the clipboard (`text`), and the French status shown when it is
 * copied (`done`) or when the clipboard is refused (`refused`, which must hold the text).
 */
export interface Copied {
  text: string;
  done: string;
  refused: string;
}

export interface Readout {
  key: string;
  label: string;
  kind: 'value' | 'matrix' | 'table';
  text?: string;
  /** `matrix`: the 9 entries, row-major. */
  cells?: string[];
  caption?: string;
  /** A step of an algorithm shown one at a time: true for the step on view (marked `aria-current="step"`). */
  current?: boolean;
  /**
   * `value`: a mark the page styles (`faux`: the value is wrong, shown in red); the text must
   * say it too (never colour alone).
   */
  flag?: 'faux' | '';
  /** `table`: the column headers, the rows of cells (a fixed shape), the row marked active. */
  head?: string[];
  rows?: string[][];
  active?: number;
}

/**
 * A widget's model (`<id>.model.mjs`): shared by the build and the browser, no three.js. `S`
 * is the shape of its state (what its fields hold), `C` what `compute` returns.
 */
export interface Model<S = State, C extends Computed = Computed> {
  id: string;
  title: string;
  fields: Record<string, Field>;
  groups?: { legend: string; keys: string[] }[];
  actions?: Action<S>[];
  layout?: 'wide';
  /** The numbers the widget shows, from the core (graders and sync read these). */
  compute(state: S, core: Core): C;
  /** The numbers of `compute`, formatted the French way, with their labels. */
  readouts(state: S, core: Core): Readout[];
  /** The still image of a state, as SVG (the poster, and the live view without WebGL). */
  poster(state: S, core: Core): string;
  /** A short French description of what the view shows, for screen readers. */
  describe(state: S, core: Core): string;
  angleUnit?(state: S): 'deg' | 'rad';
  /**
   * The keys a reader's change carries with it, from the core: a change of input mode (polar to
   * Cartesian…) keeps the point where it was by setting the other mode's inputs to it. Called
   * before the change with the state it applies to; a link, a remote window or an animation
   * sets whole states and is not carried.
   */
  carry?(patch: Partial<S>, state: S, core: Core): Partial<S>;
  /**
   * Work still running for this state (a long computation in a worker), if any: the widget
   * shows a « calcul en cours » state, and the host shows the state again once it resolves.
   */
  pending?(state: S, core: Core): Promise<unknown> | null;
  /**
   * The readout (its key) that shows the effect of a reader's change, when it may lie far below
   * the control (a choice whose result is at the end of a long panel): the host scrolls it into
   * view after the change, only if it is not on screen already.
   */
  reveal?(patch: Partial<S>): string | undefined;
}

/** What `Model.compute` returns: named numbers and arrays of numbers (a quaternion, a matrix). */
export type Computed = Record<string, number | Float64Array>;

export interface ViewContext {
  core: Core;
  renderer: WebGLRenderer;
  canvas: HTMLCanvasElement;
  palette: Palette;
}

export interface View<S = State> {
  /** Draws a state (and an animation's pose); may throw: the host then shows a notice. */
  render(state: S, pose: Pose | null): void;
  resize(width: number, height: number): void;
  /** Recolours for a theme change. */
  repaint?(palette: Palette): void;
  dispose(): void;
}

/** What a view's drag handler sees of its host. */
export interface HostApi<S = State> {
  readonly core: Core;
  readonly state: S;
}

export interface DragEvent {
  /** Movement since the last event, in CSS pixels. */
  dx: number;
  dy: number;
  /** Pointer position in normalized device coordinates (−1 … 1, y up). */
  x: number;
  y: number;
  first: boolean;
  /** `mouse`, `pen` or `touch`: a finger is coarse, and a touch may be meant to scroll. */
  pointerType: string;
}

/** A widget's 3D view (`<id>.ts`): loaded with three.js, when the reader engages. */
export interface WidgetModule<S = State> {
  createView(ctx: ViewContext): View<S>;
  /** Pointer dragging in the view, a second way to change the state. */
  /**
   * The patch for this pointer position, or null for none; `false` on the first event declines
   * the whole gesture (the pointer is released and its moves ignored).
   */
  drag?(host: HostApi<S>, e: DragEvent, view: View<S>): Partial<S> | null | false;
}

/** One widget: its id (a topic id), its model, and the loader of its 3D view. */
export interface Entry {
  id: string;
  /** Each model has its own state shape (validated by its fields). */
  // biome-ignore lint/suspicious/noExplicitAny: the registry holds models of different state shapes
  model: Model<any, any>;
  // biome-ignore lint/suspicious/noExplicitAny: as above, for the view modules
  load(): Promise<{ default: WidgetModule<any> }>;
}
