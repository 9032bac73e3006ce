// The glossary's section references (`<lesson-slug>#<section-id>`) resolved at build time
// against the rendered lessons: the lesson's title, the section's title and its URL. A reference
// that names no lesson or no section fails the build, naming the term.
import { render } from 'astro:content';
import type { MarkdownHeading } from 'astro';
import { lessonSlug, lessonsInOrder, lessonUrl } from './lessons';

export interface SectionLink {
  href: string;
  section: string;
  lesson: string;
}

/**
 * A test build from another content folder (MATHS3D_CONTENT: a lesson or two written for a
 * test) has none of the course's sections: its glossary keeps the links that resolve, and the
 * real build, with every lesson, refuses a reference that does not.
 */
const TEST_CONTENT = Boolean(process.env.MATHS3D_CONTENT);

/** Every section of every lesson, by `<lesson-slug>#<section-id>`. */
async function sectionIndex(): Promise<Map<string, SectionLink>> {
  const index = new Map<string, SectionLink>();
  for (const lesson of await lessonsInOrder()) {
    const { headings } = await render(lesson);
    for (const h of headings.filter((h: MarkdownHeading) => h.depth === 2 || h.depth === 3)) {
      index.set(`${lessonSlug(lesson)}#${h.slug}`, { href: `${lessonUrl(lesson)}#${h.slug}`, section: h.text, lesson: lesson.data.title });
    }
  }
  return index;
}

/**
 * The links of each term's `sections`, by term id; throws, in French, on a reference that does
 * not resolve (in a test build from another content folder, leaves it out).
 */
export async function resolveSections(terms: { id: string; term: string; sections: string[] }[]): Promise<Map<string, SectionLink[]>> {
  const index = await sectionIndex();
  const out = new Map<string, SectionLink[]>();
  for (const t of terms) {
    out.set(
      t.id,
      t.sections
        .map((ref) => {
          const link = index.get(ref);
          if (!link && !TEST_CONTENT)
            throw new Error(
              `glossaire (web/glossary.mjs), terme « ${t.term} » : la section « ${ref} » n’existe pas (attendu : « chapitre-n/leçon#identifiant-de-section »)`,
            );
          return link;
        })
        .filter((l): l is SectionLink => l !== undefined),
    );
  }
  return out;
}
