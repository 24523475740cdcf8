// Rebuilds dist/viewer.js, the script `htloops view` inlines into its HTML:
//   cd viewer && npm ci && npm run build
// The result is committed, so building htloops needs neither Node.js nor the network;
// CMake embeds it into the binary (src/htloops/render/viewer_html.cpp).
import { build } from 'esbuild';
import { readFileSync, writeFileSync } from 'node:fs';

const out = new URL('./dist/viewer.js', import.meta.url);
await build({
  entryPoints: [new URL('./src/main.js', import.meta.url).pathname],
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['es2020'],
  legalComments: 'inline',  // keeps three.js's licence notice in the bundle
  outfile: out.pathname,
  logLevel: 'warning',
});

// The bundle goes inside <script>...</script>: it must not contain "</script".
const js = readFileSync(out, 'utf8');
if (/<\/script/i.test(js)) throw new Error('dist/viewer.js contains "</script"');
// One final newline, no trailing spaces: byte-for-byte reproducible.
writeFileSync(out, js.trimEnd() + '\n');
console.log(`dist/viewer.js: ${js.length} bytes`);
