// Many solids in one set of flat arrays: the bulk layout of the engine's
// `ShardBuffers` (docs/bulk-shards.md), as typed arrays: copies, or views
// of the engine's memory.
/// <reference lib="esnext.disposable" preserve="true" />
import type { ModuleMemory } from './memory.js';

/** The engine's side of a readout whose arrays are viewed, not copied. */
interface EngineBuffers {
  readonly count: number;
  /** Byte address and element count of each array, in `VIEWED` order. */
  layout(): Uint32Array;
  free(): void;
}

/** The arrays of `EngineBuffers.layout()`, in its order, with their kinds. */
const VIEWED = [
  ['positions', Float32Array],
  ['normals', Float32Array],
  ['uvs', Float32Array],
  ['indices', Uint32Array],
  ['vertexOffsets', Uint32Array],
  ['indexOffsets', Uint32Array],
  ['ids', Uint32Array],
  ['loose', Uint8Array],
  ['area', Float64Array],
  ['mass', Float64Array],
  ['center', Float64Array],
  ['inertia', Float64Array],
  ['convexPoints', Float32Array],
  ['convexPointOffsets', Uint32Array],
  ['convexPartOffsets', Uint32Array],
] as const;

/** The engine buffers a view set looks into, by set. */
const ENGINE = new WeakMap<Shards, { buffers: EngineBuffers; memory: ModuleMemory }>();
/** The key under which each view holds its engine buffers, so that the
 * garbage collector frees them only once no view is left. */
const HOLDS = Symbol('splitter-glass engine buffers');

/** `view`, holding `engine` alive for as long as it is reachable. */
function holding<T extends object>(view: T, engine: EngineBuffers | undefined): T {
  if (engine !== undefined) Object.defineProperty(view, HOLDS, { value: engine });
  return view;
}

/** A `Shards` set whose arrays are views of `engine`'s arrays in the
 * module's `memory` (no copy); it keeps `engine` until `free()` or until
 * neither it nor any of its arrays is reachable. */
export function viewOf(engine: EngineBuffers, moduleMemory: ModuleMemory): Shards {
  const layout = engine.layout();
  const memory = moduleMemory.buffer();
  const arrays: Record<string, unknown> = { count: engine.count };
  VIEWED.forEach(([name, Kind], k) => {
    arrays[name] = holding(new Kind(memory, layout[2 * k]!, layout[2 * k + 1]!), engine);
  });
  const shards = new Shards(arrays as unknown as ShardArrays);
  ENGINE.set(shards, { buffers: engine, memory: moduleMemory });
  return shards;
}
/** One shard's part of a `Shards` set: views (no copies) into its arrays
 * (which, for a view set, hold as long as the set's: see `Shards`). */
export interface ShardMeshView {
  /** x y z per vertex, metres. */
  readonly positions: Float32Array;
  /** Unit outward normal per vertex. */
  readonly normals: Float32Array;
  /** u v per vertex. */
  readonly uvs: Float32Array;
  /** Three indices per triangle, counted from this shard's first vertex. */
  readonly indices: Uint32Array;
}

/** The arrays of a `Shards` set (see there). */
export interface ShardArrays {
  readonly count: number;
  readonly positions: Float32Array;
  readonly normals: Float32Array;
  readonly uvs: Float32Array;
  readonly indices: Uint32Array;
  readonly vertexOffsets: Uint32Array;
  readonly indexOffsets: Uint32Array;
  readonly ids: Uint32Array;
  readonly loose: Uint8Array;
  readonly area: Float64Array;
  readonly mass: Float64Array;
  readonly center: Float64Array;
  readonly inertia: Float64Array;
  readonly convexPoints: Float32Array;
  readonly convexPointOffsets: Uint32Array;
  readonly convexPartOffsets: Uint32Array;
}

/** One convex part of a shard: a prism through the pane's thickness. */
export interface ConvexPartView {
  /** Its corners, x y per corner (metres, pane frame), counter-clockwise
   * seen from the front (+z), every corner turning left or going straight
   * on; the prism runs from z = −thickness/2 to +thickness/2. A view. */
  readonly corners: Float32Array;
}

/**
 * Every shard of a set (the pieces in place, or those that fell), shard
 * after shard, in the pane frame (metres, kg).
 *
 * Shard `i` owns vertices `vertexOffsets[i] .. vertexOffsets[i + 1]` of
 * `positions` (3 floats each), `normals` (3) and `uvs` (2), and indices
 * `indexOffsets[i] .. indexOffsets[i + 1]` of `indices`, which count from
 * its own first vertex, so each range is a mesh of its own (`mesh(i)`).
 * To draw everything as one mesh, add `vertexOffsets[i]` to shard `i`'s
 * indices.
 *
 * From `pane.shards()` the arrays are copies owned by JS: nothing needs
 * freeing. From `pane.shards({ view: true })` they are views of the
 * engine's memory (`isView`): they hold until the next call into the
 * engine (which may grow its memory and detach them: they then read as
 * empty) and until `free()`; `copy()` gives arrays to keep.
 */
export class Shards implements ShardArrays {
  /** Number of shards, n. */
  readonly count: number;
  /** x y z per vertex, metres (3V floats). */
  readonly positions: Float32Array;
  /** Unit outward normal per vertex, flat shaded (3V). */
  readonly normals: Float32Array;
  /** u v per vertex (2V): faces u = x / width, v = y / height; side walls
   * u along the outline (metres / the longer side), v across the
   * thickness (0 back, 1 front). */
  readonly uvs: Float32Array;
  /** Three per triangle, counter-clockwise seen from outside, counted from
   * the shard's own first vertex (I in all). */
  readonly indices: Uint32Array;
  /** Shard `i`'s first vertex; n + 1 entries, the last is V. */
  readonly vertexOffsets: Uint32Array;
  /** Shard `i`'s first index; n + 1 entries, the last is I. */
  readonly indexOffsets: Uint32Array;
  /** The fragment id of each shard. */
  readonly ids: Uint32Array;
  /** 1 where the shard is loose (it falls), 0 where the frame holds it. */
  readonly loose: Uint8Array;
  /** Face area of each shard, m². */
  readonly area: Float64Array;
  /** Mass of each shard, kg (2500 kg/m³). */
  readonly mass: Float64Array;
  /** Centre of mass, x y z per shard, metres (3n). */
  readonly center: Float64Array;
  /** Inertia tensor about the centre of mass along the pane's axes, kg·m²,
   * `Ixx, Iyy, Izz, Ixy, Ixz, Iyz` per shard (6n): the tensor's entries,
   * so `Ixy` is minus the product of inertia. */
  readonly inertia: Float64Array;
  /** The corners of every convex part of every shard, x y per corner,
   * metres (2C floats): each part a counter-clockwise ring in the pane's
   * plane, a prism through the thickness, for compound colliders. The
   * parts of a shard tile its face exactly. */
  readonly convexPoints: Float32Array;
  /** Part `j`'s corners are `convexPointOffsets[j] .. convexPointOffsets[j + 1]`
   * (in corners); P + 1 entries for P parts, the last is C. */
  readonly convexPointOffsets: Uint32Array;
  /** Shard `i`'s parts are `convexPartOffsets[i] .. convexPartOffsets[i + 1]`;
   * n + 1 entries, the last is P. */
  readonly convexPartOffsets: Uint32Array;

  /** A set from its arrays (`Pane.shards()` and `Pane.fallen()` make
   * them; the arrays are kept, not copied). */
  constructor(raw: ShardArrays) {
    this.count = raw.count;
    this.positions = raw.positions;
    this.normals = raw.normals;
    this.uvs = raw.uvs;
    this.indices = raw.indices;
    this.vertexOffsets = raw.vertexOffsets;
    this.indexOffsets = raw.indexOffsets;
    this.ids = raw.ids;
    this.loose = raw.loose;
    this.area = raw.area;
    this.mass = raw.mass;
    this.center = raw.center;
    this.inertia = raw.inertia;
    this.convexPoints = raw.convexPoints;
    this.convexPointOffsets = raw.convexPointOffsets;
    this.convexPartOffsets = raw.convexPartOffsets;
  }

  /** True when the arrays are views of the engine's memory (see above). */
  get isView(): boolean {
    return ENGINE.has(this);
  }

  /** The same set with every array copied (`slice()`), owned by JS; for a
   * view set, while its views hold (before the next call into the engine). */
  copy(): Shards {
    const arrays: Record<string, unknown> = { count: this.count };
    for (const [name] of VIEWED) arrays[name] = this[name].slice();
    return new Shards(arrays as unknown as ShardArrays);
  }

  /** For a view set: frees the engine's arrays now, and detaches every
   * view of the engine's memory (this set's and any other view set's read
   * as empty afterwards, never as other data). Copies: does nothing. */
  free(): void {
    const engine = ENGINE.get(this);
    if (engine === undefined) return;
    ENGINE.delete(this);
    engine.buffers.free();
    engine.memory.detach();
  }

  /** Shard `index`'s convex parts, as views into `convexPoints`. Throws a
   * RangeError when `index` is not an integer from 0 to count − 1. */
  convexParts(index: number): ConvexPartView[] {
    this.#check(index);
    const parts: ConvexPartView[] = [];
    for (let j = this.convexPartOffsets[index]!; j < this.convexPartOffsets[index + 1]!; j++) {
      const [c0, c1] = [this.convexPointOffsets[j]!, this.convexPointOffsets[j + 1]!];
      parts.push({ corners: holding(this.convexPoints.subarray(2 * c0, 2 * c1), ENGINE.get(this)?.buffers) });
    }
    return parts;
  }

  #check(index: number): void {
    if (!Number.isInteger(index) || index < 0 || index >= this.count) {
      throw new RangeError(`shard index ${String(index)} is out of range: ${this.count} shards`);
    }
  }

  /** Shard `index`'s mesh, as views into the arrays. Throws a RangeError
   * when `index` is not an integer from 0 to count − 1. */
  mesh(index: number): ShardMeshView {
    this.#check(index);
    const [v0, v1] = [this.vertexOffsets[index]!, this.vertexOffsets[index + 1]!];
    const [i0, i1] = [this.indexOffsets[index]!, this.indexOffsets[index + 1]!];
    const engine = ENGINE.get(this)?.buffers;
    return {
      positions: holding(this.positions.subarray(3 * v0, 3 * v1), engine),
      normals: holding(this.normals.subarray(3 * v0, 3 * v1), engine),
      uvs: holding(this.uvs.subarray(2 * v0, 2 * v1), engine),
      indices: holding(this.indices.subarray(i0, i1), engine),
    };
  }
}

export interface Shards {
  /** `free()`, for `using shards = pane.shards({ view: true })` (where the
   * runtime has `Symbol.dispose`). */
  [Symbol.dispose](): void;
}

if (typeof Symbol.dispose === 'symbol') {
  Shards.prototype[Symbol.dispose] = Shards.prototype.free;
}
