// node bundle.mjs OUTPUT.js: the viewer (src/main.js and npm's three) as one minified script,
// through esbuild's JavaScript API (its command-line binary may not be executable after npm ci).
import { build } from 'esbuild';
import { fileURLToPath } from 'node:url';

const [output] = process.argv.slice(2);
if (!output) {
  console.error('usage: node bundle.mjs OUTPUT.js');
  process.exit(2);
}
await build({
  entryPoints: [fileURLToPath(new URL('src/main.js', import.meta.url))],
  outfile: output,
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  charset: 'ascii',
  legalComments: 'eof',
  logLevel: 'warning',
});
