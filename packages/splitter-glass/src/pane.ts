// `Pane`: a glass pane and every strike it took (the engine, no physics).
/// <reference lib="esnext.disposable" preserve="true" />
import { CORE_MEMORY, RawPane } from './engine.js';
import type { RawShardBuffers, RawShardMesh } from './engine.js';
import type { ModuleMemory } from './memory.js';
import { optionsObject, orDefault } from './options.js';
import { Shards, viewOf } from './shards.js';
import type { Cracks, Glass, PaneOptions, ReadoutOptions, Shard, StrikeOptions, StrikeReport } from './types.js';

const PANE_OPTIONS = ['width', 'height', 'thickness', 'glass', 'outline'] as const;
const STRIKE_OPTIONS = ['x', 'y', 'velocity', 'seed'] as const;

/** A WebAssembly module that holds panes: its pane class and its memory.
 * The core module by default; `splitter-glass/physics` makes a world's
 * own pane in its module (see `paneInModule`). */
export interface PaneModule {
  /** Its pane class (the glue's `Pane`; untyped here, so that the
   * published declarations never name the glue's types). */
  readonly Pane: unknown;
  readonly memory: ModuleMemory;
}

const CORE: PaneModule = { Pane: RawPane, memory: CORE_MEMORY };
/** The module the constructor makes its pane in (see `paneInModule`). */
let making: PaneModule = CORE;
/** The engine pane of a `Pane` (set in its static block). */
let rawOfPane: (pane: Pane) => RawPane;

/**
 * A glass pane and every strike it took, under the engine's default model
 * (the 2004 report's). Pane frame: metres, origin at the lower-left
 * corner, x right, y up, z through the thickness (front at +thickness/2).
 *
 * Bad options throw: a `TypeError` for a value of the wrong type or an
 * unknown option, a `RangeError` for a value out of range (the message
 * names it and what is allowed); the pane is unchanged then and keeps
 * working. Its memory (inside the WebAssembly module) is freed by
 * `free()`, by `using pane = new Pane(…)`, or by the garbage collector
 * some time after the pane is unreachable.
 *
 * ```js
 * const pane = new Pane({ width: 1.4, height: 1.4, thickness: 0.006, glass: 'annealed' });
 * const report = pane.strike({ x: 0.7, y: 0.7, velocity: 30, seed: 2 });
 * const shards = pane.shards(); // every piece in place, in bulk
 * ```
 */
export class Pane {
  #raw: RawPane | undefined;
  readonly #module: PaneModule;

  static {
    rawOfPane = (pane) => pane.#pane;
  }

  /** An intact pane; see `PaneOptions` for the options, their units and
   * defaults (1.4 m × 1.4 m × 6 mm of annealed glass). */
  constructor(options?: PaneOptions) {
    this.#module = making;
    this.#raw = rawPane(optionsObject('Pane options', options, PANE_OPTIONS, true), making.Pane as typeof RawPane);
  }

  /** The live engine pane; throws once freed. */
  get #pane(): RawPane {
    if (this.#raw === undefined) throw new Error('this Pane has been freed');
    return this.#raw;
  }

  /** Width, metres. */
  get width(): number {
    return this.#pane.width;
  }

  /** Height, metres. */
  get height(): number {
    return this.#pane.height;
  }

  /** Thickness, metres. */
  get thickness(): number {
    return this.#pane.thickness;
  }

  /** The outline's vertices, `[x, y]` metres, counter-clockwise, with its
   * bounding box at the origin; `undefined` for a rectangular pane. */
  get outline(): Array<[number, number]> | undefined {
    const flat = this.#pane.outline;
    if (flat === undefined) return undefined;
    const points: Array<[number, number]> = [];
    for (let i = 0; i + 1 < flat.length; i += 2) points.push([flat[i]!, flat[i + 1]!]);
    return points;
  }

  /** The kind of glass. */
  get glass(): Glass {
    return this.#pane.glass as Glass;
  }

  /** The speed of the break's front along the cracks, m/s (1500). */
  get crackSpeed(): number {
    return this.#pane.crackSpeed;
  }

  /** Strikes since it was made or reset, misses included. */
  get strikeCount(): number {
    return this.#pane.strikeCount();
  }

  /** Pieces still in place, held or loose (1 while intact). */
  get fragmentCount(): number {
    return this.#pane.fragmentCount();
  }

  /** Pieces still in place that the frame does not hold. */
  get looseCount(): number {
    return this.#pane.looseCount();
  }

  /** Pieces knocked out of the pane so far. */
  get fallenCount(): number {
    return this.#pane.fallenCount();
  }

  /**
   * Strikes the pane (see `StrikeOptions` for the units). It lands on one
   * piece: held glass may break (new cracks stop at old ones, and cracked
   * glass breaks more easily), a loose piece still in place is knocked
   * out (it moves to `fallen()`), a hole is a miss.
   */
  strike(options: StrikeOptions): StrikeReport {
    const o = optionsObject('strike options', options, STRIKE_OPTIONS, false);
    const raw = this.#pane.strike(
      o.x as number,
      o.y as number,
      o.velocity as number,
      orDefault(o.seed, 0) as number,
    );
    try {
      return {
        hit: raw.hit as StrikeReport['hit'],
        fragment: raw.fragment ?? null,
        broke: raw.broke,
        radials: raw.radials,
        limit: raw.limit,
        energy: raw.energy,
      };
    } finally {
      raw.free();
    }
  }

  /** Every piece still in place, held or loose, as a solid, in one call:
   * copies, or with `{ view: true }` views of the engine's memory (no
   * copy; see `ReadoutOptions` for how long they hold). */
  shards(options?: ReadoutOptions): Shards {
    const view = viewOption('shards', options);
    return bulk(this.#pane.shardBuffers(), view, this.#module.memory);
  }

  /** Every piece knocked out of the pane, as a solid, in the order they
   * fell, in one call; `options` as for `shards`. */
  fallen(options?: ReadoutOptions): Shards {
    const view = viewOption('fallen', options);
    return bulk(this.#pane.fallenBuffers(), view, this.#module.memory);
  }

  /** Piece `index` still in place (0 to `fragmentCount` − 1, the order of
   * `shards()`) on its own: one call per piece, so read many with
   * `shards()`. Throws a RangeError for an index out of range. */
  shard(index: number): Shard {
    return single(this.#pane.shardMesh(index));
  }

  /** Fallen piece `index` (0 to `fallenCount` − 1, the order of
   * `fallen()`) on its own. */
  fallenShard(index: number): Shard {
    return single(this.#pane.fallenMesh(index));
  }

  /** The id of each piece in place, in the order of `shards()` (ids last
   * across strikes: a piece that a strike leaves whole keeps its id). */
  ids(): Uint32Array {
    return this.#pane.fragmentIds();
  }

  /** 1 for each piece in place that is loose (the frame no longer holds
   * it), 0 for held glass, in the order of `shards()`. */
  looseFlags(): Uint8Array {
    return this.#pane.fragmentLoose();
  }

  /** The id of each piece knocked out of the pane, in the order of
   * `fallen()` (the order they fell). */
  fallenIds(): Uint32Array {
    return this.#pane.fallenIds();
  }

  /** Knocks every loose piece still in place out of the pane (they move to
   * `fallen()`); returns their ids in the order they fell. */
  knockOutLoose(): Uint32Array {
    return this.#pane.knockOutLoose();
  }

  /** Every crack segment once, with when it formed and which strike grew
   * it. */
  cracks(): Cracks {
    const pane = this.#pane;
    const segments = pane.crackSegments();
    return {
      count: segments.length / 4,
      segments,
      times: pane.crackTimes(),
      strikes: pane.crackStrikes(),
    };
  }

  /** The intact pane again (same size and glass). */
  reset(): void {
    this.#pane.reset();
  }

  /** The engine's bit-exact fingerprint of the fracture (strikes, cracks,
   * fragments, triangles), 16 hex digits: the native engine's for the
   * same strikes, on every platform. */
  fingerprint(): string {
    return this.#pane.fingerprint();
  }

  /** The `splitter.fracture/1` JSON document as text: the same bytes, in
   * UTF-8, as the CLI's `splitter break … -o out.json` for the same
   * strikes. (`JSON.stringify(pane)` therefore gives it as one JSON
   * string; `JSON.parse(pane.toJSON())` gives the document.) */
  toJSON(): string {
    return this.#pane.exportJson();
  }

  /** Every piece in place as glTF 2.0 binary (`.glb`): one node and mesh per
   * fragment, pane frame, metres; the CLI's `.glb` bytes. */
  toGLB(): Uint8Array {
    return this.#pane.exportGlb();
  }

  /** Frees the pane's memory now; using it afterwards throws. Calling it
   * again does nothing. */
  free(): void {
    this.#raw?.free();
    this.#raw = undefined;
  }
}

export interface Pane {
  /** `free()`, for `using pane = new Pane(…)` (where the runtime has
   * `Symbol.dispose`: Node 20, current browsers). */
  [Symbol.dispose](): void;
}

// Set only where the runtime has the symbol (else a method keyed
// "undefined" would appear), as wasm-bindgen does for its classes.
if (typeof Symbol.dispose === 'symbol') {
  Pane.prototype[Symbol.dispose] = Pane.prototype.free;
}

/** A `Pane` made in `module` rather than the core module (for
 * `splitter-glass/physics`, whose world and pane then share one memory);
 * not part of the public entries. */
export function paneInModule(module: PaneModule, options?: PaneOptions): Pane {
  making = module;
  try {
    return new Pane(options);
  } finally {
    making = CORE;
  }
}

/** The engine pane inside a `Pane` (the glue's `Pane` of the module it
 * was made in; throws once it is freed). */
export function rawOf(pane: Pane): unknown {
  return rawOfPane(pane);
}

/** The engine's pane for checked `Pane` options, made with `Raw`: a
 * rectangle, a preset shape in the width × height box, or a polygon. */
function rawPane(o: Record<string, unknown>, Raw: typeof RawPane): RawPane {
  const width = orDefault(o.width, 1.4) as number;
  const height = orDefault(o.height, 1.4) as number;
  const thickness = orDefault(o.thickness, 0.006) as number;
  const glass = o.glass as string | undefined;
  const outline = o.outline;
  if (outline === undefined) return new Raw(width, height, thickness, glass);
  if (typeof outline === 'string') return Raw.shaped(outline, width, height, thickness, glass);
  if (!Array.isArray(outline)) {
    throw new TypeError(
      `Pane options: outline must be a shape name or an array of [x, y] points in metres, got ${typeof outline}`,
    );
  }
  if (o.width !== undefined || o.height !== undefined) {
    throw new TypeError(
      "Pane options: width and height come from the outline's bounding box: leave them out with a polygon outline",
    );
  }
  const flat = new Float64Array(2 * outline.length);
  outline.forEach((point: unknown, i) => {
    const pair = Array.isArray(point) && point.length === 2 ? point : undefined;
    if (pair === undefined || typeof pair[0] !== 'number' || typeof pair[1] !== 'number') {
      throw new TypeError(`Pane options: outline[${i}] must be an [x, y] pair of numbers (metres)`);
    }
    flat[2 * i] = pair[0];
    flat[2 * i + 1] = pair[1];
  });
  return Raw.withOutline(flat, thickness, glass);
}

/** `options.view` of a readout `method`, checked; false when not given. */
function viewOption(method: string, options: ReadoutOptions | undefined): boolean {
  const o = optionsObject(`${method} options`, options, ['view'], true);
  if (!(o.view === undefined || typeof o.view === 'boolean')) {
    throw new TypeError(`${method} options: view must be a boolean, got ${typeof o.view}`);
  }
  return o.view === true;
}

/** A `Shards` set of the engine's buffers: views that keep them (`view`),
 * or copies, after which they are freed. */
function bulk(raw: RawShardBuffers, view: boolean, memory: ModuleMemory): Shards {
  if (view) return viewOf(raw, memory);
  try {
    return new Shards(raw);
  } finally {
    raw.free();
  }
}

/** One shard copied out of the engine's mesh, which is freed. */
function single(raw: RawShardMesh): Shard {
  try {
    const i = raw.inertia; // row by row
    return {
      id: raw.id,
      loose: raw.loose,
      area: raw.area,
      mass: raw.mass,
      center: raw.center,
      inertia: Float64Array.of(i[0]!, i[4]!, i[8]!, i[1]!, i[2]!, i[5]!),
      positions: raw.positions,
      normals: raw.normals,
      uvs: raw.uvs,
      indices: raw.indices,
    };
  } finally {
    raw.free();
  }
}
