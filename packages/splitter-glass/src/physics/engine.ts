// The physics WebAssembly module (the engine with splitter-sim and
// rapier3d: crates/splitter-wasm with its `physics` feature), instantiated
// once, when `splitter-glass/physics` is first imported: inlined gzipped
// and base64-encoded in ./wasm/inline.js, as the core module is (see
// ../engine.ts). It is a module of its own, with its own memory: the core
// entry never loads it.
import init from './wasm/splitter_wasm.js';
import { gzipBase64 } from './wasm/inline.js';
import { inflate } from '../inflate.js';

export { Pane as RawPhysicsPane, World as RawWorld } from './wasm/splitter_wasm.js';

await init({ module_or_path: await inflate(gzipBase64) });
