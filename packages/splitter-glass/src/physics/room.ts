// The demo room of a GlassWorld made with `environment: 'room'`: Splitter's
// own room (floor, ceiling, four walls, the window's frame) built around
// the pane, as plain data for drawing it.
import type { Vec3 } from './environment.js';

/** What a room box is. */
export type RoomBoxKind = 'floor' | 'ceiling' | 'wall' | 'frame';

/** One of the room's static boxes, axis-aligned, world frame. */
export interface RoomBox {
  /** Centre, metres. */
  readonly center: Vec3;
  /** Half the size along x, y, z, metres. */
  readonly halfExtents: Vec3;
  readonly kind: RoomBoxKind;
}

/** The room a `GlassWorld` built around its pane (`environment: 'room'`):
 * what is drawn is exactly what the shards collide with. World frame,
 * metres, y up; the pane's front faces +z. */
export interface RoomLayout {
  /** Where the pane frame's origin (its lower-left corner, mid-thickness)
   * lies: `world = pane + paneOrigin` (the room's pane is not rotated). */
  readonly paneOrigin: Vec3;
  /** Floor, ceiling, walls (the window wall in pieces around the opening)
   * and, for a rectangular pane, the frame's four bars. */
  readonly boxes: readonly RoomBox[];
  /** A shaped pane's frame and the wall around it, 8 numbers per
   * triangle: `x0, y0, x1, y1, x2, y2, halfDepth, kind` (world x and y,
   * metres, counter-clockwise seen from +z; a prism from z = −halfDepth to
   * +halfDepth; kind 3 frame, 2 wall). Empty for a rectangle. */
  readonly fill: Float64Array;
  /** The lowest corner of the room's inside (the air). */
  readonly innerMin: Vec3;
  /** The highest corner of the room's inside. */
  readonly innerMax: Vec3;
}

const KINDS: readonly RoomBoxKind[] = ['floor', 'ceiling', 'wall', 'frame'];

/** The physics module's `RoomLayout` (its getters; the glue's own type is
 * not named here, so that the published declarations never reach it). */
export interface RawRoomLayout {
  readonly boxes: Float64Array;
  readonly fill: Float64Array;
  readonly paneOrigin: Float64Array;
  readonly innerMin: Float64Array;
  readonly innerMax: Float64Array;
  free(): void;
}

/** The layout as plain data; frees `raw`. */
export function readRoom(raw: RawRoomLayout): RoomLayout {
  try {
    const flat = raw.boxes;
    const boxes: RoomBox[] = [];
    for (let i = 0; i + 6 < flat.length; i += 7) {
      boxes.push({
        center: [flat[i]!, flat[i + 1]!, flat[i + 2]!],
        halfExtents: [flat[i + 3]!, flat[i + 4]!, flat[i + 5]!],
        kind: KINDS[flat[i + 6]!] ?? 'wall',
      });
    }
    return {
      paneOrigin: vec3(raw.paneOrigin),
      boxes,
      fill: raw.fill,
      innerMin: vec3(raw.innerMin),
      innerMax: vec3(raw.innerMax),
    };
  } finally {
    raw.free();
  }
}

function vec3(a: Float64Array): Vec3 {
  return [a[0]!, a[1]!, a[2]!];
}
