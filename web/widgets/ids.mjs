// @ts-check
// The widgets that exist (derived from the registry). A widget's id is the id of the topic (and
// lesson section) it serves. The build refuses a lesson that embeds an id missing from this list.
import { REGISTRY } from './registry.mjs';

export const WIDGET_IDS = REGISTRY.map((e) => e.id);
