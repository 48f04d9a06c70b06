// The one place that talks to the wasm module (docs/wasm-api.md): loads it,
// owns the Pane and the World, frees wasm objects, and hands out plain
// TypeScript data. Everything else in the app works with these types.

import init, { Pane, World, type ShardMesh } from './wasm/splitter_wasm.js';
import wasmUrl from './wasm/splitter_wasm_bg.wasm?url';

export type Vec3 = [number, number, number];

/**
 * When the loose pieces a strike frees leave the pane: right after the
 * strike, pushed by the projectile, or only when knocked out (right click
 * / R), as in the 2004 report.
 */
export type Release = 'onStrike' | 'onKnockOut';
export const RELEASES: readonly Release[] = ['onStrike', 'onKnockOut'];

export function isRelease(s: string): s is Release {
  return (RELEASES as readonly string[]).includes(s);
}

/** Kinds of the room's static boxes, as numbered by `World.room()`. */
export const BoxKind = { Floor: 0, Ceiling: 1, Wall: 2, Frame: 3 } as const;
export type BoxKind = (typeof BoxKind)[keyof typeof BoxKind];

export interface RoomBox {
  center: Vec3;
  half: Vec3;
  kind: BoxKind;
}

export interface Room {
  /** World position of the pane frame's origin (lower-left, mid-thickness). */
  paneOrigin: Vec3;
  boxes: RoomBox[];
  /**
   * A shaped pane's frame and the wall around it: 8 numbers per triangle
   * (world x0, y0, x1, y1, x2, y2, m, CCW from +z; halfDepth; kind 3 frame
   * or 2 wall), each a prism from z = -halfDepth to +halfDepth. Empty for
   * a rectangle (whose frame is four boxes).
   */
  fill: Float64Array;
  /** Corners of the room's inside (the air), world frame. */
  innerMin: Vec3;
  innerMax: Vec3;
}

/** The pane shapes the engine knows (`Pane.shaped(shape, w, h, t, glass)`). */
export const SHAPES = ['rectangle', 'circle', 'ellipse', 'arch', 'rounded', 'car'] as const;
export type ShapeName = (typeof SHAPES)[number];

export function isShape(s: string): s is ShapeName {
  return (SHAPES as readonly string[]).includes(s);
}

/** The kinds of glass the engine knows (`new Pane(w, h, t, glass)`). */
export const GLASS_KINDS = ['annealed', 'tempered', 'laminated'] as const;
export type GlassKind = (typeof GLASS_KINDS)[number];

export function isGlassKind(s: string): s is GlassKind {
  return (GLASS_KINDS as readonly string[]).includes(s);
}

/** What a strike landed on: held glass, a loose piece still in place, or a hole. */
export type HitKind = 'glass' | 'loose' | 'hole';

export interface StrikeOutcome {
  hit: HitKind;
  /** Id of the piece struck (undefined for a hole). */
  fragment: number | undefined;
  broke: boolean;
  radials: number;
  /** m/s; NaN unless hit = glass. */
  limit: number;
  /** m/s; NaN unless hit = glass. */
  energy: number;
  /** Time the engine's strike took, ms (the physics' held glass is synced later). */
  ms: number;
}

/** One fragment's solid, copied out of wasm memory (pane frame). */
export interface FragmentMesh {
  id: number;
  loose: boolean;
  positions: Float32Array;
  normals: Float32Array;
  uvs: Float32Array;
  indices: Uint32Array;
  /** Centre of mass, pane frame. */
  center: Vec3;
}

export interface Bodies {
  /** Fragment id per body. */
  fragmentIds: Uint32Array;
  /** 7 per body: tx, ty, tz, qx, qy, qz, qw (shard-local = pane frame → world). */
  transforms: Float32Array;
}

let loaded: Promise<void> | null = null;

/** Loads and instantiates the wasm module once. */
export function loadEngine(): Promise<void> {
  loaded ??= init({ module_or_path: wasmUrl }).then(warmUp);
  return loaded;
}

/**
 * One throwaway strike and fall at load: the module's memory grows to a
 * broken pane's size, and the browser compiles the engine's and the
 * physics' code paths, here rather than in the first click's handler or
 * the first physics step (which otherwise takes 100+ ms while the wasm
 * tier-up compiles rapier; later steps with 300 shards take 1–2 ms).
 */
function warmUp(): void {
  const pane = new Pane(1.4, 1.4, 0.006);
  const world = new World(pane);
  try {
    const report = pane.strike(0.7, 0.7, 40, 0);
    report.free();
    pane.crackSegments();
    world.sync(pane);
    world.knockOut(pane, 0, 0, -1.5);
    for (let i = 0; i < 20; i++) world.step();
    world.bodyTransforms();
  } finally {
    world.free();
    pane.free();
  }
  // Tempered glass's dicing code too, on a small pane (about 1 800 dice,
  // a few ms), so that the first tempered strike runs compiled code.
  const tempered = new Pane(0.3, 0.3, 0.006, 'tempered');
  try {
    tempered.strike(0.15, 0.15, 100, 0).free();
  } finally {
    tempered.free();
  }
}

interface Freeable {
  free(): void;
}

function freeIfClass(value: unknown): void {
  if (typeof value === 'object' && value !== null && 'free' in value) {
    const f = (value as Freeable).free;
    if (typeof f === 'function') (value as Freeable).free();
  }
}

function errorText(err: unknown): string {
  return err instanceof Error ? err.message : String(err);
}

function toHit(s: string): HitKind {
  return s === 'loose' || s === 'hole' ? s : 'glass';
}

/** A glass pane in its room: the fracture (Pane) and its physics (World). */
export class Engine {
  readonly width: number;
  readonly height: number;
  readonly thickness: number;
  readonly glass: GlassKind;
  readonly shape: ShapeName;
  readonly room: Room;
  private pane: Pane;
  private world: World;
  /** The held glass changed since the world last saw it. */
  private unsynced = false;

  /** Throws the engine's message on bad sizes. */
  constructor(
    width: number,
    height: number,
    thickness: number,
    glass: GlassKind = 'annealed',
    release: Release = 'onStrike',
    shape: ShapeName = 'rectangle',
  ) {
    this.pane = shape === 'rectangle' ? new Pane(width, height, thickness, glass) : Pane.shaped(shape, width, height, thickness, glass);
    this.shape = shape;
    try {
      this.world = new World(this.pane, { release });
    } catch (err) {
      this.pane.free();
      throw new Error(errorText(err));
    }
    this.width = this.pane.width;
    this.height = this.pane.height;
    this.thickness = this.pane.thickness;
    const g = this.pane.glass;
    this.glass = isGlassKind(g) ? g : glass;
    this.room = readRoom(this.world);
  }

  /**
   * Strikes the pane at (x, y) in the pane frame. Throws the engine's error.
   * A strike that broke leaves the physics' held glass stale until
   * `syncWorld()` (cheap to defer, costly to do in the click handler).
   */
  strike(x: number, y: number, velocity: number, seed: number): StrikeOutcome {
    const t0 = performance.now();
    const report = this.pane.strike(x, y, velocity, seed);
    const outcome: StrikeOutcome = {
      hit: toHit(report.hit),
      fragment: report.fragment,
      broke: report.broke,
      radials: report.radials,
      limit: report.limit,
      energy: report.energy,
      ms: 0,
    };
    freeIfClass(report);
    if (outcome.broke) this.unsynced = true;
    outcome.ms = performance.now() - t0;
    return outcome;
  }

  /** True while the physics' held glass lags behind the pane. */
  get needsSync(): boolean {
    return this.unsynced;
  }

  /** Rebuilds the physics' held glass if a strike changed it; returns ms spent. */
  syncWorld(): number {
    if (!this.unsynced) return 0;
    const t0 = performance.now();
    this.world.sync(this.pane);
    this.unsynced = false;
    return performance.now() - t0;
  }

  /** Strikes since the last reset (those that did not break included). */
  strikeCount(): number {
    return this.pane.strikeCount();
  }

  fragmentCount(): number {
    return this.pane.fragmentCount();
  }

  looseCount(): number {
    return this.pane.looseCount();
  }

  /** Id of each fragment in place, in fragment order (ids last across strikes). */
  fragmentIds(): Uint32Array {
    return this.pane.fragmentIds();
  }

  /** 1 where the fragment in place is loose, in fragment order. */
  fragmentLoose(): Uint8Array {
    return this.pane.fragmentLoose();
  }

  /** The solid of fragment `index` (fragment order: the pieces in place). */
  fragment(index: number): FragmentMesh {
    return copyMesh(this.pane.shardMesh(index));
  }

  /** Ids of the pieces knocked out of the pane so far, in the order they fell. */
  fallenIds(): Uint32Array {
    return this.pane.fallenIds();
  }

  /** The solid of fallen piece `index` (in the order they fell). */
  fallen(index: number): FragmentMesh {
    return copyMesh(this.pane.fallenMesh(index));
  }

  /**
   * Knocks every loose piece in place out of the pane without the physics
   * (no bodies); returns their ids. For tempered glass, whose tens of
   * thousands of dice the physics cannot carry at interactive rates.
   */
  knockOutLoose(): Uint32Array {
    return this.pane.knockOutLoose();
  }

  /** x0, y0, x1, y1, … of every crack edge, pane frame. */
  cracks(): Float32Array {
    return this.pane.crackSegments();
  }

  /** The pane's outline, x0, y0, x1, y1, … (pane frame, m; empty for a rectangle). */
  outline(): Float64Array {
    return this.pane.outline ?? new Float64Array(0);
  }

  /**
   * t0, t1, … per crack edge: seconds after its strike's impact when the
   * break's front reached each end (in the order of `cracks()`).
   */
  crackTimes(): Float32Array {
    return this.pane.crackTimes();
  }

  /** The strike that grew each crack edge (as floats, for the GPU). */
  crackStrikes(): Float32Array {
    return Float32Array.from(this.pane.crackStrikes());
  }

  /**
   * Contact events since the last call, 4 floats each: fragment id,
   * impulse (N·s), area (m²), what was hit (0 room, 1 another piece, 2
   * held glass or frame); null while the physics does not report them.
   */
  takeImpacts(): Float32Array | null {
    const world = this.world as unknown as { takeImpacts?: () => Float32Array };
    return typeof world.takeImpacts === 'function' ? world.takeImpacts() : null;
  }

  /**
   * Every loose fragment in place leaves the pane, and every fallen piece
   * not yet falling (those a strike knocked out too) becomes a body with
   * this velocity (m/s); returns how many started to fall.
   */
  knockOut(push: Vec3): number {
    this.syncWorld();
    return this.world.knockOut(this.pane, push[0], push[1], push[2]);
  }

  /**
   * Only the pieces that left the pane and are not falling yet (e.g. the
   * loose piece a strike knocked out) become bodies with this velocity
   * (m/s); the loose pieces in place stay. Returns how many started to fall.
   */
  dropFallen(push: Vec3): number {
    this.syncWorld();
    return this.world.dropFallen(this.pane, push[0], push[1], push[2]);
  }

  /**
   * Follows the last strike (call it once after each strike, in place of
   * `syncWorld`): the held glass is rebuilt and, with release `onStrike`,
   * every loose piece leaves the pane; whatever left it (with `onKnockOut`
   * only a struck loose piece) becomes a body pushed by the projectile,
   * pieces near the impact hardest. Returns how many started to fall.
   */
  struck(): number {
    const n = this.world.struck(this.pane);
    this.unsynced = false;
    return n;
  }

  /** When freed pieces fall, from the next `struck` on. */
  get release(): Release {
    const r = this.world.release;
    return isRelease(r) ? r : 'onStrike';
  }

  set release(mode: Release) {
    this.world.release = mode;
  }

  /** One fixed step of 1/60 s. */
  step(): void {
    this.world.step();
  }

  bodyCount(): number {
    return this.world.bodyCount();
  }

  sleepingCount(): number {
    return this.world.sleepingCount();
  }

  /** 7 per body: tx, ty, tz, qx, qy, qz, qw. */
  bodyTransforms(): Float32Array {
    return this.world.bodyTransforms();
  }

  bodies(): Bodies {
    return {
      fragmentIds: this.world.bodyFragmentIds(),
      transforms: this.world.bodyTransforms(),
    };
  }

  /** Intact pane again, no falling bodies. */
  reset(): void {
    this.world.reset();
    this.pane.reset();
    this.world.sync(this.pane);
    this.unsynced = false;
  }

  /** glTF 2.0 binary of every shard. */
  exportGlb(): Uint8Array {
    return this.pane.exportGlb();
  }

  fingerprint(): string {
    return this.pane.fingerprint();
  }

  dispose(): void {
    this.world.free();
    this.pane.free();
  }
}

/** What a strike at the centre of a default pane does (for tests of its sound). */
export function probeStrike(glass: GlassKind, velocity: number, seed: number): { broke: boolean; energy: number; fragments: number } {
  const pane = new Pane(1.4, 1.4, 0.006, glass);
  try {
    const report = pane.strike(0.7, 0.7, velocity, seed);
    const out = { broke: report.broke, energy: report.energy, fragments: pane.fragmentCount() + pane.fallenCount() };
    freeIfClass(report);
    return out;
  } finally {
    pane.free();
  }
}

function copyMesh(m: ShardMesh): FragmentMesh {
  const c = m.center;
  const out: FragmentMesh = {
    id: m.id,
    loose: m.loose,
    positions: m.positions,
    normals: m.normals,
    uvs: m.uvs,
    indices: m.indices,
    center: [c[0], c[1], c[2]],
  };
  m.free();
  return out;
}

function vec3(a: Float64Array): Vec3 {
  return [a[0], a[1], a[2]];
}

function readRoom(world: World): Room {
  const layout = world.room();
  const origin = layout.paneOrigin;
  const raw = layout.boxes;
  const fill = layout.fill;
  const innerMin = vec3(layout.innerMin);
  const innerMax = vec3(layout.innerMax);
  freeIfClass(layout);
  const boxes: RoomBox[] = [];
  for (let i = 0; i + 6 < raw.length; i += 7) {
    boxes.push({
      center: [raw[i], raw[i + 1], raw[i + 2]],
      half: [raw[i + 3], raw[i + 4], raw[i + 5]],
      kind: toKind(raw[i + 6]),
    });
  }
  return { paneOrigin: vec3(origin), boxes, fill, innerMin, innerMax };
}

function toKind(k: number): BoxKind {
  switch (Math.round(k)) {
    case 0:
      return BoxKind.Floor;
    case 1:
      return BoxKind.Ceiling;
    case 3:
      return BoxKind.Frame;
    default:
      return BoxKind.Wall;
  }
}
