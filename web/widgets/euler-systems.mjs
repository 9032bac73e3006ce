// @ts-check
// The Euler conventions of the course and of four libraries, as one table, and how each one's
// three numbers come from the core (matrixToEulerOrder: the course's M, an order code, a frame
// code). Pure: no DOM, no three.js. Any Euler widget opts in with one line,
// `export default withConventions(model, (state, core) => M)`, which adds the choice of a system
// and of an order, the table of every system's numbers, the chosen one's line of code, and a
// « Copier le code » button. The 3D view can show the chosen system's axes
// (convention-switcher.ts).
import { fr } from '../format.mjs';

/** @typedef {import('./types').Core} Core */
/** @typedef {import('./types').Model<any, any>} AnyModel */
/** @typedef {import('./types').Readout} Readout */
/** @typedef {{ systeme: string, ordre: string }} ConventionState */

/** The six Tait–Bryan orders; the index is the core's order code (+ 6 for extrinsic). */
export const ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];

/**
 * The frames (the core's frame codes), each with its axes drawn in the course's frame: the
 * course direction of the library's x, y, z, and which way is up.
 * @type {{ code: 0 | 1 | 2, label: string, axes: number[][] }[]}
 */
export const FRAMES = [
  {
    code: 0,
    label: 'main gauche, y vers le haut, z vers l’avant',
    axes: [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ],
  },
  {
    code: 1,
    label: 'main droite, y vers le haut, z vers l’observateur',
    axes: [
      [1, 0, 0],
      [0, 1, 0],
      [0, 0, -1],
    ],
  },
  {
    code: 2,
    label: 'main droite, z vers le haut, y vers l’avant',
    axes: [
      [1, 0, 0],
      [0, 0, 1],
      [0, 1, 0],
    ],
  },
];

/**
 * One convention: its frame, its order (fixed, or the `ordre` field's letters), intrinsic or
 * extrinsic, its unit, how its three numbers are named and written in its own code (`values`
 * in its unit and its code's order, `radians` in the letters' order).
 * @typedef {{
 *   id: string, name: string, frame: 0 | 1 | 2, order?: string, extrinsic: boolean,
 *   unit: 'deg' | 'rad', byAxis: boolean, names?: string[],
 *   code(values: number[], order: string, radians: number[]): string,
 * }} System
 */

/** A number as a line of code writes it: a point, no exponent, no −0. */
function codeNumber(/** @type {number} */ x, /** @type {number} */ digits) {
  const s = x.toFixed(digits);
  return /^-0\.?0*$/.test(s) ? s.slice(1) : s;
}

/** The three numbers, x, y, z order when `byAxis`, in the letters' order otherwise. */
const list = (/** @type {number[]} */ v, digits = 6, suffix = '') => v.map((x) => codeNumber(x, digits) + suffix).join(', ');

/**
 * The table of systems. Sources of each rule:
 * - three.js: `Euler(x, y, z, order)`, radians, order strings intrinsic (`Matrix4.makeRotationFromEuler`:
 *   'XYZ' is Rx·Ry·Rz for column vectors), right-handed, y up (threejs.org/docs/#api/en/math/Euler);
 *   checked in tests/widgets/euler-systems.test.ts against three.js itself.
 * - glam: `DQuat::from_euler(EulerRot, a, b, c)`, the angles in the order of the letters;
 *   `XYZ` intrinsic (Rx·Ry·Rz), `XYZEx` extrinsic (Rz·Ry·Rx), radians (docs.rs/glam, `EulerRot`);
 *   frame-agnostic, shown here in Bevy's right-handed y-up frame; checked in
 *   crates/maths3d/tests/orders.rs against glam's own from_euler/to_euler.
 * - Unity: left-handed, y up, z forward; `Quaternion.Euler(x, y, z)` « rotates z degrees around
 *   the z axis, x degrees around the x axis, and y degrees around the y axis (in that order) »,
 *   about the fixed axes (docs.unity3d.com/ScriptReference/Quaternion.Euler.html): extrinsic
 *   Z, X, Y = intrinsic Y, X, Z, the course's own order and frame, in degrees.
 * - Blender: right-handed, z up, front view looking along +y; `rotation_euler` in radians with
 *   `rotation_mode` 'XYZ' by default, where 'XYZ' applies X first, then Y, then Z about the
 *   fixed axes (docs.blender.org/api/current/bpy.types.Object.html#bpy.types.Object.rotation_mode
 *   and mathutils.Euler: the matrix of 'XYZ' is Rz·Ry·Rx).
 * @type {System[]}
 */
export const SYSTEMS = [
  {
    id: 'cours',
    name: 'Le cours',
    frame: 0,
    order: 'YXZ',
    extrinsic: false,
    unit: 'deg',
    byAxis: false,
    names: ['h', 'p', 'b'],
    code: (_v, _order, radians) => `eulerToQuaternion(${list(radians)}); // h, p, b en radians`,
  },
  {
    id: 'threejs',
    name: 'three.js',
    frame: 1,
    extrinsic: false,
    unit: 'rad',
    byAxis: true,
    code: (v, order) => `new THREE.Euler(${list(v)}, '${order}');`,
  },
  {
    id: 'glam',
    name: 'glam, EulerRot intrinsèque',
    frame: 1,
    extrinsic: false,
    unit: 'rad',
    byAxis: false,
    code: (v, order) => `DQuat::from_euler(EulerRot::${order}, ${list(v)});`,
  },
  {
    id: 'glam-ex',
    name: 'glam, EulerRot …Ex extrinsèque',
    frame: 1,
    extrinsic: true,
    unit: 'rad',
    byAxis: false,
    code: (v, order) => `DQuat::from_euler(EulerRot::${order}Ex, ${list(v)});`,
  },
  {
    id: 'unity',
    name: 'Unity',
    frame: 0,
    order: 'ZXY',
    extrinsic: true,
    unit: 'deg',
    byAxis: true,
    code: (v) => `Quaternion.Euler(${list(v, 4, 'f')});`,
  },
  {
    id: 'blender',
    name: 'Blender',
    frame: 2,
    extrinsic: true,
    unit: 'rad',
    byAxis: true,
    code: (v, order) => `obj.rotation_mode = '${order}'; obj.rotation_euler = (${list(v)})`,
  },
];

/** The system of an id (the course's for an unknown id: a state from the URL never crashes). */
export const systemOf = (/** @type {string} */ id) => SYSTEMS.find((s) => s.id === id) ?? SYSTEMS[0];

/**
 * The letters a system uses: its own fixed order, or the chosen one.
 * @param {System} system
 * @param {string} chosen
 */
export const lettersOf = (system, chosen) => system.order ?? (ORDERS.includes(chosen) ? chosen : 'YXZ');

/**
 * A system's three angles for the course's matrix M, from the core: `letters` the order
 * (the i-th angle about the i-th letter's axis), `values` in the system's unit, in the order
 * its code takes them (x, y, z when `byAxis`).
 * @param {Core} core
 * @param {Float64Array} M  the course's matrix, row-major
 * @param {System} system
 * @param {string} chosen  the `ordre` field
 */
export function systemAngles(core, M, system, chosen) {
  const letters = lettersOf(system, chosen);
  const code = ORDERS.indexOf(letters) + (system.extrinsic ? 6 : 0);
  const radians = Array.from(core.matrixToEulerOrder(M, code, system.frame));
  const inUnit = system.unit === 'deg' ? radians.map((x) => core.degrees(x)) : radians;
  const values = system.byAxis ? [0, 1, 2].map((axis) => inUnit[letters.indexOf('XYZ'[axis])]) : inUnit;
  const names = system.names ?? (system.byAxis ? ['x', 'y', 'z'] : [...letters].map((l) => `${l.toLowerCase()}`));
  return { letters, radians, values, names };
}

/** How the rotations are applied, in French. */
export function howApplied(/** @type {System} */ system, /** @type {string} */ letters) {
  const seq = [...letters].join(' puis ');
  return system.extrinsic ? `extrinsèques (axes fixes)\u00a0: ${seq}` : `intrinsèques (axes de l’objet)\u00a0: ${seq}`;
}

/** The three numbers as the table shows them: `x = −0,7854 rad`, `h = 30,00°` (fixed decimals). */
function shownValues(/** @type {System} */ system, /** @type {number[]} */ values, /** @type {string[]} */ names) {
  const unit = system.unit === 'deg' ? '°' : '\u00a0rad';
  const digits = system.unit === 'deg' ? 2 : 4;
  return values.map((v, i) => `${names[i]} = ${fr(v, digits, { fixed: true })}${unit}`).join('\u00a0; ');
}

/** The fields a convention switcher adds to a model. */
export const CONVENTION_FIELDS = {
  systeme: {
    kind: /** @type {const} */ ('choice'),
    label: 'Convention à lire',
    values: SYSTEMS.map((s) => s.id),
    labels: Object.fromEntries(SYSTEMS.map((s) => [s.id, s.name])),
    default: 'threejs',
  },
  ordre: {
    kind: /** @type {const} */ ('choice'),
    label: 'Ordre des lettres (three.js, glam, Blender)',
    values: ORDERS,
    default: 'YXZ',
  },
};

/**
 * The readouts of the switcher: `chosen`, the chosen system's result (its three numbers, its
 * line of code, its frame, its rotations), which the panel shows first, next to the controls that
 * choose it; `table`, every system's three numbers (a line each, which wraps on a phone), after
 * the model's own readouts. Labels are fixed: the runtime updates the texts only.
 * @param {ConventionState} state
 * @param {Core} core
 * @param {Float64Array} M
 * @returns {{ chosen: Readout[], table: Readout[] }}
 */
export function conventionReadouts(state, core, M) {
  const chosen = systemOf(state.systeme);
  const shown = new Map(
    SYSTEMS.map((s) => {
      const a = systemAngles(core, M, s, state.ordre);
      return [s.id, shownValues(s, a.values, a.names)];
    }),
  );
  /** @type {Readout[]} */
  const each = SYSTEMS.map((s) => ({ key: `angles-${s.id}`, label: s.name, kind: 'value', text: shown.get(s.id) }));
  return {
    chosen: [
      { key: 'choisie', label: 'Convention choisie', kind: 'value', text: `${chosen.name}\u00a0: ${shown.get(chosen.id)}` },
      { key: 'code', label: 'Sa ligne de code', kind: 'value', text: codeLine(state, core, M) },
      { key: 'repere', label: 'Son repère', kind: 'value', text: `${chosen.name}\u00a0: ${FRAMES[chosen.frame].label}` },
      { key: 'rotations', label: 'Ses rotations', kind: 'value', text: howApplied(chosen, lettersOf(chosen, state.ordre)) },
    ],
    table: each,
  };
}

/**
 * The chosen system's line of code for this orientation.
 * @param {ConventionState} state
 * @param {Core} core
 * @param {Float64Array} M
 */
export function codeLine(state, core, M) {
  const s = systemOf(state.systeme);
  const a = systemAngles(core, M, s, state.ordre);
  return s.code(a.values, a.letters, a.radians);
}

/**
 * The model with the convention switcher: two more fields, the table and the code line after
 * its readouts, a « Copier le code » button after its actions. `matrixOf` gives the course's M
 * of the orientation shown, from the core.
 * @template {AnyModel} T
 * @param {T} model
 * @param {(state: any, core: Core) => Float64Array} matrixOf
 * @returns {T}
 */
export function withConventions(model, matrixOf) {
  return {
    ...model,
    fields: { ...model.fields, ...CONVENTION_FIELDS },
    // the model's own controls first, then the switcher's
    groups: [
      ...(model.groups ?? [{ legend: 'L’orientation', keys: Object.keys(model.fields) }]),
      { legend: 'Les autres conventions', keys: Object.keys(CONVENTION_FIELDS) },
    ],
    actions: [
      ...(model.actions ?? []),
      {
        id: 'copier-code',
        label: 'Copier le code',
        copy: (/** @type {any} */ state, /** @type {Core} */ core) => {
          const name = systemOf(state.systeme).name;
          const text = codeLine(state, core, matrixOf(state, core));
          return {
            text,
            done: `Code ${name} copié\u00a0: ${text}`,
            refused: `Le presse-papiers est refusé\u00a0; sélectionnez et copiez cette ligne (${name})\u00a0: ${text}`,
          };
        },
      },
    ],
    // a new choice of system or order: its result, first of the readouts, comes on screen if it is not
    reveal: (/** @type {any} */ patch) => ('systeme' in patch || 'ordre' in patch ? 'code' : model.reveal?.(patch)),
    readouts: (/** @type {any} */ state, /** @type {Core} */ core) => {
      const { chosen, table } = conventionReadouts(state, core, matrixOf(state, core));
      return [...chosen, ...model.readouts(state, core), ...table];
    },
  };
}
