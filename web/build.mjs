// Bundles the dashboard into one script and copies the page and the stylesheet next to it.
// Output: $EVOGAIT_WEB_OUT, or ../build/web (where evogait-gateway looks by default).
import * as esbuild from 'esbuild';
import { copyFileSync, mkdirSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = resolve(process.env.EVOGAIT_WEB_OUT || resolve(here, '../build/web'));
mkdirSync(out, { recursive: true });
await esbuild.build({
  entryPoints: [resolve(here, 'src/main.js')],
  bundle: true,
  minify: true,
  sourcemap: true,
  format: 'esm',
  target: ['es2020'],
  outfile: resolve(out, 'app.js'),
  logLevel: 'warning',
});
for (const f of ['index.html', 'style.css']) copyFileSync(resolve(here, 'src', f), resolve(out, f));
console.log(`dashboard built into ${out}`);
