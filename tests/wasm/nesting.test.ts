// Nothing a text can do breaks the module: deeply nested parentheses (which overflowed the
// parser's recursion with an English RangeError, and broke the core after 8 such texts) give
// a French error, and the module keeps working.
import { beforeAll, describe, expect, it } from 'vitest';
import { loadCore } from './signatures';

const NBSP = '\u00a0';
let parse: (text: unknown, ...rest: unknown[]) => number;
let parseAngle: (text: unknown, degrees: unknown) => number;

beforeAll(async () => {
  const core = await loadCore();
  parse = core.fn('parseNumber') as typeof parse;
  parseAngle = core.fn('parseAngle') as typeof parseAngle;
});

/** The outcome of a call: its value, or the message of the Error it threw (with its class). */
function outcome(f: () => number): { value?: number; error?: string } {
  try {
    return { value: f() };
  } catch (e) {
    return { error: `${(e as Error).constructor.name}: ${(e as Error).message}` };
  }
}

const nested = (d: number) => `${'('.repeat(d)}1${')'.repeat(d)}`;

describe('deeply nested parentheses', () => {
  it.each([2_200, 5_000, 100_000])('%i levels give a French error, not a RangeError', (d) => {
    for (const f of [() => parse(nested(d)), () => parseAngle(nested(d), true), () => parse('('.repeat(d))]) {
      const r = outcome(f);
      expect(r.error, `expected a French error, got ${JSON.stringify(r)}`).toMatch(new RegExp(`^Error: parse(Number|Angle)${NBSP}: `));
    }
  });
  it('a few levels still read', () => {
    expect(parse(nested(20))).toBe(1);
  });
  it('the module keeps working after 50 such texts', () => {
    for (let i = 0; i < 50; i++) outcome(() => parse(nested(100_000)));
    expect(parse('1,5')).toBe(1.5);
    expect(parse(nested(20))).toBe(1);
  });
  it('every depth up to 120 reads as 1 or gives a French error', () => {
    for (let d = 1; d <= 120; d++) {
      const r = outcome(() => parse(nested(d)));
      if (r.error !== undefined) expect(r.error, `depth ${d}`).toMatch(new RegExp(`^Error: parseNumber${NBSP}: `));
      else expect(r.value, `depth ${d}`).toBe(1);
    }
  });
});
