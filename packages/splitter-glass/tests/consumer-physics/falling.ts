// A TypeScript user of splitter-glass/physics (tsc --strict, lib ES2022
// only, no skipLibCheck): a tilted pane over a floor plane, a box and a
// mesh, struck, stepped, its shard poses read in bulk.
import { Pane } from 'splitter-glass';
import {
  GlassWorld,
  type Environment,
  type GlassWorldOptions,
  type PanePose,
  type Quat,
  type Release,
  type RoomBox,
  type RoomBoxKind,
  type RoomLayout,
  type StaticBox,
  type StaticMesh,
  type StaticPlane,
  type Vec3,
  type WorldOptions,
  type WorldStrikeReport,
} from 'splitter-glass/physics';

/** A rotation of `angle` radians about the unit `axis`. */
function about(axis: Vec3, angle: number): Quat {
  const s = Math.sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}

export interface Result {
  falling: number;
  bodies: number;
  poses: number;
  ids: number;
  lowestOrigin: number;
  options: Required<WorldOptions>;
}

export function run(): Result {
  const pane = new Pane({ width: 1.0, height: 0.8, thickness: 0.006, glass: 'annealed' });
  const pose: PanePose = { position: [-0.5, 0.9, 0.3], rotation: about([0, 1, 0], 0.6) };
  const floor: StaticPlane = { point: [0, 0, 0], normal: [0, 1, 0] };
  const table: StaticBox = { center: [0, 0.15, -0.8], halfExtents: [0.4, 0.15, 0.3], rotation: about([0, 1, 0], 0.4) };
  const ramp: StaticMesh = {
    vertices: new Float32Array([2, 0, 2, 3, 0, 2, 3, 0.5, 3]),
    indices: [0, 2, 1],
  };
  const environment: Environment = { boxes: [table], planes: [floor], meshes: [ramp], gravity: [0, -9.81, 0] };
  const physics: WorldOptions = { projectileMass: 0.1, sleepSpeed: 0.025 };
  const options: GlassWorldOptions = { pane, pose, environment, physics };
  const world = new GlassWorld(options);
  const report: WorldStrikeReport = world.strike({ x: 0.5, y: 0.4, velocity: 25, seed: 2 });
  world.step(120);
  const poses: Float32Array = world.poses();
  const ids: Uint32Array = world.ids();
  let lowestOrigin = Infinity;
  for (let i = 0; i < world.bodyCount; i++) lowestOrigin = Math.min(lowestOrigin, poses[7 * i + 1]!);
  const result: Result = {
    falling: report.falling,
    bodies: world.bodyCount,
    poses: poses.length,
    ids: ids.length,
    lowestOrigin,
    options: world.options,
  };
  world.free();
  pane.free();
  return result;
}

export interface RoomResult {
  kinds: RoomBoxKind[];
  falling: number;
  followed: number;
  secondHit: string;
  release: Release;
  loose: number;
  fallen: number;
  afterReset: number;
}

/** A world that makes its own pane, in Splitter's room: a strike through
 * the world, then one on the pane followed later, then a reset. */
export function room(): RoomResult {
  const world = new GlassWorld({ pane: { width: 1.2, height: 1.0 }, environment: 'room' });
  const layout: RoomLayout = world.room!;
  const kinds = layout.boxes.map((b: RoomBox) => b.kind);
  const falling = world.strike({ x: 0.6, y: 0.5, velocity: 25, seed: 1 }).falling;
  world.release = 'onKnockOut';
  const second = world.pane.strike({ x: 0.3, y: 0.3, velocity: 30, seed: 2 });
  const followed = world.followStrike();
  world.syncHeld();
  const flags: Uint8Array = world.pane.looseFlags();
  const fallen: Uint32Array = world.pane.fallenIds();
  const result: RoomResult = {
    kinds,
    falling,
    followed,
    secondHit: second.hit,
    release: world.release,
    loose: flags.reduce((n, f) => n + f, 0),
    fallen: fallen.length,
    afterReset: 0,
  };
  world.reset();
  result.afterReset = world.bodyCount + world.pane.strikeCount;
  world.free();
  return result;
}
