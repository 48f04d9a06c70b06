// The engine's WebAssembly module, instantiated once, when this package is
// first imported (a top-level await): no init call, no bundler setup. The
// module's bytes are inlined in ./wasm/inline.js as base64, as in rapier's
// -compat builds; the glue in ./wasm/splitter_wasm.js is wasm-bindgen's
// (`--target web --weak-refs`: a FinalizationRegistry frees what the
// garbage collector takes). Both are written by scripts/npm.sh.
import init from './wasm/splitter_wasm.js';
import { base64 } from './wasm/inline.js';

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

await init({ module_or_path: decodeBase64(base64) });
