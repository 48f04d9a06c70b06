// splitter-glass: real-time glass fracture (the engine, without physics).
// The WebAssembly module is inlined and instantiated on import.
export { Pane } from './pane.js';
export { Shards } from './shards.js';
export type { ConvexPartView, ShardArrays, ShardMeshView } from './shards.js';
export type {
  Cracks,
  Glass,
  PaneOptions,
  ReadoutOptions,
  Shape,
  Shard,
  StrikeOptions,
  StrikeReport,
} from './types.js';
