// The lessons in reading order, their URLs and neighbours.
import { getCollection, type CollectionEntry } from 'astro:content';
import { CHAPTERS } from '../topics.mjs';

export type Lesson = CollectionEntry<'lessons'>;

/** `chapitre-1/01-coordonnees-polaires-2d` → `chapitre-1/coordonnees-polaires-2d` */
export function lessonSlug(lesson: Lesson): string {
  return lesson.id
    .split('/')
    .map((part: string) => part.replace(/^\d+-/, ''))
    .join('/');
}

/** The lesson's URL, base path included. */
export function lessonUrl(lesson: Lesson): string {
  return `${import.meta.env.BASE_URL.replace(/\/$/, '')}/${lessonSlug(lesson)}/`;
}

export function homeUrl(): string {
  return import.meta.env.BASE_URL.endsWith('/') ? import.meta.env.BASE_URL : `${import.meta.env.BASE_URL}/`;
}

export async function lessonsInOrder(): Promise<Lesson[]> {
  const all = await getCollection('lessons');
  return all.sort((a: Lesson, b: Lesson) => a.data.chapter - b.data.chapter || a.data.order - b.data.order);
}

export function chapterTitle(n: number): string {
  return CHAPTERS.find((c) => c.number === n)?.title ?? `Chapitre ${n}`;
}

export { CHAPTERS };
