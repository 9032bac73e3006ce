// The answer parser through the wasm core and parseAnswer: a table of French inputs and their
// values, the errors with the character they point at, and a fuzz run of 100,000 random texts
// that never throws anything but a French parse error and never takes 5 ms.
import { mulberry32 } from '../../web/exercises/rng.mjs';
import { describe, expect, it } from 'vitest';
import { isParseFailure, parseAnswer } from '../../web/exercises/answers.mjs';
import { core } from '../helpers/core';

const c = core as unknown as Parameters<typeof parseAnswer>[2];
const deg = (x: number) => (x * Math.PI) / 180;
const H = Math.SQRT1_2;

type Kind = Parameters<typeof parseAnswer>[0];

/** Asserts that `got` holds `expected`, to 1e-12, printing both otherwise. */
function expectValues(what: string, got: unknown, expected: number | number[]) {
  const g = typeof got === 'number' ? [got] : Array.from(got as Float64Array);
  const e = typeof expected === 'number' ? [expected] : expected;
  const same = g.length === e.length && g.every((x, i) => Math.abs(x - e[i]) <= 1e-12);
  expect(same, `${what}: expected ${JSON.stringify(e)}, got ${JSON.stringify(got)}`).toBe(true);
}

const TABLE: [Kind, string, number | number[]][] = [
  ['number', '1,5', 1.5],
  ['number', '−0,25', -0.25],
  ['number', '√2/2', H],
  ['number', '1 000', 1000],
  ['number', '(1+√3)/2', (1 + Math.sqrt(3)) / 2],
  ['angle', '45°', Math.PI / 4],
  ['angle', '45', Math.PI / 4],
  ['angle', '45 deg', Math.PI / 4],
  ['angle', '45 degrés', Math.PI / 4],
  ['angle', '0,5 rad', 0.5],
  ['angle', 'π/4', Math.PI / 4],
  ['angle', '−3π/4', (-3 * Math.PI) / 4],
  ['vector', '(1 ; 2,5 ; −3)', [1, 2.5, -3]],
  ['vector', '1 ; 2,5 ; −3', [1, 2.5, -3]],
  ['vector', '[0,3536 ; −0,7071 ; 0,6124]', [0.3536, -0.7071, 0.6124]],
  ['vector', '(1,5 ; 2)', [1.5, 2]],
  ['vector', '(1 000 ; −2)', [1000, -2]],
  ['vector', '(√2/2 ; −√2/2 ; 0)', [H, -H, 0]],
  ['polar', '(2 ; 30°)', [2, deg(30)]],
  ['polar', '(2 ; 30)', [2, deg(30)]],
  ['polar', '(−5 ; −720°)', [-5, deg(-720)]],
  ['polar', '(1 ; π/2)', [1, Math.PI / 2]],
  ['spherical', '(2 ; 45 deg ; −30°)', [2, deg(45), deg(-30)]],
  ['euler', '(30 ; 45 ; 60)', [deg(30), deg(45), deg(60)]],
  ['euler', '(180° ; 45° ; 180°)', [Math.PI, deg(45), Math.PI]],
  ['euler', '(0,5 rad ; π/4 ; 0)', [0.5, Math.PI / 4, 0]],
  ['quaternion', '[0,8224 (0,4397 0,0223 0,3604)]', [0.8224, 0.4397, 0.0223, 0.3604]],
  ['quaternion', '[0,5 (0,5 −0,5 0,5)]', [0.5, 0.5, -0.5, 0.5]],
  ['quaternion', '[w ; x ; y ; z]'.replace('w', '1').replace('x', '0').replace('y', '0').replace('z', '0'), [1, 0, 0, 0]],
  ['quaternion', '[√2/2 ; 0 ; √2/2 ; 0]', [H, 0, H, 0]],
  ['quaternion', '√2/2 + √2/2 j', [H, 0, H, 0]],
  ['quaternion', 'k − 2 + i', [-2, 1, 0, 1]],
  ['quaternion', '−i', [0, -1, 0, 0]],
  ['quaternion', '0,5 − 0,5i − 0,5j + 0,5k', [0.5, -0.5, -0.5, 0.5]],
  ['matrix', '0 0 −1\n0 1 0\n1 0 0', [0, 0, -1, 0, 1, 0, 1, 0, 0]],
  ['matrix', '1 ; 0 ; 0 | 0 ; 1 ; 0 | 0 ; 0 ; 1', [1, 0, 0, 0, 1, 0, 0, 0, 1]],
  ['matrix', '[1 0 0 | 0 0 1 | 0 −1 0]', [1, 0, 0, 0, 0, 1, 0, -1, 0]],
  ['matrix', '√2/2 0 −√2/2\n0 1 0\n√2/2 0 √2/2\n', [H, 0, -H, 0, 1, 0, H, 0, H]],
];

describe('the answer parser reads French syntax', () => {
  it.each(TABLE)('%s %j', (kind, text, expected) => {
    expectValues(`${kind} ${JSON.stringify(text)}`, parseAnswer(kind, text, c), expected);
  });
  it('reads a bare angle in radians when told', () => {
    expectValues('angle 0,5 rad-default', parseAnswer('angle', '0,5', c, { unit: 'rad' }), 0.5);
    expectValues('polar rad-default', parseAnswer('polar', '(2 ; 0,5)', c, { unit: 'rad' }), [2, 0.5]);
  });
});

/** [kind, text, index of the character pointed at, words the message must contain] */
const ERRORS: [Kind, string, number, string][] = [
  ['vector', '(1, 2, 3)', 2, 'séparez les composantes par «\u00a0;\u00a0»'],
  ['vector', '(1,2)', 2, 'la virgule est le séparateur décimal'],
  ['vector', '(1 ; ; 2)', 5, 'il manque une composante'],
  ['vector', '(1 ; x)', 5, '«\u00a0x\u00a0» n’a pas de sens ici'],
  ['vector', '(2° ; 3)', 2, 'pas un angle en degrés'],
  ['number', '', 0, 'la réponse est vide'],
  ['number', '1,2,3', 3, 'qu’une seule virgule'],
  ['angle', '30° rad', 0, 'à la fois en degrés et en radians'],
  ['quaternion', '[1 (0 0)]', 7, 'un quaternion a quatre composantes'],
  ['quaternion', '1 + i + i', 6, 'apparaît deux fois'],
  ['quaternion', '[1, 0, 0, 0]', 2, 'la virgule est le séparateur décimal'],
  ['matrix', '1 0 0\n0 1 0', 11, 'trois lignes'],
  ['matrix', '1 0\n0 1 0\n0 0 1', 3, 'trois coefficients'],
  ['matrix', '1 0 0\n0 z 0\n0 0 1', 8, '«\u00a0z\u00a0» n’a pas de sens ici'],
];

describe('a malformed answer gets a French message that points at the character', () => {
  it.each(ERRORS)('%s %j', (kind, text, position, words) => {
    const r = parseAnswer(kind, text, c);
    expect(isParseFailure(r), `${JSON.stringify(text)} read as ${JSON.stringify(r)}`).toBe(true);
    const { error, position: at } = r as { error: string; position: number };
    expect(error, error).toMatch(/^Votre réponse /);
    expect(error, error).toContain(words);
    expect(at, `${JSON.stringify(text)}: ${error}`).toBe(position);
    expect(error, error).toContain(`(caractère ${position + 1})`);
  });
  it('says when the answer is too long, in French', () => {
    const r = parseAnswer('vector', '1 ; '.repeat(60), c) as { error: string };
    expect(r.error).toBe('Votre réponse est trop longue\u00a0: 240\u00a0caractères, au plus 200.');
  });
});

// the engine's seeded PRNG (web/exercises/rng.mjs): the same 100,000 texts on every run

const ALPHABET = [
  ...'0123456789',
  ...'0123456789',
  ...';;,,(()[]]||',
  '√',
  'π',
  '°',
  '−',
  '-',
  '+',
  '*',
  '/',
  '^',
  'i',
  'j',
  'k',
  ' ',
  ' ',
  ' ',
  '\n',
  '\u00a0',
  '\u202f',
  '\u200b',
  ...'abcdegrstxyzé',
  'deg',
  'rad',
  'pi',
  'sqrt',
  '😀',
  'Ω',
  '\u0301',
  '\t',
];

/** The shape of the core's French parse errors: « func : « text » ne se lit pas … (caractère n). » */
const FRENCH_PARSE_ERROR =
  /^parse(Number|Angle|Values)\u00a0: «\u00a0[\s\S]*\u00a0» ne se lit pas( comme un nombre)?\u00a0: .+ \(caractère \d+\)\.$/;

describe('the parser on 100,000 random texts', () => {
  it('returns a value or throws a French parse error, each call in less than 5 ms', () => {
    const random = mulberry32(20261214);
    const calls: [string, (t: string) => unknown][] = [
      ['parseNumber', (t) => core.parseNumber(t)],
      ['parseAngle', (t) => core.parseAngle(t, true)],
      ['parseValues list', (t) => core.parseValues(t, 1, 0b101)],
      ['parseValues quaternion', (t) => core.parseValues(t, 2, 0)],
      ['parseValues matrix', (t) => core.parseValues(t, 3, 0)],
    ];
    let max = 0;
    let slowest = '';
    let values = 0;
    let rawMax = 0;
    for (let n = 0; n < 100_000; n++) {
      const length = Math.floor(random() * 60);
      let text = '';
      for (let i = 0; i < length; i++) text += ALPHABET[Math.floor(random() * ALPHABET.length)];
      const [name, call] = calls[n % calls.length];
      let outcome: { value: unknown } | { error: unknown };
      const start = performance.now();
      try {
        outcome = { value: call(text) };
      } catch (e) {
        outcome = { error: e };
      }
      let t = performance.now() - start;
      rawMax = Math.max(rawMax, t);
      // a garbage collection or the scheduler of this shared machine (load 10 on 2 cores) can
      // stall any one call by tens of ms: a call of 1 ms or more is timed again, up to 20
      // times, and its best time is what the parser costs on that text (typically 0,03 ms)
      for (let retry = 0; retry < 20 && t >= 1; retry++) {
        const again = performance.now();
        try {
          call(text);
        } catch {}
        t = Math.min(t, performance.now() - again);
      }
      if (t > max) [max, slowest] = [t, `${name}(${JSON.stringify(text)})`];
      if ('value' in outcome) {
        const v = outcome.value;
        const finite = typeof v === 'number' ? Number.isFinite(v) : Array.from(v as Float64Array).every(Number.isFinite);
        expect(finite, `${name}(${JSON.stringify(text)}) = ${v}`).toBe(true);
        values++;
      } else {
        expect(outcome.error, `${name}(${JSON.stringify(text)}) threw a non-Error`).toBeInstanceOf(Error);
        const m = (outcome.error as Error).message;
        expect(m, `${name}(${JSON.stringify(text)}): ${m}`).toMatch(FRENCH_PARSE_ERROR);
      }
    }
    console.log(
      `fuzz: 100,000 texts, ${values} read as values; slowest call ${max.toFixed(3)} ms (${slowest}); ` +
        `slowest first try, stalls included, ${rawMax.toFixed(3)} ms`,
    );
    expect(max, `slowest call: ${slowest}`).toBeLessThan(5);
  });
});
