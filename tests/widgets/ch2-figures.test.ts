// The chapter-2 figures whose look was reworked: the drift plot's two layouts (a phone's
// narrow one keeps its labels apart and inside the box), one superscript writer for frSci and
// the log scale's ticks, the faint rotation behind a sheared matrix, the lost-axis readout of
// blocage-cardan away from the lock, and deplacement-angulaire's A = B (no axis). Numbers from
// the core, here as in the widgets.
import { describe, expect, it } from 'vitest';
import { core } from '../../web/core/node.mjs';
import { frSci, superscript } from '../../web/format.mjs';
import blocage from '../../web/widgets/blocage-cardan.model.mjs';
import deplacement from '../../web/widgets/deplacement-angulaire.model.mjs';
import { figure } from '../../web/widgets/derive-matrices.model.mjs';
import { NARROW, spread, ticks, WIDE } from '../../web/widgets/drift-plot.mjs';
import matrices, { ghost, SHEAR } from '../../web/widgets/matrices.model.mjs';
import { defaults } from '../../web/widgets/state.mjs';
import type { Core, State } from '../../web/widgets/types';

const c = core as unknown as Core;
const NBSP = '\u00a0';

describe('drift-plot', () => {
  it('spreads the end labels by the gap, in their order, none under the floor', () => {
    const out = spread([1.5, 1.5, 4, 1.6], 0.62, 1.65);
    expect(out).toEqual([1.65, 2.27, 4, 2.89]);
  });

  it('the tick labels of the log scale are superscript powers of ten, as frSci writes them', () => {
    expect(ticks(1000).y.map((t) => t.text)).toEqual(['1', '10⁻⁴', '10⁻⁸', '10⁻¹²', '10⁻¹⁶']);
    expect(superscript(-16)).toBe('⁻¹⁶');
    expect(frSci(0.0123, 1)).toBe(`1,2${NBSP}×${NBSP}10⁻²`);
  });

  it.each([
    ['wide', WIDE],
    ['narrow', NARROW],
  ] as const)('the %s layout keeps the curves in the plot, the frames and the end labels inside the box', (_, layout) => {
    const state = { n: 3, angle: 1, k: '100', mesure: 'forme' } as const;
    const fig = figure(state, c, layout);
    const { plot, box } = layout;
    for (const curve of fig.curves)
      for (const [x, y] of curve.points) {
        expect(x, `${curve.key}: x in the plot`).toBeGreaterThanOrEqual(plot.x0 - 1e-9);
        expect(x).toBeLessThanOrEqual(plot.x1 + 1e-9);
        expect(y, `${curve.key}: y in the plot`).toBeGreaterThanOrEqual(plot.y0 - 1e-9);
        expect(y).toBeLessThanOrEqual(plot.y1 + 1e-9);
      }
    const ys = fig.tags.map((t) => t.at[1]).sort((a, b) => a - b);
    for (let i = 1; i < ys.length; i++) expect(ys[i] - ys[i - 1], 'end labels a gap apart').toBeGreaterThanOrEqual(layout.gap - 1e-9);
    expect(ys[0] + 0.15, 'the lowest end label clear of the x axis').toBeGreaterThanOrEqual(plot.y0 + 0.15 - 1e-9);
    for (const f of fig.frames)
      for (const p of [f.o, f.x, f.xy, f.y]) {
        expect(p[0], `${f.name} inside the box`).toBeGreaterThanOrEqual(0);
        expect(p[0]).toBeLessThanOrEqual(box.w);
        expect(p[1] + 0.6, `${f.name} and its y′ label under the top`).toBeLessThanOrEqual(box.h);
      }
  });

  it('the narrow layout puts the frames above the plot, side by side, apart', () => {
    const fig = figure({ n: 3, angle: 1, k: '0', mesure: 'forme' }, c, NARROW);
    const [a, b] = fig.frames;
    expect(a.o[1], 'above the plot and its title').toBeGreaterThan(NARROW.plot.y1 + 1);
    expect(Math.max(a.x[0], a.xy[0]), 'the first frame ends before the second').toBeLessThan(b.y[0] - 0.5);
  });
});

describe('matrices', () => {
  const start = defaults(matrices.fields) as State & { M: number[] };
  const sheared = { ...start, M: start.M.map((v, i) => (i === 3 ? v + SHEAR : v)) };

  it('no faint rotation behind a rotation, nor behind a matrix already repaired', () => {
    expect(ghost(start as never, c)).toBeNull();
    expect(ghost({ ...sheared, gs: true } as never, c)).toBeNull();
  });

  it('behind the sheared matrix, the rotation Gram-Schmidt makes of it (the core’s), or the identity after the transpose', () => {
    expect(Array.from(ghost(sheared as never, c)!)).toEqual(Array.from(c.orthonormalize(new Float64Array(sheared.M))));
    const back = ghost({ ...sheared, apres: 'transposee' } as never, c)!;
    const I = [1, 0, 0, 0, 1, 0, 0, 0, 1];
    back.forEach((v, i) => expect(Math.abs(v - I[i]), `entry ${i}`).toBeLessThan(1e-12));
  });

  it('a matrix Gram-Schmidt cannot repair (a zero row) gets no faint plane, and no error', () => {
    expect(ghost({ ...start, M: [0, 0, 0, 0, 0, 0, 0, 0, 1] } as never, c)).toBeNull();
  });

  it('the shear button adds SHEAR to m₂₁ and says so in French', () => {
    const action = matrices.actions!.find((a) => a.id === 'cisailler') as { label: string; patch(s: State, core: Core): State };
    expect(action.label).toBe(`Cisailler${NBSP}: ajouter 0,8 à m₂₁`);
    expect((action.patch(start, c).M as number[])[3]).toBeCloseTo(start.M[3] + SHEAR, 9);
  });
});

describe('blocage-cardan', () => {
  const perdu = (s: State) => blocage.readouts(s as never, c).find((r) => r.key === 'perdu')!;
  const base = { h: 30, p: 40, b: 20, h2: 0, p2: 0, b2: 0 };

  it('away from the lock, the lost-axis readout says in French that no axis is lost', () => {
    const r = perdu(base);
    expect(r.label).toBe('Axe perdu, à gauche');
    expect(r.text).toBe('aucun (tangage à 40°, pas à ±90°)');
    expect(perdu({ ...base, p: 89 }).text).toBe('aucun (tangage à 89°, pas à ±90°)');
  });

  it('at the lock, the triple a turn about the lost axis asks for, and its jump', () => {
    const r = perdu({ ...base, h: 45, p: 90, b: 0 });
    expect(r.label).toBe('10° autour de l’axe perdu demandent, à gauche');
    expect(r.text).toBe(`(135°${NBSP}; 80°${NBSP}; 90°), un saut de 90°`);
  });
});

describe('deplacement-angulaire', () => {
  it('A = B has no axis, for every orientation on a grid of 15° steps (the core’s difference is the identity)', () => {
    const wrong: string[] = [];
    for (let h = -180; h <= 180; h += 15)
      for (let p = -90; p <= 90; p += 15)
        for (let b = -180; b <= 180; b += 15) {
          const s = { ha: h, pa: p, ba: b, hb: h, pb: p, bb: b, t: 0.3 };
          const text = deplacement.readouts(s as never, c).find((r) => r.key === 'axe')!.text!;
          if (!text.startsWith('aucun')) wrong.push(`(${h}, ${p}, ${b}): ${text}`);
        }
    expect(wrong, 'states whose axis is not « aucun »').toEqual([]);
  });
});
