// Bundles the dashboard into one script and copies the page and the stylesheet next to it.
// Output: $EVOGAIT_WEB_OUT, or ../build/web (where evogait-gateway looks by default).
import * as esbuild from 'esbuild';
import { copyFileSync, mkdirSync, readdirSync, rmSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = resolve(process.env.EVOGAIT_WEB_OUT || resolve(here, '../build/web'));
mkdirSync(out, { recursive: true });
for (const f of readdirSync(out)) if (/^(app|chunk-)/.test(f)) rmSync(resolve(out, f));  // chunks of earlier builds
await esbuild.build({
  entryPoints: [resolve(here, 'src/main.js')],
  bundle: true,
  minify: true,
  sourcemap: true,
  format: 'esm',
  splitting: true,  // three.js in its own chunk, loaded by the evaluation page only
  target: ['es2020'],
  outdir: out,
  entryNames: 'app',
  chunkNames: 'chunk-[hash]',
  logLevel: 'warning',
});
for (const f of ['index.html', 'style.css']) copyFileSync(resolve(here, 'src', f), resolve(out, f));
console.log(`dashboard built into ${out}`);
