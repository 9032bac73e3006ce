// The static paths of a lesson's slide pages (the slide view, the presenter window): one per
// lesson, so a new lesson gets its slides with no extra work.
import { lessonSlug, lessonsInOrder, lessonUrl, type Lesson } from './lessons';
import { slidesOf, type Slide } from './slides';

export interface DeckProps {
  lesson: Lesson;
  slides: Slide[];
  /** `chapitre-2/slerp` */
  slug: string;
  /** the lesson page's URL */
  lessonHref: string;
}

/** One entry per lesson: its params and its slides. */
export async function deckPaths(): Promise<{ params: { chapter: string; lesson: string }; props: DeckProps }[]> {
  const lessons = await lessonsInOrder();
  return lessons.map((lesson) => {
    const slug = lessonSlug(lesson);
    const [chapter, name] = slug.split('/');
    return { params: { chapter, lesson: name }, props: { lesson, slides: slidesOf(lesson), slug, lessonHref: lessonUrl(lesson) } };
  });
}
