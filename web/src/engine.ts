// The one place that talks to the engine, through the npm package's public
// entries as any user would: `splitter-glass` (the core `Pane`) and
// `splitter-glass/physics` (`GlassWorld` in Splitter's room, which makes
// the pane beside its physics, so a strike is computed once). Loads them,
// owns the world, and hands out plain TypeScript data. Everything else in
// the app works with these types.

import type { Pane, Shard } from 'splitter-glass';
import type { GlassWorld, RoomLayout } from 'splitter-glass/physics';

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

/** Kinds of the room's static boxes (`world.room.boxes[i].kind` of the package, as numbers). */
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

/** One fragment's solid, copied out of the engine (pane frame). */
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

/** The package's classes, once loaded. */
interface Library {
  Pane: typeof Pane;
  GlassWorld: typeof GlassWorld;
}

let library: Library | null = null;
let loaded: Promise<void> | null = null;

/** Loads the package's modules once (each instantiates its inlined
 * WebAssembly on import); a failure rejects, for the page to show. */
export function loadEngine(): Promise<void> {
  loaded ??= Promise.all([import('splitter-glass'), import('splitter-glass/physics')]).then(([core, physics]) => {
    library = { Pane: core.Pane, GlassWorld: physics.GlassWorld };
    warmUp(library);
  });
  return loaded;
}

function lib(): Library {
  if (library === null) throw new Error('the engine is not loaded yet (loadEngine)');
  return library;
}

/**
 * One throwaway strike and fall at load: the module's memory grows to a
 * broken pane's size, and the browser compiles the engine's and the
 * physics' code paths, here rather than in the first click's handler or
 * the first physics step (which otherwise takes 100+ ms while the wasm
 * tier-up compiles rapier; later steps with 300 shards take 1–2 ms).
 */
function warmUp({ GlassWorld }: Library): void {
  const world = new GlassWorld({ pane: { width: 1.4, height: 1.4, thickness: 0.006 }, environment: 'room' });
  try {
    world.pane.strike({ x: 0.7, y: 0.7, velocity: 40, seed: 0 });
    world.pane.cracks();
    world.syncHeld();
    world.knockOut({ push: [0, 0, -1.5] });
    world.step(20);
    world.poses();
  } finally {
    world.free();
  }
  // Tempered glass's dicing code too, on a small pane (about 1 800 dice,
  // a few ms), so that the first tempered strike runs compiled code.
  const tempered = new GlassWorld({ pane: { width: 0.3, height: 0.3, thickness: 0.006, glass: 'tempered' }, environment: 'room' });
  try {
    tempered.pane.strike({ x: 0.15, y: 0.15, velocity: 100, seed: 0 });
  } finally {
    tempered.free();
  }
}

/** A glass pane in its room: the fracture (`world.pane`) and its physics. */
export class Engine {
  readonly width: number;
  readonly height: number;
  readonly thickness: number;
  readonly glass: GlassKind;
  readonly shape: ShapeName;
  readonly room: Room;
  private readonly world: GlassWorld;
  private readonly pane: Pane;
  /** The held glass changed since the world last saw it. */
  private unsynced = false;
  /** The crack arrays of the pane as it is (cleared by strikes and resets). */
  private crackData: ReturnType<Pane['cracks']> | null = null;

  /** Throws the engine's message (TypeError, RangeError) on bad sizes. */
  constructor(
    width: number,
    height: number,
    thickness: number,
    glass: GlassKind = 'annealed',
    release: Release = 'onStrike',
    shape: ShapeName = 'rectangle',
  ) {
    const pane = shape === 'rectangle' ? { width, height, thickness, glass } : { outline: shape, width, height, thickness, glass };
    this.world = new (lib().GlassWorld)({ pane, environment: 'room', physics: { release } });
    this.pane = this.world.pane;
    this.shape = shape;
    this.width = this.pane.width;
    this.height = this.pane.height;
    this.thickness = this.pane.thickness;
    const g = this.pane.glass;
    this.glass = isGlassKind(g) ? g : glass;
    this.room = toRoom(this.world.room!);
  }

  /**
   * Strikes the pane at (x, y) in the pane frame. Throws the engine's error.
   * A strike that broke leaves the physics' held glass stale until
   * `syncWorld()` or `struck()` (cheap to defer, costly to do in the click
   * handler).
   */
  strike(x: number, y: number, velocity: number, seed: number): StrikeOutcome {
    const t0 = performance.now();
    const report = this.pane.strike({ x, y, velocity, seed });
    this.crackData = null;
    if (report.broke) this.unsynced = true;
    return {
      hit: report.hit,
      fragment: report.fragment ?? undefined,
      broke: report.broke,
      radials: report.radials,
      limit: report.limit,
      energy: report.energy,
      ms: performance.now() - t0,
    };
  }

  /** True while the physics' held glass lags behind the pane. */
  get needsSync(): boolean {
    return this.unsynced;
  }

  /** Rebuilds the physics' held glass if a strike changed it; returns ms spent. */
  syncWorld(): number {
    if (!this.unsynced) return 0;
    const t0 = performance.now();
    this.world.syncHeld();
    this.unsynced = false;
    return performance.now() - t0;
  }

  /** Strikes since the last reset (those that did not break included). */
  strikeCount(): number {
    return this.pane.strikeCount;
  }

  fragmentCount(): number {
    return this.pane.fragmentCount;
  }

  looseCount(): number {
    return this.pane.looseCount;
  }

  /** Id of each fragment in place, in fragment order (ids last across strikes). */
  fragmentIds(): Uint32Array {
    return this.pane.ids();
  }

  /** 1 where the fragment in place is loose, in fragment order. */
  fragmentLoose(): Uint8Array {
    return this.pane.looseFlags();
  }

  /** The solid of fragment `index` (fragment order: the pieces in place). */
  fragment(index: number): FragmentMesh {
    return toMesh(this.pane.shard(index));
  }

  /** Ids of the pieces knocked out of the pane so far, in the order they fell. */
  fallenIds(): Uint32Array {
    return this.pane.fallenIds();
  }

  /** The solid of fallen piece `index` (in the order they fell). */
  fallen(index: number): FragmentMesh {
    return toMesh(this.pane.fallenShard(index));
  }

  /**
   * Knocks every loose piece in place out of the pane without the physics
   * (no bodies); returns their ids. For tempered glass, whose tens of
   * thousands of dice the physics cannot carry at interactive rates.
   */
  knockOutLoose(): Uint32Array {
    return this.pane.knockOutLoose();
  }

  /** The pane's cracks, read once per strike. */
  private crackArrays(): ReturnType<Pane['cracks']> {
    this.crackData ??= this.pane.cracks();
    return this.crackData;
  }

  /** x0, y0, x1, y1, … of every crack edge, pane frame. */
  cracks(): Float32Array {
    return this.crackArrays().segments;
  }

  /** The pane's outline, x0, y0, x1, y1, … (pane frame, m; empty for a rectangle). */
  outline(): Float64Array {
    return Float64Array.from((this.pane.outline ?? []).flat());
  }

  /**
   * t0, t1, … per crack edge: seconds after its strike's impact when the
   * break's front reached each end (in the order of `cracks()`).
   */
  crackTimes(): Float32Array {
    return this.crackArrays().times;
  }

  /** The strike that grew each crack edge (as floats, for the GPU). */
  crackStrikes(): Float32Array {
    return Float32Array.from(this.crackArrays().strikes);
  }

  /**
   * Contact events since the last call, 4 floats each: fragment id,
   * impulse (N·s), area (m²), what was hit (0 room, 1 another piece, 2
   * held glass or frame); null while the physics does not report them
   * (it does not yet: the package's GlassWorld has no contact events).
   */
  takeImpacts(): Float32Array | null {
    return null;
  }

  /**
   * Every loose fragment in place leaves the pane, and every fallen piece
   * not yet falling (those a strike knocked out too) becomes a body with
   * this velocity (m/s); returns how many started to fall.
   */
  knockOut(push: Vec3): number {
    this.syncWorld();
    return this.world.knockOut({ push });
  }

  /**
   * Follows the last strike (call it once after each strike, in place of
   * `syncWorld`): the held glass is rebuilt and, with release `onStrike`,
   * every loose piece leaves the pane; whatever left it (with `onKnockOut`
   * only a struck loose piece) becomes a body pushed by the projectile,
   * pieces near the impact hardest. Returns how many started to fall.
   */
  struck(): number {
    const n = this.world.followStrike();
    this.unsynced = false;
    return n;
  }

  /** When freed pieces fall, from the next `struck` on. */
  get release(): Release {
    return this.world.release;
  }

  set release(mode: Release) {
    this.world.release = mode;
  }

  /** One fixed step of 1/60 s. */
  step(): void {
    this.world.step();
  }

  bodyCount(): number {
    return this.world.bodyCount;
  }

  sleepingCount(): number {
    return this.world.sleepingCount;
  }

  /** 7 per body: tx, ty, tz, qx, qy, qz, qw. */
  bodyTransforms(): Float32Array {
    return this.world.poses();
  }

  bodies(): Bodies {
    return { fragmentIds: this.world.ids(), transforms: this.world.poses() };
  }

  /** Intact pane again, no falling bodies. */
  reset(): void {
    this.world.reset();
    this.crackData = null;
    this.unsynced = false;
  }

  /** glTF 2.0 binary of every shard. */
  exportGlb(): Uint8Array {
    return this.pane.toGLB();
  }

  fingerprint(): string {
    return this.pane.fingerprint();
  }

  dispose(): void {
    this.world.free();
  }
}

/** What a strike at the centre of a default pane does (for tests of its sound). */
export function probeStrike(glass: GlassKind, velocity: number, seed: number): { broke: boolean; energy: number; fragments: number } {
  const pane = new (lib().Pane)({ width: 1.4, height: 1.4, thickness: 0.006, glass });
  try {
    const report = pane.strike({ x: 0.7, y: 0.7, velocity, seed });
    return { broke: report.broke, energy: report.energy, fragments: pane.fragmentCount + pane.fallenCount };
  } finally {
    pane.free();
  }
}

function toMesh(s: Shard): FragmentMesh {
  const c = s.center;
  return {
    id: s.id,
    loose: s.loose,
    positions: s.positions,
    normals: s.normals,
    uvs: s.uvs,
    indices: s.indices,
    center: [c[0]!, c[1]!, c[2]!],
  };
}

const BOX_KINDS: Record<RoomLayout['boxes'][number]['kind'], BoxKind> = {
  floor: BoxKind.Floor,
  ceiling: BoxKind.Ceiling,
  wall: BoxKind.Wall,
  frame: BoxKind.Frame,
};

function toRoom(layout: RoomLayout): Room {
  return {
    paneOrigin: [...layout.paneOrigin],
    boxes: layout.boxes.map((b) => ({ center: [...b.center], half: [...b.halfExtents], kind: BOX_KINDS[b.kind] })),
    fill: layout.fill,
    innerMin: [...layout.innerMin],
    innerMax: [...layout.innerMax],
  };
}
