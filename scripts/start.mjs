// `npm start`: installs what is missing, builds the core and the site, serves it on localhost.
import { setup } from './setup.mjs';
import { buildWasm } from './build-wasm.mjs';
import { buildSite } from './build.mjs';
import { serve } from './serve.mjs';

setup();
buildWasm();
await buildSite();
const port = Number(process.env.PORT ?? 4321);
serve({ port, base: process.env.BASE_PATH ?? '/' }).then(
  ({ url }) => console.log(`\n  Le cours est prêt : ${url}\n  (Ctrl+C pour arrêter)\n`),
  (e) => {
    console.error(`Impossible de servir le site sur le port ${port} : ${e.message}. Essayez PORT=4400 npm start.`);
    process.exit(1);
  },
);
