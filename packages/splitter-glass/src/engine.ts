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

// The web APIs used here, which the ES2022 library does not declare (the
// package's types need neither the DOM's nor Node's).
declare class DecompressionStream {
  constructor(format: 'gzip');
}
declare class Blob {
  constructor(parts: Uint8Array[]);
  stream(): { pipeThrough(transform: DecompressionStream): unknown };
}
declare class Response {
  constructor(body: unknown);
  arrayBuffer(): Promise<ArrayBuffer>;
}

export {
  Pane as RawPane,
  ShardBuffers as RawShardBuffers,
  ShardMesh as RawShardMesh,
  StrikeReport as RawStrikeReport,
} from './wasm/splitter_wasm.js';

/** The bytes that `text` encodes in base64 (RFC 4648, with padding). */
export function decodeBase64(text: string): Uint8Array {
  const alphabet = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
  const value = new Uint8Array(128);
  for (let i = 0; i < alphabet.length; i++) value[alphabet.charCodeAt(i)] = i;
  const padding = text.endsWith('==') ? 2 : text.endsWith('=') ? 1 : 0;
  const bytes = new Uint8Array((text.length / 4) * 3 - padding);
  let at = 0;
  for (let i = 0; i < text.length; i += 4) {
    const word =
      (value[text.charCodeAt(i)]! << 18) |
      (value[text.charCodeAt(i + 1)]! << 12) |
      (value[text.charCodeAt(i + 2)]! << 6) |
      value[text.charCodeAt(i + 3)]!;
    bytes[at++] = word >> 16;
    if (at < bytes.length) bytes[at++] = (word >> 8) & 0xff;
    if (at < bytes.length) bytes[at++] = word & 0xff;
  }
  return bytes;
}

/** The bytes that `gzipped` inflates to. */
async function gunzip(gzipped: Uint8Array): Promise<ArrayBuffer> {
  if (typeof DecompressionStream !== 'function') {
    throw new Error('splitter-glass needs DecompressionStream (Node 18+, current browsers)');
  }
  const inflated = new Blob([gzipped]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Response(inflated).arrayBuffer();
}

/** The module's linear memory (the part of WebAssembly.Memory used here;
 * the ES2022 library does not declare it). */
interface LinearMemory {
  readonly buffer: ArrayBuffer;
  grow(pages: number): number;
}

const exports = (await init({ module_or_path: await gunzip(decodeBase64(gzipBase64)) })) as unknown as {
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
