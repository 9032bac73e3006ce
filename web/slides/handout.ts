// The handout page (web/pages/[chapter]/[lesson]/diapos/polycopie/): lays the slides out on A4
// pages and prints the widgets in the state the URL hash gives.
//
// The layout rule (A4 portrait; web/styles/handout.css holds the same sizes):
// - a page's printable area is 186 × 265 mm; under an 8 mm header, its rows share 257 mm cut
//   into six « sixths » (a row of u sixths is u × 43,5 mm − 4 mm of gap tall);
// - each slide takes the smallest row in which its notes fit whole: a third of the page
//   (2 sixths: the slide 116 mm wide on the left, its notes on the right), else half a page
//   (3 sixths, same columns), else a full page (the slide across the page, its notes under
//   it); notes longer than a full page shrink their type, down to 80 %, then go on over as
//   many full pages as they need (« notes (suite) »), cut between paragraphs only; a single
//   paragraph longer than a page (never met in a lesson) shrinks further, down to 60 %;
// - slides fill the pages in order: a page takes the next slide while its rows add up to at
//   most six sixths (three thirds, two halves, or a third and a half), else the slide opens a
//   new page. So a lesson without long notes prints three slides a page.
// A slide is never cut: its row has a fixed height within one page, and its content is scaled
// to its 16:9 frame when it is longer than the stage.
import type { Pool } from '../widgets/host';
import { decodeHash, parseState } from '../widgets/state.mjs';

/** Sixths of a page, by row kind. */
export const ROW_UNITS = { tiers: 2, moitie: 3, page: 6, suite: 6 } as const;
export type RowKind = keyof typeof ROW_UNITS;
const KINDS: RowKind[] = ['tiers', 'moitie', 'page'];
/** The smallest type, in percent, before notes go on over another page; and the last resort. */
const SHRINK_TO = 80;
const SHRINK_LAST = 60;
const PAGE_UNITS = 6;
/** The slide view's stage, in CSS pixels (the type of split.mjs's estimate: 24 px). */
const STAGE = { w: 1280, h: 720 };

/**
 * Packs rows (their sixths, in order) into pages: a page takes the next row while the total
 * stays within six sixths. Returns the rows of each page, as indices.
 */
export function packPages(units: number[]): number[][] {
  const pages: number[][] = [];
  let used = PAGE_UNITS;
  units.forEach((u, i) => {
    if (used + u > PAGE_UNITS) {
      pages.push([]);
      used = 0;
    }
    pages[pages.length - 1].push(i);
    used += u;
  });
  return pages;
}

/** Scales a slide's content down when it is longer than the stage, so nothing is cut. */
function fitStage(inner: HTMLElement): void {
  let f = 1;
  inner.style.width = '';
  inner.style.transform = '';
  for (let k = 0; k < 5; k++) {
    const h = inner.scrollHeight;
    if (h * f <= STAGE.h + 0.5) break;
    f = Math.min(f, STAGE.h / h) * 0.99;
    inner.style.width = `${STAGE.w / f}px`;
    inner.style.transform = `scale(${f})`;
  }
}

/** The slide's frame scaled to its column (its width changes with the row kind). */
function scaleThumb(slide: HTMLElement): void {
  const frame = slide.querySelector<HTMLElement>('.handout-frame')!;
  const stage = slide.querySelector<HTMLElement>('.handout-stage')!;
  stage.style.transform = `scale(${frame.clientWidth / STAGE.w})`;
}

const fits = (notes: HTMLElement) => notes.scrollHeight <= notes.clientHeight + 1;

/** Shrinks the type of notes that overflow, step by step, down to `min` percent. */
function shrink(notes: HTMLElement, min: number): void {
  for (let pct = 95; pct >= min && !fits(notes); pct -= 5) notes.style.fontSize = `${pct}%`;
}

/** The element whose children are the notes' paragraphs (inside the `:::notes` block). */
const paragraphsOf = (notes: HTMLElement) => notes.querySelector<HTMLElement>('.notes-orateur') ?? notes;

/**
 * A full page for the rest of a slide's notes: the paragraphs that do not fit in `notes` move
 * there, last first, until they do. Null when nothing has to move (or nothing can).
 */
function spill(slide: HTMLElement, notes: HTMLElement): HTMLElement | null {
  const from = paragraphsOf(notes);
  if (fits(notes) || from.children.length < 2) return null;
  const page = document.createElement('article');
  page.className = 'handout-slide handout-suite';
  page.dataset.n = slide.dataset.n;
  page.dataset.row = 'suite';
  const title = document.createElement('p');
  title.className = 'handout-suite-title';
  title.textContent = `Notes de la diapositive ${slide.dataset.n} (suite)`;
  const rest = document.createElement('div');
  rest.className = 'handout-notes';
  rest.style.fontSize = notes.style.fontSize;
  const to = from === notes ? rest : rest.appendChild(from.cloneNode(false) as HTMLElement);
  page.append(title, rest);
  slide.after(page);
  while (!fits(notes) && from.children.length > 1) to.prepend(from.lastElementChild!);
  return page;
}

/**
 * The smallest row kind in which the slide's notes fit; on a full page, notes that still
 * overflow are set smaller, then go on over further pages. Returns the slide's row and those
 * of its notes' pages.
 */
function chooseRow(slide: HTMLElement): RowKind[] {
  const notes = slide.querySelector<HTMLElement>('.handout-notes')!;
  for (const kind of KINDS) {
    slide.dataset.row = kind;
    scaleThumb(slide);
    if (fits(notes)) return [kind];
  }
  shrink(notes, SHRINK_TO);
  const rows: RowKind[] = ['page'];
  let last: HTMLElement = slide;
  let box = notes;
  for (let page = spill(last, box); page; page = spill(last, box)) {
    rows.push('suite');
    last = page;
    box = page.querySelector<HTMLElement>('.handout-notes')!;
  }
  shrink(box, SHRINK_LAST);
  return rows;
}

/** The sheets: one per printed page, each with its header, its rows in order. */
function buildSheets(container: HTMLElement, title: string, total: number): void {
  for (const s of container.querySelectorAll<HTMLElement>('.handout-stage-inner')) fitStage(s);
  const kinds = [...container.querySelectorAll<HTMLElement>('.handout-slide')].flatMap(chooseRow);
  // the slides and the pages their notes go on over, in order
  const slides = [...container.querySelectorAll<HTMLElement>('.handout-slide')];
  const pages = packPages(kinds.map((k) => ROW_UNITS[k]));
  const sheets = pages.map((rows, p) => {
    const sheet = document.createElement('section');
    sheet.className = 'handout-sheet';
    sheet.setAttribute('aria-label', `Page ${p + 1} sur ${pages.length}`);
    const head = document.createElement('p');
    head.className = 'handout-sheet-head';
    head.setAttribute('aria-hidden', 'true');
    const first = Number(slides[rows[0]].dataset.n);
    const last = Number(slides[rows[rows.length - 1]].dataset.n);
    const range = first === last ? `diapositive ${first}` : `diapositives ${first} à ${last}`;
    head.append(Object.assign(document.createElement('span'), { textContent: title }));
    head.append(Object.assign(document.createElement('span'), { textContent: `${range} sur ${total}` }));
    sheet.append(head, ...rows.map((i) => slides[i]));
    return sheet;
  });
  container.replaceChildren(...sheets);
  container.dataset.laidOut = '';
}

/** No WebGL on paper: the hosts draw their posters only. */
const NO_WEBGL: Pool = { acquire() {}, release() {} };

/** Two animation frames: the posters, redrawn at the next one, are in place after. */
const frames = () => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r())));

/** The page's notice line (screen only). */
function notice(root: HTMLElement, message: string): void {
  const el = root.querySelector<HTMLElement>('.handout-notice');
  if (!el) return;
  el.textContent = message;
  el.hidden = !message;
}

/**
 * The widgets in the state the hash gives (the lesson page's forms): each one's poster and
 * readouts redrawn by its model from the core. A bad part gets a French notice and the lesson's
 * starting state.
 */
async function applyStates(root: HTMLElement): Promise<void> {
  const target = decodeHash(location.hash);
  if (!target?.widgets.size) return;
  // the widget runtime only when a link gives a state (never three.js: there is no WebGL here)
  const [{ Host }, { entry }] = await Promise.all([import('../widgets/host'), import('../widgets/registry.mjs')]);
  const problems: string[] = [];
  const jobs: Promise<void>[] = [];
  const ids = new Set<string>();
  for (const figure of root.querySelectorAll<HTMLElement>('figure.widget[data-handout-widget]')) {
    const e = entry(figure.dataset.handoutWidget!);
    if (!e) continue;
    const id = figure.dataset.instance ?? e.id;
    ids.add(id);
    const params = target.widgets.get(id);
    if (!params) continue;
    let initial: Record<string, unknown> = {};
    try {
      initial = JSON.parse(figure.dataset.state ?? '{}');
    } catch {
      /* the build wrote it; defaults if it was damaged */
    }
    const start = parseState(e.model.fields, initial).state;
    const host = new Host(figure, id, e, start, NO_WEBGL);
    const { state, errors } = parseState(e.model.fields, params);
    if (target.malformed || errors.length) {
      problems.push(`«\u00a0${id}\u00a0» (${target.malformed ? 'lien mal formé' : errors.join('\u00a0; ')})`);
      continue;
    }
    const given = Object.fromEntries(Object.keys(params).map((k) => [k, state[k]]));
    jobs.push(
      host.start().then(
        () => host.replace({ ...start, ...given }, 'link'),
        () => void problems.push(`«\u00a0${id}\u00a0» (le moteur de calcul n’a pas pu se charger)`),
      ),
    );
  }
  for (const id of target.widgets.keys()) if (!ids.has(id)) problems.push(`«\u00a0${id.slice(0, 40)}\u00a0» (pas dans cette leçon)`);
  await Promise.all(jobs);
  await frames();
  if (problems.length)
    notice(
      root,
      `Le lien ne donne pas un état valide pour ${problems.join(', ')}\u00a0: ces figures sont imprimées dans leur état de départ.`,
    );
}

/** Brings the handout page alive: states from the hash, pages laid out, the « Imprimer » button. */
export async function setupHandout(): Promise<void> {
  const root = document.querySelector<HTMLElement>('[data-handout]');
  if (!root) return;
  const button = root.querySelector<HTMLButtonElement>('[data-handout-print]');
  if (button) {
    button.disabled = false;
    button.addEventListener('click', () => print());
  }
  const sheets = root.querySelector<HTMLElement>('[data-handout-sheets]')!;
  try {
    await applyStates(root);
  } finally {
    // the layout measures the posters, the readouts and the type (KaTeX's fonts) in their final state
    await document.fonts.ready;
    buildSheets(sheets, root.dataset.title ?? document.title, Number(root.dataset.total));
    addEventListener('hashchange', () => location.reload());
    root.dataset.ready = '';
  }
}
