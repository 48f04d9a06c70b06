// The physics WebAssembly module (the engine with splitter-sim and
// rapier3d: crates/splitter-wasm with its `physics` feature), instantiated
// once, when `splitter-glass/physics` is first imported: inlined gzipped
// and base64-encoded in ./wasm/inline.js, as the core module is (see
// ../engine.ts). It is a module of its own, with its own memory: the core
// entry never loads it.
import init, { Pane } from './wasm/splitter_wasm.js';
import { gzipBase64 } from './wasm/inline.js';
import { inflate } from '../inflate.js';
import { moduleMemory, type LinearMemory } from '../memory.js';
import type { PaneModule } from '../pane.js';

export {
  Pane as RawPhysicsPane,
  World as RawWorld,
} from './wasm/splitter_wasm.js';

const exports = (await init({ module_or_path: await inflate(gzipBase64) })) as unknown as {
  readonly memory: LinearMemory;
};

/** The physics module as a home for panes: a world's own pane lives here,
 * beside the world, so a strike is computed once. (Its pane class has the
 * core's methods: the same crate with the same bindings.) */
export const PHYSICS_MODULE: PaneModule = {
  Pane,
  memory: moduleMemory(exports.memory),
};
