// The slide view's keys: what each one does, and when the deck must leave a key alone (a widget
// control, a text field, a button being pressed). Pure functions, shared by both windows.

export type Command =
  | 'next'
  | 'previous'
  | 'first'
  | 'last'
  | 'overview'
  | 'fullscreen'
  | 'blackout'
  | 'help'
  | 'other'
  | 'enter'
  | 'escape'
  | { digit: string };

/** What the deck reads of a key press. */
export interface KeyLike {
  key: string;
  shiftKey: boolean;
  ctrlKey: boolean;
  altKey: boolean;
  metaKey: boolean;
}

/** Keys made of one character (letters, digits, « . », « ? »): they can be turned off (WCAG 2.1.4). */
const SINGLE: Record<string, Command> = {
  n: 'next',
  p: 'previous',
  o: 'overview',
  f: 'fullscreen',
  b: 'blackout',
  '.': 'blackout',
  s: 'other',
  '?': 'help',
};

/**
 * The command of a key press, or null. `letters` false turns off every single-character
 * shortcut (letters, digits, punctuation); the arrows, Space, PageUp/PageDown, Home/End stay.
 */
export function commandOf(e: KeyLike, letters: boolean): Command | null {
  if (e.ctrlKey || e.altKey || e.metaKey) return null;
  switch (e.key) {
    case 'ArrowRight':
    case 'ArrowDown':
    case 'PageDown':
      return 'next';
    case 'ArrowLeft':
    case 'ArrowUp':
    case 'PageUp':
      return 'previous';
    case ' ':
      return e.shiftKey ? 'previous' : 'next';
    case 'Home':
      return 'first';
    case 'End':
      return 'last';
    case 'Enter':
      return 'enter';
    case 'Escape':
      return 'escape';
  }
  if (!letters || e.key.length !== 1) return null;
  if (/^[0-9]$/.test(e.key)) return { digit: e.key };
  return SINGLE[e.key.toLowerCase()] ?? null;
}

/** Elements whose own keys always win, whatever the key: text fields, an open dialog. */
const OWN_KEYS =
  'input:not([type="range"]):not([type="radio"]):not([type="checkbox"]), select, textarea, [contenteditable]:not([contenteditable="false"]), dialog[open]';
/** Controls that keep the arrows, Home and End (APG: slider, radio group). */
const ARROW_KEYS = 'input[type="range"], input[type="radio"], [role="slider"], [role="radiogroup"]';
const ARROWS = new Set(['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'Home', 'End']);
/** Inside a widget, single characters are the control's (the help says so): none is a shortcut there. */
const WIDGET = 'figure.widget';
/** Elements that Space and Enter press or follow. */
const PRESSABLE = 'button, a[href], summary, input, [role="button"], [role="switch"], [role="checkbox"], [role="radio"]';

/**
 * True when the deck must leave this key to the focused element: every key in a text field or
 * an open dialog; the arrows, Home and End on a slider or a radio button (a slider keeps its
 * arrows); Space and Enter on a button, a link or a box (which press or follow it); single
 * characters anywhere in a widget (no letter shortcut fires while a widget's control has
 * focus). PageUp and PageDown (what a presentation remote sends) always move
 * the slides outside text fields: an instructor who has just moved a slider or pressed
 * « Lancer l’animation » goes on with the remote.
 */
export function leavesKey(target: EventTarget | null, key: string): boolean {
  if (!(target instanceof Element)) return false;
  if (target.closest(OWN_KEYS)) return true;
  if (ARROWS.has(key) && target.closest(ARROW_KEYS)) return true;
  if ((key === ' ' || key === 'Enter') && target.closest(PRESSABLE)) return true;
  return key.length === 1 && !!target.closest(WIDGET);
}
