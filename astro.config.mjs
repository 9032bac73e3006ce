// The course site: static output, lessons from content/, math rendered at build time.
import crypto from 'node:crypto';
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
import { checkBuiltTextIntegration } from './scripts/check-built-text.mjs';

// BASE_PATH=/cours/ npm run build serves the site under a sub-path.
const base = process.env.BASE_PATH ?? '/';

// Astro caches each lesson's rendering in its cacheDir, keyed by the lesson's text only (not
// by the remark plugins): a test build from another content folder (MATHS3D_CONTENT) gets a
// cache of its own, so parallel test builds and the real build never read each other's pages.
const cacheDir = process.env.MATHS3D_CONTENT
  ? path.join(
      os.tmpdir(),
      `maths3d-astro-cache-${crypto.createHash('sha256').update(path.resolve(process.env.MATHS3D_CONTENT)).digest('hex').slice(0, 12)}`,
    )
  : undefined;

export default defineConfig({
  srcDir: './web',
  publicDir: './web/public',
  // MATHS3D_OUT: the sub-path test builds a second site beside dist/
  outDir: process.env.MATHS3D_OUT ?? './dist',
  base,
  ...(cacheDir ? { cacheDir } : {}),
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
    rehypePlugins: [[rehypeKatex, { output: 'htmlAndMathml', strict: 'error', throwOnError: true }]],
  },
  vite: {
    build: { assetsInlineLimit: 0, chunkSizeWarningLimit: 800 },
    server: { fs: { allow: ['.'] } },
  },
});
