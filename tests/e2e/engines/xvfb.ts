// globalSetup of the `engines` project: one X server (Xvfb) for the whole run, on a display
// number it picks itself (-displayfd), so that Firefox and WebKit run headful (headless
// Firefox has no WebGL here). The display is handed to the tests with `provide`; the server is
// stopped in the teardown, and on any exit of this process.
import { spawn, type ChildProcess } from 'node:child_process';
import type { TestProject } from 'vitest/node';

declare module 'vitest' {
  export interface ProvidedContext {
    display: string;
  }
}

/** Starts Xvfb and resolves with its display (":99"), once it accepts clients. */
function startXvfb(): Promise<{ xvfb: ChildProcess; display: string }> {
  return new Promise((resolve, reject) => {
    const xvfb = spawn('Xvfb', ['-displayfd', '3', '-screen', '0', '1920x1080x24', '-nolisten', 'tcp'], {
      stdio: ['ignore', 'ignore', 'pipe', 'pipe'],
    });
    let stderr = '';
    xvfb.stderr!.on('data', (d) => (stderr += d));
    xvfb.once('error', reject);
    xvfb.once('exit', (code) => reject(new Error(`Xvfb s’est arrêté (code ${code}) : ${stderr.trim()}`)));
    let out = '';
    (xvfb.stdio[3] as NodeJS.ReadableStream).on('data', (d) => {
      out += d;
      if (out.includes('\n')) resolve({ xvfb, display: `:${out.trim()}` });
    });
  });
}

export default async function setup(project: TestProject): Promise<() => void> {
  const { xvfb, display } = await startXvfb();
  xvfb.removeAllListeners('exit');
  const stop = () => {
    if (xvfb.exitCode === null && !xvfb.killed) xvfb.kill('SIGTERM');
  };
  process.once('exit', stop);
  project.provide('display', display);
  return stop;
}
