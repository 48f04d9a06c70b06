// Step 4 of scripts/npm.sh: node scripts/npm-inline.mjs BINDGEN_DIR WASM OUT_DIR
// Writes into OUT_DIR the wasm-bindgen glue (splitter_wasm.js, .d.ts) with
// its default module URL taken out, and inline.js (+ .d.ts): the module
// gzipped, as one base64 string, which src/engine.ts inflates and
// instantiates on import. Gzipped first, the string is about a third of
// the module's size (base64 of the raw module gzips only to half of it),
// so what a page downloads is close to the module's own gzipped size.
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';

const [bindgen, wasm, out] = process.argv.slice(2);
if (!out) throw new Error('usage: npm-inline.mjs BINDGEN_DIR WASM OUT_DIR');

// The glue's `init()` falls back to fetching splitter_wasm_bg.wasm beside
// itself; bundlers see that `new URL(…, import.meta.url)` and look for the
// file. The package always passes the inlined bytes, so the fallback goes.
const fallback = /module_or_path = new URL\('splitter_wasm_bg\.wasm', import\.meta\.url\);/g;
const glue = readFileSync(join(bindgen, 'splitter_wasm.js'), 'utf8');
const found = glue.match(fallback)?.length ?? 0;
if (found !== 1) {
  throw new Error(`expected the glue's default module URL once, found it ${found} times`);
}
const patched = glue.replace(
  fallback,
  "throw new Error('splitter-glass: the WebAssembly module is inlined; pass its bytes');",
);
writeFileSync(join(out, 'splitter_wasm.js'), patched);
const types = readFileSync(join(bindgen, 'splitter_wasm.d.ts'), 'utf8');
writeFileSync(join(out, 'splitter_wasm.d.ts'), types);

// The physics module's `WorldOptions` (crates/splitter-wasm/src/options.rs)
// on its own: the glue's .d.ts names DOM types (its init's inputs), which
// a user's declarations checked against lib ES2022 alone must not reach.
const options = types.match(/\/\*\*[^]*?\*\/\s*export type Release = [^]*?\nexport interface WorldOptions \{[^]*?\n\}\n/);
if (options) writeFileSync(join(out, 'world-options.d.ts'), `${options[0]}`);

const bytes = readFileSync(wasm);
const gzipped = gzipSync(bytes, { level: 9 });
writeFileSync(
  join(out, 'inline.js'),
  `// The engine's WebAssembly module (${bytes.length} bytes), gzipped (${gzipped.length}), base64.\n` +
    `export const gzipBase64 = '${gzipped.toString('base64')}';\n`,
);
writeFileSync(
  join(out, 'inline.d.ts'),
  '/** The engine\'s WebAssembly module, gzipped, base64. */\nexport declare const gzipBase64: string;\n',
);
