// The plain values the API takes and gives. Units: metres, seconds, m/s,
// kg; the pane frame has its origin at the pane's lower-left corner, x to
// the right, y up, z through the thickness (front at +thickness/2).

/** The kinds of glass. Annealed (float) glass breaks into a web of radial
 * and ring cracks; tempered glass is 4.5 times as strong and dices whole
 * into small pieces; laminated glass cracks but its interlayer holds the
 * pieces, unless a hard hit (30 m/s or more) punches a hole. */
export type Glass = 'annealed' | 'tempered' | 'laminated';

/** The preset outlines, each in the pane's `width × height` box: the
 * rectangle (the default), a circle or ellipse, an arch (a rectangle under
 * a semicircle: its height must exceed half its width), a rounded
 * rectangle, a car's side window. Curves are polygons within 0.5 mm of the
 * curve. */
export type Shape = 'rectangle' | 'circle' | 'ellipse' | 'arch' | 'rounded' | 'car';

/** The options of `new Pane(options)`; every one has a default. */
export interface PaneOptions {
  /** Width, metres: 0.01–100, at most 100 times the height. Default 1.4.
   * With a polygon `outline`, leave it out (the polygon's box is the
   * pane's). */
  width?: number | undefined;
  /** Height, metres: 0.01–100, at most 100 times the width. Default 1.4.
   * With a polygon `outline`, leave it out. */
  height?: number | undefined;
  /** The pane's outline: a preset `Shape` (any case) sized by `width` ×
   * `height`, or any simple polygon as `[x, y]` points in metres (3 to
   * 4096 vertices, convex or concave, either orientation; consecutive
   * duplicates are merged; it is shifted so that its bounding box starts
   * at the origin, and that box gives `width` and `height`). Default: the
   * `width × height` rectangle. A polygon that crosses or touches itself,
   * has no area or vertices closer than the tolerance is a RangeError
   * naming the problem (say, the two edges that cross). */
  outline?: Shape | ReadonlyArray<readonly [number, number]> | undefined;
  /** Thickness, metres: 0.0005–0.1. Default 0.006 (6 mm). */
  thickness?: number | undefined;
  /** The kind of glass (any case). Default `'annealed'`. */
  glass?: Glass | undefined;
}

/** The options of `pane.shards(options)` and `pane.fallen(options)`. */
export interface ReadoutOptions {
  /** `true`: the arrays are views of the engine's own memory, not copies,
   * so the readout costs only the engine building them. They hold until
   * the next call into the engine (any `Pane` method or `new Pane`, which
   * may grow its memory and detach them: they then read as empty, length
   * 0) and until `shards.free()`; `shards.copy()` gives arrays to keep.
   * Default `false`: copies owned by JS, which hold for ever. */
  view?: boolean | undefined;
}

/** The options of `pane.strike(options)`. */
export interface StrikeOptions {
  /** Where it hits, metres from the pane's left edge: 0 to the width. */
  x: number;
  /** Where it hits, metres from the pane's bottom edge: 0 to the height. */
  y: number;
  /** Impact velocity, m/s: 0–2000. Annealed glass breaks from about
   * 10 m/s at the centre (less towards the frame). */
  velocity: number;
  /** Seed of the strike's random stream: an integer 0 to 2^53. The same
   * strikes with the same seeds give the same fracture, bit for bit, on
   * every platform. Default 0. */
  seed?: number | undefined;
}

/** What one strike did. */
export interface StrikeReport {
  /** What it landed on: `'glass'` (held glass: it may have broken),
   * `'loose'` (a loose piece still in place: knocked out, now among the
   * fallen) or `'hole'` (no glass there: a miss). */
  readonly hit: 'glass' | 'loose' | 'hole';
  /** The id of the fragment struck; `null` for a hole. */
  readonly fragment: number | null;
  /** True when the glass cracked. */
  readonly broke: boolean;
  /** Number of radial cracks planned (0 when it did not break). */
  readonly radials: number;
  /** The velocity the strike had to exceed there, m/s; NaN unless it hit
   * held glass. */
  readonly limit: number;
  /** Crack energy, velocity − limit, m/s (it broke when > 0); NaN unless it
   * hit held glass. */
  readonly energy: number;
}

/** Every crack segment once, split at every junction. */
export interface Cracks {
  /** Number of segments. */
  readonly count: number;
  /** `x0, y0, x1, y1` per segment, metres, pane frame. */
  readonly segments: Float32Array;
  /** `t0, t1` per segment, seconds after the impact of the strike that
   * grew it: when the break's front (1500 m/s) reached each end. */
  readonly times: Float32Array;
  /** The index of the strike that grew each segment (0 for the first). */
  readonly strikes: Uint32Array;
}

/** One piece as a solid slab of glass, pane frame. */
export interface Shard {
  /** The fragment's id (ids last across strikes). */
  readonly id: number;
  /** True when the frame does not hold it (it falls). */
  readonly loose: boolean;
  /** Face area, m². */
  readonly area: number;
  /** Mass, kg (2500 kg/m³). */
  readonly mass: number;
  /** Centre of mass, x y z, metres. */
  readonly center: Float64Array;
  /** Inertia tensor about the centre of mass, kg·m²: `Ixx, Iyy, Izz, Ixy,
   * Ixz, Iyz` (the tensor's entries; `Ixy` is minus the product of
   * inertia). */
  readonly inertia: Float64Array;
  /** x y z per vertex, metres. */
  readonly positions: Float32Array;
  /** Unit outward normal per vertex (flat shaded). */
  readonly normals: Float32Array;
  /** u v per vertex: faces u = x / width, v = y / height; side walls u
   * along the outline, v across the thickness. */
  readonly uvs: Float32Array;
  /** Three indices per triangle into this shard's vertices,
   * counter-clockwise seen from outside. */
  readonly indices: Uint32Array;
}
