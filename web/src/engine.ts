// The one place that talks to the wasm module (docs/wasm-api.md): loads it,
// owns the Pane and the World, frees wasm objects, and hands out plain
// TypeScript data. Everything else in the app works with these types.

import init, { Pane, World } from './wasm/splitter_wasm.js';
import wasmUrl from './wasm/splitter_wasm_bg.wasm?url';

export type Vec3 = [number, number, number];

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
}

export interface StrikeOutcome {
  broke: boolean;
  radials: number;
  limit: number;
  energy: number;
  /** Time the engine took (strike + rebuilding the physics' held glass), ms. */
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
  loaded ??= init({ module_or_path: wasmUrl }).then(() => undefined);
  return loaded;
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

/** A glass pane in its room: the fracture (Pane) and its physics (World). */
export class Engine {
  readonly width: number;
  readonly height: number;
  readonly thickness: number;
  readonly room: Room;
  private pane: Pane;
  private world: World;

  /** Throws the engine's message on bad sizes. */
  constructor(width: number, height: number, thickness: number) {
    this.pane = new Pane(width, height, thickness);
    try {
      this.world = new World(this.pane);
    } catch (err) {
      this.pane.free();
      throw new Error(errorText(err));
    }
    this.width = this.pane.width;
    this.height = this.pane.height;
    this.thickness = this.pane.thickness;
    this.room = readRoom(this.world);
  }

  /** Strikes the pane at (x, y) in the pane frame. Throws the engine's error. */
  strike(x: number, y: number, velocity: number, seed: number): StrikeOutcome {
    const t0 = performance.now();
    const report = this.pane.strike(x, y, velocity, seed);
    const outcome = {
      broke: report.broke,
      radials: report.radials,
      limit: report.limit,
      energy: report.energy,
    };
    freeIfClass(report);
    if (outcome.broke) this.world.sync(this.pane);
    return { ...outcome, ms: performance.now() - t0 };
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

  /** Every fragment's solid, in fragment order. */
  fragments(): FragmentMesh[] {
    const n = this.pane.fragmentCount();
    const out: FragmentMesh[] = [];
    for (let i = 0; i < n; i++) {
      const m = this.pane.shardMesh(i);
      const c = m.center;
      out.push({
        id: m.id,
        loose: m.loose,
        positions: m.positions,
        normals: m.normals,
        uvs: m.uvs,
        indices: m.indices,
        center: [c[0], c[1], c[2]],
      });
      m.free();
    }
    return out;
  }

  /** x0, y0, x1, y1, … of every crack edge, pane frame. */
  cracks(): Float32Array {
    return this.pane.crackSegments();
  }

  /** Loose fragments not yet falling become bodies with this velocity (m/s). */
  knockOut(push: Vec3): number {
    return this.world.knockOut(this.pane, push[0], push[1], push[2]);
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

function readRoom(world: World): Room {
  const layout = world.room();
  const origin = layout.paneOrigin;
  const raw = layout.boxes;
  freeIfClass(layout);
  const boxes: RoomBox[] = [];
  for (let i = 0; i + 6 < raw.length; i += 7) {
    boxes.push({
      center: [raw[i], raw[i + 1], raw[i + 2]],
      half: [raw[i + 3], raw[i + 4], raw[i + 5]],
      kind: toKind(raw[i + 6]),
    });
  }
  return { paneOrigin: [origin[0], origin[1], origin[2]], boxes };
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
