// Every lesson parses; its topics are known ids with a section each; its widgets exist; it has
// speaker notes for its slides, in every `##` section; every one of the 41 topics has its section
// and its widget; a coverage report of the 41 topics.
import { describe, expect, it } from 'vitest';
import { TOPIC_IDS, TOPICS } from '../../web/topics.mjs';
import { WIDGET_IDS } from '../../web/widgets/ids.mjs';
import { lessonFiles, readLesson } from '../helpers/lessons';

const lessons = lessonFiles().map(readLesson);

/** A lesson body's `##` sections (title and text up to the next `##`), fenced code left out. */
function h2Sections(body: string): { title: string; text: string }[] {
  const lines = body.replace(/^(```|~~~)[\s\S]*?^\1/gm, '').split('\n');
  const sections: { title: string; text: string }[] = [];
  for (const line of lines) {
    const h = line.match(/^## +(.*?)\s*(?:\{#[a-z0-9-]+\})?\s*$/);
    if (h) sections.push({ title: h[1], text: '' });
    else if (sections.length) sections[sections.length - 1].text += `${line}\n`;
  }
  return sections;
}

/** Whether a text holds a `:::notes` block (a container directive opening on its own line). */
const hasNotes = (text: string) => /^ {0,3}:::notes\s*$/m.test(text);

describe('lessons', () => {
  it('there are lessons, and the topic list has the 41 ids of ARCHITECTURE.md', () => {
    expect(lessons.length).toBeGreaterThan(0);
    expect(TOPIC_IDS.length).toBe(41);
    expect(new Set(TOPIC_IDS).size).toBe(41);
  });

  it.each(lessons.map((l) => [l.file, l]))('%s: front matter has title, chapter, order, topics, summary', (_, l) => {
    const f = l.front;
    expect(typeof f.title, `${l.file}: title`).toBe('string');
    expect([1, 2], `${l.file}: chapter`).toContain(f.chapter);
    expect(Number.isInteger(f.order), `${l.file}: order`).toBe(true);
    expect(Array.isArray(f.topics) && f.topics.length > 0, `${l.file}: topics`).toBe(true);
    expect(typeof f.summary, `${l.file}: summary`).toBe('string');
  });

  it.each(lessons.map((l) => [l.file, l]))('%s: every topic is a known id and has its section', (_, l) => {
    for (const t of l.front.topics as string[]) {
      expect(TOPIC_IDS, `${l.file}: unknown topic « ${t} »`).toContain(t);
      expect(l.body, `${l.file}: no section {#${t}}`).toMatch(new RegExp(`^#{2,3} .*\\{#${t}\\}\\s*$`, 'm'));
      const topic = TOPICS.find((x: { id: string }) => x.id === t);
      expect(topic.chapter, `${l.file}: topic ${t} belongs to chapter ${topic.chapter}`).toBe(l.front.chapter);
    }
  });

  it.each(lessons.map((l) => [l.file, l]))('%s: every widget id exists', (_, l) => {
    for (const m of l.body.matchAll(/::widget(?:\[[^\]]*\])?\{#([a-z0-9-]+)/g)) {
      expect(WIDGET_IDS, `${l.file}: unknown widget « ${m[1]} »`).toContain(m[1]);
    }
  });

  it.each(lessons.map((l) => [l.file, l]))('%s: has speaker notes (:::notes), in every ## section', (_, l) => {
    expect(hasNotes(l.body), `${l.file}: aucun bloc « :::notes » (notes pour l’enseignant, listées en mode présentateur)`).toBe(true);
    const bare = h2Sections(l.body)
      .filter((s) => !hasNotes(s.text))
      .map((s) => `${l.file}: section « ${s.title} » sans bloc « :::notes »`);
    expect(bare, `${l.file}: sections sans notes`).toEqual([]);
  });

  it('every one of the 41 topics has a section in a lesson and a widget of its id in that section', () => {
    const missing: string[] = [];
    for (const { id } of TOPICS) {
      const lesson = lessons.find((l) => (l.front.topics as string[]).includes(id));
      if (!lesson) {
        missing.push(`${id} : aucune leçon ne la couvre`);
        continue;
      }
      // the section runs from its heading to the next heading of the same or a higher level
      const m = lesson.body.match(new RegExp(`^(#{2,3}) .*\\{#${id}\\}\\s*$`, 'm'));
      const start = m ? lesson.body.indexOf(m[0]) + m[0].length : -1;
      const rest = start < 0 ? '' : lesson.body.slice(start);
      const end = m ? rest.search(new RegExp(`^#{2,${m[1].length}} `, 'm')) : -1;
      const section = end < 0 ? rest : rest.slice(0, end);
      if (!WIDGET_IDS.includes(id)) missing.push(`${id} : pas de widget de cet id`);
      else if (!new RegExp(`::widget(?:\\[[^\\]]*\\])?\\{#${id}[\\s}]`).test(section))
        missing.push(`${id} : le widget n’est pas dans sa section (${lesson.file})`);
    }
    expect(missing, 'notions sans section ou sans widget').toEqual([]);
  });

  it('no topic is covered twice, and the coverage report is printed', () => {
    const sections = new Map<string, string>();
    const widgets = new Map<string, string>();
    for (const l of lessons) {
      for (const t of l.front.topics as string[]) {
        expect(sections.has(t), `${t} covered by ${sections.get(t)} and ${l.file}`).toBe(false);
        sections.set(t, l.file);
      }
      for (const m of l.body.matchAll(/::widget(?:\[[^\]]*\])?\{#([a-z0-9-]+)/g)) widgets.set(m[1], l.file);
    }
    const rows = TOPIC_IDS.map((id: string) => `${sections.has(id) ? '✓' : '·'} section  ${widgets.has(id) ? '✓' : '·'} widget  ${id}`);
    const covered = TOPIC_IDS.filter((id: string) => sections.has(id) && widgets.has(id)).length;
    console.log(`Couverture : ${covered}/41 notions avec section et widget\n${rows.join('\n')}`);
  });
});
