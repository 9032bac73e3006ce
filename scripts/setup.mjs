// Installs whatever is missing: npm packages, the wasm32 Rust target, the pinned wasm-bindgen
// CLI, and (for the tests) Debian's Chromium, French hunspell and grammalecte, poppler-utils (to read
// the course's PDF back), and the other engines: Firefox
// ESR (Gecko), WebKitGTK's WebDriver and MiniBrowser (WebKit), and Xvfb to run them headful.
// Idempotent and quick when everything is there.
import fs from 'node:fs';
import path from 'node:path';
import { root, run, read, step } from './lib.mjs';

export const WASM_BINDGEN_VERSION = '0.2.130';
/** WebKitGTK's browser for automation (Debian's libwebkit2gtk-4.1-0). */
export const MINIBROWSER = '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';

/**
 * Whether node_modules holds what package-lock.json asks for: npm's own record of it
 * (node_modules/.package-lock.json) is newer than the lock, or, when it is older (a fresh
 * checkout writes the lock anew), it lists every required package at the locked version.
 * Optional packages are skipped: those of other platforms are never installed.
 */
export function npmFresh(lock, installed) {
  if (!fs.existsSync(installed)) return false;
  if (fs.statSync(installed).mtimeMs >= fs.statSync(lock).mtimeMs) return true;
  const wanted = JSON.parse(fs.readFileSync(lock, 'utf8')).packages ?? {};
  const have = JSON.parse(fs.readFileSync(installed, 'utf8')).packages ?? {};
  return Object.entries(wanted).every(([key, p]) => key === '' || p.optional || have[key]?.version === p.version);
}

function npmPackages() {
  const lock = path.join(root, 'package-lock.json');
  const installed = path.join(root, 'node_modules', '.package-lock.json');
  if (npmFresh(lock, installed)) return;
  step('npm ci (dépendances npm)', () => run('npm', ['ci', '--no-audit', '--no-fund']));
}

function rustTarget() {
  const targets = read('rustup', ['target', 'list', '--installed']) ?? '';
  if (targets.split('\n').includes('wasm32-unknown-unknown')) return;
  step('rustup target add wasm32-unknown-unknown', () => run('rustup', ['target', 'add', 'wasm32-unknown-unknown']));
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
  if (!fs.existsSync('/usr/bin/grammalecte-cli')) missing.push('grammalecte-cli');
  // pdftotext and pdfinfo: the tests read the course's PDF back (tests/size/pdf.test.ts)
  if (!fs.existsSync('/usr/bin/pdftotext') || !fs.existsSync('/usr/bin/pdfinfo')) missing.push('poppler-utils');
  if (!fs.existsSync('/usr/bin/firefox-esr')) missing.push('firefox-esr');
  // WebKitWebDriver; its dependency libwebkit2gtk-4.1-0 brings the MiniBrowser it drives
  if (!fs.existsSync('/usr/bin/WebKitWebDriver') || !fs.existsSync(MINIBROWSER)) missing.push('webkit2gtk-driver');
  if (!fs.existsSync('/usr/bin/Xvfb')) missing.push('xvfb');
  if (missing.length === 0) return;
  if (process.getuid?.() !== 0) {
    console.error(
      `Il manque des paquets Debian : ${missing.join(', ')}. ` + `Installez-les avec : sudo apt-get install -y ${missing.join(' ')}`,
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
