// @ts-check
// Every widget's model, by id (derived from the registry; for the build and the bench).
import { REGISTRY } from './registry.mjs';

/** @type {Record<string, import('./types').Model>} */
export const MODELS = Object.fromEntries(REGISTRY.map((e) => [e.id, e.model]));
