// World.struck and World's options (issue 9, point 1): the pieces a strike
// frees fall right after it, pushed by the projectile, unless the world's
// release is "onKnockOut" (the 2004 report's behaviour: they wait in the
// pane). Build first: scripts/build-wasm.sh && node --test web/tests-node/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import api from './wasm-module.mjs';

const { Pane, World } = api;

const DEFAULTS = {
  release: 'onStrike',
  projectileMass: 0.1,
  pushRadius: 0.1,
  pushFraction: 0.5,
  convexParts: false,
  shardContacts: false,
  floorGuard: true,
  solverIterations: 4,
  stabilizationIterations: 1,
  pgsIterations: 1,
  ccd: false,
  ccdSubsteps: 1,
  softCcd: 0,
  contactSkin: 0,
  contactClustering: true,
  contactFrequency: 30,
  staticContactFrequency: 60,
  lengthUnit: 0.5,
  sleepSpeed: 0.025,
  timeUntilSleep: 0.5,
  angularDamping: 1,
};

/** `options` with its f32 settings read back as f64 (0.025 is 0.02500000037…). */
function rounded(options) {
  return Object.fromEntries(Object.entries(options).map(([k, v]) => [k, typeof v === 'number' ? Math.fround(v) : v]));
}

/** A 1.4 m pane struck at the centre at `velocity`, and a world for it. */
function struckPane(velocity = 30, options = undefined) {
  const pane = new Pane(1.4, 1.4, 0.006);
  const world = new World(pane, options);
  pane.strike(0.7, 0.7, velocity, 1);
  return { pane, world };
}

/** `q` (x, y, z, w) applied to `v`. */
function rotate(q, v) {
  const [x, y, z, w] = q;
  // v + 2 w (u × v) + 2 u × (u × v), u = (x, y, z).
  const c = [y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0]];
  const cc = [y * c[2] - z * c[1], z * c[0] - x * c[2], x * c[1] - y * c[0]];
  return [0, 1, 2].map((k) => v[k] + 2 * w * c[k] + 2 * cc[k]);
}

/**
 * How each body's centre of mass moved in `steps` steps (world frame, m),
 * and the angle it turned through (rad). `centers`: each body's centre of
 * mass in its local (pane) frame, in body order.
 */
function moves(world, centers, steps) {
  const start = world.bodyTransforms();
  for (let s = 0; s < steps; s++) world.step();
  const end = world.bodyTransforms();
  const com = (t, i) => {
    const r = rotate(t.subarray(7 * i + 3, 7 * i + 7), centers[i]);
    return [0, 1, 2].map((k) => r[k] + t[7 * i + k]);
  };
  const out = [];
  for (let i = 0; i < world.bodyCount(); i++) {
    const a = com(start, i);
    const b = com(end, i);
    const qa = start.subarray(7 * i + 3, 7 * i + 7);
    const qb = end.subarray(7 * i + 3, 7 * i + 7);
    // The angle between the two rotations: 2 acos |qa · qb|.
    const dot = Math.abs(qa[0] * qb[0] + qa[1] * qb[1] + qa[2] * qb[2] + qa[3] * qb[3]);
    out.push({ dz: b[2] - a[2], dy: b[1] - a[1], angle: 2 * Math.acos(Math.min(1, dot)) });
  }
  return out;
}

/** Each fallen piece's centre of mass, pane frame, in fallen (= body) order. */
function centers(pane) {
  const out = [];
  for (let i = 0; i < pane.fallenCount(); i++) {
    const mesh = pane.fallenMesh(i);
    out.push([...mesh.center]);
    mesh.free();
  }
  return out;
}

/** A point inside fragment `index` (its largest face triangle's centroid), pane frame. */
function insidePoint(pane, index) {
  const mesh = pane.shardMesh(index);
  const p = mesh.positions;
  const ix = mesh.indices;
  let best = [0, 0, 0];
  for (let t = 0; t < ix.length; t += 3) {
    const [a, b, c] = [ix[t], ix[t + 1], ix[t + 2]].map((k) => [p[3 * k], p[3 * k + 1]]);
    const area = Math.abs((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])) / 2;
    if (area > best[2]) best = [(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, area];
  }
  mesh.free();
  return best;
}

function mean(xs) {
  return xs.reduce((s, x) => s + x, 0) / xs.length;
}

test('the options: every default, and what was asked for', () => {
  const pane = new Pane(1.4, 1.4, 0.006);
  assert.deepEqual(rounded(new World(pane).options), rounded(DEFAULTS));
  assert.deepEqual(rounded(new World(pane, null).options), rounded(DEFAULTS));
  assert.deepEqual(rounded(new World(pane, {}).options), rounded(DEFAULTS));
  const asked = { release: 'onKnockOut', projectileMass: 0.5, shardContacts: true, solverIterations: 8, sleepSpeed: 0.05 };
  // An option given as undefined is its default.
  const world = new World(pane, { ...asked, pushRadius: undefined });
  assert.deepEqual(rounded(world.options), rounded({ ...DEFAULTS, ...asked }));
  assert.equal(world.release, 'onKnockOut');
  world.release = 'onStrike';
  assert.equal(world.release, 'onStrike');
  assert.equal(world.options.release, 'onStrike');
});

test('a piece freed by a strike starts moving without a knock-out, and leaves the pane', () => {
  const { pane, world } = struckPane(30);
  const loose = pane.looseCount();
  assert.ok(loose > 5, `${loose} loose pieces`);
  const looseIds = new Set(pane.fragmentIds().filter((_, i) => pane.fragmentLoose()[i] === 1));
  assert.equal(world.struck(pane), loose);
  assert.equal(pane.looseCount(), 0, 'the pane holds only the glass the frame holds');
  assert.equal(world.bodyCount(), loose);
  assert.deepEqual(new Set(world.bodyFragmentIds()), looseIds);
  assert.deepEqual([...world.bodyFragmentIds()], [...pane.fallenIds()], 'bodies in the order the pieces fell');
  const moved = moves(world, centers(pane), 20);
  for (const [i, m] of moved.entries()) {
    assert.ok(m.dy < -0.1 || m.dz < -0.05, `body ${i} after 1/3 s: ${JSON.stringify(m)}`);
  }
  // Nothing new freed: nothing more falls, and knockOut finds nothing left.
  assert.equal(world.struck(pane), 0);
  assert.equal(world.knockOut(pane, 0, 0, -1), 0);
});

test('pieces near the impact are pushed hardest, some spin, and far ones mostly drop', () => {
  // 20 m/s (the simulator's default): 138 loose pieces up to 34 cm from the impact.
  const { pane, world } = struckPane(20);
  world.struck(pane);
  const c = centers(pane);
  const d = c.map(([x, y]) => Math.hypot(x - 0.7, y - 0.7));
  // One step: the speed each piece left with (gravity does not act on z).
  const moved = moves(world, c, 1);
  const speed = moved.map((m) => -60 * m.dz);
  // Beyond the 0.5 m/s every freed piece leaves with: the projectile's push.
  const push = speed.map((v) => v - 0.5);
  const order = d.map((_, i) => i).sort((a, b) => d[a] - d[b]);
  const quarter = Math.floor(order.length / 4);
  assert.ok(quarter >= 10, `${order.length} pieces`);
  const near = mean(order.slice(0, quarter).map((i) => push[i]));
  const far = mean(order.slice(-quarter).map((i) => push[i]));
  assert.ok(Math.min(...push) > -1e-3, `every piece leaves at 0.5 m/s at least: ${Math.min(...speed)}`);
  assert.ok(near > 3 * far, `the push into the room: near ${near.toFixed(3)} m/s, far ${far.toFixed(3)} m/s`);
  // Far pieces: in 0.5 s gravity drops them 1.2 m while they move < 0.4 m into the room.
  assert.ok(mean(order.slice(-quarter).map((i) => speed[i])) < 0.8, 'far pieces mostly drop');
  const spin = Math.max(...moved.map((m) => 60 * m.angle));
  assert.ok(spin > 5, `the fastest spin is ${spin.toFixed(2)} rad/s`);
});

test('a heavier projectile pushes the freed pieces harder', () => {
  const push = (projectileMass) => {
    const { pane, world } = struckPane(30, { projectileMass });
    world.struck(pane);
    return mean(moves(world, centers(pane), 6).map((m) => -m.dz));
  };
  const light = push(0.05);
  const heavy = push(0.5);
  assert.ok(heavy > 1.5 * light, `mean push in 0.1 s: 0.05 kg ${light.toFixed(4)} m, 0.5 kg ${heavy.toFixed(4)} m`);
});

test('with release "onKnockOut" loose pieces wait in the pane until knocked out', () => {
  const { pane, world } = struckPane(30, { release: 'onKnockOut' });
  const loose = pane.looseCount();
  assert.equal(world.struck(pane), 0);
  assert.equal(pane.looseCount(), loose);
  assert.equal(world.bodyCount(), 0);
  // A strike on a loose piece knocks out that piece alone, pushed.
  const [cx, cy] = insidePoint(pane, pane.fragmentLoose().indexOf(1));
  const report = pane.strike(cx, cy, 30, 2);
  assert.equal(report.hit, 'loose');
  assert.equal(world.struck(pane), 1);
  assert.deepEqual([...world.bodyFragmentIds()], [report.fragment]);
  assert.equal(pane.looseCount(), loose - 1);
  assert.equal(world.knockOut(pane, 0, 0, -1), loose - 1);
  assert.equal(pane.looseCount(), 0);
  // The release can change between strikes.
  world.release = 'onStrike';
  pane.strike(0.3, 0.3, 40, 3);
  const freed = pane.looseCount();
  const before = world.bodyCount();
  assert.equal(world.struck(pane), freed);
  assert.equal(world.bodyCount(), before + freed);
});

test('the same strike releases bit-identical falls', () => {
  const run = () => {
    const { pane, world } = struckPane(35);
    world.struck(pane);
    for (let s = 0; s < 90; s++) world.step();
    return world.bodyTransforms();
  };
  assert.deepEqual(run(), run());
});

test('struck needs a struck pane of the world’s size and glass', () => {
  const pane = new Pane(1.4, 1.4, 0.006);
  const world = new World(pane);
  const rangeError = (fn, pattern) =>
    assert.throws(fn, (e) => e instanceof RangeError && pattern.test(e.message));
  rangeError(() => world.struck(pane), /has not been struck/);
  pane.strike(0.7, 0.7, 30, 1);
  rangeError(() => world.struck(new Pane(1, 1, 0.006)), /world was made for a 1.4 × 1.4 × 0.006 m pane/);
  assert.ok(pane.looseCount() > 0, 'a failed struck changes nothing');
  assert.ok(world.struck(pane) > 0);
  pane.reset();
  world.reset();
  rangeError(() => world.struck(pane), /has not been struck/);
});
