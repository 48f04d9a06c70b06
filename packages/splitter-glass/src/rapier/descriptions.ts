// Rigid-body and collider descriptions of one shard, for any rapier world.
import type * as RAPIER from '@dimforge/rapier3d-compat';
import type { Shards } from '../shards.js';
import { insetRing } from './inset.js';
import { principalAxes } from './principalAxes.js';

/** The `@dimforge/rapier3d-compat` module as imported and `init()`ed by
 * the user (its default export or `import * as`): the adapter never loads
 * its own, so bodies and colliders are of the user's world. */
export type Rapier = Pick<typeof RAPIER, 'World' | 'RigidBodyDesc' | 'ColliderDesc'>;

/** A position, metres, and a unit quaternion: where the pane frame
 * (origin at the pane's lower-left corner) is in the world. */
export interface PaneFramePose {
  readonly position: RAPIER.Vector;
  readonly rotation: RAPIER.Rotation;
}

/** How a shard's colliders are made. */
export interface ColliderOptions {
  /** How far each convex part is drawn in from the shard's outline before
   * it becomes a collider, metres (the shard's mass is the true one). */
  readonly inset: number;
  /** Friction coefficient (rapier averages the two sides). */
  readonly friction: number;
  /** Restitution, 0–1. */
  readonly restitution: number;
}

/** Glass against glass and the user's colliders: as the simulator's. */
export const GLASS_FRICTION = 0.6;
/** Glass bounces a little. */
export const GLASS_RESTITUTION = 0.2;
/** The default inset of colliders, metres (0.2 mm). */
export const COLLIDER_INSET = 2e-4;
/** How far the inset may move a corner of a collider, metres: a sliver
 * would otherwise lose millimetres at its ends. */
export const INSET_REACH = 5e-4;

/**
 * The colliders of shard `index` of `shards`: one convex polyhedron per
 * convex part (a prism through the thickness, z from −thickness/2 to
 * +thickness/2), in the pane frame, which is the shard's body frame. The
 * exact prism is given to rapier as a mesh (`ColliderDesc.convexMesh`:
 * its hull would merge corners a few micrometres apart); a part drawn in
 * (`inset` > 0) as the hull of its corners (`convexHull`).
 * Density 0: the body carries the shard's true mass properties
 * (`shardBodyDesc`). A part with nothing solid left is dropped, so the
 * list may be empty for a degenerate sliver.
 */
export function shardColliderDescs(
  rapier: Rapier,
  shards: Shards,
  index: number,
  thickness: number,
  options: ColliderOptions,
): RAPIER.ColliderDesc[] {
  const descs: RAPIER.ColliderDesc[] = [];
  for (const { corners } of shards.convexParts(index)) {
    const exact = prism(corners, thickness);
    const desc =
      (options.inset > 0 ? rapier.ColliderDesc.convexHull(prism(insetRing(corners, options.inset, INSET_REACH), thickness)) : null) ??
      rapier.ColliderDesc.convexMesh(exact, prismTriangles(corners.length / 2)) ??
      rapier.ColliderDesc.convexHull(exact);
    if (desc === null) continue;
    descs.push(desc.setDensity(0).setFriction(options.friction).setRestitution(options.restitution));
  }
  return descs;
}

/** The 3D corners of a prism over ring `corners` (x y per corner). */
function prism(corners: ArrayLike<number>, thickness: number): Float32Array {
  const n = corners.length / 2;
  const points = new Float32Array(6 * n);
  for (let k = 0; k < n; k++) {
    for (const [side, z] of [[0, -thickness / 2], [1, thickness / 2]] as const) {
      points.set([corners[2 * k]!, corners[2 * k + 1]!, z], 6 * k + 3 * side);
    }
  }
  return points;
}

/** The triangles of `prism`'s prism over `n` corners, counter-clockwise
 * seen from outside: the back (fan, reversed), the front (fan), the walls. */
function prismTriangles(n: number): Uint32Array {
  const out: number[] = [];
  for (let k = 1; k + 1 < n; k++) out.push(0, 2 * k + 2, 2 * k, 1, 2 * k + 1, 2 * k + 3);
  for (let k = 0; k < n; k++) {
    const [a, b] = [2 * k, 2 * ((k + 1) % n)];
    out.push(a, b, b + 1, a, b + 1, a + 1);
  }
  return Uint32Array.from(out);
}

/** A shard's motion as it leaves the pane, world frame. */
export interface ShardVelocity {
  /** Linear velocity of its centre of mass, m/s. */
  readonly linvel: RAPIER.Vector;
  /** Angular velocity, rad/s. */
  readonly angvel: RAPIER.Vector;
}

/**
 * A dynamic body for shard `index` of `shards`: its frame is the pane
 * frame at `pose` (so the shard's mesh and colliders need no offset), with
 * the engine's mass (kg), centre of mass (m) and inertia tensor (kg·m²) as
 * its mass properties, and `velocity` (default at rest). `userData` is
 * `{ shard: id }`, the fragment id.
 */
export function shardBodyDesc(
  rapier: Rapier,
  shards: Shards,
  index: number,
  pose: PaneFramePose,
  velocity?: ShardVelocity,
): RAPIER.RigidBodyDesc {
  const c = shards.center;
  const axes = principalAxes(shards.inertia, 6 * index);
  const { x, y, z } = pose.position;
  const desc = rapier.RigidBodyDesc.dynamic()
    .setTranslation(x, y, z)
    .setRotation(pose.rotation)
    .setAdditionalMassProperties(
      shards.mass[index]!,
      { x: c[3 * index]!, y: c[3 * index + 1]!, z: c[3 * index + 2]! },
      axes.moments,
      axes.frame,
    )
    .setUserData({ shard: shards.ids[index]! });
  if (velocity !== undefined) {
    desc.setLinvel(velocity.linvel.x, velocity.linvel.y, velocity.linvel.z).setAngvel(velocity.angvel);
  }
  return desc;
}
