// GlassWorld: a Pane's shards falling in our rapier world, among the
// user's static boxes, planes and triangle meshes (or Splitter's demo
// room), the pane at any pose.
/// <reference lib="esnext.disposable" preserve="true" />
import { optionsObject } from '../options.js';
import { Pane, paneInModule, rawOf } from '../pane.js';
import type { PaneOptions, StrikeOptions, StrikeReport } from '../types.js';
import { PHYSICS_MODULE, RawPhysicsPane, RawWorld } from './engine.js';
// Its own declaration file: the glue's names DOM types (see npm-inline.mjs).
import type { Release, WorldOptions } from './wasm/world-options.js';
import {
  packEnvironment,
  packPose,
  type Environment,
  type PanePose,
  type Vec3,
} from './environment.js';
import { readRoom, type RoomLayout } from './room.js';

/** The options of `new GlassWorld(options)`. */
export interface GlassWorldOptions {
  /** The pane whose shards fall: either `PaneOptions` (as for `new
   * Pane`), and the world makes the pane itself, beside its physics
   * (`world.pane`; each strike is computed once; strike it through
   * `world.strike`, or with `world.pane.strike` followed by
   * `world.followStrike()`), or a `Pane` from `splitter-glass` (a
   * `GlassPane`'s `pane`), which must be intact (never struck, or reset):
   * the world then keeps its own copy of it, and every strike must go
   * through `world.strike`, which strikes the pane and the copy alike
   * (computed twice). */
  pane: Pane | PaneOptions;
  /** Where the pane frame (its lower-left corner, mid-thickness) lies in
   * the world. Default: at the origin, unrotated. Not with `'room'`. */
  pose?: PanePose | undefined;
  /** The static scene; default: nothing (the shards fall for ever).
   * `'room'`: Splitter's demo room built around the pane (floor, ceiling,
   * four walls, the pane in a frame in the window wall, a
   * shaped pane's frame and wall following its outline), the pane where
   * the room puts it (`world.room.paneOrigin`), gravity 9.81 m/s² along
   * −y, the floor guard on the room's floor. */
  environment?: Environment | 'room' | undefined;
  /** The physics settings (projectile, solver, sleep …; see
   * `WorldOptions`). `floorGuard` (default true) keeps to the
   * environment's floor plane: the highest plane with normal +y when
   * gravity is straight down; without one it is off. */
  physics?: WorldOptions | undefined;
}

/** What `world.strike` did: the pane's strike report, and how many pieces
 * started to fall. */
export interface WorldStrikeReport extends StrikeReport {
  /** Pieces that left the pane with this strike (bodies appended). */
  readonly falling: number;
}

const OPTIONS = ['pane', 'pose', 'environment', 'physics'] as const;
const KNOCK_OPTIONS = ['push'] as const;

/**
 * A pane's shards as rigid bodies in Splitter's own rapier world (a
 * WebAssembly module of its own, inlined in this subpath): the glass still
 * held is one fixed body at the pane's pose, every piece that falls out of
 * it is a dynamic body, stepped at a fixed 1/60 s. World frame: metres,
 * the user's axes; gravity default 9.81 m/s² along −y.
 *
 * Strike the pane through the world: `world.strike(…)` strikes the pane,
 * rebuilds the held glass and drops the pieces that came loose, pushed by
 * the projectile out of the pane's back. Read the bodies' poses in bulk
 * with `poses()` each frame.
 *
 * Bad options throw a `TypeError` (wrong type, unknown option) or a
 * `RangeError` (a value out of range; the message names it). Memory is
 * freed by `free()`, `using`, or the garbage collector.
 */
export class GlassWorld {
  /** The pane: the world's own (made from `PaneOptions`; `free()` frees
   * it too) or the caller's (`free()` leaves it alone). */
  readonly pane: Pane;
  /** The room, for a world made with `environment: 'room'`; else
   * undefined. */
  readonly room: RoomLayout | undefined;
  /** The world's copy of a caller's pane; undefined when the world made
   * the pane itself. */
  #copy: RawPhysicsPane | undefined;
  #world: RawWorld | undefined;

  /** A world with the pane's held glass at `pose` among `environment`. */
  constructor(options: GlassWorldOptions) {
    const o = optionsObject('GlassWorld options', options, OPTIONS, false);
    const environment = o.environment;
    const room = environment === 'room';
    if (typeof environment === 'string' && !room) {
      throw new TypeError(`GlassWorld options: 'environment' must be an Environment object or 'room', got '${environment}'`);
    }
    if (room && o.pose !== undefined) {
      throw new TypeError("GlassWorld options: 'pose' cannot be given with environment 'room' (the room places the pane)");
    }
    const physics = o.physics;
    if (physics !== undefined && (typeof physics !== 'object' || physics === null)) {
      throw new TypeError("GlassWorld options: 'physics' must be a WorldOptions object");
    }
    const pose = room ? undefined : packPose(o.pose);
    const env = room ? undefined : packEnvironment(environment as Environment | undefined);
    const given = o.pane;
    let pane: Pane;
    let copy: RawPhysicsPane | undefined;
    if (given instanceof Pane) {
      if (given.strikeCount !== 0 || given.fallenCount !== 0) {
        throw new RangeError(
          `GlassWorld options: 'pane' must be intact (it has taken ${given.strikeCount} strikes): make the world first, then strike through it, or reset the pane`,
        );
      }
      pane = given;
      // The same pane in the physics module: a rectangle, or the pane's own outline.
      const outline = given.outline;
      copy =
        outline === undefined
          ? new RawPhysicsPane(given.width, given.height, given.thickness, given.glass)
          : RawPhysicsPane.withOutline(Float64Array.from(outline.flat()), given.thickness, given.glass);
    } else if (typeof given === 'object' && given !== null && !Array.isArray(given)) {
      pane = paneInModule(PHYSICS_MODULE, given as PaneOptions);
    } else {
      throw new TypeError("GlassWorld options: 'pane' must be a Pane from splitter-glass or a PaneOptions object");
    }
    const held = copy ?? (rawOf(pane) as RawPhysicsPane);
    const settings = (physics as WorldOptions | undefined) ?? null;
    let world: RawWorld;
    try {
      world =
        env === undefined
          ? new RawWorld(held, settings)
          : RawWorld.inEnvironment(
              held,
              pose!,
              env.boxes,
              env.planes,
              env.meshVertices,
              env.meshIndices,
              env.meshSizes,
              env.gravity,
              settings,
            );
    } catch (e) {
      if (copy === undefined) pane.free();
      else copy.free();
      throw e;
    }
    this.room = room ? readRoom(world.room()) : undefined;
    this.#world = world;
    this.#copy = copy;
    this.pane = pane;
  }

  get #raw(): RawWorld {
    if (this.#world === undefined) throw new Error('this GlassWorld has been freed');
    return this.#world;
  }

  /** The pane as the physics module holds it: the copy, or the world's own. */
  get #held(): RawPhysicsPane {
    return this.#copy ?? (rawOf(this.pane) as RawPhysicsPane);
  }

  /** The physics settings in use, every option filled in. */
  get options(): Required<WorldOptions> {
    return this.#raw.options;
  }

  /** When freed pieces fall: `'onStrike'` (right after the strike, the
   * default) or `'onKnockOut'` (they wait in the pane for `knockOut`).
   * Settable between strikes; pieces already falling are left alone. A
   * value other than these two throws (TypeError, RangeError). */
  get release(): Release {
    return this.#raw.release;
  }

  set release(mode: Release) {
    this.#raw.release = mode;
  }

  /**
   * Strikes the pane (see `StrikeOptions`: pane frame, metres, m/s) and
   * follows it: the held glass is rebuilt and, with `release` `'onStrike'`
   * (the default), every loose piece leaves the pane now (as
   * `pane.knockOutLoose()`); each becomes a body pushed by the projectile
   * out of the pane's back (its −z, turned with the pose) at 0.5 m/s at
   * least. Throws as `pane.strike` does (nothing changes then), and, for
   * a caller's pane, an `Error` if it was struck, knocked out or reset
   * other than through this world.
   */
  strike(options: StrikeOptions): WorldStrikeReport {
    const raw = this.#raw;
    const copy = this.#copy;
    if (copy === undefined) {
      const report = this.pane.strike(options);
      return { ...report, falling: this.followStrike() };
    }
    this.#check();
    const report = this.pane.strike(options);
    copy.strike(options.x, options.y, options.velocity, options.seed ?? 0).free();
    if (raw.release === 'onStrike') this.pane.knockOutLoose();
    const falling = raw.struck(copy);
    this.#check();
    return { ...report, falling };
  }

  /**
   * Follows the last `world.pane.strike(…)` as `strike` does (held glass
   * rebuilt, freed pieces dropped as `release` says, pushed by that
   * strike's projectile); returns how many started to fall. For a world
   * that made its pane, so that the strike (in a click handler) and the
   * physics (a frame later) can be apart. Throws an `Error` for a
   * caller's pane (strike that through `world.strike`), a `RangeError`
   * when the pane has not been struck since it was made or reset.
   */
  followStrike(): number {
    const raw = this.#raw;
    if (this.#copy !== undefined) {
      throw new Error('GlassWorld: followStrike is for a pane the world made; strike a caller\'s pane through world.strike');
    }
    return raw.struck(this.#held);
  }

  /**
   * Rebuilds the held glass after strikes without dropping anything: for
   * when the loose pieces are knocked out of `world.pane` and shown
   * without bodies (`pane.knockOutLoose()`), e.g. the tens of thousands of
   * a tempered pane's dice. For a caller's pane, `strike` has done it.
   */
  syncHeld(): void {
    const raw = this.#raw;
    this.#check();
    raw.sync(this.#held);
  }

  /**
   * Knocks every loose piece still in place out of the pane (with
   * `release` `'onKnockOut'` they wait there after a strike) and drops
   * them, with every fallen piece not yet falling, moving at `push` (m/s,
   * world frame; default none). Returns how many started to fall.
   */
  knockOut(options?: { push?: Vec3 | undefined }): number {
    const o = optionsObject('knockOut options', options, KNOCK_OPTIONS, true);
    const push = o.push === undefined ? [0, 0, 0] : vec3('knockOut options: push', o.push);
    const raw = this.#raw;
    this.#check();
    if (this.#copy !== undefined) this.pane.knockOutLoose();
    const n = raw.knockOut(this.#held, push[0]!, push[1]!, push[2]!);
    this.#check();
    return n;
  }

  /** The intact pane again (`pane.reset()`), no bodies, the held glass
   * rebuilt. */
  reset(): void {
    const raw = this.#raw;
    this.pane.reset();
    this.#copy?.reset();
    raw.reset();
    raw.sync(this.#held);
  }

  /** Advances the simulation by `steps` fixed steps of 1/60 s (default 1:
   * call it once per frame at 60 Hz). */
  step(steps = 1): void {
    if (!Number.isInteger(steps) || steps < 0 || steps > 1e6) {
      throw new RangeError(`step: steps must be an integer from 0 to 1000000, got ${String(steps)}`);
    }
    const raw = this.#raw;
    for (let i = 0; i < steps; i++) raw.step();
  }

  /** How many bodies there are (falling or lying). */
  get bodyCount(): number {
    return this.#raw.bodyCount();
  }

  /** How many bodies are asleep (at rest). */
  get sleepingCount(): number {
    return this.#raw.sleepingCount();
  }

  /** The fragment id of each body, in body order: body `i` is the piece of
   * `pane.fallen()` whose `ids` entry is `ids()[i]`. */
  ids(): Uint32Array {
    return this.#raw.bodyFragmentIds();
  }

  /**
   * Every body's pose in one call: 7 floats per body, in body order,
   * `tx, ty, tz, qx, qy, qz, qw`, mapping the shard's own coordinates (the
   * pane frame, metres: those of `pane.fallen()`'s positions) to the world,
   * `world = rotate(q, local) + t`. A mesh of that geometry placed in the
   * world frame takes `position.fromArray(p, 7 i)` and
   * `quaternion.fromArray(p, 7 i + 3)`. The array is fresh each call.
   */
  poses(): Float32Array {
    return this.#raw.bodyTransforms();
  }

  /** Frees the world's memory now, and the pane if the world made it (a
   * caller's pane is left alone); using it afterwards throws. Calling it
   * again does nothing. */
  free(): void {
    const owned = this.#world !== undefined && this.#copy === undefined;
    this.#world?.free();
    this.#copy?.free();
    if (owned) this.pane.free();
    this.#world = undefined;
    this.#copy = undefined;
  }

  /** Throws unless the world's copy is the pane, bit for bit (a pane the
   * world made is its own copy). */
  #check(): void {
    const copy = this.#copy;
    if (copy === undefined) return;
    if (copy.fingerprint() !== this.pane.fingerprint() || copy.fallenCount() !== this.pane.fallenCount) {
      throw new Error(
        'GlassWorld: the pane was struck, knocked out or reset other than through this world; make a new world for it',
      );
    }
  }
}

export interface GlassWorld {
  /** `free()`, for `using world = new GlassWorld(…)`. */
  [Symbol.dispose](): void;
}

if (typeof Symbol.dispose === 'symbol') {
  GlassWorld.prototype[Symbol.dispose] = GlassWorld.prototype.free;
}

function vec3(what: string, value: unknown): number[] {
  if (!Array.isArray(value) || value.length !== 3 || !value.every((v) => typeof v === 'number')) {
    throw new TypeError(`${what} must be an array of 3 numbers`);
  }
  return value as number[];
}
