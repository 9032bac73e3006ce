// The search field at work, loaded on its first focus (web/scripts/search.ts): Pagefind's script
// and index load then too (never with the page), results are the lessons' sections, best first
// (web/lib/search-results.mjs), each opening its page at the section. Arrow keys move through
// the results, Enter opens the first, Escape clears.
import { rankSections, type PagefindData } from '../lib/search-results.mjs';

interface Pagefind {
  options(o: Record<string, unknown>): Promise<void>;
  init(): Promise<void>;
  search(q: string): Promise<{ results: { data(): Promise<PagefindData> }[] } | null>;
}

/** Pages whose sections are ranked (Pagefind's best pages hold the best sections), and sections shown. */
const PAGES = 10;
const SHOWN = 8;

let loading: Promise<Pagefind> | null = null;

/** Pagefind's module, from the site (`<base>pagefind/pagefind.js`), loaded once. */
function loadPagefind(base: string): Promise<Pagefind> {
  loading ??= import(/* @vite-ignore */ `${base}pagefind/pagefind.js`).then(async (pf: Pagefind) => {
    await pf.options({ baseUrl: base, excerptLength: 22 });
    await pf.init();
    return pf;
  });
  loading.catch(() => {
    loading = null;
  });
  return loading;
}

/**
 * Pagefind's excerpt (escaped text with `<mark>` around the matches) as nodes: text and marks
 * only, read by an inert DOMParser document (nothing of it runs or loads), never as live HTML.
 */
function excerptNodes(html: string): Node[] {
  const body = new DOMParser().parseFromString(`<body>${html}</body>`, 'text/html').body;
  return [...body.childNodes].map((n) => {
    if (n.nodeName !== 'MARK') return document.createTextNode(n.textContent ?? '');
    const m = document.createElement('mark');
    m.textContent = n.textContent;
    return m;
  });
}

/** One result: the section's title (the link), the lesson's title, the excerpt. */
function resultItem(r: ReturnType<typeof rankSections>[number]): HTMLLIElement {
  const li = document.createElement('li');
  const a = document.createElement('a');
  a.href = r.url;
  a.className = 'search-result';
  const title = document.createElement('span');
  title.className = 'search-result-title';
  title.textContent = r.section;
  const lesson = document.createElement('span');
  lesson.className = 'search-result-lesson';
  lesson.textContent = r.lesson;
  const excerpt = document.createElement('span');
  excerpt.className = 'search-result-excerpt';
  excerpt.append(...excerptNodes(r.excerpt));
  a.append(title, lesson, excerpt);
  li.append(a);
  return li;
}

const plural = (n: number) => (n >= SHOWN ? `Les ${n} sections les plus proches` : n > 1 ? `${n} sections trouvées` : '1 section trouvée');

/** The query as the status line repeats it: at most 40 characters (a pasted page is not read out whole). */
const quoted = (q: string) => (q.length > 40 ? `${q.slice(0, 40)}…` : q);

/**
 * Wires the header's search field (already focused, maybe with a query typed meanwhile, and
 * Enter pressed: `enterPressed`): its results, its keys, and Pagefind, which starts loading now.
 */
export function startSearch(input: HTMLInputElement, list: HTMLOListElement, status: HTMLElement, enterPressed = false): void {
  const base = document.body.dataset.base ?? '/';
  let asked = 0;
  /** Enter came before the results of what is typed (maybe before this module): open the first once they are shown. */
  let openWhenShown = enterPressed;

  const say = (text: string) => {
    status.textContent = text;
  };
  const close = () => {
    list.replaceChildren();
    list.hidden = true;
    say('');
  };
  const links = () => [...list.querySelectorAll<HTMLAnchorElement>('a.search-result')];

  const run = async () => {
    const query = input.value.trim();
    const mine = ++asked;
    // the shown results answer another query from now on: Enter waits for this one's
    delete list.dataset.query;
    if (!query) return close();
    let pf: Pagefind;
    try {
      if (!loading) say('Chargement de l’index de recherche…');
      pf = await loadPagefind(base);
    } catch {
      if (mine === asked)
        say('La recherche n’a pas pu se charger (hors ligne avant une première visite\u00a0?)\u00a0: réessayez une fois connecté.');
      return;
    }
    const found = await pf.search(query);
    if (mine !== asked || !found) return;
    const pages = await Promise.all(found.results.slice(0, PAGES).map((r) => r.data()));
    if (mine !== asked) return;
    const sections = rankSections(pages, { limit: SHOWN, query });
    list.replaceChildren(...sections.map(resultItem));
    list.hidden = sections.length === 0;
    // the query these results answer (a test, or a tool, waits on it)
    list.dataset.query = query;
    say(sections.length ? plural(sections.length) : `Aucun résultat pour «\u00a0${quoted(query)}\u00a0».`);
    if (openWhenShown) {
      openWhenShown = false;
      links()[0]?.click();
    }
  };

  // coming back to a query shows its results again
  input.addEventListener('focus', () => {
    if (input.value.trim()) void run();
  });
  input.addEventListener('input', () => void run());
  // leaving the search (a click or Tab elsewhere) folds the results away; the query stays
  const search = input.closest('search') ?? input.parentElement;
  search?.addEventListener('focusout', (e) => {
    if (!(e.relatedTarget instanceof Node && search.contains(e.relatedTarget))) {
      list.hidden = true;
    }
  });
  input.addEventListener('keydown', (e) => {
    if (e.key === 'Escape') {
      if (input.value) e.preventDefault();
      input.value = '';
      close();
    } else if (e.key === 'ArrowDown' && !list.hidden) {
      e.preventDefault();
      links()[0]?.focus();
    } else if (e.key === 'Enter') {
      e.preventDefault();
      // the first result of what is typed: now if shown, or once it comes (never a former query's)
      if (list.dataset.query === input.value.trim()) links()[0]?.click();
      else openWhenShown = input.value.trim() !== '';
    }
  });
  // a result on this page only scrolls to its section: fold the list away so that it shows
  list.addEventListener('click', (e) => {
    if (e.target instanceof Element && e.target.closest('a')) list.hidden = true;
  });
  list.addEventListener('keydown', (e) => {
    const all = links();
    const i = all.indexOf(document.activeElement as HTMLAnchorElement);
    if (i < 0) return;
    if (e.key === 'ArrowDown' || e.key === 'ArrowUp') {
      e.preventDefault();
      const next = e.key === 'ArrowDown' ? i + 1 : i - 1;
      (next < 0 ? input : all[Math.min(next, all.length - 1)]).focus();
    } else if (e.key === 'Escape') {
      e.preventDefault();
      input.focus();
      close();
    }
  });
  if (input.value.trim()) void run();
  else void loadPagefind(base).catch(() => {});
}
