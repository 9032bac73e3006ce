// Every lesson ends with a quiz from the bank: its last block is `::quiz{…}` naming 2 to 4
// generators that exist (or topics that have some); a lesson without one fails here.
import { describe, expect, it } from 'vitest';
import { select } from '../../web/exercises/engine.mjs';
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
