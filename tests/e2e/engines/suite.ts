// The checks every engine passes, written once: each engine's test file only says how to drive
// its browser (an `Engine`). One browser per engine for the whole file, one page per lesson:
// the page loads, every widget comes alive (a WebGL canvas that draws, no fallback notice),
// one keyboard interaction per widget gives the core's values, and nothing went wrong on the
// way (no page error, no console error, no request to another origin, no failed request).
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { core } from '../../helpers/core';
import fs from 'node:fs';
import path from 'node:path';
import { builtPages, dist, pageUrl, root } from '../../helpers/lessons';
import { fr, frDeg, frQuat, frSci, frTuple } from '../../../web/format.mjs';
import { AXIS as DRIFT_AXIS, SAMPLES as DRIFT_SAMPLES } from '../../../web/widgets/derive-matrices.model.mjs';
import { SHEAR, START } from '../../../web/widgets/matrices.model.mjs';
import { decodePng, inkOf } from './png';
import { openTestSite, type TestSite } from './site';

export type Key = 'ArrowRight' | 'End' | 'Enter';

/** One tab of the engine's browser. */
export interface EnginePage {
  /** Navigates and waits for the load event. */
  goto(url: string): Promise<void>;
  /** Runs a function in the page (serialized: no closure over test variables). */
  evaluate<T, A extends unknown[]>(fn: (...args: A) => T, ...args: A): Promise<T>;
  /** A PNG of the element, scrolled into view. */
  screenshot(selector: string): Promise<Buffer>;
  /** Focuses the element and presses a key, as a keyboard does. */
  press(selector: string, key: Key): Promise<void>;
  /** Moves the mouse to a viewport point (CSS px). */
  moveMouse(to: [number, number]): Promise<void>;
  /** Presses the mouse at viewport point `from` (CSS px), moves it to `to` in a few steps, releases it. */
  drag(from: [number, number], to: [number, number]): Promise<void>;
  /** Page errors, console errors and warnings; URLs of other origins asked for. */
  problems(): Promise<{ errors: string[]; external: string[] }>;
  close(): Promise<void>;
}

export interface Engine {
  version: string;
  /** A new tab for the site at `origin` (requests elsewhere are other origins). */
  newPage(origin: string): Promise<EnginePage>;
  close(): Promise<void>;
}

export interface EngineSpec {
  name: string;
  /**
   * Why the offline test is skipped in this engine, if it is: measured, never assumed (the
   * test itself fails if a browser said to have service workers has none).
   */
  noServiceWorker?: string;
  /** Starts the browser on the X display given. */
  launch(display: string): Promise<Engine>;
}

const ARTIFACTS = path.join(root, 'tests/.artifacts');
const FALLBACK = /n’est pas disponible|n’a pas pu se charger/;
const NOT_FOUND = '/page-inexistante/';

/** Home, every lesson and the 404 page (asked for at a path that does not exist), with the widgets each one has. */
// (the slide pages, which show one widget at a time, have a test of their own below, and the
// whole of tests/e2e/slides.test.ts in Chromium); an exercise's figures (data-hash="off") are its own;
// the whole course on one page (/cours-complet/) holds the lessons again as posters, no live widget
// (tests/e2e/course-print.test.ts)
export const ENGINE_PAGES = builtPages()
  .filter((file) => !file.includes('/diapos/') && !file.startsWith('cours-complet/'))
  .map((file) => ({
    url: file === '404.html' ? NOT_FOUND : pageUrl(file),
    widgets: [
      ...fs.readFileSync(path.join(dist, file), 'utf8').matchAll(/<figure(?![^>]*data-hash="off")[^>]*\bdata-instance="([^"]+)"/g),
    ].map((m) => m[1]),
  }));

/** What dist/sw.js precaches: its cache name and the URLs of its files. */
function precacheList(): { version: string; urls: string[] } {
  const sw = fs.readFileSync(path.join(dist, 'sw.js'), 'utf8');
  const constant = (name: string) => JSON.parse(sw.match(new RegExp(`^const ${name} = (.*);$`, 'm'))![1]);
  const base: string = constant('BASE');
  return { version: constant('VERSION'), urls: [...constant('FILES'), ...constant('HASHED')].map((f: string) => base + f) };
}

const rad = (deg: number) => core.radians(deg);
type Readouts = Record<string, string | string[]>;

/**
 * A key on a slider (`field`), or Enter on one of the widget's buttons (`action`, for a widget
 * without a slider); `expected` gets the sliders' values after the key.
 */
type Interaction =
  { field: string; key: Key; action?: never; expected: Expected } | { action: string; key: 'Enter'; field?: never; expected: Expected };
/** The readouts after the key, from the sliders' values and the state the page configured the figure with (its data-state). */
type Expected = (v: Record<string, number>, configured: Record<string, unknown>) => Readouts;

/**
 * One keyboard interaction per widget: the slider it focuses, the key it presses, and the
 * readouts that must follow, computed here by the core from the state the sliders show after
 * the key (`v`, by field).
 */
export const KEYBOARD: Record<string, Interaction> = {
  'polaire-2d': {
    field: 'r',
    key: 'ArrowRight',
    expected: (v) => {
      const [x, y] = core.polarToCartesian(v.r, rad(v.theta));
      return { r: fr(v.r, 2), x: fr(x, 3, { fixed: true }), y: fr(y, 3, { fixed: true }) };
    },
  },
  'euler-conventions': {
    field: 'h',
    key: 'ArrowRight',
    expected: (v) => ({
      M: Array.from(core.eulerToMatrix(rad(v.h), rad(v.p), rad(v.b)), (m) => fr(m, 4, { fixed: true })),
      q: frQuat(core.eulerToQuaternion(rad(v.h), rad(v.p), rad(v.b)), 4, { fixed: true }),
    }),
  },
  slerp: {
    field: 't',
    key: 'End',
    expected: (v) => {
      const q0 = core.eulerToQuaternion(rad(v.h0), rad(v.p0), rad(v.b0));
      const q1 = core.eulerToQuaternion(rad(v.h1), rad(v.p1), rad(v.b1));
      return { t: fr(v.t, 2, { fixed: true }), q: frQuat(core.slerp(q0, q1, v.t), 4, { fixed: true }) };
    },
  },
  // chapter 2, first half
  lerp: {
    field: 'beta',
    key: 'ArrowRight',
    expected: (v) => {
      const l = core.lerpPoint(new Float64Array([v.ax, v.ay, 0]), new Float64Array([v.bx, v.by, 0]), v.beta);
      return { l: frTuple([l[0], l[1]], 3, { fixed: true }) };
    },
  },
  'euler-avantages': {
    field: 'h',
    key: 'ArrowRight',
    expected: (v) => ({ M: Array.from(core.eulerToMatrix(rad(v.h), rad(v.p), rad(v.b)), (m) => fr(m, 4, { fixed: true })) }),
  },
  'orientation-direction': {
    field: 'h',
    key: 'ArrowRight',
    // the right wing: x turned by the orientation's quaternion
    expected: (v) => ({
      aile: frTuple(core.quatRotateVector(core.eulerToQuaternion(rad(v.h), rad(v.p), rad(v.b)), new Float64Array([1, 0, 0])), 4, {
        fixed: true,
      }),
    }),
  },
  'alias-euler': {
    field: 'hA',
    key: 'ArrowRight',
    // the nose (object's +z) of A, then of B, turned by their quaternions
    expected: (v) => {
      const nose = (h: number, p: number, b: number) =>
        frTuple(core.quatRotateVector(core.eulerToQuaternion(rad(h), rad(p), rad(b)), new Float64Array([0, 0, 1])), 4, { fixed: true });
      return { nez: `${nose(v.hA, v.pA, v.bA)}, ${nose(v.hB, v.pB, v.bB)}` };
    },
  },
  'blocage-cardan': {
    field: 'h',
    key: 'ArrowRight',
    expected: (v) => ({
      gauche: `(${[v.h, v.p, v.b].map((a) => frDeg(core.degrees(rad(a)), 2)).join('\u00a0; ')})`,
      ML: Array.from(core.eulerToMatrix(rad(v.h), rad(v.p), rad(v.b)), (m) => fr(m, 4, { fixed: true })),
    }),
  },
  'deplacement-angulaire': {
    field: 'ha',
    key: 'ArrowRight',
    // d = q(B)·q(A)⁻¹, the sign with w ≥ 0
    expected: (v) => {
      const qa = core.eulerToQuaternion(rad(v.ha), rad(v.pa), rad(v.ba));
      const qb = core.eulerToQuaternion(rad(v.hb), rad(v.pb), rad(v.bb));
      const raw = core.quatMultiply(qb, core.quatConjugate(qa));
      const d = raw[0] < 0 ? raw.map((c) => -c) : raw;
      return { qa: frQuat(qa, 4, { fixed: true }), qb: frQuat(qb, 4, { fixed: true }), d: frQuat(d, 4, { fixed: true }) };
    },
  },
  'derive-matrices': {
    field: 'angle',
    key: 'ArrowRight',
    // 10ⁿ products without correction (k = 0): the last sample of the core's experiment, each
    // series' shape error (index 1 to 4 of a group of 9)
    expected: (v) => {
      const run = core.driftExperiment(10 ** v.n, DRIFT_SAMPLES, rad(v.angle), new Float64Array(DRIFT_AXIS), 0);
      const end = run.subarray(run.length - 9);
      return {
        N: `${fr(10 ** v.n, 0)} produits de ${fr(v.angle, 1)}° autour de (1\u00a0; 2\u00a0; 3)`,
        erreurs: ['M f32', 'M f64', 'q f32', 'q f64'].flatMap((name, i) => [name, frSci(end[1 + i], 1), '—']),
      };
    },
  },
  'interpolation-euler': {
    field: 't',
    key: 'ArrowRight',
    expected: (v) => {
      const e0 = new Float64Array([rad(v.h0), rad(v.p0), rad(v.b0)]);
      const e1 = new Float64Array([rad(v.h1), rad(v.p1), rad(v.b1)]);
      const triple = (e: ArrayLike<number>) => `(${Array.from(e, (x) => `${fr(core.degrees(x), 1, { fixed: true })}°`).join('\u00a0; ')})`;
      const q = core.slerp(core.eulerToQuaternion(e0[0], e0[1], e0[2]), core.eulerToQuaternion(e1[0], e1[1], e1[2]), v.t);
      return {
        t: fr(v.t, 2, { fixed: true }),
        'angles-naif': triple(core.lerpEuler(e0, e1, v.t, false)),
        'angles-wrap': triple(core.lerpEuler(e0, e1, v.t, true)),
        'angles-slerp': triple(core.quaternionToEuler(q)),
      };
    },
  },
  matrices: {
    // no slider: Enter on « Cisailler » adds SHEAR to m₂₁ of the starting rotation
    action: 'cisailler',
    key: 'Enter',
    expected: () => {
      const M = new Float64Array(START.map((m, i) => (i === 3 ? m + SHEAR : m)));
      return {
        A: Array.from(M, (m) => fr(m, 4, { fixed: true })),
        erreur: fr(core.matrixOrthonormalityError(M), 4, { fixed: true }),
        det: fr(core.matrixDeterminant(M), 4, { fixed: true }),
      };
    },
  },
  // lessons 09 and 10, the quaternions
  'quaternion-axe-angle': {
    field: 'theta',
    key: 'ArrowRight',
    // n̂ from its heading and pitch, q = [cos(θ/2) ; sin(θ/2) n̂]
    expected: (v) => {
      const q = core.quatFromAxisAngle(core.sphericalHpToCartesian(1, rad(v.ah), rad(v.ap)), rad(v.theta));
      return { cos: fr(q[0], 4, { fixed: true }), q: frQuat(q, 4, { fixed: true }) };
    },
  },
  'quaternion-negation-identite': {
    field: 'theta',
    key: 'ArrowRight',
    // about the vertical axis (the default choice: heading 0°, pitch −90°), the nose turned by q and by −q
    expected: (v) => {
      const q = core.quatFromAxisAngle(core.sphericalHpToCartesian(1, 0, rad(-90)), rad(v.theta));
      const nose = (r: Float64Array) => frTuple(core.quatRotateVector(r, new Float64Array([0, 0, 1])), 4, { fixed: true });
      return { 'nez-q': nose(q), 'nez-moins-q': nose(core.quatNegate(q)) };
    },
  },
  'quaternion-norme-conjugue': {
    field: 'k',
    key: 'ArrowRight',
    // q = k·(a unit quaternion): its norm and q · q do not depend on the axis
    expected: (v) => {
      const q = core.quatMultiply(new Float64Array([v.k, 0, 0, 0]), core.quatFromAxisAngle(new Float64Array([0, 1, 0]), rad(v.theta)));
      return { norme: fr(core.quatNorm(q), 4, { fixed: true }), norme2: fr(core.quatDot(q, q), 4, { fixed: true }) };
    },
  },
  'quaternion-produit': {
    field: 'na',
    key: 'ArrowRight',
    // a about y, b about z (the default choices), scaled to their norms
    expected: (v) => {
      const turn = (axis: number[], deg: number, k: number) =>
        core.quatMultiply(new Float64Array([k, 0, 0, 0]), core.quatFromAxisAngle(new Float64Array(axis), rad(deg)));
      const a = turn([0, 1, 0], v.ta, v.na);
      const b = turn([0, 0, 1], v.tb, v.nb);
      return {
        a: frQuat(a, 4, { fixed: true }),
        ab: frQuat(core.quatMultiply(a, b), 4, { fixed: true }),
        ba: frQuat(core.quatMultiply(b, a), 4, { fixed: true }),
        normAb: fr(core.quatNorm(core.quatMultiply(a, b)), 4, { fixed: true }),
      };
    },
  },
  'quaternion-rotation-vecteur': {
    field: 'vx',
    key: 'ArrowRight',
    // a = 90° about y, b = 90° about z (the defaults); « a puis b » is ba
    expected: (v) => {
      const a = core.quatFromAxisAngle(new Float64Array([0, 1, 0]), rad(90));
      const b = core.quatFromAxisAngle(new Float64Array([0, 0, 1]), rad(90));
      const p = new Float64Array([0, v.vx, v.vy, v.vz]);
      const turned = (q: Float64Array, r: Float64Array) => core.quatMultiply(core.quatMultiply(q, r), core.quatInverse(q));
      const p1 = turned(a, p);
      return {
        p1: frQuat(p1, 4, { fixed: true }),
        p2: frQuat(turned(b, p1), 4, { fixed: true }),
        ba: frQuat(core.quatMultiply(b, a), 4, { fixed: true }),
      };
    },
  },
  // lesson 12 (log-exp-puissance): the exponent t, about the page's axis y with the sign +q
  'quaternion-log-exp-puissance': {
    field: 't',
    key: 'ArrowRight',
    expected: (v) => {
      const q = core.quatFromAxisAngle(new Float64Array([0, 1, 0]), rad(v.theta));
      const quat = (x: ArrayLike<number>) => frQuat(x, 4, { fixed: true });
      return { log: quat(core.quatLog(q)), qt: quat(core.quatPow(q, v.t)), autre: quat(core.quatPow(core.quatNegate(q), v.t)) };
    },
  },
  // lesson 15 (nlerp): ArrowRight on t, slerp and nlerp at the new t and the rotation each has done
  nlerp: {
    field: 't',
    key: 'ArrowRight',
    expected: (v) => {
      const q0 = core.eulerToQuaternion(rad(v.h0), rad(v.p0), rad(v.b0));
      const q1 = core.eulerToQuaternion(rad(v.h1), rad(v.p1), rad(v.b1));
      const qs = core.slerp(q0, q1, v.t);
      const qn = core.nlerp(q0, q1, v.t);
      const turned = (q: Float64Array) => `${fr(core.degrees(core.quatAngle(q0, q)), 2, { fixed: true })}°`;
      return {
        qs: frQuat(qs, 4, { fixed: true }),
        qn: frQuat(qn, 4, { fixed: true }),
        turnedS: turned(qs),
        turnedN: turned(qn),
      };
    },
  },
  // lesson 17 (euler-matrice): the heading slider of euler-vers-matrice; Enter on « Au pôle »
  // of matrice-vers-euler (no slider), which takes the gimbal-lock branch
  'euler-vers-matrice': {
    field: 'h',
    key: 'ArrowRight',
    expected: (v) => ({ M: Array.from(core.eulerToMatrix(rad(v.h), rad(v.p), rad(v.b)), (m) => fr(m, 4, { fixed: true })) }),
  },
  'matrice-vers-euler': {
    action: 'nord',
    key: 'Enter',
    expected: () => {
      const typed = Array.from(core.eulerToMatrix(0, rad(90), rad(-45)), (m) => Math.round(m * 1e6) / 1e6 + 0);
      const e = core.matrixToEuler(core.orthonormalize(new Float64Array(typed)));
      return { angles: `(${Array.from(e, (x) => frDeg(core.degrees(x), 2)).join('\u00a0; ')})` };
    },
  },
  // lesson 11 (difference-produit-scalaire): the widgets' starting states as the lesson writes them
  'quaternion-difference': {
    // a = 90° about y becomes the reference orientation: d = b a⁻¹ is then b (90° about x)
    action: 'reference',
    key: 'Enter',
    expected: () => {
      const a = core.quatFromAxisAngle(new Float64Array([0, 1, 0]), 0);
      const b = core.quatFromAxisAngle(new Float64Array([1, 0, 0]), rad(90));
      const q = (x: ArrayLike<number>) => frQuat(x, 4, { fixed: true });
      return { qa: q(a), d: q(core.quatDifference(a, b)), verif: `${q(core.quatMultiply(core.quatDifference(a, b), a))} = b` };
    },
  },
  'quaternion-produit-scalaire': {
    // a is the identity, b turns about y by θ
    field: 'tb',
    key: 'ArrowRight',
    expected: (v) => {
      const a = core.quatFromAxisAngle(new Float64Array([0, 1, 0]), 0);
      const b = core.quatFromAxisAngle(new Float64Array([0, 1, 0]), rad(v.tb));
      const dot = core.quatDot(a, b);
      return {
        qb: frQuat(b, 4, { fixed: true }),
        dot: `${fr(dot, 4, { fixed: true })}\u00a0: ${dot > 0 ? 'positif' : 'négatif'}`,
        theta: `${fr(core.degrees(core.quatAngle(a, b)), 2, { fixed: true })}°`,
      };
    },
  },
  // lesson 18 (quaternion-matrice): Enter on « −q » of quaternion-vers-matrice (no slider), which
  // keeps M and turns the round trip's sign; Enter on « Demi-tour autour de y » of
  // matrice-vers-quaternion (no slider), where only the y candidate exists
  'quaternion-vers-matrice': {
    action: 'oppose',
    key: 'Enter',
    expected: () => {
      const minus = core.quatNegate(new Float64Array([0.8, 0.4, 0.2, 0.4]));
      return { unitaire: frQuat(core.quatNormalize(minus), 4, { fixed: true }) };
    },
  },
  'matrice-vers-quaternion': {
    action: 'demi-tour',
    key: 'Enter',
    expected: () => {
      const M = core.orthonormalize(new Float64Array([-1, 0, 0, 0, 1, 0, 0, 0, -1]));
      return { q: frQuat(core.matrixToQuaternion(M), 4, { fixed: true }) };
    },
  },
  // lesson 19 (euler-quaternion): the heading slider of euler-vers-quaternion (q = h·p·b and its
  // round trip); Enter on « Au pôle » of quaternion-vers-euler (no slider), the gimbal-lock branch
  'euler-vers-quaternion': {
    field: 'h',
    key: 'ArrowRight',
    expected: (v) => {
      const q = core.eulerToQuaternion(rad(v.h), rad(v.p), rad(v.b));
      return { retour: `(${Array.from(core.quaternionToEuler(q), (x) => frDeg(core.degrees(x), 2)).join('\u00a0; ')})` };
    },
  },
  'quaternion-vers-euler': {
    action: 'nord',
    key: 'Enter',
    expected: () => {
      const typed = Array.from(core.eulerToQuaternion(rad(20), rad(90), rad(50)), (x) => Math.round(x * 1e6) / 1e6 + 0);
      const e = core.quaternionToEuler(new Float64Array(typed));
      return { angles: `(${Array.from(e, (x) => frDeg(core.degrees(x), 2)).join('\u00a0; ')})` };
    },
  },
  // lesson 20 (convertisseur): ArrowRight on the first Euler angle (the course's heading h):
  // the quaternion the lab keeps (6 decimals, normalized) and the canonical angles, from the core
  convertisseur: {
    field: 'a1',
    key: 'ArrowRight',
    expected: (v) => {
      const exact = core.eulerToQuaternion(rad(v.a1), rad(v.a2), rad(v.a3));
      const q = core.quatNormalize(new Float64Array(Array.from(exact, (x) => Math.round(x * 1e6) / 1e6 + 0)));
      return { q: frQuat(q, 4, { fixed: true }) };
    },
  },
  // lesson 16 (avantages-comparaison): the slider s of the interpolation demonstration
  'quaternion-avantages': {
    field: 's',
    key: 'ArrowRight',
    expected: (v) => {
      const I = new Float64Array([1, 0, 0, 0]);
      const q1 = core.eulerToQuaternion(rad(120), rad(60), rad(150));
      const turned = core.quatAngle(I, core.slerp(I, q1, v.s / 100));
      const share = fr((100 * turned) / core.quatAngle(I, q1), 1, { fixed: true });
      return { r1: fr(v.s / 100, 2, { fixed: true }), r3: `${fr(core.degrees(turned), 1, { fixed: true })}°, ${share}\u00a0% du trajet` };
    },
  },
  // comparaison: the slider s (the heading of a) on the row the page configured: the lesson's
  // « Concaténer » (« a puis b » with b a quarter turn about x is the product ba), or the figure
  // page's default « Tourner des points » (a applied to the point (0, 0, 1,65))
  comparaison: {
    field: 's',
    key: 'ArrowRight',
    expected: (v, configured) => {
      const a = core.eulerToQuaternion(rad(v.s * 3.6 - 180), rad(30), rad(20));
      if (configured.tache === 'concatener') {
        const b = core.quatFromAxisAngle(new Float64Array([1, 0, 0]), rad(90));
        return { quaternion: frQuat(core.quatMultiply(b, a), 4, { fixed: true }) };
      }
      expect(configured.tache, 'comparaison: a row this entry knows').toBe('tourner');
      return { quaternion: frTuple(core.quatRotateVector(a, new Float64Array([0, 0, 1.65])), 4, { fixed: true }) };
    },
  },
  // chapter 1: each widget's first slider, and readouts computed here through the bindings
  'unites-angles': {
    field: 'r',
    key: 'ArrowRight',
    // s = r θ, θ in radians (the model's product is the core's lerp from 0)
    expected: (v) => ({ r: fr(v.r, 2), s: fr(core.lerp(0, rad(v.theta), v.r), 3, { fixed: true }) }),
  },
  'alias-polaires': {
    field: 'r',
    key: 'ArrowRight',
    expected: (v) => ({ P: frTuple(core.polarToCartesian(v.r, rad(v.theta)), 3, { fixed: true }) }),
  },
  'forme-canonique-polaire': {
    field: 'r',
    key: 'ArrowRight',
    expected: (v) => {
      const [r, t] = core.canonicalPolar(v.r, rad(v.theta));
      return {
        xy: frTuple(core.polarToCartesian(v.r, rad(v.theta)), 3, { fixed: true }),
        canonique: `(${fr(r, 2)}\u00a0; ${frDeg(core.degrees(t), 2)})`,
      };
    },
  },
  'polaire-vers-cartesien': {
    field: 'r',
    key: 'ArrowRight',
    expected: (v) => {
      const [x, y] = core.polarToCartesian(v.r, rad(v.theta));
      return { x: `r cos θ = ${fr(x, 3, { fixed: true })}`, y: `r sin θ = ${fr(y, 3, { fixed: true })}` };
    },
  },
  atan2: {
    field: 'x',
    key: 'ArrowRight',
    expected: (v) => {
      const a = core.atan2(v.y, v.x);
      return { atan2: `${fr(core.degrees(a), 2, { fixed: true })}° (${fr(a, 4, { fixed: true })}\u00a0rad)` };
    },
  },
  'usages-polaires': {
    field: 'h',
    key: 'ArrowRight',
    // the camera looks at the target T = O along u(h ; p), from d behind: C = O − d·u
    expected: (v) => ({
      camera: frTuple(
        Array.from(core.sphericalHpToCartesian(v.d, rad(v.h), rad(v.p)), (u) => 0 - u),
        3,
        { fixed: true },
      ),
    }),
  },
  cylindriques: {
    field: 'r',
    key: 'ArrowRight',
    expected: (v) => {
      const [x, y, z] = core.cylindricalToCartesian(v.r, rad(v.theta), v.z);
      return { x: fr(x, 3, { fixed: true }), y: fr(y, 3, { fixed: true }), z: fr(z, 3, { fixed: true }) };
    },
  },
  spheriques: {
    field: 'r',
    key: 'ArrowRight',
    expected: (v) => {
      const [x, y, z] = core.sphericalToCartesian(v.r, rad(v.theta), rad(v.phi));
      return { x: fr(x, 3, { fixed: true }), y: fr(y, 3, { fixed: true }), z: fr(z, 3, { fixed: true }) };
    },
  },
  'spheriques-jeu': {
    field: 'r',
    key: 'ArrowRight',
    expected: (v) => ({ xyz: frTuple(core.sphericalHpToCartesian(v.r, rad(v.h), rad(v.p)), 3, { fixed: true }) }),
  },
  'alias-spheriques': {
    field: 'r',
    key: 'ArrowRight',
    expected: (v) => {
      const xyz = frTuple(core.sphericalHpToCartesian(v.r, rad(v.h), rad(v.p)), 3, { fixed: true });
      return { donne: `(${fr(v.r, 2)}\u00a0; ${frDeg(v.h, 1)}\u00a0; ${frDeg(v.p, 1)}) → ${xyz}` };
    },
  },
  'vecteurs-polaires': {
    field: 'L',
    key: 'ArrowRight',
    expected: (v) => ({ composantes: frTuple(core.sphericalHpToCartesian(v.L, rad(v.h), rad(v.p)), 3, { fixed: true }) }),
  },
};

/**
 * What probe.js saw in the page: its errors, and the URLs of other origins the page asked for,
 * whether the CSP blocked them (securitypolicyviolation) or they went out (resource timing).
 */
export function readProbe(page: EnginePage): Promise<{ errors: string[]; external: string[] }> {
  return page.evaluate(() => {
    const probe = (window as unknown as { __engineProbe?: { errors: string[]; blocked: { uri: string; directive: string }[] } })
      .__engineProbe;
    if (!probe) return { errors: ['probe.js did not run in this page'], external: [] };
    const other = (u: string) => /^https?:/.test(u) && new URL(u).origin !== location.origin;
    const timed = performance
      .getEntriesByType('resource')
      .map((e) => e.name)
      .filter(other);
    const blocked = probe.blocked.filter((b) => other(b.uri)).map((b) => b.uri);
    const refused = probe.blocked.filter((b) => !other(b.uri)).map((b) => `CSP ${b.directive}: ${b.uri}`);
    return { errors: [...probe.errors, ...refused], external: [...new Set([...blocked, ...timed])] };
  });
}

const figure = (id: string) => `figure[data-instance="${id}"]`;

/** Polls `read` until `done` holds (or the time runs out); returns the last value read. */
async function poll<T>(read: () => Promise<T>, done: (v: T) => boolean, ms = 10_000): Promise<T> {
  const end = Date.now() + ms;
  let v = await read();
  while (!done(v) && Date.now() < end) {
    await new Promise((r) => setTimeout(r, 100));
    v = await read();
  }
  return v;
}

/** The range inputs of a widget: value, min, max, step, by field. */
function sliders(page: EnginePage, id: string) {
  return page.evaluate((sel: string) => {
    const out: Record<string, { value: number; min: number; max: number; step: number }> = {};
    for (const i of document.querySelectorAll<HTMLInputElement>(`${sel} input[type="range"][data-field]`)) {
      out[i.dataset.field!] = { value: Number(i.value), min: Number(i.min), max: Number(i.max), step: Number(i.step) };
    }
    return out;
  }, figure(id));
}

/** The widget's readouts as shown: text, or the cells of a matrix. */
function readouts(page: EnginePage, id: string, keys: string[]) {
  return page.evaluate(
    (sel: string, ks: string[]) => {
      const out: Record<string, string | string[]> = {};
      for (const k of ks) {
        const el = document.querySelector(`${sel} [data-key="${k}"]`);
        out[k] =
          el?.tagName === 'TABLE' ? [...el.querySelectorAll('td')].map((td) => td.textContent ?? '') : (el?.textContent ?? '(absent)');
      }
      return out;
    },
    figure(id),
    keys,
  );
}

/** The widget's view as the reader gets it: live (a drawn canvas), the poster, or a notice. */
function liveness(page: EnginePage, id: string) {
  return page.evaluate((sel: string) => {
    const f = document.querySelector<HTMLElement>(sel)!;
    const poster = f.querySelector<HTMLElement>('.widget-poster');
    return {
      live: f.classList.contains('is-live'),
      canvas: !!f.querySelector('.widget-stage canvas'),
      posterShown: !!poster && getComputedStyle(poster).visibility !== 'hidden' && getComputedStyle(poster).display !== 'none',
      status: f.querySelector('.widget-status')?.textContent ?? '',
    };
  }, figure(id));
}

export function engineSuite(spec: EngineSpec): void {
  let site: TestSite;
  let engine: Engine;
  beforeAll(async () => {
    site = await openTestSite();
    const started = Date.now();
    engine = await spec.launch(inject('display'));
    console.log(`${spec.name} ${engine.version}: started in ${Date.now() - started} ms`);
  });
  afterAll(async () => {
    await engine?.close();
    await site?.close();
  });

  it(`${spec.name}: the watchers catch a console warning, an uncaught exception and a request to another origin (they are not blind)`, async () => {
    const page = await engine.newPage(site.url);
    await page.goto(`${site.url}/`);
    await page.evaluate(() => {
      const img = document.createElement('img');
      img.src = 'https://example.invalid/sonde.png';
      document.body.append(img);
      console.warn('sonde-console');
      setTimeout(() => {
        throw new Error('sonde-exception');
      });
    });
    const seen = await poll(
      () => page.problems(),
      (p) => p.external.length > 0 && ['sonde-console', 'sonde-exception'].every((w) => p.errors.some((e) => e.includes(w))),
      5_000,
    );
    expect(seen.external, 'the request to example.invalid').toContain('https://example.invalid/sonde.png');
    expect(seen.errors.join('\n'), 'the console warning').toContain('sonde-console');
    expect(seen.errors.join('\n'), 'the uncaught exception').toContain('sonde-exception');
    await page.close();
  });

  // After one visit the site works offline (web/offline/sw.template.js precaches it all): on a
  // server of its own, so that the outage is real (connections refused) and the other tests
  // keep theirs. The watcher probe.js is the test server's, not the site's: it is added to the
  // worker's cache once the precache is checked, so that offline pages still report errors.
  it.skipIf(!!spec.noServiceWorker)(
    `${spec.name}: offline after one visit, a lesson never visited opens and its widget comes alive; an unknown address gets the 404 page`,
    async () => {
      const started = Date.now();
      const own = await openTestSite();
      const page = await engine.newPage(own.url);
      try {
        await page.goto(`${own.url}/`);
        const { version, urls } = precacheList();
        const state = () =>
          page.evaluate(
            async (name: string, lesson: string) => {
              if (!('serviceWorker' in navigator))
                return { serviceWorker: false, ready: false, controlled: false, caches: {}, lesson: false };
              const ready = await Promise.race([
                navigator.serviceWorker.ready.then((r) => r.active?.state === 'activated'),
                new Promise<boolean>((r) => setTimeout(() => r(false), 500)),
              ]);
              const found: Record<string, number> = {};
              for (const k of await caches.keys()) found[k] = (await (await caches.open(k)).keys()).length;
              const hit = await (await caches.open(name)).match(lesson);
              return { serviceWorker: true, ready, controlled: !!navigator.serviceWorker.controller, caches: found, lesson: !!hit };
            },
            version,
            `${own.url}/chapitre-2/slerp/`,
          );
        const want = { serviceWorker: true, ready: true, controlled: true, caches: { [version]: urls.length }, lesson: true };
        const sw = await poll(
          state,
          // key by key: a driver may hand the object back with its keys in another order
          (s) => Object.entries(want).every(([k, v]) => JSON.stringify(s[k as keyof typeof s]) === JSON.stringify(v)),
          30_000,
        );
        expect(sw, `${spec.name}: the worker active and in control, its precache (${version}) complete`).toEqual(want);
        await page.evaluate((name: string) => caches.open(name).then((c) => c.add('/__engines/probe.js')), version);
        console.log(`${spec.name}: precache complete (${urls.length} files) in ${Date.now() - started} ms`);

        await own.close(); // the outage: from now on, connections are refused
        const refused = await fetch(`${own.url}/`).then(
          () => 'answered',
          () => 'refused',
        );
        expect(refused, 'the server is down').toBe('refused');

        // a navigation the worker does not answer ends on the browser's own error page
        const navigation = await page.goto(`${own.url}/chapitre-2/slerp/`).then(
          () => 'loaded',
          (e: Error) => e.message.split('\n')[0],
        );
        expect(navigation, 'offline, the navigation to /chapitre-2/slerp/').toBe('loaded');
        const h1 = await page.evaluate(() => document.querySelector('h1')?.textContent ?? '(no h1)');
        expect(h1, 'offline, the h1 of /chapitre-2/slerp/').toContain('Slerp');
        await page.evaluate((sel: string) => document.querySelector(sel)!.scrollIntoView({ block: 'center' }), figure('slerp'));
        await page.evaluate(() => window.scrollBy(0, 1));
        const live = await poll(
          () => liveness(page, 'slerp'),
          (s) => (s.live && s.canvas) || FALLBACK.test(s.status),
          30_000,
        );
        expect(live, 'offline, slerp live with a canvas, no notice, the poster hidden').toEqual({
          live: true,
          canvas: true,
          posterShown: false,
          status: '',
        });
        await new Promise((r) => setTimeout(r, 300));
        const { ink } = inkOf(decodePng(await page.screenshot(`${figure('slerp')} .widget-stage`)));
        expect(ink, 'offline, slerp: share of drawn pixels').toBeGreaterThan(0.01);
        const { errors, external } = await page.problems();
        expect(errors, `${spec.name}: errors offline on /chapitre-2/slerp/`).toEqual([]);
        expect(external, `${spec.name}: requests to other origins offline`).toEqual([]);

        const unknown = await page.goto(`${own.url}/jamais-vue-hors-ligne/`).then(
          () => 'loaded',
          (e: Error) => e.message.split('\n')[0],
        );
        expect(unknown, 'offline, the navigation to an unknown address').toBe('loaded');
        const notFound = await page.evaluate(() => document.querySelector('h1')?.textContent ?? '(no h1)');
        expect(notFound, 'offline, an unknown address: the 404 page').toBe('Page introuvable');
        console.log(`${spec.name}: offline after one visit, done in ${Date.now() - started} ms`);
      } finally {
        await page.close();
        await own.close();
      }
    },
  );

  // The slide view: a key moves to the widget's slide, the widget comes alive there, a key on
  // its slider gives the core's value, and the URL says the slide and the state.
  it(`${spec.name}: the slide view moves with the keyboard, its widget lives on its slide, and the URL says #n?state`, async () => {
    const page = await engine.newPage(site.url);
    try {
      const deck = '/chapitre-2/slerp/diapos/';
      const html = fs.readFileSync(path.join(dist, 'chapitre-2/slerp/diapos/index.html'), 'utf8');
      const n = Number(html.match(/<section[^>]*class="slide slide-figure"[^>]*data-n="(\d+)"/)![1]);
      await page.goto(`${site.url}${deck}#${n - 1}`);
      const shown = () => page.evaluate(() => document.querySelector<HTMLElement>('.slide:not([hidden])')?.dataset.n ?? '(none)');
      expect(await poll(shown, (v) => v === String(n - 1)), 'the slide of the link').toBe(String(n - 1));
      await page.press('main.deck', 'ArrowRight');
      expect(await poll(shown, (v) => v === String(n)), 'ArrowRight: the next slide').toBe(String(n));
      const live = await poll(
        () => liveness(page, 'slerp'),
        (l) => l.live,
        30_000,
      );
      expect(live.live, `slerp live on slide ${n}: ${live.status}`).toBe(true);
      await page.press('#slerp-t-range', 'ArrowRight');
      const t = await poll(
        () => readouts(page, 'slerp', ['t']).then((r) => r.t as string),
        (v) => v === fr(0.36, 2),
        5_000,
      );
      expect(t, 'ArrowRight on the t slider: t = 0,36').toBe(fr(0.36, 2));
      expect(await shown(), 'a focused slider keeps its arrow keys: the slide stays').toBe(String(n));
      const hash = await poll(
        () => page.evaluate(() => location.hash),
        (h) => h.includes('t=0.36'),
        5_000,
      );
      expect(hash.startsWith(`#${n}?`) && hash.includes('t=0.36'), `the URL: ${hash}`).toBe(true);
      expect(await page.problems()).toEqual({ errors: [], external: [] });
    } finally {
      await page.close();
    }
  });

  // Found in Gecko: a drag that ends due west of the pole, a hair below the polar axis, gave
  // θ = −180°, outside the canonical (−180°, 180°]. The pointer lands on whole pixels; the page
  // is shifted by a fraction of a pixel so that the axis runs about 0.03 px above that row, as it
  // may on any layout (it did, by chance, on the lesson's layout in Firefox at 1280 × 900).
  describe(`${spec.name}: dragging the point of polaire-2d due west, a hair below the axis`, () => {
    const id = 'polaire-2d';
    let page: EnginePage;
    let drag: { theta: string; pointer: number[]; pole: number[] };
    beforeAll(async () => {
      page = await engine.newPage(site.url);
      await page.goto(`${site.url}/chapitre-1/polaires-plan/`);
      await page.evaluate((sel: string) => {
        document.querySelector(sel)!.scrollIntoView({ block: 'center' });
        scrollTo(0, Math.round(scrollY));
      }, figure(id));
      const live = await poll(
        () => liveness(page, id),
        (s) => s.live,
        30_000,
      );
      expect(live.live, `${id} live`).toBe(true);
      const canvasBox = () =>
        page.evaluate((sel: string) => {
          const r = document.querySelector(`${sel} canvas`)!.getBoundingClientRect();
          return { x: r.x, y: r.y, width: r.width, height: r.height, cy: r.y + r.height / 2 };
        }, figure(id));
      // where a pointer sent to a whole pixel lands in the page (Gecko: a fixed fraction off)
      await page.evaluate(() =>
        addEventListener('pointermove', (e) => ((window as unknown as { __pointer: number[] }).__pointer = [e.clientX, e.clientY]), true),
      );
      await page.moveMouse([10, 10]);
      const offset =
        (await poll(
          () => page.evaluate(() => (window as unknown as { __pointer?: number[] }).__pointer),
          (p) => !!p,
        ))![1] - 10;
      const before = await canvasBox();
      const gap = Math.ceil(before.cy - offset) + offset - before.cy;
      await page.evaluate((px: number) => (document.documentElement.style.paddingTop = `${px}px`), gap >= 0.03 ? gap - 0.03 : gap + 0.97);
      const box = await canvasBox();
      const row = Math.ceil(box.cy - offset);
      await page.drag([Math.round(box.x + box.width / 2), row], [Math.round(box.x + box.width * 0.25), row]);
      const theta = await poll(
        () => readouts(page, id, ['theta']).then((r) => r.theta as string),
        (t) => t !== '40°',
        5_000,
      );
      const pointer = await page.evaluate(() => (window as unknown as { __pointer: number[] }).__pointer);
      drag = { theta, pointer, pole: [box.x + box.width / 2, box.cy] };
    });
    afterAll(async () => page?.close());

    it('the pointer ended a hair (under 0.08 px) below the axis, a quarter of the canvas west of the pole', () => {
      // layouts round to 1/60 px (Gecko) or 1/64 px (WebKit): under 0.1 px is within 0.05° of
      // due west at this distance, where θ rounds to ±180.0°
      const below = drag.pointer[1] - drag.pole[1];
      expect(below > 0 && below < 0.08, `pointer ${drag.pointer}, pole ${drag.pole}: ${below} px below`).toBe(true);
      expect(drag.pointer[0], `pointer ${drag.pointer}, pole ${drag.pole}`).toBeLessThan(drag.pole[0]);
    });

    it('θ reads 180° (canonical), never −180°', () => {
      expect(drag.theta, `θ after the drag (canonical: in (−180°, 180°]); pointer ${drag.pointer}, pole ${drag.pole}`).toBe('180°');
    });
  });

  describe.each(ENGINE_PAGES)(`${spec.name}: $url`, ({ url, widgets }) => {
    let page: EnginePage;
    beforeAll(async () => {
      site.clearLog();
      page = await engine.newPage(site.url);
      await page.goto(site.url + url);
      const found = await page.evaluate(() =>
        [...document.querySelectorAll<HTMLElement>('figure.widget[data-widget]:not([data-hash="off"])')].map((f) => f.dataset.instance!),
      );
      expect(found, `the widgets of ${url}`).toEqual(widgets);
      // a scroll engages the reader: every widget near the viewport loads its WebGL view
      await page.evaluate(() => window.scrollBy(0, 1));
    });
    afterAll(async () => page?.close());

    if (widgets.length > 0)
      it('runs every widget live: a WebGL canvas that draws, no fallback notice', async () => {
        for (const id of widgets) {
          await page.evaluate((sel: string) => document.querySelector(sel)!.scrollIntoView({ block: 'center' }), figure(id));
          const state = await poll(
            () => liveness(page, id),
            (s) => (s.live && s.canvas) || FALLBACK.test(s.status),
            30_000,
          );
          expect(state, `${id}: live with a canvas, no notice, the poster hidden`).toEqual({
            live: true,
            canvas: true,
            posterShown: false,
            status: '',
          });
          await new Promise((r) => setTimeout(r, 300));
          const png = await page.screenshot(`${figure(id)} .widget-stage`);
          fs.mkdirSync(ARTIFACTS, { recursive: true });
          fs.writeFileSync(path.join(ARTIFACTS, `${spec.name.toLowerCase()}-${id}.png`), png);
          const { ink, colors } = inkOf(decodePng(png));
          expect(ink, `${id}: share of drawn pixels`).toBeGreaterThan(0.01);
          expect(ink, `${id}: share of drawn pixels (a black or uniform canvas fails)`).toBeLessThan(0.9);
          expect(colors, `${id}: distinct colours`).toBeGreaterThan(12);
        }
      });

    if (widgets.length > 0)
      it('answers the keyboard: one key on a slider of each widget, and the readouts are the core’s', async () => {
        for (const id of widgets) {
          const k = KEYBOARD[id];
          expect(k, `${id}: a keyboard interaction to test (KEYBOARD in tests/e2e/engines/suite.ts)`).toBeDefined();
          const before = await sliders(page, id);
          const control = k.action
            ? `${figure(id)} button[data-action="${k.action}"]`
            : `${figure(id)} input[type="range"][data-field="${k.field}"]`;
          // the controls are enabled once the core has loaded
          await poll(
            () => page.evaluate((sel: string) => document.querySelector<HTMLInputElement | HTMLButtonElement>(sel)!.disabled, control),
            (d) => !d,
            20_000,
          );
          let after = before;
          if (k.action) await page.press(control, k.key);
          else {
            const s = before[k.field];
            const want = k.key === 'End' ? s.max : Math.min(s.max, s.value + s.step);
            expect(want, `${id}: ${k.key} on ${k.field} must change it (start ${s.value})`).not.toBe(s.value);
            await page.press(control, k.key);
            after = await poll(
              () => sliders(page, id),
              (v) => Math.abs(v[k.field].value - want) < 1e-9,
              5_000,
            );
            expect(after[k.field].value, `${id}: ${k.field} after ${k.key} (from ${s.value})`).toBeCloseTo(want, 9);
          }
          const values = Object.fromEntries(Object.entries(after).map(([f, v]) => [f, v.value]));
          const configured = await page.evaluate(
            (sel: string) => JSON.parse(document.querySelector<HTMLElement>(sel)!.dataset.state ?? '{}') as Record<string, unknown>,
            figure(id),
          );
          const expected = k.expected(values, configured);
          const shown = await poll(
            () => readouts(page, id, Object.keys(expected)),
            // key by key: a driver may hand the object back with its keys in another order
            (r) => Object.keys(expected).every((key) => JSON.stringify(r[key]) === JSON.stringify(expected[key])),
            5_000,
          );
          expect(shown, `${id}: readouts after ${k.key} on ${k.action ?? k.field}, state ${JSON.stringify(values)}`).toEqual(expected);
        }
      });

    it('logs no error, asks no other origin, and every request it makes succeeds', async () => {
      await new Promise((r) => setTimeout(r, 300));
      const { errors, external } = await page.problems();
      expect(errors, `${spec.name}: errors on ${url}`).toEqual([]);
      expect(external, `${spec.name}: requests to other origins from ${url}`).toEqual([]);
      const failed = site.log.filter((s) => s.status >= 400 && !(url === NOT_FOUND && s.path === NOT_FOUND));
      expect(failed, `${spec.name}: failed requests from ${url}`).toEqual([]);
    });
  });
}
