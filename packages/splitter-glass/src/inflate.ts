// The inlined WebAssembly modules' bytes: base64, then gzip (see
// scripts/npm-inline.mjs), inflated with the web's DecompressionStream.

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
export async function gunzip(gzipped: Uint8Array): Promise<ArrayBuffer> {
  if (typeof DecompressionStream !== 'function') {
    throw new Error('splitter-glass needs DecompressionStream (Node 18+, current browsers)');
  }
  const inflated = new Blob([gzipped]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Response(inflated).arrayBuffer();
}

/** The module inlined as `gzipBase64` (gzipped, base64), inflated. */
export function inflate(gzipBase64: string): Promise<ArrayBuffer> {
  return gunzip(decodeBase64(gzipBase64));
}
