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

/** Elements whose own keys always win: a widget (its sliders keep their arrows), text fields. */
const OWN_KEYS = 'figure.widget, input, select, textarea, [contenteditable]:not([contenteditable="false"]), dialog[open]';
/** Elements that Space and Enter press or follow. */
const PRESSABLE = 'button, a[href], summary, [role="button"], [role="switch"], [role="checkbox"]';

/**
 * True when the deck must leave this key to the focused element: every key in a widget (its
 * controls, its buttons, its view), a text field or an open dialog; Space and Enter on a button
 * or a link (which press or follow it). Outside widgets, a button or a link has no use for the
 * arrows, so a presenter who clicked « Suivante » goes on with the keyboard.
 */
export function leavesKey(target: EventTarget | null, key: string): boolean {
  if (!(target instanceof Element)) return false;
  if (target.closest(OWN_KEYS)) return true;
  return (key === ' ' || key === 'Enter') && !!target.closest(PRESSABLE);
}
