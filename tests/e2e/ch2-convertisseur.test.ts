// Lesson 20 of chapter 2 (convertisseur) and its widget, the rotation lab, on one page of the
// built site: the view draws with WebGL; keyboard changes and typed French values give the core's
// numbers, computed here through the bindings and formatted with web/format.mjs; refused entries
// (a matrix that is not a rotation, the zero quaternion, the zero axis, an ambiguous paste) say
// why in French and change nothing; the URL hash restores a state; the three lines of code are
// the core's numbers; 1,000 seeded orientations (poles, half turns, q and −q among them) typed in
// turn into each representation come back through every other one as the core says; no console
// error and no axe violation in the figures, after the interactions, in the light and dark themes (the whole page: pages.test.ts).
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { fr, frDeg, frQuat } from '../../web/format.mjs';
import { core } from '../helpers/core';
import type { Watch } from './browser';
import { expectDrawn, expectFiguresAccessible, useLessonPage } from './lesson';

const URL_PATH = '/chapitre-2/convertisseur/';
const ID = 'convertisseur';

let page: Page;
let w: Watch;
useLessonPage(URL_PATH, [ID], (l) => {
  ({ page, w } = l);
});

const fig = () => page.locator(`figure[data-instance="${ID}"]`);
const text = (key: string) => fig().locator(`[data-key="${key}"]`).textContent();
const cells = (key: string) => fig().locator(`[data-key="${key}"] td`).allTextContents();
const hash = (h: string) => page.evaluate((v) => (location.hash = v), h);
const rad = (d: number) => core.radians(d);
const six = (q: ArrayLike<number>) => new Float64Array(Array.from(q, (x) => Math.round(x * 1e6) / 1e6 + 0));
/** The unit quaternion the lab keeps for an exact one: 6 decimals (what a link keeps), normalized. */
const kept = (q: ArrayLike<number>) => core.quatNormalize(six(q));
const f4 = (x: number) => fr(x, 4, { fixed: true });
const deg2 = (x: number) => frDeg(x, 2);

/** What the lab shows for the unit quaternion q, from the core. */
function expected(q: Float64Array) {
  const e = core.quaternionToEuler(q);
  const pole = Math.abs(e[1]) === Math.PI / 2;
  return {
    q: frQuat(q, 4, { fixed: true }),
    M: Array.from(core.quaternionToMatrix(q), f4),
    euler: `(${Array.from(e, (x) => deg2(core.degrees(x))).join('\u00a0; ')})${pole ? '\u00a0: un pôle' : ''}`,
  };
}
async function shown() {
  const euler = (await text('euler'))!;
  return { q: await text('q'), M: await cells('M'), euler: euler.replace(/, p = .*$/, '') };
}
/** Writes the first cells of a field without sending them a change. */
const setCells = (field: string, values: string[]) =>
  fig()
    .locator(`input[data-field="${field}"]`)
    .evaluateAll((els, vs) => vs.forEach((v, i) => ((els[i] as HTMLInputElement).value = v)), values);
const atEuler = (h: number, p: number, b: number) => kept(core.eulerToQuaternion(rad(h), rad(p), rad(b)));

describe('convertisseur', () => {
  it('draws with WebGL: ink and many colours, the poster hidden', async () => {
    await expectDrawn(page, ID);
  });

  it('starts at (30° ; 45° ; 60°): q, M and the canonical angles are the core’s', async () => {
    expect(await shown()).toEqual(expected(atEuler(30, 45, 60)));
  });

  it('ArrowRight on the first angle, End on the second (a pole), Home on the third: the core’s values', async () => {
    const slider = (k: string) => fig().locator(`input[type="range"][data-field="${k}"]`);
    await slider('a1').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(shown).toEqual(expected(atEuler(31, 45, 60)));
    expect(await slider('a1').getAttribute('aria-valuetext')).toBe('31 degrés');
    await slider('a2').focus();
    await page.keyboard.press('End');
    // the slider goes to 180°: pitch 180° is the canonical (−149° ; 0° ; −120°)
    await expect.poll(shown).toEqual(expected(atEuler(31, 180, 60)));
    await slider('a2').fill('90');
    await expect.poll(shown).toEqual(expected(atEuler(31, 90, 60)));
    expect(await text('euler')).toContain('un pôle');
    await slider('a3').focus();
    await page.keyboard.press('Home');
    await expect.poll(shown).toEqual(expected(atEuler(31, 90, -180)));
    // the other representations follow: the matrix fields hold the core's M
    const M = core.quaternionToMatrix(core.eulerToQuaternion(rad(31), rad(90), rad(-180)));
    const typed = await fig()
      .locator('input[data-field="M"]')
      .evaluateAll((els) => els.map((e) => (e as HTMLInputElement).value));
    expect(typed).toEqual(Array.from(M, (m) => fr(Math.round(m * 1e6) / 1e6 + 0, 4)));
  });

  it('a typed French quaternion is read and normalized; the zero quaternion is refused and changes nothing', async () => {
    await hash(`#${ID}?systeme=cours&q=1,0,0,0&a1=0&a2=0&a3=0&M=1,0,0,0,1,0,0,0,1&aa=1,0,0,0&coller=`);
    await expect.poll(shown).toEqual(expected(new Float64Array([1, 0, 0, 0])));
    const q = fig().locator('input[data-field="q"]');
    await q.nth(0).fill('√2/2');
    await q.nth(2).fill('−√2/2');
    await q.nth(2).press('Enter');
    const half = Math.SQRT1_2;
    await expect.poll(shown).toEqual(expected(kept([half, 0, -half, 0])));
    const before = await shown();
    // the four cells typed at once (moving from cell to cell would send each a change)
    await setCells('q', ['0', '0', '0', '0']);
    await q.nth(3).press('Enter');
    await expect.poll(() => fig().locator('[data-error="q"]').textContent()).toContain('quaternion nul');
    expect(await shown()).toEqual(before);
    expect(await q.nth(3).inputValue(), 'the reader’s text stays').toBe('0');
  });

  it('refuses a matrix that is not a rotation and a zero axis, in French, keeping the orientation', async () => {
    const before = await shown();
    const m = fig().locator('input[data-field="M"]').first();
    await m.fill('0,5');
    await m.press('Enter');
    await expect.poll(() => fig().locator('[data-error="M"]').textContent()).toContain('n’est pas une rotation');
    expect(await shown()).toEqual(before);
    const aa = fig().locator('input[data-field="aa"]');
    await setCells('aa', ['0', '0', '0']);
    await aa.nth(2).press('Enter');
    await expect.poll(() => fig().locator('[data-error="aa"]').textContent()).toContain('n’a pas de direction');
    expect(await shown()).toEqual(before);
  });

  it('a paste is read by the core: « 1,2,3 » and a mirror are refused, a quarter turn is applied', async () => {
    const before = await shown();
    const paste = fig().locator('input[data-field="coller"]');
    await paste.fill('1,2,3');
    await paste.press('Enter');
    await expect.poll(() => text('collage')).toContain('la virgule est le séparateur décimal');
    expect(await shown()).toEqual(before);
    await paste.fill('1 ; 0 ; 0 | 0 ; 1 ; 0 | 0 ; 0 ; −1');
    await paste.press('Enter');
    await expect.poll(() => text('collage')).toContain('déterminant');
    expect(await shown()).toEqual(before);
    await paste.fill('0 ; 0 ; 1 | 0 ; 1 ; 0 | −1 ; 0 ; 0');
    await paste.press('Enter');
    const quarter = kept(core.matrixToQuaternion(core.orthonormalize(new Float64Array([0, 0, 1, 0, 1, 0, -1, 0, 0]))));
    await expect.poll(shown).toEqual(expected(quarter));
    expect(await text('collage')).toContain('Matrice lue et appliquée');
  });

  it('choosing three.js (keyboard) rewrites the three angles in its convention; the orientation stays', async () => {
    await hash(`#${ID}?systeme=cours&a1=30&a2=45&a3=60&q=${Array.from(six(core.eulerToQuaternion(rad(30), rad(45), rad(60)))).join(',')}`);
    const q = atEuler(30, 45, 60);
    await expect.poll(shown).toEqual(expected(q));
    await fig().locator('input[data-field="systeme"][value="cours"]').focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => fig().locator('input[data-field="systeme"][value="threejs"]').isChecked()).toBe(true);
    expect(await shown()).toEqual(expected(q));
    // three.js, order YXZ (the default), right-handed y up: the core's matrixToEulerOrder
    const angles = core.matrixToEulerOrder(core.quaternionToMatrix(q), 2, 1);
    const entries = ['a1', 'a2', 'a3'].map((k) => fig().locator(`input[type="text"][data-field="${k}"]`).inputValue());
    expect(await Promise.all(entries)).toEqual(Array.from(angles, (a) => `${fr(Number(core.degrees(a).toFixed(1)), 2)}°`));
  });

  it('the code lines are the core’s numbers with a decimal point; a copy button reports in French', async () => {
    const q = atEuler(30, 45, 60);
    const code = (v: ArrayLike<number>, suffix = '') => Array.from(v, (x) => x.toFixed(6) + suffix).join(', ');
    expect(await text('code-three')).toBe(`object.quaternion.set(${code(core.toThreeQuaternion(q))});`);
    const e = core.toThreeMatrix(core.quaternionToMatrix(q));
    expect(await text('code-glam')).toBe(
      `let q = Quat::from_xyzw(${code(core.toThreeQuaternion(q))}); let m = Mat3::from_cols_array(&[${code([0, 1, 2, 4, 5, 6, 8, 9, 10].map((i) => e[i]))}]);`,
    );
    expect(await text('code-unity')).toContain(`new Quaternion(${code([q[1], q[2], q[3], q[0]], 'f')})`);
    await fig().locator('button[data-action="copier-unity"]').click();
    await expect
      .poll(() => fig().locator('.widget-status').textContent())
      .toMatch(/^Copié\u00a0: le code Unity|presse-papiers est refusé.*new Quaternion\(/);
  });

  it('restores a state from the URL hash: a half turn about y', async () => {
    await hash(`#${ID}?q=0,0,1,0&systeme=cours&a1=180&a2=0&a3=0`);
    await expect.poll(shown).toEqual(expected(new Float64Array([0, 0, 1, 0])));
  });

  it('round-trips 1,000 seeded orientations typed into each representation through every other one', async () => {
    await hash(`#${ID}?systeme=cours&ordre=YXZ`);
    await expect.poll(() => fig().locator('input[data-field="systeme"][value="cours"]').isChecked()).toBe(true);
    const cases = orientations(1000);
    const typed = cases.map((q, i) => ({ kind: KINDS[i % 4], texts: typedTexts(KINDS[i % 4], q) }));
    const results = await page.evaluate((list) => {
      const root = document.querySelector('figure[data-instance="convertisseur"]')!;
      const inputs = (f: string) => [...root.querySelectorAll<HTMLInputElement>(`input[type="text"][data-field="${f}"]`)];
      const values = (f: string) => inputs(f).map((i) => i.value);
      const read = (k: string) => root.querySelector(`[data-key="${k}"]`)!.textContent!;
      return list.map(({ kind, texts }) => {
        const fields = kind === 'euler' ? ['a1', 'a2', 'a3'] : [kind];
        // one field after the other, as a reader types them: the Euler angles are three fields
        // (each change shows the state in every control), the others one field of cells
        let k = 0;
        for (const f of fields) {
          const cells = inputs(f);
          for (const c of cells) c.value = texts[k++];
          cells.at(-1)!.dispatchEvent(new Event('change'));
        }
        const errors = fields.map((f) => root.querySelector(`[data-error="${f}"]`)!.textContent).filter(Boolean);
        return {
          errors,
          q: values('q'),
          M: values('M'),
          aa: values('aa'),
          e: ['a1', 'a2', 'a3'].map((f) => values(f)[0]),
          qShown: read('q'),
          MShown: [...root.querySelectorAll('[data-key="M"] td')].map((td) => td.textContent!),
          euler: read('euler'),
        };
      });
    }, typed);
    let worst = 0;
    results.forEach((r, i) => {
      const truth = sourceQuaternion(typed[i].kind, typed[i].texts);
      const where = `orientation ${i} typed as ${typed[i].kind} ${JSON.stringify(typed[i].texts)}`;
      expect(r.errors, where).toEqual([]);
      const gaps = {
        qField: core.quatAngle(truth, core.quatNormalize(new Float64Array(r.q.map(num)))),
        MField: core.quatAngle(truth, core.matrixToQuaternion(core.orthonormalize(new Float64Array(r.M.map(num))))),
        aaField: core.quatAngle(truth, core.quatFromAxisAngle(new Float64Array(r.aa.slice(0, 3).map(num)), rad(num(r.aa[3])))),
        eField: core.quatAngle(truth, core.eulerToQuaternion(...(r.e.map((x) => rad(num(x))) as [number, number, number]))),
        qShown: core.quatAngle(truth, core.quatNormalize(new Float64Array(numbers(r.qShown)))),
        euler: core.quatAngle(truth, core.eulerToQuaternion(...(numbers(r.euler).slice(0, 3).map(rad) as [number, number, number]))),
      };
      // the matrix shown is the core's quaternionToMatrix of the lab's q, within its 4 decimals
      const M = core.quaternionToMatrix(truth);
      const cellGap = Math.max(...r.MShown.map((c, k) => Math.abs(num(c) - M[k])));
      expect(cellGap, `${where}: matrix shown`).toBeLessThan(6e-5);
      // display precision: 4 decimals (a component, a cell) or 0,1° (an Euler field) turn by < 2·10⁻³ rad
      // the Euler fields a reader did not type are carried to 0,1° (three angles: < 3·10⁻³ rad)
      for (const [k, g] of Object.entries(gaps)) expect(g, `${where}: ${k}`).toBeLessThan(k === 'eField' ? 3e-3 : 2e-3);
      worst = Math.max(worst, ...Object.values(gaps));
    });
    expect(worst, 'the largest gap over 1,000 orientations, radians').toBeLessThan(3e-3);
  }, 60_000);
});

describe('the page', () => {
  it('has no console error, and no axe violation in its figures, in the light and dark themes', async () => {
    expect(w.errors).toEqual([]);
    await expectFiguresAccessible(page);
  });
});

// ——— the 1,000 orientations ———

const KINDS = ['q', 'M', 'aa', 'euler'] as const;
type Kind = (typeof KINDS)[number];

/** A French number as the page writes it, read back. */
function num(s: string): number {
  return Number(
    s
      .replace(/\u2212/g, '-')
      .replace(/[°\s\u00a0]/g, '')
      .replace(',', '.'),
  );
}
/** Every number of a readout (« [0,8224 (0,4397 …)] », « (30° ; 45° ; 60°) »). */
function numbers(s: string): number[] {
  return (s.match(/[−-]?\d+(?:,\d+)?/g) ?? []).map(num);
}

/** A seeded generator (mulberry32). */
function random(seed: number) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** n unit quaternions: random ones, poles (p = ±90°), half turns, and −q of the one before. */
function orientations(n: number): Float64Array[] {
  const g = random(2026);
  const out: Float64Array[] = [];
  for (let i = 0; i < n; i++) {
    const pick = i % 10;
    if (pick === 0) out.push(core.eulerToQuaternion(rad(360 * g() - 180), rad(g() < 0.5 ? 90 : -90), rad(360 * g() - 180)));
    else if (pick === 1) out.push(core.quatFromAxisAngle(new Float64Array([g() - 0.5, g() - 0.5, g() - 0.5]), Math.PI));
    else if (pick === 2 && i > 0) out.push(core.quatNegate(out[i - 1]));
    else out.push(core.quatNormalize(new Float64Array([g() - 0.5, g() - 0.5, g() - 0.5, g() - 0.5])));
  }
  return out;
}

/** What a reader types for q in one representation, the French way (6 decimals, degrees). */
function typedTexts(kind: Kind, q: Float64Array): string[] {
  if (kind === 'q') return Array.from(q, (x) => fr(x, 6));
  if (kind === 'M') return Array.from(core.quaternionToMatrix(q), (x) => fr(x, 6));
  if (kind === 'aa') {
    const a = core.quatToAxisAngle(q);
    return [fr(a[0], 6), fr(a[1], 6), fr(a[2], 6), `${fr(core.degrees(a[3]), 4)}°`];
  }
  return Array.from(core.quaternionToEuler(q), (x) => `${fr(core.degrees(x), 4)}°`);
}

/** The orientation the typed texts stand for, from the core. */
function sourceQuaternion(kind: Kind, texts: string[]): Float64Array {
  const x = texts.map(num);
  if (kind === 'q') return core.quatNormalize(new Float64Array(x));
  if (kind === 'M') return core.matrixToQuaternion(core.orthonormalize(new Float64Array(x)));
  if (kind === 'aa') return core.quatFromAxisAngle(new Float64Array(x.slice(0, 3)), rad(x[3]));
  return core.eulerToQuaternion(rad(x[0]), rad(x[1]), rad(x[2]));
}
