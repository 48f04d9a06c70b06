// GlassWorld: a Pane's shards falling in our rapier world, among the
// user's static boxes, planes and triangle meshes, the pane at any pose.
/// <reference lib="esnext.disposable" preserve="true" />
import { optionsObject } from '../options.js';
import { Pane } from '../pane.js';
import type { StrikeOptions, StrikeReport } from '../types.js';
import { RawPhysicsPane, RawWorld } from './engine.js';
// Its own declaration file: the glue's names DOM types (see npm-inline.mjs).
import type { WorldOptions } from './wasm/world-options.js';
import {
  packEnvironment,
  packPose,
  type Environment,
  type PanePose,
  type Vec3,
} from './environment.js';

/** The options of `new GlassWorld(options)`. */
export interface GlassWorldOptions {
  /** The pane whose shards fall, from `splitter-glass` (a `GlassPane`'s
   * `pane`). It must be intact (never struck, or reset): from then on,
   * strike it through the world (`world.strike`), which strikes the pane
   * and the world's own copy of it alike. */
  pane: Pane;
  /** Where the pane frame (its lower-left corner, mid-thickness) lies in
   * the world. Default: at the origin, unrotated. */
  pose?: PanePose | undefined;
  /** The static scene; default: nothing (the shards fall for ever). */
  environment?: Environment | undefined;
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
 * Strike the pane through the world: `world.strike(…)` strikes `pane` and
 * the world's own copy of it (the same strike gives the same fracture bit
 * for bit, so the copy is the pane), rebuilds the held glass and drops the
 * pieces that came loose, pushed by the projectile out of the pane's back.
 * Read the bodies' poses in bulk with `poses()` each frame.
 *
 * Bad options throw a `TypeError` (wrong type, unknown option) or a
 * `RangeError` (a value out of range; the message names it). Memory is
 * freed by `free()`, `using`, or the garbage collector.
 */
export class GlassWorld {
  /** The pane (the caller's; `free()` leaves it alone). */
  readonly pane: Pane;
  #copy: RawPhysicsPane | undefined;
  #world: RawWorld | undefined;

  /** A world with the pane's held glass at `pose` among `environment`. */
  constructor(options: GlassWorldOptions) {
    const o = optionsObject('GlassWorld options', options, OPTIONS, false);
    if (!(o.pane instanceof Pane)) {
      throw new TypeError("GlassWorld options: 'pane' must be a Pane from splitter-glass");
    }
    const pane = o.pane;
    if (pane.strikeCount !== 0 || pane.fallenCount !== 0) {
      throw new RangeError(
        `GlassWorld options: 'pane' must be intact (it has taken ${pane.strikeCount} strikes): make the world first, then strike through it, or reset the pane`,
      );
    }
    const pose = packPose(o.pose);
    const env = packEnvironment(o.environment);
    const physics = o.physics;
    if (physics !== undefined && (typeof physics !== 'object' || physics === null)) {
      throw new TypeError("GlassWorld options: 'physics' must be a WorldOptions object");
    }
    // The same pane in the physics module: a rectangle, or the pane's own outline.
    const outline = pane.outline;
    const copy =
      outline === undefined
        ? new RawPhysicsPane(pane.width, pane.height, pane.thickness, pane.glass)
        : RawPhysicsPane.withOutline(Float64Array.from(outline.flat()), pane.thickness, pane.glass);
    try {
      this.#world = RawWorld.inEnvironment(
        copy,
        pose,
        env.boxes,
        env.planes,
        env.meshVertices,
        env.meshIndices,
        env.meshSizes,
        env.gravity,
        (physics as WorldOptions | undefined) ?? null,
      );
    } catch (e) {
      copy.free();
      throw e;
    }
    this.#copy = copy;
    this.pane = pane;
  }

  get #raw(): RawWorld {
    if (this.#world === undefined) throw new Error('this GlassWorld has been freed');
    return this.#world;
  }

  /** The physics settings in use, every option filled in. */
  get options(): Required<WorldOptions> {
    return this.#raw.options;
  }

  /**
   * Strikes the pane (see `StrikeOptions`: pane frame, metres, m/s) and
   * follows it: the held glass is rebuilt and, with `release` `'onStrike'`
   * (the default), every loose piece leaves the pane now, in the pane and
   * in the world alike (`pane.knockOutLoose()`); each becomes a body
   * pushed by the projectile out of the pane's back (its −z, turned with
   * the pose) at 0.5 m/s at least. Throws as `pane.strike` does (nothing
   * changes then), and an `Error` if the pane was struck, knocked out or
   * reset other than through this world.
   */
  strike(options: StrikeOptions): WorldStrikeReport {
    const raw = this.#raw;
    const copy = this.#copy!;
    this.#check();
    const report = this.pane.strike(options);
    copy.strike(options.x, options.y, options.velocity, options.seed ?? 0).free();
    if (raw.release === 'onStrike') this.pane.knockOutLoose();
    const falling = raw.struck(copy);
    this.#check();
    return { ...report, falling };
  }

  /**
   * Knocks every loose piece still in place out of the pane (with
   * `release` `'onKnockOut'` they wait there after a strike) and drops
   * them, moving at `push` (m/s, world frame; default none). Returns how
   * many started to fall.
   */
  knockOut(options?: { push?: Vec3 | undefined }): number {
    const o = optionsObject('knockOut options', options, KNOCK_OPTIONS, true);
    const push = o.push === undefined ? [0, 0, 0] : vec3('knockOut options: push', o.push);
    const raw = this.#raw;
    this.#check();
    this.pane.knockOutLoose();
    const n = raw.knockOut(this.#copy!, push[0]!, push[1]!, push[2]!);
    this.#check();
    return n;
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

  /** Frees the world's memory now (the pane is the caller's); using it
   * afterwards throws. Calling it again does nothing. */
  free(): void {
    this.#world?.free();
    this.#copy?.free();
    this.#world = undefined;
    this.#copy = undefined;
  }

  /** Throws unless the world's copy is the pane, bit for bit. */
  #check(): void {
    const copy = this.#copy!;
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
