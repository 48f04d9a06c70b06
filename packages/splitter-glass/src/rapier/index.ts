// splitter-glass/rapier: a GlassPane's shards in your own
// @dimforge/rapier3d-compat world (needs the peer dependencies `three` and
// `@dimforge/rapier3d-compat`; the module is passed in, never imported).
export { RapierGlass } from './rapierGlass.js';
export type { Impact, RapierGlassOptions, ShardBody } from './rapierGlass.js';
export {
  shardBodyDesc,
  shardColliderDescs,
  COLLIDER_INSET,
  GLASS_FRICTION,
  GLASS_RESTITUTION,
  INSET_REACH,
} from './descriptions.js';
export type { ColliderOptions, PaneFramePose, Rapier, ShardVelocity } from './descriptions.js';
export { pushes, nearestPoint } from './push.js';
export type { PiecePush, PushModel } from './push.js';
export { principalAxes } from './principalAxes.js';
export type { PrincipalAxes } from './principalAxes.js';
export { shardGeometry } from './shardGeometry.js';
