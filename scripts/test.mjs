// `npm test`: installs what is missing, then runs every check, the cheap ones first so that a
// formatting slip fails in seconds: rustfmt and Biome (format and lint of the JS/TS), clippy
// (host and wasm32), then the builds, tsc, cargo test (unit, integration, property and doc
// tests), and vitest (wasm bindings, content, server, budgets; then the browser tests against
// the built site, in Chromium, then in Firefox and WebKit).
import { run, step } from './lib.mjs';
import { setup } from './setup.mjs';
import { buildWasm } from './build-wasm.mjs';
import { buildSite } from './build.mjs';

const started = Date.now();
setup({ forTests: true });
step('cargo fmt --check', () => run('cargo', ['fmt', '--all', '--check']));
step('biome ci (format et lint du JS/TS)', () => run('npx', ['biome', 'ci', '.']));
step('cargo clippy -D warnings (host and wasm32)', () => {
  run('cargo', ['clippy', '--workspace', '--all-targets', '--quiet', '--', '-D', 'warnings']);
  run('cargo', ['clippy', '-p', 'maths3d-wasm', '--target', 'wasm32-unknown-unknown', '--quiet', '--', '-D', 'warnings']);
});
buildWasm();
await buildSite();
step('tsc --noEmit (the site’s TypeScript and the models’ JavaScript)', () => run('npx', ['tsc', '--noEmit', '-p', 'tsconfig.json']));
step('cargo test --workspace', () => run('cargo', ['test', '--workspace', '--quiet']));
step('vitest : liaisons wasm, contenu, serveur, budgets', () => run('npx', ['vitest', 'run', '--project', 'unit']));
step('vitest : navigateur (Chromium) contre le site construit', () => run('npx', ['vitest', 'run', '--project', 'e2e']));
step('vitest : Firefox (Gecko) et WebKit contre le site construit', () => run('npx', ['vitest', 'run', '--project', 'engines']));
console.log(`\nTous les tests sont passés en ${((Date.now() - started) / 60000).toFixed(1)} min.`);
