// Every lesson ends with a quiz from the bank: its last block is `::quiz{…}` naming 2 to 4
// generators that exist (or topics that have some); a lesson without one fails here.
import { describe, expect, it } from 'vitest';
import { select } from '../../web/exercises/engine.mjs';
import { TOPICS } from '../../web/topics.mjs';
import { lessonFiles, readLesson } from '../helpers/lessons';

const QUIZ = /::quiz\{(generateurs|topics)="([^"]*)"\}\s*$/;

describe.each(lessonFiles().map((f) => [readLesson(f).file, readLesson(f)] as const))('%s', (_file, lesson) => {
  it('ends with a quiz of 2 to 4 exercises of the bank', () => {
    const m = lesson.body.match(QUIZ);
    expect(m, `${lesson.file} : la leçon doit se terminer par ::quiz{generateurs="…"}`).not.toBeNull();
    const names = m![2].split(/[\s,]+/).filter(Boolean);
    const gens = select(m![1] === 'generateurs' ? { ids: names } : { topics: names });
    expect(gens.length).toBeGreaterThanOrEqual(2);
    expect(gens.length).toBeLessThanOrEqual(4);
  });
});

describe('chapter 1', () => {
  it('every topic has a generator in the quiz of the lesson that covers it', () => {
    const missing: string[] = [];
    for (const { id } of TOPICS.filter((t: { chapter: number }) => t.chapter === 1)) {
      const lesson = lessonFiles()
        .map(readLesson)
        .find((l) => (l.front.topics as string[]).includes(id));
      const m = lesson?.body.match(QUIZ);
      const names = m ? m[2].split(/[\s,]+/).filter(Boolean) : [];
      const gens = m ? select(m[1] === 'generateurs' ? { ids: names } : { topics: names }) : [];
      if (!gens.some((g: { topic: string }) => g.topic === id)) missing.push(`${id} (${lesson?.file ?? 'aucune leçon'})`);
    }
    expect(missing, 'notions du chapitre 1 sans exercice dans le quiz de leur leçon').toEqual([]);
  });
});
