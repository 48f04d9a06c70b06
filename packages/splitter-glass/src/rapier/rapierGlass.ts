// RapierGlass: a GlassPane's shards in the user's own rapier world.
import type * as RAPIER from '@dimforge/rapier3d-compat';
import * as THREE from 'three';
import { optionsObject } from '../options.js';
import type { Shards } from '../shards.js';
import { GlassPane, type HitOptions } from '../three/glassPane.js';
import type { StrikeReport } from '../types.js';
import {
  COLLIDER_INSET,
  GLASS_FRICTION,
  GLASS_RESTITUTION,
  shardBodyDesc,
  shardColliderDescs,
  type ColliderOptions,
  type PaneFramePose,
  type Rapier,
  type ShardVelocity,
} from './descriptions.js';
import { inverseInertiaTimes, principalAxes, rotate } from './principalAxes.js';
import { pushes, type PushModel } from './push.js';
import { shardGeometry } from './shardGeometry.js';

/** The options of `new RapierGlass(rapier, world, glass, options)`; every
 * one has a default. */
export interface RapierGlassOptions {
  /** Colliders drawn in from each shard's outline, metres: 0–0.01, default
   * 2e-4 (0.2 mm; the pieces start touching, and a gap keeps the solver
   * from seeing contacts between pieces that are only parting). */
  inset?: number | undefined;
  /** Friction coefficient of the glass, ≥ 0. Default 0.6. */
  friction?: number | undefined;
  /** Restitution of the glass, 0–1. Default 0.2. */
  restitution?: number | undefined;
  /** Mass of the projectile, kg, 0–1000. Default 0.1 (a thrown stone). */
  projectileMass?: number | undefined;
  /** Fraction of the projectile's momentum handed to the pieces it frees,
   * 0–1. Default 0.5. */
  pushFraction?: number | undefined;
  /** How fast the push falls off away from the impact, metres (a piece
   * this far away gets 1/e of the share of one at the impact), 1e-4–1000.
   * Default 0.1. */
  pushRadius?: number | undefined;
  /** Speed every freed piece leaves the pane with at least, m/s, away
   * from the side that was hit: 0–100, default 0.5 (clear of the glass
   * within a step). */
  releaseSpeed?: number | undefined;
  /** Fastest spin the push gives a piece, rad/s: 0–1000, default 50 (the
   * push at the edge of a crumb would spin it at 10⁴ rad/s; at 60 steps a
   * second, a piece turning much more than 50° a step meets its contacts
   * late and is flung off them). */
  maxSpin?: number | undefined;
  /** The collision-group bit (0–15) that marks the held glass's colliders,
   * default 15: a shard leaving the pane ignores that group until it is
   * clear of the pane's slab (it starts touching the glass around it), then
   * collides with everything. Keep this bit out of your own colliders'
   * memberships if they must not be ignored, or choose another. */
  heldGroup?: number | undefined;
  /** Continuous collision detection for every shard body (rapier's
   * `ccdEnabled`). Default true: pieces near the impact leave at up to the
   * projectile's speed, and at 40 m/s one moves 0.67 m a step, through
   * any thin floor or wall. */
  ccd?: boolean | undefined;
}

/** What hit the pane, for the push on the pieces it freed. */
export interface Impact {
  /** Where, world frame, metres (taken onto the pane's plane). */
  readonly point: THREE.Vector3;
  /** The speed into the pane, m/s (the part along the pane's normal). */
  readonly velocity: number;
  /** Where the projectile travelled, world frame (any length): the
   * pieces are pushed out of the side it came from. Default: into the
   * front face (towards the pane's −z). */
  readonly direction?: THREE.Vector3 | undefined;
}

/** One falling shard. */
export interface ShardBody {
  /** The fragment id. */
  readonly id: number;
  /** Mass, kg. */
  readonly mass: number;
  /** Its dynamic rigid body in the user's world (frame: the pane frame). */
  readonly body: RAPIER.RigidBody;
  /** Its colliders, one per convex part. */
  readonly colliders: readonly RAPIER.Collider[];
  /** Its mesh, a child of `RapierGlass.shards`, moved by `update()`. */
  readonly mesh: THREE.Mesh<THREE.BufferGeometry, THREE.Material[]>;
  /** The spin the push gives it (off its centre of mass), rad/s, world
   * frame: set by `update()` once the shard is clear of the pane's slab
   * (spinning inside the hole it left, a small piece would tumble into the
   * glass around it and stick there). */
  readonly spin: RAPIER.Vector;
}

/** A shard leaving the pane: spun once its centre of mass is `clear`
 * metres along `out` (world) from where it started. */
interface Leaving {
  readonly shard: ShardBody;
  readonly from: THREE.Vector3;
  readonly out: THREE.Vector3;
  readonly clear: number;
}

const OPTIONS = ['inset', 'friction', 'restitution', 'projectileMass', 'pushFraction', 'pushRadius', 'releaseSpeed', 'maxSpin', 'heldGroup'] as const;
const RANGES: Record<(typeof OPTIONS)[number], [number, number, number]> = {
  inset: [COLLIDER_INSET, 0, 0.01],
  friction: [GLASS_FRICTION, 0, 1e3],
  restitution: [GLASS_RESTITUTION, 0, 1],
  projectileMass: [0.1, 0, 1e3],
  pushFraction: [0.5, 0, 1],
  pushRadius: [0.1, 1e-4, 1e3],
  releaseSpeed: [0.5, 0, 100],
  maxSpin: [50, 0, 1e3],
  heldGroup: [15, 0, 15],
};
/** Rapier's collision groups of a collider that is in and meets every group. */
const ALL_GROUPS = 0xffff_ffff;

/**
 * A `GlassPane`'s physics in the user's own `@dimforge/rapier3d-compat`
 * world: the held glass is one fixed body at the pane's pose (a collider
 * per convex part of every held piece), and each piece that falls becomes
 * a dynamic body with one convex collider per convex part, the engine's
 * mass, centre of mass and inertia, and the projectile's push as its
 * initial velocity (its spin once it is clear of the pane: `ShardBody.spin`;
 * until then it ignores the held glass, see `heldGroup`). Its meshes are the children of `shards` (add it to the
 * scene); `update()` after each `world.step()` moves them.
 *
 * The pane may be anywhere (the GlassPane's world matrix: nested parents,
 * any rotation) but not scaled: a body is rigid, so size the pane by its
 * width, height and thickness instead (a RangeError otherwise).
 */
export class RapierGlass {
  /** The rapier module given. */
  readonly rapier: Rapier;
  /** The user's world. */
  readonly world: RAPIER.World;
  /** The pane. */
  readonly glass: GlassPane;
  /** The held glass: a fixed body at the pane frame's pose. */
  readonly held: RAPIER.RigidBody;
  /** The falling shards' meshes (add this group to the scene). */
  readonly shards = new THREE.Group();
  #bodies: ShardBody[] = [];
  #leaving: Leaving[] = [];
  readonly #colliderOptions: ColliderOptions;
  readonly #push: PushModel;
  readonly #releaseSpeed: number;
  readonly #maxSpin: number;
  readonly #ccd: boolean;
  /** Groups of the held glass's colliders, and of a leaving shard's. */
  readonly #groups: { held: number; leaving: number };
  #heldColliders: RAPIER.Collider[] = [];
  #dropped = 0;
  #strikes = -1;

  /** Throws a TypeError for arguments of the wrong kind or an unknown
   * option, a RangeError for an option out of range or a scaled pane. */
  constructor(rapier: Rapier, world: RAPIER.World, glass: GlassPane, options?: RapierGlassOptions) {
    if (typeof rapier !== 'object' || rapier === null || typeof rapier.RigidBodyDesc?.dynamic !== 'function' || typeof rapier.ColliderDesc?.convexHull !== 'function') {
      throw new TypeError("RapierGlass: rapier must be the module of '@dimforge/rapier3d-compat' (after its init())");
    }
    if (typeof rapier.World !== 'function' || !(world instanceof rapier.World)) {
      throw new TypeError('RapierGlass: world must be a World of the rapier module given');
    }
    if (!(glass instanceof GlassPane)) throw new TypeError('RapierGlass: glass must be a GlassPane');
    const o = optionsObject('RapierGlass options', options, [...OPTIONS, 'ccd'], true);
    if (o.ccd !== undefined && typeof o.ccd !== 'boolean') throw new TypeError("RapierGlass options: 'ccd' must be a boolean");
    this.#ccd = o.ccd !== false;
    const value = (key: (typeof OPTIONS)[number]): number => {
      const [fallback, min, max] = RANGES[key];
      const v = o[key];
      if (v === undefined) return fallback;
      if (typeof v !== 'number') throw new TypeError(`RapierGlass options: '${key}' must be a number`);
      if (!(v >= min && v <= max)) throw new RangeError(`RapierGlass options: '${key}' is ${v}, allowed ${min} to ${max}`);
      return v;
    };
    this.rapier = rapier;
    this.world = world;
    this.glass = glass;
    this.#colliderOptions = { inset: value('inset'), friction: value('friction'), restitution: value('restitution') };
    this.#push = { projectileMass: value('projectileMass'), pushFraction: value('pushFraction'), pushRadius: value('pushRadius') };
    this.#releaseSpeed = value('releaseSpeed');
    this.#maxSpin = value('maxSpin');
    const bit = value('heldGroup');
    if (!Number.isInteger(bit)) throw new RangeError(`RapierGlass options: 'heldGroup' is ${bit}, a bit from 0 to 15`);
    const others = 0xffff & ~(1 << bit);
    // Rapier's groups: memberships in the high 16 bits, the filter in the low.
    this.#groups = { held: ((1 << bit) << 16) | 0xffff, leaving: ((others << 16) | others) >>> 0 };
    const pose = this.#pose();
    this.held = world.createRigidBody(rapier.RigidBodyDesc.fixed().setTranslation(pose.position.x, pose.position.y, pose.position.z).setRotation(pose.rotation));
    this.shards.name = 'splitter-shards';
    this.#rebuildHeld();
  }

  /** The falling shards, in the order they fell (`clear()` starts a new list). */
  get bodies(): readonly ShardBody[] {
    return this.#bodies;
  }

  /** `glass.hit(worldPoint, velocity, options)` (see there), then
   * `release` of what it freed, pushed by this hit. */
  hit(worldPoint: THREE.Vector3, velocity: number, options?: HitOptions): StrikeReport {
    const report = this.glass.hit(worldPoint, velocity, options);
    const direction = options?.direction;
    this.release({ point: worldPoint, velocity: this.#normalSpeed(velocity, direction), direction });
    return report;
  }

  /** `glass.hitIntersection(…)` (see there), then `release` of what it
   * freed, pushed by this hit. */
  hitIntersection(intersection: THREE.Intersection, velocity: number, options?: HitOptions & { ray?: THREE.Ray | undefined }): StrikeReport {
    const report = this.glass.hitIntersection(intersection, velocity, options);
    const direction = options?.direction ?? options?.ray?.direction;
    this.release({ point: intersection.point, velocity: this.#normalSpeed(velocity, direction), direction });
    return report;
  }

  /**
   * Knocks every loose piece out of the pane (`pane.knockOutLoose()`),
   * gives each piece that fell since the last call a body (pushed by
   * `impact` when given, else only the release speed out of the front),
   * rebuilds the held glass's colliders, and returns the new bodies. Call
   * it after striking `glass` yourself; `hit` calls it.
   */
  release(impact?: Impact): ShardBody[] {
    const pane = this.glass.pane;
    pane.knockOutLoose();
    this.glass.refresh();
    const fallen = pane.fallen();
    if (fallen.count < this.#dropped) this.#dropped = 0; // the pane was reset
    const pieces: number[] = [];
    for (let i = this.#dropped; i < fallen.count; i++) pieces.push(i);
    this.#dropped = fallen.count;
    const pose = this.#pose();
    const out = this.#outOfPane(impact);
    let kicks: { impulse: number; x: number; y: number }[] | undefined;
    if (impact !== undefined) {
      const at = this.glass.frame.worldToLocal(impact.point.clone());
      kicks = pushes(fallen, pieces, at.x, at.y, Math.max(0, impact.velocity), this.#push);
    }
    const added = pieces.flatMap((i, k) => this.#add(fallen, i, pose, this.#velocity(fallen, i, pose, out, kicks?.[k])) ?? []);
    this.#rebuildHeld();
    return added;
  }

  /** After `world.step()`: moves each shard mesh to its body, and the held
   * glass's body to the pane's pose (should the pane have moved). */
  update(): void {
    const pose = this.#pose();
    const t = this.held.translation();
    const q = this.held.rotation();
    const p = pose.position;
    const r = pose.rotation;
    if (t.x !== p.x || t.y !== p.y || t.z !== p.z || q.x !== r.x || q.y !== r.y || q.z !== r.z || q.w !== r.w) {
      this.held.setTranslation(p, true);
      this.held.setRotation(r, true);
    }
    this.#leaving = this.#leaving.filter(({ shard, from, out, clear }) => {
      const c = shard.body.worldCom();
      if ((c.x - from.x) * out.x + (c.y - from.y) * out.y + (c.z - from.z) * out.z < clear) return true;
      shard.body.setAngvel(shard.spin, true);
      for (const collider of shard.colliders) collider.setCollisionGroups(ALL_GROUPS);
      return false;
    });
    this.shards.updateWorldMatrix(true, false);
    const inverse = this.shards.matrixWorld.clone().invert();
    const position = new THREE.Vector3();
    const rotation = new THREE.Quaternion();
    const one = new THREE.Vector3(1, 1, 1);
    for (const { body, mesh } of this.#bodies) {
      const bt = body.translation();
      const bq = body.rotation();
      position.set(bt.x, bt.y, bt.z);
      rotation.set(bq.x, bq.y, bq.z, bq.w);
      mesh.matrix.compose(position, rotation, one).premultiply(inverse);
      mesh.matrixWorldNeedsUpdate = true;
    }
  }

  /** Removes every falling shard: bodies, colliders, meshes. */
  clear(): void {
    for (const { body, mesh } of this.#bodies) {
      this.world.removeRigidBody(body);
      mesh.geometry.dispose();
      mesh.removeFromParent();
    }
    this.#bodies = [];
    this.#leaving = [];
  }

  /** `clear()`, and the held glass's body out of the world. The GlassPane
   * is the caller's (its own `dispose()`). */
  dispose(): void {
    this.clear();
    this.world.removeRigidBody(this.held);
    this.#heldColliders = [];
    this.shards.removeFromParent();
  }

  /** The pane frame's pose in the world; a RangeError when scaled. */
  #pose(): PaneFramePose {
    this.glass.updateWorldMatrix(true, true);
    const position = new THREE.Vector3();
    const rotation = new THREE.Quaternion();
    const scale = new THREE.Vector3();
    this.glass.frame.matrixWorld.decompose(position, rotation, scale);
    if ([scale.x, scale.y, scale.z].some((s) => Math.abs(s - 1) > 1e-6)) {
      throw new RangeError(
        `RapierGlass: the GlassPane is scaled in the world (${scale.x}, ${scale.y}, ${scale.z}); physics needs scale 1: size the pane by its width, height and thickness`,
      );
    }
    return { position: { x: position.x, y: position.y, z: position.z }, rotation: { x: rotation.x, y: rotation.y, z: rotation.z, w: rotation.w } };
  }

  /** The part of `velocity` along the pane's normal, m/s. */
  #normalSpeed(velocity: number, direction: THREE.Vector3 | undefined): number {
    if (direction === undefined) return velocity;
    const normal = this.#normal();
    return (velocity * Math.abs(direction.dot(normal))) / direction.length();
  }

  /** The pane's front normal (+z of its frame), world frame. */
  #normal(): THREE.Vector3 {
    return new THREE.Vector3(0, 0, 1).applyQuaternion(this.glass.frame.getWorldQuaternion(new THREE.Quaternion()));
  }

  /** +1 when the pieces leave through the front (+z), −1 through the back
   * (a hit on the front pushes them out of the back). */
  #outOfPane(impact: Impact | undefined): 1 | -1 {
    const d = impact?.direction;
    return d !== undefined && d.dot(this.#normal()) > 0 ? 1 : -1;
  }

  /** Piece `i`'s velocity as it leaves, world frame: the release speed
   * and its push, out of side `out` (pane z); its spin at most `maxSpin`. */
  #velocity(fallen: Shards, i: number, pose: PaneFramePose, out: 1 | -1, kick: { impulse: number; x: number; y: number } | undefined): ShardVelocity {
    const mass = fallen.mass[i]!;
    const impulse = kick !== undefined && mass > 0 ? kick.impulse : 0;
    const speed = this.#releaseSpeed + (mass > 0 ? impulse / mass : 0);
    // Angular: I⁻¹ (r × J), pane frame, with J = (0, 0, out · impulse) at
    // the kick's point on the middle plane.
    const c = fallen.center;
    // r × (0, 0, j): the lever's z part does not turn a push along z.
    const [rx, ry] = kick ? [kick.x - c[3 * i]!, kick.y - c[3 * i + 1]!] : [0, 0];
    const j = out * impulse;
    const torque = { x: ry * j, y: -rx * j, z: 0 };
    const spin = inverseInertiaTimes(principalAxes(fallen.inertia, 6 * i), torque);
    const rate = Math.hypot(spin.x, spin.y, spin.z);
    const keep = rate > this.#maxSpin ? this.#maxSpin / rate : 1;
    return {
      linvel: rotate(pose.rotation, { x: 0, y: 0, z: out * speed }),
      angvel: rotate(pose.rotation, { x: spin.x * keep, y: spin.y * keep, z: spin.z * keep }),
    };
  }

  /** Piece `i` of `fallen` as a body, colliders and mesh; `undefined` when
   * nothing solid is left of it. */
  #add(fallen: Shards, i: number, pose: PaneFramePose, velocity: ShardVelocity): ShardBody | undefined {
    const descs = shardColliderDescs(this.rapier, fallen, i, this.glass.thickness, this.#colliderOptions);
    if (descs.length === 0) return undefined;
    const desc = shardBodyDesc(this.rapier, fallen, i, pose, { linvel: velocity.linvel, angvel: { x: 0, y: 0, z: 0 } });
    const body = this.world.createRigidBody(desc.setCcdEnabled(this.#ccd));
    const colliders = descs.map((d) => this.world.createCollider(d.setCollisionGroups(this.#groups.leaving), body));
    body.recomputeMassPropertiesFromColliders(); // mass() and worldCom() right away, not after a step
    const materials = [this.glass.materials.shardFace, this.glass.materials.shardEdge];
    const mesh = new THREE.Mesh(shardGeometry(fallen, i), materials);
    mesh.name = `shard-${fallen.ids[i]!}`;
    mesh.matrixAutoUpdate = false;
    this.shards.add(mesh);
    const shard: ShardBody = { id: fallen.ids[i]!, mass: fallen.mass[i]!, body, colliders, mesh, spin: velocity.angvel };
    this.#bodies.push(shard);
    const { x, y, z } = body.worldCom();
    const v = velocity.linvel;
    const out = new THREE.Vector3(v.x, v.y, v.z).normalize();
    // Its slab is out of the pane's once it moved a thickness (and 1 mm) away.
    this.#leaving.push({ shard, from: new THREE.Vector3(x, y, z), out, clear: out.lengthSq() > 0 ? this.glass.thickness + 1e-3 : 0 });
    return shard;
  }

  /** The held glass's colliders, again, when the pane changed. */
  #rebuildHeld(): void {
    const pane = this.glass.pane;
    if (pane.strikeCount === this.#strikes && this.#heldColliders.length > 0) return;
    this.#strikes = pane.strikeCount;
    for (const c of this.#heldColliders) this.world.removeCollider(c, false);
    const held = pane.shards();
    const options = { ...this.#colliderOptions, inset: 0 };
    this.#heldColliders = [];
    for (let i = 0; i < held.count; i++) {
      if (held.loose[i] === 1) continue;
      for (const d of shardColliderDescs(this.rapier, held, i, pane.thickness, options)) {
        this.#heldColliders.push(this.world.createCollider(d.setCollisionGroups(this.#groups.held), this.held));
      }
    }
  }
}
