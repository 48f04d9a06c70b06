// splitter-glass/physics: a Pane's shards falling in Splitter's own rapier
// world (its own WebAssembly module, inlined here and instantiated on
// import), among the user's static boxes, planes and triangle meshes, the
// pane at any pose. No peer dependency: three.js and rapier.js are not
// needed (move your meshes from `world.poses()`).
export { GlassWorld } from './glassWorld.js';
export type { GlassWorldOptions, WorldStrikeReport } from './glassWorld.js';
export type {
  Environment,
  PanePose,
  Quat,
  StaticBox,
  StaticMesh,
  StaticPlane,
  Vec3,
} from './environment.js';
export type { Release, WorldOptions } from './wasm/world-options.js';
export type { RoomBox, RoomBoxKind, RoomLayout } from './room.js';
