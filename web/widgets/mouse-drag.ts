// The touch rule of the course's 3D views, once: a finger on the figure scrolls the page (the
// first event declines the drag), a mouse or a pen drags.
import type { DragEvent, HostApi } from './types';

/** A drag for a mouse or a pen only: a finger scrolls the page (the touch rule of the course's views). */
export function mouseDrag<S>(
  patch: (host: HostApi<S>, e: DragEvent) => Partial<S> | null,
): (host: HostApi<S>, e: DragEvent) => Partial<S> | null | false {
  return (host, e) => (e.first ? (e.pointerType === 'touch' ? false : null) : patch(host, e));
}
