// Builds the viewer into dist/ (or the folder given as the first argument): viewer.js (three.js and the
// viewer in one script, no network at view time) and index.html.
import * as esbuild from 'esbuild';
import { copyFileSync, mkdirSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const outdir = resolve(process.argv[2] ?? resolve(here, 'dist'));
mkdirSync(outdir, { recursive: true });
await esbuild.build({
  entryPoints: [resolve(here, 'src/main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  outfile: resolve(outdir, 'viewer.js'),
  legalComments: 'eof',
  logLevel: 'warning',
});
copyFileSync(resolve(here, 'index.html'), resolve(outdir, 'index.html'));
