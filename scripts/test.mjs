// `npm test`: installs what is missing, builds, then runs every test: cargo test (unit,
// integration, property and doc tests), clippy, rustfmt, and vitest (wasm bindings, content,
// exercises, and the browser tests against the built site, in Chromium, then in Firefox and
// WebKit).
import { run, step } from './lib.mjs';
import { setup } from './setup.mjs';
import { buildWasm } from './build-wasm.mjs';
import { buildSite } from './build.mjs';

const started = Date.now();
setup({ forTests: true });
buildWasm();
step('cargo test --workspace', () => run('cargo', ['test', '--workspace', '--quiet']));
step('cargo clippy -D warnings (host and wasm32)', () => {
  run('cargo', ['clippy', '--workspace', '--all-targets', '--quiet', '--', '-D', 'warnings']);
  run('cargo', ['clippy', '-p', 'maths3d-wasm', '--target', 'wasm32-unknown-unknown', '--quiet', '--', '-D', 'warnings']);
});
step('cargo fmt --check', () => run('cargo', ['fmt', '--all', '--check']));
await buildSite();
step('tsc --noEmit (the site’s TypeScript)', () => run('npx', ['tsc', '--noEmit', '-p', 'tsconfig.json']));
step('vitest : liaisons wasm, contenu, budgets', () => run('npx', ['vitest', 'run', '--project', 'unit']));
step('vitest : navigateur (Chromium) contre le site construit', () => run('npx', ['vitest', 'run', '--project', 'e2e']));
step('vitest : Firefox (Gecko) et WebKit contre le site construit', () => run('npx', ['vitest', 'run', '--project', 'engines']));
console.log(`\nTous les tests sont passés en ${((Date.now() - started) / 60000).toFixed(1)} min.`);
