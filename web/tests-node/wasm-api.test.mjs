// The wasm API (docs/wasm-api.md) as the web app sees it. Build first:
//   scripts/build-wasm.sh && node --test web/tests-node/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import api from './wasm-module.mjs';
import { nativeGoldens } from '../../scripts/native-goldens.mjs';

const { Pane, World } = api;

/** Asserts that `fn` throws a JS Error whose message matches `pattern`. */
function throwsError(fn, pattern) {
  assert.throws(fn, (e) => {
    assert.ok(e instanceof Error, `not an Error: ${e}`);
    assert.match(e.message, pattern);
    return true;
  });
}

function brokenPane() {
  const pane = new Pane(1.4, 1.4, 0.006);
  const report = pane.strike(0.7, 0.7, 20, 1);
  return { pane, report };
}

test('a 20 m/s strike at the centre breaks the default pane', () => {
  const { pane, report } = brokenPane();
  assert.equal(report.broke, true);
  assert.equal(report.hit, 'glass');
  assert.equal(report.fragment, 0);
  assert.ok(report.radials >= 2 && report.radials % 2 === 0, `radials ${report.radials}`);
  assert.ok(report.limit > 0 && Math.abs(report.limit + report.energy - 20) < 1e-9);
  assert.equal(pane.strikeCount(), 1);
  assert.ok(pane.fragmentCount() > 1);
  assert.ok(pane.looseCount() > 0 && pane.looseCount() < pane.fragmentCount());
  assert.deepEqual([pane.width, pane.height, pane.thickness], [1.4, 1.4, 0.006]);
  const segments = pane.crackSegments();
  assert.ok(segments instanceof Float32Array && segments.length > 0 && segments.length % 4 === 0);
  for (const v of segments) assert.ok(v >= -1e-6 && v <= 1.4 + 1e-6);
});

test('crack times: one pair per segment, from the impact at the crack speed', () => {
  const { pane } = brokenPane();
  const segments = pane.crackSegments();
  const times = pane.crackTimes();
  const strikes = pane.crackStrikes();
  assert.ok(times instanceof Float32Array && strikes instanceof Uint32Array);
  assert.equal(times.length, segments.length / 2);
  assert.equal(strikes.length, segments.length / 4);
  assert.equal(pane.crackSpeed, 1500);
  let last = 0;
  for (let s = 0; s < strikes.length; s++) {
    assert.equal(strikes[s], 0);
    const [t0, t1] = [times[2 * s], times[2 * s + 1]];
    assert.ok(t1 >= t0, `segment ${s}: ${t0} → ${t1}`);
    const length = Math.hypot(segments[4 * s + 2] - segments[4 * s], segments[4 * s + 3] - segments[4 * s + 1]);
    assert.ok(Math.abs(t1 - t0 - length / 1500) < 1e-8, `segment ${s}: ${t1 - t0} s over ${length} m`);
    for (const e of [0, 1]) {
      const d = Math.hypot(segments[4 * s + 2 * e] - 0.7, segments[4 * s + 2 * e + 1] - 0.7);
      assert.ok(times[2 * s + e] >= d / 1500 - 1e-8);
    }
    last = Math.max(last, t1);
  }
  // A 1.4 m pane breaks in under a few milliseconds.
  assert.ok(last > 3e-4 && last < 3e-3, `last crack at ${last} s`);
  // A second strike's cracks count from their own impact.
  pane.strike(0.3, 1.1, 15, 2);
  const again = pane.crackStrikes();
  assert.ok(again.includes(1) && again.includes(0));
  pane.reset();
  assert.equal(pane.crackTimes().length, 0);
});

test('fragment arrays agree and the areas sum to the pane', () => {
  const { pane } = brokenPane();
  const n = pane.fragmentCount();
  const ids = pane.fragmentIds();
  const loose = pane.fragmentLoose();
  const areas = pane.fragmentAreas();
  assert.ok(ids instanceof Uint32Array && loose instanceof Uint8Array && areas instanceof Float64Array);
  assert.equal(ids.length, n);
  assert.equal(loose.length, n);
  assert.equal(areas.length, n);
  assert.equal(new Set(ids).size, n);
  assert.equal(loose.reduce((s, v) => s + v, 0), pane.looseCount());
  const total = areas.reduce((s, a) => s + a, 0);
  assert.ok(Math.abs(total - 1.4 * 1.4) < 1e-9, `areas sum to ${total}`);
  assert.ok(areas.every((a) => a > 0));
});

test('every shard mesh is consistent', () => {
  const { pane } = brokenPane();
  const ids = pane.fragmentIds();
  const loose = pane.fragmentLoose();
  const areas = pane.fragmentAreas();
  let mass = 0;
  for (let i = 0; i < pane.fragmentCount(); i++) {
    const m = pane.shardMesh(i);
    const { positions, normals, uvs, indices } = m;
    assert.ok(positions instanceof Float32Array && normals instanceof Float32Array);
    assert.ok(uvs instanceof Float32Array && indices instanceof Uint32Array);
    const vertices = positions.length / 3;
    assert.ok(Number.isInteger(vertices) && vertices >= 6, `shard ${i}: ${positions.length} positions`);
    assert.equal(normals.length, positions.length);
    assert.equal(uvs.length, 2 * vertices);
    assert.ok(indices.length > 0 && indices.length % 3 === 0);
    for (const k of indices) assert.ok(k < vertices, `shard ${i}: index ${k} of ${vertices}`);
    for (let v = 0; v < vertices; v++) {
      const [x, y, z] = normals.subarray(3 * v, 3 * v + 3);
      assert.ok(Math.abs(Math.hypot(x, y, z) - 1) < 1e-5);
      assert.ok(Math.abs(positions[3 * v + 2]) <= 0.003 + 1e-7);
    }
    assert.equal(m.id, ids[i]);
    assert.equal(m.loose, loose[i] === 1);
    assert.equal(m.area, areas[i]);
    assert.ok(Math.abs(m.mass - 2500 * areas[i] * 0.006) < 1e-9 * Math.max(1, m.mass));
    const c = m.center;
    assert.ok(c instanceof Float64Array && c.length === 3 && Math.abs(c[2]) < 1e-12);
    assert.ok(c[0] > 0 && c[0] < 1.4 && c[1] > 0 && c[1] < 1.4);
    assert.equal(m.inertia.length, 9);
    mass += m.mass;
    m.free();
  }
  assert.ok(Math.abs(mass - 2500 * 1.96 * 0.006) < 1e-6);
});

test('bad inputs throw an Error with a useful message and leave the pane usable', () => {
  const { pane } = brokenPane();
  const before = pane.fingerprint();
  throwsError(() => pane.strike(0.7, 0.7, NaN, 1), /velocity must be a finite number/);
  throwsError(() => pane.strike(0.7, 0.7, Infinity, 1), /velocity/);
  throwsError(() => pane.strike(0.7, 0.7, 2001, 1), /velocity .*out of range/);
  throwsError(() => pane.strike(NaN, 0.7, 20, 1), /strike x must be a finite number/);
  throwsError(() => pane.strike(1.5, 0.7, 20, 1), /off the pane/);
  throwsError(() => pane.strike(0.7, -0.01, 20, 1), /off the pane/);
  throwsError(() => pane.strike(0.7, 0.7, 20, -1), /seed must be a non-negative integer/);
  throwsError(() => pane.strike(0.7, 0.7, 20, 1.5), /seed/);
  throwsError(() => pane.strike(0.7, 0.7, 20, 2 ** 54), /seed/);
  throwsError(() => pane.strike(0.7, 0.7, 20, NaN), /seed/);
  const n = pane.fragmentCount();
  throwsError(() => pane.shardMesh(n), new RegExp(`shard index ${n} is out of range.*0 to ${n - 1}`));
  throwsError(() => pane.shardMesh(-1), /out of range/);
  throwsError(() => pane.shardMesh(0.5), /out of range/);
  throwsError(() => pane.shardMesh(NaN), /out of range/);
  // Nothing changed, and the pane still works.
  assert.equal(pane.fingerprint(), before);
  assert.equal(pane.strikeCount(), 1);
  assert.ok(pane.shardMesh(n - 1).indices.length > 0);
  pane.strike(0.3, 0.3, 25, 2 ** 53);
  assert.equal(pane.strikeCount(), 2);
});

test('bad pane sizes throw', () => {
  throwsError(() => new Pane(0, 1.4, 0.006), /pane width = 0 is out of range/);
  throwsError(() => new Pane(1.4, NaN, 0.006), /pane height must be a finite number/);
  throwsError(() => new Pane(1.4, 1.4, -0.006), /thickness/);
  throwsError(() => new Pane(1e9, 1.4, 0.006), /out of range/);
  throwsError(() => new Pane(10, 0.05, 0.006), /aspect ratio/);
  // The module is fine afterwards.
  assert.equal(new Pane(1, 1, 0.004).fragmentCount(), 1);
});

test('glass kinds: tempered dices into loose pieces, laminated holds them', () => {
  assert.equal(new Pane(1.4, 1.4, 0.006).glass, 'annealed');
  const tempered = new Pane(1.4, 1.4, 0.006, 'Tempered');
  assert.equal(tempered.glass, 'tempered');
  const t = tempered.strike(0.7, 0.7, 100, 1);
  assert.ok(t.broke && tempered.fragmentCount() > 100, `${tempered.fragmentCount()} pieces`);
  assert.equal(tempered.looseCount(), tempered.fragmentCount(), 'every piece is loose');
  const laminated = new Pane(1.4, 1.4, 0.006, 'laminated');
  laminated.strike(0.7, 0.7, 20, 1);
  assert.ok(laminated.fragmentCount() > 1);
  assert.equal(laminated.looseCount(), 0, 'the interlayer holds every piece');
  throwsError(() => new Pane(1.4, 1.4, 0.006, 'plexiglass'), /unknown glass 'plexiglass'/);
  // A world is for one pane: same size and glass.
  const world = new World(tempered);
  throwsError(() => world.sync(laminated), /of laminated glass but the world was made for .* of tempered glass/);
  const pieces = tempered.fragmentCount();
  assert.equal(world.knockOut(tempered, 0, 0, -1), pieces);
  assert.equal(tempered.fragmentCount(), 0);
  assert.equal(tempered.fallenCount(), pieces);
});

test('a slow strike does not break; reset gives the intact pane', () => {
  const pane = new Pane(1.4, 1.4, 0.006);
  const intact = pane.fingerprint();
  const soft = pane.strike(0.7, 0.7, 1, 0);
  assert.equal(soft.hit, 'glass');
  assert.equal(soft.broke, false);
  assert.equal(soft.radials, 0);
  assert.ok(soft.energy <= 0);
  assert.equal(pane.fragmentCount(), 1);
  assert.equal(pane.crackSegments().length, 0);
  pane.strike(0.7, 0.7, 30, 3);
  assert.ok(pane.fragmentCount() > 1);
  pane.reset();
  assert.equal(pane.fragmentCount(), 1);
  assert.equal(pane.strikeCount(), 0);
  assert.equal(pane.fingerprint(), intact);
});

test('fingerprints equal the native goldens (determinism native = wasm)', () => {
  for (const g of nativeGoldens()) {
    const pane = new Pane(...g.pane);
    g.hits.forEach(({ at, velocity, seed }, i) => {
      if (g.knockOutAfter === i) pane.knockOutLoose();
      pane.strike(at[0], at[1], velocity, seed);
    });
    assert.equal(pane.crackSegments().length / 4, g.cracks, `${g.name}: cracks`);
    assert.equal(pane.fragmentCount(), g.fragments, `${g.name}: fragments`);
    assert.equal(pane.fingerprint(), g.fingerprint, `${g.name}: fingerprint`);
    pane.free();
  }
});

test('the fingerprint repeats and depends on the seed', () => {
  const a = new Pane(1.4, 1.4, 0.006);
  const b = new Pane(1.4, 1.4, 0.006);
  a.strike(0.7, 0.7, 20, 1);
  b.strike(0.7, 0.7, 20, 1);
  assert.match(a.fingerprint(), /^[0-9a-f]{16}$/);
  assert.equal(a.fingerprint(), b.fingerprint());
  b.reset();
  b.strike(0.7, 0.7, 20, 2);
  assert.notEqual(a.fingerprint(), b.fingerprint());
});

test('a strike on a loose piece knocks it out; then it is a hole', () => {
  const pane = new Pane(1.4, 1.4, 0.006);
  pane.strike(0.7, 0.7, 40, 1);
  const n = pane.fragmentCount();
  const loose = pane.looseCount();
  // The hit point itself is a crack vertex; strike just beside it, inside
  // the centre's small loose pieces.
  const again = pane.strike(0.7 + 0.002, 0.7 + 0.001, 40, 2);
  assert.equal(again.hit, 'loose');
  assert.equal(again.broke, false);
  assert.ok(Number.isNaN(again.limit) && Number.isNaN(again.energy));
  assert.equal(pane.fallenCount(), 1);
  assert.deepEqual([...pane.fallenIds()], [again.fragment]);
  assert.equal(pane.fragmentCount(), n - 1);
  assert.ok(!pane.fragmentIds().includes(again.fragment));
  const fallen = pane.fallenMesh(0);
  assert.equal(fallen.id, again.fragment);
  assert.ok(fallen.indices.length > 0);
  throwsError(() => pane.fallenMesh(1), /fallen index 1 is out of range: it must be 0/);
  const miss = pane.strike(0.7 + 0.002, 0.7 + 0.001, 40, 3);
  assert.equal(miss.hit, 'hole');
  assert.equal(miss.fragment, undefined);
  // Everything loose falls; the pieces in place and the fallen tile the pane.
  const ids = pane.knockOutLoose();
  assert.ok(ids instanceof Uint32Array && ids.length === loose - 1);
  assert.equal(pane.looseCount(), 0);
  assert.equal(pane.fallenCount(), loose);
  let area = pane.fragmentAreas().reduce((s, a) => s + a, 0);
  for (let i = 0; i < pane.fallenCount(); i++) area += pane.fallenMesh(i).area;
  assert.ok(Math.abs(area - 1.96) < 1e-9, `in place + fallen = ${area}`);
  assert.equal(pane.knockOutLoose().length, 0);
});

test('exportGlb gives a glTF 2.0 binary', () => {
  const { pane } = brokenPane();
  const glb = pane.exportGlb();
  assert.ok(glb instanceof Uint8Array);
  assert.equal(new TextDecoder().decode(glb.subarray(0, 4)), 'glTF');
  const view = new DataView(glb.buffer, glb.byteOffset, glb.byteLength);
  assert.equal(view.getUint32(4, true), 2);
  assert.equal(view.getUint32(8, true), glb.length);
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + jsonLength)));
  assert.equal(json.nodes.length, pane.fragmentCount());
});

test('the room layout', () => {
  const pane = new Pane(1.4, 1.4, 0.006);
  const world = new World(pane);
  const room = world.room();
  const origin = room.paneOrigin;
  assert.ok(origin instanceof Float64Array && origin.length === 3);
  assert.ok(origin[1] > 0, 'the pane is above the floor');
  const boxes = room.boxes;
  assert.ok(boxes instanceof Float64Array && boxes.length > 0 && boxes.length % 7 === 0);
  const kinds = new Set();
  for (let i = 0; i < boxes.length; i += 7) {
    for (let k = 3; k < 6; k++) assert.ok(boxes[i + k] > 0, 'half extents are positive');
    kinds.add(boxes[i + 6]);
  }
  assert.deepEqual([...kinds].sort(), [0, 1, 2, 3]);
  const floor = boxes.findIndex((v, i) => i % 7 === 6 && v === 0) - 6;
  assert.ok(Math.abs(boxes[floor + 1] + boxes[floor + 4]) < 1e-12, 'the floor top is at y = 0');
  assert.equal(world.bodyCount(), 0);
  assert.equal(world.bodyTransforms().length, 0);
});

test('knocked-out shards fall, 7 floats per body', () => {
  const pane = new Pane(1.4, 1.4, 0.006);
  pane.strike(0.7, 0.7, 30, 1);
  const world = new World(pane);
  world.sync(pane);
  const origin = world.room().paneOrigin;
  const loose = pane.looseCount();
  const looseIds = new Set(pane.fragmentIds().filter((_, i) => pane.fragmentLoose()[i] === 1));
  const n = world.knockOut(pane, 0, 0, -1.5);
  assert.equal(n, loose, 'every loose piece falls');
  assert.equal(world.bodyCount(), n);
  assert.equal(pane.looseCount(), 0, 'they left the pane');
  assert.equal(pane.fallenCount(), loose);
  assert.equal(world.knockOut(pane, 0, 0, -1.5), 0, 'the same shards do not fall twice');
  const ids = world.bodyFragmentIds();
  assert.ok(ids instanceof Uint32Array && ids.length === n);
  assert.deepEqual(new Set(ids), looseIds);
  assert.deepEqual(new Set(pane.fallenIds()), looseIds);
  const start = world.bodyTransforms();
  assert.ok(start instanceof Float32Array && start.length === 7 * n);
  for (let i = 0; i < n; i++) {
    // Unmoved: identity rotation at the pane's origin.
    for (let k = 0; k < 3; k++) assert.ok(Math.abs(start[7 * i + k] - origin[k]) < 1e-6);
    assert.ok(Math.abs(start[7 * i + 6] - 1) < 1e-6);
  }
  for (let s = 0; s < 300; s++) world.step();
  const end = world.bodyTransforms();
  assert.equal(end.length, 7 * n);
  let fell = 0;
  for (let i = 0; i < n; i++) {
    const q = end.subarray(7 * i + 3, 7 * i + 7);
    assert.ok(Math.abs(Math.hypot(...q) - 1) < 1e-4, 'unit quaternion');
    assert.ok(end.subarray(7 * i, 7 * i + 7).every(Number.isFinite));
    if (end[7 * i + 1] < start[7 * i + 1] - 0.1) fell++;
  }
  assert.ok(fell > n / 2, `only ${fell} of ${n} bodies moved down`);
  assert.ok(world.sleepingCount() <= n);
  world.reset();
  assert.equal(world.bodyCount(), 0);
  pane.reset();
  pane.strike(0.7, 0.7, 30, 1);
  world.sync(pane);
  assert.equal(world.knockOut(pane, 0, 0, -1), n, 'after reset the same shards fall again');
});

test('a piece a strike knocked out falls at the next knockOut', () => {
  const pane = new Pane(1.4, 1.4, 0.006);
  pane.strike(0.7, 0.7, 40, 1);
  const world = new World(pane);
  world.sync(pane);
  const loose = pane.looseCount();
  const report = pane.strike(0.702, 0.701, 40, 2);
  assert.equal(report.hit, 'loose');
  assert.equal(pane.looseCount(), loose - 1);
  assert.equal(world.knockOut(pane, 0, 0, -1), loose);
  assert.ok(world.bodyFragmentIds().includes(report.fragment));
});

test('dropFallen drops only the piece a strike knocked out; knockOut adds the rest, none twice', () => {
  const pane = new Pane(1.4, 1.4, 0.006);
  pane.strike(0.7, 0.7, 40, 1);
  const world = new World(pane);
  world.sync(pane);
  const loose = pane.looseCount();
  const looseIds = new Set(pane.fragmentIds().filter((_, i) => pane.fragmentLoose()[i] === 1));
  assert.ok(loose > 2, `${loose} loose pieces`);
  assert.equal(world.dropFallen(pane, 0, 0, -1), 0, 'nothing has left the pane yet');
  const areas = new Map([...pane.fragmentIds()].map((id, i) => [id, pane.fragmentAreas()[i]]));
  const report = pane.strike(0.702, 0.701, 40, 2);
  assert.equal(report.hit, 'loose');
  assert.equal(world.dropFallen(pane, 0, 0, -1.5), 1, 'exactly the struck piece falls');
  assert.equal(world.bodyCount(), 1);
  assert.deepEqual([...world.bodyFragmentIds()], [report.fragment]);
  assert.equal(pane.looseCount(), loose - 1, 'the other loose pieces stay in place');
  // The body is that piece: its mass is the fallen piece's.
  const mesh = pane.fallenMesh(0);
  assert.equal(mesh.id, report.fragment);
  assert.ok(Math.abs(mesh.area - areas.get(report.fragment)) < 1e-12);
  const y0 = world.bodyTransforms()[1];
  for (let s = 0; s < 30; s++) {
    assert.equal(world.dropFallen(pane, 0, 0, -1.5), 0, 'no piece falls twice');
    world.step();
  }
  assert.ok(world.bodyTransforms()[1] < y0 - 0.05, 'it falls');
  assert.equal(world.bodyCount(), 1);
  // The rest fall at a knock-out, after it, each once.
  assert.equal(world.knockOut(pane, 0, 0, -1.5), loose - 1);
  assert.equal(pane.looseCount(), 0);
  const ids = [...world.bodyFragmentIds()];
  assert.equal(ids.length, loose);
  assert.equal(ids[0], report.fragment);
  assert.deepEqual(new Set(ids), looseIds);
  assert.deepEqual(ids, [...pane.fallenIds()], 'bodies in the order the pieces fell');
  assert.equal(world.knockOut(pane, 0, 0, -1.5), 0);
  assert.equal(world.dropFallen(pane, 0, 0, -1.5), 0);
  // After a reset of both, the pane's new fallen pieces fall.
  world.reset();
  pane.reset();
  pane.strike(0.7, 0.7, 40, 1);
  world.sync(pane);
  assert.equal(world.dropFallen(pane, 0, 0, -1), 0);
  assert.equal(pane.strike(0.702, 0.701, 40, 2).hit, 'loose');
  assert.equal(world.dropFallen(pane, 0, 0, -1), 1);
  assert.equal(world.bodyCount(), 1);
});

test('World rejects bad inputs and stays usable', () => {
  const pane = new Pane(1.4, 1.4, 0.006);
  pane.strike(0.7, 0.7, 30, 1);
  const world = new World(pane);
  throwsError(() => world.knockOut(pane, NaN, 0, 0), /push x must be a finite number/);
  throwsError(() => world.knockOut(pane, 0, 0, -Infinity), /push z/);
  const other = new Pane(1, 1, 0.006);
  throwsError(() => world.sync(other), /world was made for a 1.4 × 1.4 × 0.006 m pane/);
  throwsError(() => world.knockOut(other, 0, 0, -1), /world was made for/);
  throwsError(() => world.dropFallen(pane, 0, NaN, 0), /push y must be a finite number/);
  throwsError(() => world.dropFallen(other, 0, 0, -1), /world was made for/);
  throwsError(() => world.dropFallen(new Pane(1.4, 1.4, 0.006, 'tempered'), 0, 0, -1), /of tempered glass but the world was made for/);
  assert.equal(world.bodyCount(), 0);
  assert.ok(world.knockOut(pane, 0, 0, -1) > 0);
  world.step();
  assert.equal(world.bodyTransforms().length, 7 * world.bodyCount());
});
