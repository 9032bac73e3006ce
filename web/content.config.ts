// The lessons: one Markdown file per lesson in content/, its topics in the front matter.
import { defineCollection, z } from 'astro:content';
import { glob } from 'astro/loaders';
import { TOPIC_IDS } from './topics.mjs';

const lessons = defineCollection({
  // MATHS3D_CONTENT lets the tests build a folder of broken lessons
  loader: glob({ pattern: '**/*.md', base: process.env.MATHS3D_CONTENT ?? './content' }),
  schema: z
    .object({
      title: z.string().min(3),
      chapter: z.union([z.literal(1), z.literal(2)]),
      order: z.number().int().positive(),
      topics: z.array(z.enum(TOPIC_IDS as [string, ...string[]])).min(1),
      summary: z.string().min(10),
    })
    .strict(),
});

export const collections = { lessons };
