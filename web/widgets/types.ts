// What a widget module provides to the runtime.
import type { WebGLRenderer } from 'three';
import type { Core } from '../core/index';
import type { Field, State } from './controls';
import type { Palette } from './scene';

/** A transient pose of an animation (not part of the state, not in the URL). */
export type Pose = Record<string, number>;

export interface ViewContext {
  core: Core;
  renderer: WebGLRenderer;
  canvas: HTMLCanvasElement;
  palette: Palette;
}

export interface View {
  render(state: State, pose: Pose | null): void;
  resize(width: number, height: number): void;
  /** Recolours for a theme change. */
  repaint?(palette: Palette): void;
  dispose(): void;
}

export interface HostApi {
  readonly core: Core;
  readonly state: State;
  readonly reducedMotion: boolean;
  set(patch: State, fromUser?: boolean): void;
  /** Runs `frames(s)` for s from 0 to 1 over `ms`; `steps` discrete poses under reduced motion. */
  animate(ms: number, frames: (s: number) => Pose, steps?: number[]): Promise<boolean>;
  stop(): void;
  status(message: string): void;
}

export interface DragEvent {
  /** Movement since the last event, in CSS pixels. */
  dx: number;
  dy: number;
  /** Pointer position in normalized device coordinates (−1 … 1, y up). */
  x: number;
  y: number;
  first: boolean;
}

/** A widget's model (`<id>.model.mjs`): shared by the build and the browser, no three.js. */
export interface Model {
  id: string;
  title: string;
  fields: Record<string, Field>;
  groups?: { legend: string; keys: string[] }[];
  /** The buttons; the view module runs them. */
  actions?: { id: string; label: string }[];
  layout?: 'wide';
  parse(raw: Record<string, unknown>): { state: State; errors: string[] };
  readouts(state: State, core: Core): { key: string; label: string; kind: string; text?: string; cells?: string[] }[];
  /** The still image of a state, as SVG (the poster, and the live view without WebGL). */
  poster(state: State, core: Core): string;
  /** A short French description of what the view shows, for screen readers. */
  describe(state: State, core: Core): string;
  angleUnit?(state: State): 'deg' | 'rad';
}

/** A widget's 3D view (`<id>.ts`): loaded with three.js, when the reader engages. */
export interface WidgetModule {
  createView(ctx: ViewContext): View;
  /** Runs the model's action `id` (an animation, a reset). */
  run?(id: string, host: HostApi): Promise<void> | void;
  /** Pointer dragging in the view, a second way to change the state. */
  drag?(host: HostApi, e: DragEvent, view: View): State | null;
}
