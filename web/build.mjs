// Bundles the viewer (src/main.js: the viewer and the live page, + three.js) into one minified script:
//   node build.mjs [OUT]    (default dist/viewer.bundle.js; `make web` runs it)
// The bundle is checked in and compiled into arflow (cmake/embed_text.cmake), so building arflow
// needs no npm; tests/io/test_io.cpp rebuilds it to a temp file and checks the checked-in one is current.
import { build } from 'esbuild';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const outfile = process.argv[2] || join(here, 'dist', 'viewer.bundle.js');
await build({
  entryPoints: [join(here, 'src', 'main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2019',
  legalComments: 'eof',
  charset: 'ascii',
  outfile,
  logLevel: 'warning',
});
