// The exercises in the browser: each card written by the build comes alive once the core is
// loaded. The student types an answer (or sets a widget), sees it read back typeset before
// grading, checks it, gets right or wrong with the reason and the tolerance, hints and the
// worked solution on demand, and the answer and the expected one drawn side by side in the
// matching widget's 3D view. « Un autre exercice du même type » draws a new seed (KaTeX's
// JavaScript is then loaded, once, from the site itself); the seed is in the URL,
// `#<generateur>?graine=<n>`. Every graded answer is recorded in the progress (localStorage).
import { loadCore, type Core } from '../core/index';
import type { Host } from '../widgets/host';
import { echoTeX, REASONS as GRADER_REASONS, isParseFailure, parseAnswer } from './answers.mjs';
import { MISTAKES as REASONS } from './mistakes.mjs';
import { type Exercise, exercise, generator, grade } from './engine.mjs';
import { KATEX_OPTIONS, cardIds, cardParts, type Katex, typo } from './render.mjs';
import { freshSeed } from './rng.mjs';
import { watchFormulas } from '../scripts/scrollable';
import { load, record, type Progress } from './progress.mjs';
import { browserStore, onSavedElsewhere, showProgress } from './progress-ui';
import { seedFromHash } from './seed-link';

let katexLoading: Promise<Katex> | null = null;
/** KaTeX's JavaScript, loaded on the first need (a new exercise, an answer to read back). */
const katex = () => (katexLoading ??= import('katex').then((m) => m.default as unknown as Katex));

/** The parse failures: not an answer, so not an attempt. */
const UNREAD = new Set(['syntaxe', 'forme']);

/**
 * Markup built by the site (render.mjs, KaTeX's output for the core's numbers), as nodes:
 * parsed, never assigned through innerHTML; the student's text never goes through it.
 */
function nodesOf(html: string): Node[] {
  const doc = new DOMParser().parseFromString(`<body>${html}</body>`, 'text/html');
  return [...doc.body.childNodes].map((n) => document.importNode(n, true));
}

const widgets = () => (globalThis as { maths3dWidgets?: Map<string, Host> }).maths3dWidgets;

/** The host of a quiz figure, once the widget runtime has made it (it starts with the page). */
async function hostOf(figure: Element | null): Promise<Host | undefined> {
  const id = (figure as HTMLElement | null)?.dataset.instance;
  if (!id) return undefined;
  for (let i = 0; i < 100; i++) {
    const h = widgets()?.get(id);
    if (h) return h;
    await new Promise((r) => setTimeout(r, 100));
  }
  return undefined;
}

/** The kind of answer the parser reads for an exercise (an orientation: its form). */
const parseKind = (ex: Exercise) =>
  (ex.kind === 'orientation' ? (ex.options.form as string) : ex.options.quaternion ? 'quaternion' : ex.kind) as Parameters<
    typeof parseAnswer
  >[0];

/** The student's parsed answer, or the parser's French message and the character it stopped at. */
function readAnswer(ex: Exercise, text: string, core: Core): { value: number | Float64Array } | { error: string; at?: number } {
  const v = parseAnswer(parseKind(ex), text, core, { unit: ex.options.unit ?? 'deg' });
  if (isParseFailure(v)) {
    const f = v as { error: string; position: number };
    return { error: f.error, at: f.position };
  }
  return { value: v as number | Float64Array };
}

/** The orientation of a parsed answer as a unit quaternion [w, x, y, z], through the core; null if it is none. */
function asQuaternion(ex: Exercise, value: number | Float64Array, core: Core): Float64Array | null {
  if (typeof value === 'number') return null;
  try {
    switch (ex.options.form) {
      case 'euler':
        return value.length === 3 ? core.eulerToQuaternion(value[0], value[1], value[2]) : null;
      case 'matrix':
        // typed entries are rounded: the nearest rotation (the core's orthonormalization)
        return value.length === 9 ? core.matrixToQuaternion(core.orthonormalize(value)) : null;
      default:
        return value.length === 4 ? core.quatNormalize(value) : null;
    }
  } catch {
    return null;
  }
}

class Card {
  ex!: Exercise;
  private readonly form: HTMLFormElement;
  private readonly input: HTMLInputElement | HTMLTextAreaElement | null;
  private readonly echo: HTMLElement | null;
  private readonly feedback: HTMLElement;
  private readonly slot: HTMLElement;
  private interactive?: Host;
  private echoTimer = 0;

  constructor(
    readonly el: HTMLElement,
    readonly core: Core,
    private readonly quiz: Quiz,
  ) {
    const ids = cardIds(el.dataset.generateur!);
    this.form = el.querySelector('form')!;
    this.input = el.querySelector<HTMLInputElement | HTMLTextAreaElement>(`#${ids.input}`);
    this.echo = el.querySelector<HTMLElement>(`#${ids.echo}`);
    this.feedback = el.querySelector('.exercise-feedback')!;
    this.slot = el.querySelector('.exercise-compare-slot')!;
    this.ex = exercise(generator(el.dataset.generateur!)!, Number(el.dataset.graine), core);
    this.bind();
  }

  private bind(): void {
    this.form.addEventListener('submit', (e) => {
      e.preventDefault();
      void this.check();
    });
    this.el.querySelector('.exercise-next')!.addEventListener('click', () => void this.another());
    // a matrix's text area: Entrée starts a new row, Ctrl+Entrée (or ⌘+Entrée) checks
    this.input?.addEventListener('keydown', (e: Event) => {
      if (!(e instanceof KeyboardEvent)) return;
      if (this.input instanceof HTMLTextAreaElement && e.key === 'Enter' && (e.ctrlKey || e.metaKey)) {
        e.preventDefault();
        this.form.requestSubmit();
      }
    });
    this.input?.addEventListener('input', () => {
      clearTimeout(this.echoTimer);
      this.echoTimer = window.setTimeout(() => void this.readBack(), 150);
    });
    for (const key of this.el.querySelectorAll<HTMLButtonElement>('[data-insert]')) {
      key.addEventListener('click', () => this.insert(key.dataset.insert!));
    }
    const fig = this.el.querySelector('.exercise-interactive figure');
    if (fig) {
      void hostOf(fig).then((h) => {
        this.interactive = h;
        // read back what the student sets (not the starting state: KaTeX loads on a first need)
        h?.subscribe((c) => {
          if (c.origin === 'user' || c.origin === 'reset') void this.readBack();
          else this.echo?.replaceChildren();
        });
      });
    }
    for (const c of this.el.querySelectorAll<HTMLInputElement | HTMLButtonElement | HTMLTextAreaElement>('input, button, textarea'))
      c.disabled = false;
  }

  /** Inserts a symbol of the key row at the caret (replacing a selection), and keeps the focus. */
  private insert(symbol: string): void {
    if (!this.input) return;
    const start = this.input.selectionStart ?? this.input.value.length;
    const end = this.input.selectionEnd ?? start;
    this.input.setRangeText(symbol, start, end, 'end');
    this.input.focus();
    this.input.dispatchEvent(new Event('input'));
  }

  /** The answer as it stands: the text typed, the widget's state, or the option chosen. */
  private answerText(): string {
    if (this.ex.kind === 'choice') return this.el.querySelector<HTMLInputElement>('input[type="radio"]:checked')?.value ?? '';
    if (this.ex.interactive && this.interactive) return this.ex.interactive.text(this.interactive.state as Record<string, number>);
    return this.input?.value ?? '';
  }

  /** Shows the answer read back, typeset, before any grading; or where it cannot be read. */
  private async readBack(): Promise<void> {
    if (!this.echo) return;
    const text = this.answerText();
    if (!text.trim()) {
      this.echo.replaceChildren();
      return;
    }
    const read = readAnswer(this.ex, text, this.core);
    if ('error' in read) {
      this.echo.replaceChildren(this.pointAt(text, read.at), document.createTextNode(` ${typo(read.error)}`));
      this.echo.dataset.state = 'erreur';
      return;
    }
    const k = await katex();
    const label = document.createElement('span');
    label.textContent = typo('Lu : ');
    const math = document.createElement('span');
    try {
      // KaTeX's output for the core's numbers (escaped by KaTeX), never the student's raw text
      math.replaceChildren(...nodesOf(k.renderToString(echoTeX(parseKind(this.ex), read.value, this.core), KATEX_OPTIONS)));
    } catch {
      math.textContent = text;
    }
    this.echo.replaceChildren(label, math);
    this.echo.dataset.state = 'lu';
  }

  /** The typed text with the character where reading stopped marked (and said, for screen readers). */
  private pointAt(text: string, at: number | undefined): Node {
    const code = document.createElement('code');
    // the parser counts code points
    const chars = [...text];
    if (at === undefined || at < 0 || at > chars.length) {
      code.textContent = text;
      return code;
    }
    const mark = document.createElement('mark');
    mark.textContent = chars[at] ?? '␣';
    code.append(chars.slice(0, at).join(''), mark, chars.slice(at + 1).join(''));
    const where = document.createElement('span');
    where.className = 'visually-hidden';
    where.textContent = ` (caractère ${at + 1})`;
    const frag = document.createDocumentFragment();
    frag.append(code, where);
    return frag;
  }

  private async check(): Promise<void> {
    const text = this.answerText();
    if (!text.trim()) {
      this.say('vide', 'Écrivez d’abord une réponse.', null);
      this.input?.focus();
      return;
    }
    const result = grade(this.ex, text, this.core);
    const unread = !result.correct && UNREAD.has(result.reason);
    if (unread) {
      await this.readBack();
      // a text that does not read: the read-back under the field already says why and where
      const shown = result.reason === 'syntaxe' && this.echo?.dataset.state === 'erreur';
      this.say(
        result.reason,
        shown ? 'Réponse illisible, non comptée (la raison est indiquée sous le champ).' : `Réponse non comptée. ${result.message}`,
        null,
      );
      this.input?.focus();
      return;
    }
    const name = REASONS[result.reason] ?? (result.reason === 'faux' ? '' : (GRADER_REASONS as Record<string, string>)[result.reason]);
    // the grader's right message starts with « Juste »; a wrong one gets the verdict and the reason first
    const verdict = result.correct ? '' : `Pas juste${name ? ` (erreur reconnue : ${name})` : ''}. `;
    const counted = this.quiz.recorded(this.ex.id, this.ex.seed, result.correct);
    const practice = counted
      ? ''
      : ' Cet exercice est déjà compté dans votre progression (sa première réponse)\u00a0: tirez-en un autre pour un nouvel essai.';
    this.say(result.reason, `${verdict}${result.message} Réponse attendue : ${this.ex.answer}.${practice}`, result.correct);
    await this.compare(text);
  }

  private say(reason: string, message: string, correct: boolean | null): void {
    this.feedback.textContent = typo(message);
    this.feedback.dataset.reason = reason;
    this.feedback.dataset.result = correct === null ? 'illisible' : correct ? 'juste' : 'faux';
  }

  /** The answer and the expected one, side by side in the widget's view (when there is one). */
  private async compare(text: string): Promise<void> {
    const c = this.ex.compare;
    if (!c) return;
    const read = readAnswer(this.ex, text, this.core);
    if ('error' in read) return;
    const value = this.ex.kind === 'orientation' ? asQuaternion(this.ex, read.value, this.core) : Array.from(read.value as Float64Array);
    if (!value) return;
    const block = this.quiz.compareBlock(c.widget);
    if (!block) return;
    this.slot.append(block);
    const note = block.querySelector<HTMLElement>('.exercise-compare-note');
    if (note) {
      note.textContent = typo(c.note ?? '');
      note.hidden = !c.note;
    }
    block.hidden = false;
    const [mine, expected] = block.querySelectorAll('figure');
    const [h1, h2] = await Promise.all([hostOf(mine), hostOf(expected)]);
    try {
      h1?.replace({ ...h1.initial, ...c.of(value) }, 'remote');
      h2?.replace({ ...h2.initial, ...c.of(this.ex.expected) }, 'remote');
    } catch {
      block.hidden = true;
    }
  }

  /** A French notice on the card (a link it could not follow); an empty one hides it. */
  notice(message: string): void {
    let el = this.el.querySelector<HTMLElement>('.exercise-notice');
    if (!message) {
      if (el) el.hidden = true;
      return;
    }
    if (!el) {
      el = document.createElement('p');
      el.className = 'exercise-notice';
      el.setAttribute('role', 'status');
      this.el.querySelector('.exercise-statement')!.before(el);
    }
    el.textContent = message;
    el.hidden = false;
  }

  /** Shows the exercise of another seed (new statement, hints, solution; the answer cleared). */
  async show(seed: number): Promise<void> {
    // graded against the exercise on screen until the new one is drawn (KaTeX may still load)
    const next = exercise(generator(this.el.dataset.generateur!)!, seed, this.core);
    const parts = cardParts(next, this.core, await katex());
    this.ex = next;
    this.el.dataset.graine = String(seed);
    const slot = (name: string) => this.el.querySelector<HTMLElement>(`[data-slot="${name}"]`);
    // the build's own markup, from the core's numbers through KaTeX: never the student's text
    for (const name of ['statement', 'hints', 'solution', 'format', 'tolerance', 'choices'] as const) {
      const el = slot(name);
      if (!el) continue;
      el.replaceChildren(...nodesOf(name === 'choices' ? `<legend>Votre réponse</legend>${parts.choices}` : parts[name]));
    }
    // its wide formulas, if any, become tab stops as those of the page do
    watchFormulas(this.el);
    for (const r of this.el.querySelectorAll<HTMLInputElement>('input[type="radio"]')) r.disabled = false;
    this.el.querySelector<HTMLDetailsElement>('.exercise-solution')!.open = false;
    if (this.input) this.input.value = '';
    this.echo?.replaceChildren();
    this.feedback.textContent = '';
    delete this.feedback.dataset.result;
    const block = this.slot.querySelector<HTMLElement>('.exercise-compare');
    if (block) block.hidden = true;
    if (this.interactive && this.ex.interactive)
      this.interactive.replace({ ...this.interactive.initial, ...this.ex.interactive.initial }, 'remote');
  }

  private async another(): Promise<void> {
    const seed = freshSeed(this.ex.seed);
    await this.show(seed);
    history.replaceState(history.state, '', `#${this.ex.id}?graine=${seed}`);
    this.el.querySelector<HTMLElement>('.exercise-title')!.tabIndex = -1;
    this.el.querySelector<HTMLElement>('.exercise-title')!.focus();
  }
}

class Quiz {
  private progress: Progress;
  readonly cards: Card[] = [];

  constructor(readonly core: Core) {
    const { progress, notice } = load(browserStore);
    this.progress = progress;
    showProgress(this.progress, notice);
    // another tab recorded an answer: show the sum
    onSavedElsewhere((p, n) => {
      this.progress = p;
      showProgress(p, n);
    });
  }

  /** The comparison figures of a widget, from the card's own quiz section. */
  compareBlock(widget: string): HTMLElement | null {
    return document.querySelector<HTMLElement>(`.exercise-compare[data-compare="${widget}"]`);
  }

  /** Records a graded answer; false if this exercise (generator and seed) was already counted. */
  recorded(id: string, seed: number, correct: boolean): boolean {
    const r = record(browserStore, this.progress, id, seed, correct);
    this.progress = r.progress;
    showProgress(this.progress, r.notice);
    return r.counted;
  }
}

/** Brings the page's exercise cards alive. */
export async function startQuiz(): Promise<void> {
  const els = [...document.querySelectorAll<HTMLElement>('article.exercise[data-generateur]')];
  let core: Core;
  try {
    core = await loadCore();
  } catch (e) {
    for (const el of els) {
      el.querySelector('.exercise-feedback')!.textContent =
        `Le moteur de calcul n’a pas pu se charger (${(e as Error).message})\u00a0: l’énoncé, les indices et la solution restent lisibles.`;
    }
    return;
  }
  const quiz = new Quiz(core);
  // a card a task: drawing an exercise and its first number formats takes a few tens of ms on
  // a slow phone, eight of them at once blocked the page for a quarter of a second
  for (const el of els) {
    quiz.cards.push(new Card(el, core, quiz));
    await new Promise((r) => setTimeout(r, 0));
  }
  const fromHash = async () => {
    for (const c of quiz.cards) c.notice('');
    const target = seedFromHash(location.hash);
    const card = target && quiz.cards.find((c) => c.ex.id === target.id);
    if (!card || !target) return;
    if ('error' in target) card.notice(target.error);
    else if (card.ex.seed !== target.seed) await card.show(target.seed);
    card.el.scrollIntoView({ block: 'start' });
  };
  await fromHash();
  addEventListener('hashchange', () => void fromHash());
  document.documentElement.dataset.quiz = 'pret';
}
