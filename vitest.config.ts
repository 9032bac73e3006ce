import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: 'unit',
          include: [
            'tests/wasm/**/*.test.ts',
            'tests/content/**/*.test.ts',
            'tests/size/**/*.test.ts',
            'tests/server/**/*.test.ts',
            'tests/widgets/**/*.test.ts',
            'tests/exercises/**/*.test.ts',
            'tests/slides/**/*.test.ts',
          ],
          // the slow files are node-bound (astro builds, generators, grammalecte): one per core
          maxWorkers: 2,
          testTimeout: 180_000,
        },
      },
      {
        test: {
          name: 'e2e',
          include: ['tests/e2e/**/*.test.ts'],
          exclude: ['tests/e2e/engines/**'],
          // two files at a time: each waits on its browser's CPU drawing part of the time (760 s
          // one file at a time, 550 s with two, 513 s with three but the CPU saturated and a
          // timing test failing)
          maxWorkers: 2,
          testTimeout: 120_000,
          // a readout on a loaded 2-core machine can take more than the default second to follow
          expect: { poll: { timeout: 5_000 } },
          hookTimeout: 180_000,
        },
      },
      {
        test: {
          name: 'engines',
          include: ['tests/e2e/engines/**/*.test.ts'],
          globalSetup: ['tests/e2e/engines/xvfb.ts'],
          // one worker per engine: the two browsers wait on each other's GPU-less drawing less
          // than on their own (22 s for both, 31 s one after the other, on this machine)
          maxWorkers: 2,
          testTimeout: 120_000,
          hookTimeout: 120_000,
        },
      },
    ],
  },
});
