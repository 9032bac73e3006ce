// Small helpers shared by the project's scripts. Node built-ins only: these scripts run
// before `npm ci` has installed anything.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import { fileURLToPath } from 'node:url';
import path from 'node:path';

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

/** Runs a command in the repository, inheriting stdio; exits the process if it fails. */
export function run(cmd, args, options = {}) {
  const started = Date.now();
  const r = spawnSync(cmd, args, { cwd: root, stdio: 'inherit', ...options });
  if (r.error) {
    console.error(`✗ ${cmd} ${args.join(' ')}: ${r.error.message}`);
    process.exit(1);
  }
  if (r.status !== 0) {
    console.error(`✗ ${cmd} ${args.join(' ')} exited with ${r.status}`);
    process.exit(r.status ?? 1);
  }
  return Date.now() - started;
}

/** Runs a command and returns its stdout, or null if it cannot run. */
export function read(cmd, args) {
  const r = spawnSync(cmd, args, { cwd: root, encoding: 'utf8' });
  if (r.error || r.status !== 0) return null;
  return r.stdout.trim();
}

/** Prints a step title and runs it, with its duration. */
export function step(title, fn) {
  const started = Date.now();
  console.log(`\n▶ ${title}`);
  const out = fn();
  console.log(`✓ ${title} (${((Date.now() - started) / 1000).toFixed(1)} s)`);
  return out;
}

/** Every file under `dir`, as paths relative to it (`a/b.html`), depth first. */
export function files(dir, prefix = '') {
  return fs
    .readdirSync(dir, { withFileTypes: true })
    .flatMap((e) => (e.isDirectory() ? files(path.join(dir, e.name), `${prefix}${e.name}/`) : [`${prefix}${e.name}`]));
}
