// Installs whatever is missing: npm packages, the wasm32 Rust target, the pinned wasm-bindgen
// CLI, and (for the tests) Debian's Chromium and French hunspell. Idempotent and quick when
// everything is there.
import fs from 'node:fs';
import path from 'node:path';
import { root, run, read, step } from './lib.mjs';

export const WASM_BINDGEN_VERSION = '0.2.130';

function npmPackages() {
  const lock = path.join(root, 'package-lock.json');
  const installed = path.join(root, 'node_modules', '.package-lock.json');
  const fresh =
    fs.existsSync(installed) && fs.statSync(installed).mtimeMs >= fs.statSync(lock).mtimeMs;
  if (fresh) return;
  step('npm ci (dépendances npm)', () => run('npm', ['ci', '--no-audit', '--no-fund']));
}

function rustTarget() {
  const targets = read('rustup', ['target', 'list', '--installed']) ?? '';
  if (targets.split('\n').includes('wasm32-unknown-unknown')) return;
  step('rustup target add wasm32-unknown-unknown', () =>
    run('rustup', ['target', 'add', 'wasm32-unknown-unknown']),
  );
}

function wasmBindgen() {
  const version = read('wasm-bindgen', ['--version']);
  if (version === `wasm-bindgen ${WASM_BINDGEN_VERSION}`) return;
  // No --locked: one locked dependency of 0.2.130 is missing from the registry.
  step(`cargo install wasm-bindgen-cli ${WASM_BINDGEN_VERSION} (about 5 minutes)`, () =>
    run('cargo', ['install', 'wasm-bindgen-cli', '--version', WASM_BINDGEN_VERSION]),
  );
}

function debianPackages() {
  const missing = [];
  if (!fs.existsSync('/usr/bin/chromium')) missing.push('chromium');
  if (!fs.existsSync('/usr/bin/hunspell')) missing.push('hunspell');
  if (!fs.existsSync('/usr/share/hunspell/fr_FR.dic')) missing.push('hunspell-fr');
  if (missing.length === 0) return;
  if (process.getuid?.() !== 0) {
    console.error(
      `Il manque des paquets Debian : ${missing.join(', ')}. ` +
        `Installez-les avec : sudo apt-get install -y ${missing.join(' ')}`,
    );
    process.exit(1);
  }
  step(`apt-get install ${missing.join(' ')}`, () => {
    run('apt-get', ['update', '-qq']);
    run('apt-get', ['install', '-y', '-qq', ...missing], {
      env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' },
    });
  });
}

/** Everything `npm start` needs; with `forTests`, also what `npm test` needs. */
export function setup({ forTests = false } = {}) {
  npmPackages();
  rustTarget();
  wasmBindgen();
  if (forTests) debianPackages();
}

if (import.meta.url === `file://${process.argv[1]}`) setup({ forTests: process.argv.includes('--tests') });
