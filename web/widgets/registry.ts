// Where each widget's browser module lives; loaded only when the widget nears the viewport.
import type { WidgetModule } from './types';

export const LOADERS: Record<string, () => Promise<{ default: WidgetModule }>> = {
  'polaire-2d': () => import('./polaire-2d'),
  'euler-conventions': () => import('./euler-conventions'),
  slerp: () => import('./slerp'),
};
