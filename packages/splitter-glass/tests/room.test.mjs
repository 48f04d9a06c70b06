// splitter-glass/physics from the packed tarball: a GlassWorld that makes
// its own pane (`pane: PaneOptions`), in Splitter's room (`environment:
// 'room'`), as the simulator uses it. The world's pane is the same fracture
// as a core Pane; a strike followed later equals `world.strike`; the room's
// shards land on its floor; syncHeld, reset and release work; the pane's
// ids, loose flags and fallen ids agree with its bulk readouts (views
// included, read from the physics module's memory); bad options throw.
//   bash scripts/npm.sh && node --test packages/splitter-glass/tests/room.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { installTarball } from './installed.mjs';

let installed;
let core;
let physics;

before(async () => {
  installed = await installTarball('splitter-glass-room-');
  ({ core, physics } = installed);
});

after(() => installed?.remove());

const STRIKES = [
  { x: 0.7, y: 0.7, velocity: 25, seed: 3 },
  { x: 0.35, y: 1.0, velocity: 30, seed: 4 },
];

test("a world's own pane is the same fracture as a core Pane, and its readouts agree", () => {
  const world = new physics.GlassWorld({ pane: { glass: 'laminated' }, environment: 'room' });
  const pane = new core.Pane({ glass: 'laminated' });
  for (const s of STRIKES) {
    world.pane.strike(s);
    pane.strike(s);
  }
  assert.equal(world.pane.fingerprint(), pane.fingerprint());
  const shards = world.pane.shards();
  assert.deepEqual([...world.pane.ids()], [...shards.ids]);
  assert.deepEqual([...world.pane.looseFlags()], [...shards.loose]);
  assert.ok(shards.loose.some((l) => l === 1), 'some loose pieces');
  const view = world.pane.shards({ view: true });
  assert.deepEqual([...view.positions], [...shards.positions], 'views read the physics module memory');
  view.free();
  world.knockOut();
  assert.deepEqual([...world.pane.fallenIds()], [...world.pane.fallen().ids]);
  assert.deepEqual([...world.ids()].sort(), [...world.pane.fallenIds()].sort());
  world.free();
  assert.throws(() => world.pane.fingerprint(), /freed/, "free() frees the world's own pane");
  pane.free();
});

test("the room: its layout, its shards on its floor, a strike followed later equals world.strike", () => {
  const poses = [];
  for (const later of [false, true]) {
    const world = new physics.GlassWorld({ pane: {}, environment: 'room' });
    const room = world.room;
    assert.deepEqual([...new Set(room.boxes.map((b) => b.kind))].sort(), ['ceiling', 'floor', 'frame', 'wall']);
    assert.equal(room.fill.length, 0, 'a rectangle has no fill');
    const falling = later
      ? (world.pane.strike(STRIKES[0]), world.followStrike())
      : world.strike(STRIKES[0]).falling;
    assert.ok(falling > 10, `${falling} pieces fall`);
    assert.equal(world.pane.looseCount, 0, 'onStrike: every loose piece left');
    world.step(360);
    poses.push([...world.poses()]);
    const floor = room.innerMin[1];
    const bottoms = lowestCorners(world);
    assert.ok(Math.min(...bottoms) > floor - 0.004, `lowest corner ${Math.min(...bottoms) - floor} m from the floor`);
    assert.ok(bottoms.filter((b) => b < floor + 0.02).length > falling / 2, 'most pieces lie on the floor');
    world.free();
  }
  assert.deepEqual(poses[1], poses[0], 'bit-identical');
});

test('syncHeld, reset and release', () => {
  const world = new physics.GlassWorld({ pane: {}, environment: 'room', physics: { release: 'onKnockOut' } });
  assert.equal(world.release, 'onKnockOut');
  world.pane.strike(STRIKES[0]);
  world.syncHeld();
  assert.equal(world.bodyCount, 0, 'syncHeld drops nothing');
  assert.ok(world.pane.looseCount > 0);
  world.release = 'onStrike';
  world.pane.strike(STRIKES[1]);
  const n = world.followStrike();
  assert.ok(n > 0 && world.pane.looseCount === 0, `${n} fell`);
  world.reset();
  assert.equal(world.bodyCount, 0);
  assert.equal(world.pane.strikeCount, 0);
  assert.equal(world.pane.fragmentCount, 1);
  assert.throws(() => (world.release = 'later'), RangeError);
  assert.throws(() => world.followStrike(), RangeError, 'not struck since the reset');
  assert.ok(world.strike(STRIKES[0]).falling > 0, 'it works after the errors');
  world.free();
});

test('bad options throw TypeError or RangeError', () => {
  const { GlassWorld } = physics;
  const cases = [
    [{ pane: 5, environment: 'room' }, TypeError, /'pane' must be a Pane from splitter-glass or a PaneOptions object/],
    [{ pane: { width: -1 }, environment: 'room' }, RangeError, /width/],
    [{ pane: { colour: 'green' } }, TypeError, /colour/],
    [{ pane: {}, environment: 'hall' }, TypeError, /'environment' must be an Environment object or 'room'/],
    [{ pane: {}, environment: 'room', pose: { position: [0, 0, 0] } }, TypeError, /'pose' cannot be given with environment 'room'/],
    [{ pane: {}, environment: 'room', physics: { projectileMass: -1 } }, RangeError, /projectileMass/],
  ];
  for (const [options, kind, message] of cases) {
    assert.throws(() => new GlassWorld(options), (e) => e instanceof kind && message.test(e.message), JSON.stringify(options));
  }
  const pane = new core.Pane();
  const world = new GlassWorld({ pane, environment: 'room' });
  assert.throws(() => world.followStrike(), /followStrike is for a pane the world made/);
  assert.ok(world.strike(STRIKES[0]).falling > 0, "a caller's pane still strikes through the world");
  world.free();
  assert.equal(pane.strikeCount, 1, "free() leaves a caller's pane alone");
  pane.free();
});

/** The lowest world y of each body's mesh (its fallen solid at its pose). */
function lowestCorners(world) {
  const fallen = world.pane.fallen();
  const index = new Map([...fallen.ids].map((id, i) => [id, i]));
  const poses = world.poses();
  return [...world.ids()].map((id, b) => {
    const mesh = fallen.mesh(index.get(id));
    const q = poses.subarray(7 * b + 3, 7 * b + 7);
    let low = Infinity;
    for (let v = 0; v < mesh.positions.length; v += 3) {
      const y = rotateY(q, mesh.positions[v], mesh.positions[v + 1], mesh.positions[v + 2]) + poses[7 * b + 1];
      low = Math.min(low, y);
    }
    return low;
  });
}

/** The y of (x, y, z) rotated by the unit quaternion q (v + w t + u × t,
 * t = 2 u × v). */
function rotateY([qx, qy, qz, qw], x, y, z) {
  const tx = 2 * (qy * z - qz * y);
  const ty = 2 * (qz * x - qx * z);
  const tz = 2 * (qx * y - qy * x);
  return y + qw * ty + (qz * tx - qx * tz);
}
