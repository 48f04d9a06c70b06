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
export interface LinearMemory {
  readonly buffer: ArrayBuffer;
  grow(pages: number): number;
}

const exports = (await init({ module_or_path: await inflate(gzipBase64) })) as unknown as {
  readonly memory: LinearMemory;
};

/** A module's memory, as readout views see it. */
export interface ModuleMemory {
  /** The memory as it is now. Views of it hold until it grows. */
  buffer(): ArrayBuffer;
  /** Detaches every view of the memory (a zero-page grow gives it a new
   * buffer and detaches the old one, so a view left behind reads as
   * empty instead of as whatever is written there next). */
  detach(): void;
}

/** Wraps a module's `memory` export as a `ModuleMemory`. */
export function moduleMemory(memory: LinearMemory): ModuleMemory {
  return { buffer: () => memory.buffer, detach: () => void memory.grow(0) };
}

/** The core module's memory. */
export const CORE_MEMORY = moduleMemory(exports.memory);
