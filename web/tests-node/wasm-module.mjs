// Loads the built module (scripts/build-wasm.sh → target/wasm-api/) under Node.
// SPLITTER_WASM_DIR points elsewhere (a directory with splitter_wasm.js and
// splitter_wasm_bg.wasm), e.g. to compare builds.
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';

const dir = process.env.SPLITTER_WASM_DIR
  ? pathToFileURL(resolve(process.env.SPLITTER_WASM_DIR) + '/')
  : new URL('../../target/wasm-api/', import.meta.url);
const api = await import(new URL('splitter_wasm.js', dir).href);
await api.default({ module_or_path: readFileSync(new URL('splitter_wasm_bg.wasm', dir)) });

export default api;
