// The course site: static output, lessons from content/, math rendered at build time.
import crypto from 'node:crypto';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { defineConfig } from 'astro/config';
import remarkDirective from 'remark-directive';
import remarkMath from 'remark-math';
import rehypeKatex from 'rehype-katex';
import { remarkBaseLinks, remarkBlocks, remarkHeadingIds, remarkRestrictHtml } from './web/markdown/structure.mjs';
import { remarkComputed } from './web/markdown/computed.mjs';
import { remarkWidgets } from './web/markdown/widgets.mjs';
import { remarkQuiz } from './web/markdown/quiz.mjs';
import { rehypeGlossaryLinks } from './web/markdown/glossary-links.mjs';
import { checkBuiltTextIntegration } from './scripts/check-built-text.mjs';

// BASE_PATH=/cours/ npm run build serves the site under a sub-path.
const base = process.env.BASE_PATH ?? '/';

// Astro caches each lesson's rendering in its cacheDir, keyed by the lesson's text only (not
// by the remark plugins, nor by the widgets' models and the core whose output the lesson's HTML
// holds): a test build from another content folder (MATHS3D_CONTENT) gets a cache of its own,
// named after that folder and after the code that renders lessons, so parallel test builds and
// the real build never read each other's pages, and a changed model is never served stale.
// The real build caches in .cache/astro of this checkout (`npm run build` empties it first), not
// in Astro's default node_modules/.astro, which worktrees sharing one node_modules would share.
/** The files whose change changes a rendered lesson: the markdown plugins, models, the core. */
function renderingFiles() {
  const dirs = ['web/markdown', 'web/widgets', 'web/exercises', 'web/core', 'crates/maths3d-wasm/pkg'];
  const files = dirs.flatMap((d) => (fs.existsSync(d) ? fs.readdirSync(d, { recursive: true }).map((f) => path.join(d, String(f))) : []));
  return [...files, 'web/format.mjs', 'web/topics.mjs', 'web/glossary.mjs']
    .filter((f) => fs.existsSync(f) && fs.statSync(f).isFile())
    .sort();
}
function cacheKey(contentDir) {
  const h = crypto.createHash('sha256').update(path.resolve(contentDir));
  for (const f of renderingFiles()) h.update(f).update(fs.readFileSync(f));
  return h.digest('hex').slice(0, 12);
}
const cacheDir = process.env.MATHS3D_CONTENT
  ? path.join(os.tmpdir(), `maths3d-astro-cache-${cacheKey(process.env.MATHS3D_CONTENT)}`)
  : path.resolve('.cache/astro');

export default defineConfig({
  srcDir: './web',
  publicDir: './web/public',
  // MATHS3D_OUT: the sub-path test builds a second site beside dist/
  outDir: process.env.MATHS3D_OUT ?? './dist',
  base,
  cacheDir,
  trailingSlash: 'always',
  build: { format: 'directory', inlineStylesheets: 'never', assets: 'assets' },
  devToolbar: { enabled: false },
  // after the build: no page shows `[[=`, NaN, undefined, Infinity or [object Object]
  integrations: [checkBuiltTextIntegration()],
  markdown: {
    syntaxHighlight: false,
    remarkPlugins: [
      remarkMath,
      remarkDirective,
      remarkRestrictHtml,
      remarkHeadingIds,
      remarkBlocks,
      remarkComputed,
      // before remarkWidgets: the quiz's figures are numbered after the lesson's own
      remarkQuiz,
      remarkWidgets,
      [remarkBaseLinks, { base }],
    ],
    // before KaTeX: the first use of each glossary term in a lesson links to /glossaire/
    rehypePlugins: [
      [rehypeGlossaryLinks, { base }],
      [rehypeKatex, { output: 'htmlAndMathml', strict: 'error', throwOnError: true }],
    ],
  },
  vite: {
    build: { assetsInlineLimit: 0, chunkSizeWarningLimit: 800 },
    server: { fs: { allow: ['.'] } },
    // a worker's files named as the page's (assets/name.hash.ext): the worker's copy of the
    // core's .wasm is then the very file the page loads, written once
    worker: {
      rollupOptions: { output: { entryFileNames: 'assets/[name].[hash].js', assetFileNames: 'assets/[name].[hash][extname]' } },
    },
  },
});
