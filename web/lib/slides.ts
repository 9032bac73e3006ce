// A lesson's slides (web/slides/split.mjs), from the same rendered HTML as its page.
import { splitLesson, type Slide } from '../slides/split.mjs';
import { chapterTitle, lessonUrl, type Lesson } from './lessons';

export type { Slide };

export function slidesOf(lesson: Lesson): Slide[] {
  const html = lesson.rendered?.html;
  if (!html) throw new Error(`${lesson.filePath ?? lesson.id} : la leçon n’a pas pu être rendue, pas de diapositives.`);
  return splitLesson({
    html,
    title: lesson.data.title,
    summary: lesson.data.summary,
    chapter: `Chapitre ${lesson.data.chapter}\u00a0: ${chapterTitle(lesson.data.chapter)}`,
    lessonHref: lessonUrl(lesson),
  });
}
