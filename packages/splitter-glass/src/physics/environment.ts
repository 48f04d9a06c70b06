// The static scene and the pane's pose of a GlassWorld, as option objects,
// checked by shape here (TypeError) and packed into the flat arrays the
// physics module takes; their values are checked there (RangeError,
// naming e.g. `boxes[1].halfExtents[0]`).
import { optionsObject } from '../options.js';

/** x, y, z: metres (or m/s, m/s², as the field says). */
export type Vec3 = readonly [number, number, number];
/** A rotation as a unit quaternion x, y, z, w (three.js's
 * `quaternion.toArray()` order); normalised when its length is within
 * 0.001 of 1. */
export type Quat = readonly [number, number, number, number];

/** Where the pane frame (the pane's lower-left corner, mid-thickness; x
 * along the width, y along the height, +z out of the front) lies in the
 * world: `world = rotate(rotation, pane) + position`. For a `GlassPane`,
 * that is `glass.frame.matrixWorld` (decompose it; no scale). */
export interface PanePose {
  /** Metres, within ±10 000 m. Default [0, 0, 0]. */
  position?: Vec3 | undefined;
  /** Default [0, 0, 0, 1] (the pane in the world's x-y plane). */
  rotation?: Quat | undefined;
}

/** A static box. */
export interface StaticBox {
  /** Centre, metres. */
  center: Vec3;
  /** Half the size along the box's own axes, metres, each more than 0 and
   * at most 10 000 (a 10 m × 0.2 m × 10 m floor slab: [5, 0.1, 5]). */
  halfExtents: Vec3;
  /** Default [0, 0, 0, 1] (axis-aligned). */
  rotation?: Quat | undefined;
}

/** A static plane: everything behind it (opposite its normal) is solid. */
export interface StaticPlane {
  /** Any point on it, metres. */
  point: Vec3;
  /** Out of the solid, into the air; any non-zero length. A floor: [0, 1, 0]. */
  normal: Vec3;
}

/** A static triangle mesh. Shards collide with the front of its
 * triangles (the side from which their corners run counter-clockwise)
 * and rest up to 2 mm above them (its contact skin). Solid behind the
 * front: each triangle is a prism reaching 0.1 m (at most its longest
 * edge) behind it, so a closed mesh thinner than that has solid poking
 * out of its far side. */
export interface StaticMesh {
  /** x y z per vertex, metres (e.g. a BufferGeometry's position array, in
   * world coordinates). */
  vertices: ArrayLike<number>;
  /** Three vertex indices per triangle. */
  indices: ArrayLike<number>;
}

/** The static scene; every part optional. */
export interface Environment {
  boxes?: readonly StaticBox[] | undefined;
  planes?: readonly StaticPlane[] | undefined;
  meshes?: readonly StaticMesh[] | undefined;
  /** m/s², at most 1000 long. Default [0, −9.81, 0]. */
  gravity?: Vec3 | undefined;
}

/** The flat arrays `World.inEnvironment` takes. */
export interface PackedEnvironment {
  boxes: Float64Array;
  planes: Float64Array;
  meshVertices: Float64Array;
  meshIndices: Uint32Array;
  meshSizes: Uint32Array;
  gravity: Float64Array;
}

const IDENTITY: Quat = [0, 0, 0, 1];

/** `pose` as 7 numbers: position, rotation. */
export function packPose(pose: unknown): Float64Array {
  const o = optionsObject('pose', pose, ['position', 'rotation'], true);
  return Float64Array.of(
    ...numbers('pose.position', o.position ?? [0, 0, 0], 3),
    ...numbers('pose.rotation', o.rotation ?? IDENTITY, 4),
  );
}

/** `environment` as flat arrays (see `PackedEnvironment`). */
export function packEnvironment(environment: unknown): PackedEnvironment {
  const o = optionsObject('environment', environment, ['boxes', 'planes', 'meshes', 'gravity'], true);
  const boxes = list('environment.boxes', o.boxes).flatMap((b, i) => {
    const what = `environment.boxes[${i}]`;
    const x = optionsObject(what, b, ['center', 'halfExtents', 'rotation'], false);
    return [
      ...numbers(`${what}.center`, x.center, 3),
      ...numbers(`${what}.halfExtents`, x.halfExtents, 3),
      ...numbers(`${what}.rotation`, x.rotation ?? IDENTITY, 4),
    ];
  });
  const planes = list('environment.planes', o.planes).flatMap((p, i) => {
    const what = `environment.planes[${i}]`;
    const x = optionsObject(what, p, ['point', 'normal'], false);
    return [...numbers(`${what}.point`, x.point, 3), ...numbers(`${what}.normal`, x.normal, 3)];
  });
  const vertices: number[] = [];
  const indices: number[] = [];
  const sizes: number[] = [];
  list('environment.meshes', o.meshes).forEach((m, i) => {
    const what = `environment.meshes[${i}]`;
    const x = optionsObject(what, m, ['vertices', 'indices'], false);
    const v = arrayLike(`${what}.vertices`, x.vertices);
    const t = arrayLike(`${what}.indices`, x.indices);
    if (v.length % 3 !== 0 || t.length % 3 !== 0) {
      throw new RangeError(`${what}: vertices and indices must come in threes, got ${v.length} and ${t.length}`);
    }
    for (let k = 0; k < t.length; k++) {
      const index = t[k]!;
      if (!Number.isInteger(index) || index < 0 || index > 0xffffffff) {
        throw new RangeError(`${what}.indices[${k}] must be a non-negative integer, got ${index}`);
      }
    }
    for (let k = 0; k < v.length; k++) vertices.push(v[k]!);
    for (let k = 0; k < t.length; k++) indices.push(t[k]!);
    sizes.push(v.length / 3, t.length / 3);
  });
  return {
    boxes: Float64Array.from(boxes),
    planes: Float64Array.from(planes),
    meshVertices: Float64Array.from(vertices),
    meshIndices: Uint32Array.from(indices),
    meshSizes: Uint32Array.from(sizes),
    gravity: Float64Array.from(numbers('environment.gravity', o.gravity ?? [0, -9.81, 0], 3)),
  };
}

function list(what: string, value: unknown): unknown[] {
  if (value === undefined) return [];
  if (!Array.isArray(value)) throw new TypeError(`${what} must be an array`);
  return value;
}

function numbers(what: string, value: unknown, length: number): number[] {
  if (!Array.isArray(value) && !ArrayBuffer.isView(value)) {
    throw new TypeError(`${what} must be an array of ${length} numbers`);
  }
  const array = value as ArrayLike<unknown>;
  if (array.length !== length) {
    throw new TypeError(`${what} must be an array of ${length} numbers, got ${array.length} items`);
  }
  const out: number[] = [];
  for (let i = 0; i < length; i++) {
    const v = array[i];
    if (typeof v !== 'number') throw new TypeError(`${what}[${i}] must be a number`);
    out.push(v);
  }
  return out;
}

function arrayLike(what: string, value: unknown): ArrayLike<number> {
  if (Array.isArray(value)) {
    if (!value.every((v) => typeof v === 'number')) throw new TypeError(`${what} must hold numbers only`);
    return value as number[];
  }
  if (ArrayBuffer.isView(value) && !(value instanceof DataView)) return value as unknown as ArrayLike<number>;
  throw new TypeError(`${what} must be an array or a typed array of numbers`);
}
