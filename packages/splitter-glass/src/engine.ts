// The engine's WebAssembly module, instantiated once, when this package is
// first imported (a top-level await): no init call, no bundler setup. The
// module is inlined in ./wasm/inline.js, gzipped and base64-encoded (as in
// rapier's -compat builds, which inline it ungzipped), and inflated with
// the web's DecompressionStream (Node 18+, Chrome 80+, Firefox 113+,
// Safari 16.4+). The glue in ./wasm/splitter_wasm.js is wasm-bindgen's
// (`--target web --weak-refs`: a FinalizationRegistry frees what the
// garbage collector takes). Both are written by scripts/npm.sh.
import init from './wasm/splitter_wasm.js';
import { gzipBase64 } from './wasm/inline.js';
import { inflate } from './inflate.js';
import { moduleMemory, type LinearMemory } from './memory.js';

export {
  Pane as RawPane,
  ShardBuffers as RawShardBuffers,
  ShardMesh as RawShardMesh,
  StrikeReport as RawStrikeReport,
} from './wasm/splitter_wasm.js';

export { decodeBase64 } from './inflate.js';

const exports = (await init({ module_or_path: await inflate(gzipBase64) })) as unknown as {
  readonly memory: LinearMemory;
};

/** The core module's memory. */
export const CORE_MEMORY = moduleMemory(exports.memory);
