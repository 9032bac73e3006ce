// The exercise « produit-de-quaternions » asks for the Hamilton product ab, which is one
// quaternion: ab is accepted, −ab (the same orientation) is refused and named as a sign error,
// ba is named as the wrong order. The products come from the core.
import { describe, expect, it } from 'vitest';
import { core } from '../../web/core/node.mjs';
import { GENERATORS, exercise, grade } from '../../web/exercises/engine.mjs';
import { txtQuat } from '../../web/exercises/tex.mjs';

const gen = GENERATORS.find((g) => g.id === 'produit-de-quaternions');
const SEEDS = 200;

describe('produit-de-quaternions', () => {
  it('is in the bank', () => {
    expect(gen?.id, 'générateur « produit-de-quaternions » introuvable').toBe('produit-de-quaternions');
  });

  it(`accepts ab and refuses −ab as a sign error, for ${SEEDS} seeds`, () => {
    const failures: string[] = [];
    for (let seed = 0; seed < SEEDS; seed++) {
      const ex = exercise(gen as never, seed, core as never);
      const ab = Float64Array.from(ex.expected as number[]);
      const right = grade(ex, txtQuat(ab), core as never);
      if (!right.correct) failures.push(`graine ${seed} : ab « ${txtQuat(ab)} » refusé (attendu : accepté) → ${right.reason}`);
      const minus = txtQuat(core.quatNegate(ab));
      const r = grade(ex, minus, core as never);
      if (r.correct || r.reason !== 'signe')
        failures.push(`graine ${seed} : −ab « ${minus} » → ${r.correct ? 'accepté' : r.reason} (attendu : refusé, signe)`);
      else if (!r.message.includes('−ab')) failures.push(`graine ${seed} : message « ${r.message} » (attendu : il nomme −ab)`);
    }
    expect(failures.slice(0, 5), `${failures.length} échecs`).toEqual([]);
  });

  it(`names ba as the wrong order, for ${SEEDS} seeds`, () => {
    const failures: string[] = [];
    for (let seed = 0; seed < SEEDS; seed++) {
      const ex = exercise(gen as never, seed, core as never);
      const ba = ex.mistakes.find((m) => m.reason === 'ordre');
      if (!ba) {
        failures.push(`graine ${seed} : pas d’erreur « ordre » (attendu : ba)`);
        continue;
      }
      const r = grade(ex, txtQuat(ba.value as number[]), core as never);
      if (r.correct || r.reason !== 'ordre') failures.push(`graine ${seed} : ba → ${r.correct ? 'accepté' : r.reason} (attendu : ordre)`);
    }
    expect(failures.slice(0, 5), `${failures.length} échecs`).toEqual([]);
  });
});
