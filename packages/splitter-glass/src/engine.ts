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

export {
  Pane as RawPane,
  ShardBuffers as RawShardBuffers,
  ShardMesh as RawShardMesh,
  StrikeReport as RawStrikeReport,
} from './wasm/splitter_wasm.js';

export { decodeBase64 } from './inflate.js';

/** The module's linear memory (the part of WebAssembly.Memory used here;
 * the ES2022 library does not declare it). */
interface LinearMemory {
  readonly buffer: ArrayBuffer;
  grow(pages: number): number;
}

const exports = (await init({ module_or_path: await inflate(gzipBase64) })) as unknown as {
  readonly memory: LinearMemory;
};

/** The module's memory as it is now. Views of it hold until it grows. */
export function engineMemory(): ArrayBuffer {
  return exports.memory.buffer;
}

/** Detaches every view of the module's memory (a zero-page grow gives
 * the memory a new buffer and detaches the old one, so a view left
 * behind reads as empty instead of as whatever is written there next). */
export function detachViews(): void {
  exports.memory.grow(0);
}
