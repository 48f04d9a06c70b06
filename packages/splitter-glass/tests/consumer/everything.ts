// Uses the whole public API of splitter-glass, as a user's TypeScript would.
// tests/package.test.mjs installs the packed tarball into a fresh project,
// type-checks this file with `tsc --strict` (no DOM or Node types: the
// package's declarations must stand alone), runs it and checks what it
// returns.
import { Pane, Shards } from 'splitter-glass';
import type {
  ConvexPartView,
  Cracks,
  Glass,
  PaneOptions,
  ReadoutOptions,
  Shape,
  Shard,
  ShardArrays,
  ShardMeshView,
  StrikeOptions,
  StrikeReport,
} from 'splitter-glass';

function check(condition: boolean, what: string): void {
  if (!condition) throw new Error(`failed: ${what}`);
}

export interface Summary {
  report: StrikeReport;
  glass: Glass;
  fragments: number;
  loose: number;
  fallen: number;
  strikes: number;
  cracks: number;
  shards: number;
  fallenShards: number;
  massKg: number;
  fingerprint: string;
  jsonBytes: number;
  glbBytes: number;
  disposed: boolean;
}

export function run(): Summary {
  const options: PaneOptions = { width: 1.4, height: 1.4, thickness: 0.006, glass: 'annealed' };
  const pane = new Pane(options);
  check(pane.width === 1.4 && pane.height === 1.4 && pane.thickness === 0.006, 'size');
  check(pane.crackSpeed > 1000, 'crack speed');
  check(pane.fragmentCount === 1 && pane.strikeCount === 0, 'intact');

  const hit: StrikeOptions = { x: 0.7, y: 0.7, velocity: 30, seed: 2 };
  const defaults: PaneOptions = { width: undefined, glass: undefined }; // undefined: the default
  const byDefault = new Pane(defaults);
  check(byDefault.width === 1.4 && byDefault.glass === 'annealed', 'undefined is the default');
  byDefault.free();
  const shape: Shape = 'arch';
  const arch = new Pane({ outline: shape, width: 1, height: 1.2, glass: 'laminated' });
  const polygon: PaneOptions = { outline: [[0, 0], [1, 0], [0.5, 0.8]] };
  const triangle = new Pane(polygon);
  const corners: Array<[number, number]> | undefined = triangle.outline;
  check(arch.outline !== undefined && corners?.length === 3 && pane.outline === undefined, 'outlines');
  arch.free();
  triangle.free();
  const report: StrikeReport = pane.strike(hit);
  check(report.broke && report.hit === 'glass' && report.fragment === 0, 'the strike breaks it');
  check(Math.abs(report.limit + report.energy - 30) < 1e-9, 'limit + energy = velocity');

  const cracks: Cracks = pane.cracks();
  check(cracks.count > 0 && cracks.segments.length === 4 * cracks.count, 'cracks');
  check(cracks.times.length === 2 * cracks.count && cracks.strikes.length === cracks.count, 'times');

  const shards: Shards = pane.shards();
  const arrays: ShardArrays = shards;
  check(arrays.count === pane.fragmentCount, 'one shard per fragment');
  const view: ShardMeshView = shards.mesh(0);
  const one: Shard = pane.shard(0);
  check(view.positions.length === one.positions.length && one.id === shards.ids[0], 'shard 0');
  const massKg = shards.mass.reduce((a, b) => a + b, 0);
  const parts: ConvexPartView[] = shards.convexParts(0);
  check(parts.length > 0 && parts[0]!.corners.length >= 6, 'convex parts of shard 0');
  check(shards.convexPartOffsets.length === shards.count + 1, 'convex part offsets');
  const readout: ReadoutOptions = { view: true };
  {
    using views: Shards = pane.shards(readout);
    const kept: Shards = views.copy();
    check(views.isView && !kept.isView && views.mass[0] === shards.mass[0], 'a view readout and its copy');
  }

  const ids: Uint32Array = pane.ids();
  const flags: Uint8Array = pane.looseFlags();
  check(ids.every((id, i) => id === shards.ids[i]) && ids.length === shards.count, 'ids in shards() order');
  check(flags.reduce((n, f) => n + f, 0) === pane.looseCount, 'loose flags');
  const loose = pane.looseCount;
  const knocked: Uint32Array = pane.knockOutLoose();
  const fallenIds: Uint32Array = pane.fallenIds();
  check(fallenIds.length === loose && fallenIds.every((id, i) => id === knocked[i]), 'fallen ids');
  check(knocked.length === loose && pane.fallenCount === loose, 'knock out');
  const fallen: Shards = pane.fallen();
  check(fallen.count === loose && (loose === 0 || pane.fallenShard(0).id === fallen.ids[0]), 'fallen');
  const fallenCount = pane.fallenCount;

  const fingerprint: string = pane.fingerprint();
  const json: string = pane.toJSON();
  check((JSON.parse(json) as { schema: string }).schema === 'splitter.fracture/1', 'json');
  const glb: Uint8Array = pane.toGLB();
  check(glb[0] === 0x67 && glb[1] === 0x6c, 'glTF magic');

  const strikes = pane.strikeCount;
  const glass: Glass = pane.glass;
  pane.reset();
  check(pane.fragmentCount === 1, 'reset');

  // Errors are typed, and the pane keeps working.
  try {
    pane.strike({ x: 9, y: 0.7, velocity: 20 });
    check(false, 'off the pane throws');
  } catch (e) {
    check(e instanceof RangeError, 'a RangeError');
  }
  check(pane.strike({ x: 0.7, y: 0.7, velocity: 20 }).broke, 'works after an error');
  pane.free();
  pane.free();

  // `using` frees at the end of the block (TypeScript lowers it to
  // Symbol.dispose, which Node 20 has).
  let escaped: Pane | undefined;
  {
    using scoped = new Pane({ glass: 'tempered', width: 0.4, height: 0.3 });
    scoped.strike({ x: 0.2, y: 0.15, velocity: 100, seed: 1 });
    check(scoped.looseCount === scoped.fragmentCount, 'tempered: every piece loose');
    escaped = scoped;
  }
  let disposed = false;
  try {
    escaped.fingerprint();
  } catch (e) {
    disposed = e instanceof Error && /freed/.test(e.message);
  }

  return {
    report,
    glass,
    fragments: shards.count,
    loose,
    fallen: fallenCount,
    strikes,
    cracks: cracks.count,
    shards: shards.count,
    fallenShards: fallen.count,
    massKg,
    fingerprint,
    jsonBytes: json.length,
    glbBytes: glb.length,
    disposed,
  };
}
