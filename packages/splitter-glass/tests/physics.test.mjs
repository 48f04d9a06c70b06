// splitter-glass/physics from the packed tarball, in Node: a tilted pane
// struck over the user's floor plane and a turned box drops every loose
// shard onto them and none below; the same inputs give bit-identical poses
// twice; bad inputs throw typed errors and the world keeps working; the
// core entry never loads the physics module; a TypeScript user type-checks
// under tsc --strict.
//   bash scripts/npm.sh && node --test packages/splitter-glass/tests/physics.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { cpSync, existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = fileURLToPath(new URL('.', import.meta.url));
const repo = resolve(here, '../../..');
const version = JSON.parse(readFileSync(join(here, '../package.json'), 'utf8')).version;
const tarball = resolve(process.env.SPLITTER_GLASS_TGZ ?? join(repo, `target/npm/splitter-glass-${version}.tgz`));
const own = join(here, '../node_modules');

let project;
let core; // splitter-glass
let physics; // splitter-glass/physics

before(async () => {
  assert.ok(existsSync(tarball), `no tarball at ${tarball}: run scripts/npm.sh first`);
  project = mkdtempSync(join(tmpdir(), 'splitter-glass-physics-'));
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'user', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--loglevel=error', tarball], { cwd: project, stdio: 'inherit' });
  writeFileSync(join(project, 'entry.mjs'), [
    "export * as core from 'splitter-glass';",
    "export * as physics from 'splitter-glass/physics';",
  ].join('\n'));
  ({ core, physics } = await import(pathToFileURL(join(project, 'entry.mjs')).href));
});

after(() => {
  if (project) rmSync(project, { recursive: true, force: true });
});

/** A rotation of `angle` radians about the unit `axis`, [x, y, z, w]. */
function about(axis, angle) {
  const s = Math.sin(angle / 2);
  return [axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)];
}

/** The quaternion product a · b. */
function multiply([ax, ay, az, aw], [bx, by, bz, bw]) {
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

/** `v` rotated by the unit quaternion `q`. */
function rotate([qx, qy, qz, qw], [x, y, z]) {
  const cx = qy * z - qz * y + qw * x;
  const cy = qz * x - qx * z + qw * y;
  const cz = qx * y - qy * x + qw * z;
  return [x + 2 * (qy * cz - qz * cy), y + 2 * (qz * cx - qx * cz), z + 2 * (qx * cy - qy * cx)];
}

/** The pane turned 0.6 rad about y and tilted back 0.3 rad about its own x. */
const POSE = { position: [-0.5, 0.9, 0.3], rotation: multiply(about([0, 1, 0], 0.6), about([1, 0, 0], -0.3)) };
/** Where the box's top is, world y, metres. */
const TABLE_TOP = 0.3;
/** The floor plane y = 0, and a 0.3 m high box turned 0.4 rad about y
 * behind the pane, where part of the shards land. */
const ENVIRONMENT = {
  planes: [{ point: [0, 0, 0], normal: [0, 1, 0] }],
  boxes: [{ center: [-0.3, TABLE_TOP / 2, -0.6], halfExtents: [0.4, TABLE_TOP / 2, 0.3], rotation: about([0, 1, 0], 0.4) }],
};
const STRIKE = { x: 0.5, y: 0.4, velocity: 25, seed: 2 };

function world(options = {}) {
  const pane = new core.Pane({ width: 1.0, height: 0.8 });
  return new physics.GlassWorld({ pane, pose: POSE, environment: ENVIRONMENT, ...options, ...(options.pane ? {} : { pane }) });
}

/** The lowest world y of each body's true corners (its fallen geometry
 * moved by its pose). */
function lowestPoints(w) {
  const fallen = w.pane.fallen();
  const byId = new Map([...fallen.ids].map((id, i) => [id, i]));
  const poses = w.poses();
  return [...w.ids()].map((id, b) => {
    const i = byId.get(id);
    assert.ok(i !== undefined, `body ${b}: fragment ${id} is not among the fallen`);
    const t = [poses[7 * b], poses[7 * b + 1], poses[7 * b + 2]];
    const q = [poses[7 * b + 3], poses[7 * b + 4], poses[7 * b + 5], poses[7 * b + 6]];
    let lowest = Infinity;
    for (let v = fallen.vertexOffsets[i]; v < fallen.vertexOffsets[i + 1]; v++) {
      const p = rotate(q, [fallen.positions[3 * v], fallen.positions[3 * v + 1], fallen.positions[3 * v + 2]]);
      lowest = Math.min(lowest, p[1] + t[1]);
    }
    return lowest;
  });
}

test('a tilted pane struck over a floor plane and a box drops every loose shard onto them, none below', (t) => {
  const w = world();
  const report = w.strike(STRIKE);
  assert.equal(report.hit, 'glass');
  assert.ok(report.broke);
  assert.ok(report.falling > 10, `${report.falling} pieces fell`);
  assert.equal(w.bodyCount, report.falling);
  assert.equal(w.pane.looseCount, 0, 'the loose pieces left the pane too');
  assert.deepEqual([...w.ids()].sort((a, b) => a - b), [...w.pane.fallen().ids].sort((a, b) => a - b));
  // They start where they were in the pane: at the pose.
  const start = w.poses();
  assert.equal(start.length, 7 * w.bodyCount);
  for (let b = 0; b < w.bodyCount; b++) {
    for (let k = 0; k < 4; k++) assert.ok(Math.abs(start[7 * b + 3 + k] - POSE.rotation[k]) < 1e-3, `body ${b} starts turned as the pane`);
  }
  w.step(5 * 60);
  const lowest = lowestPoints(w);
  let onTable = 0;
  for (const [b, y] of lowest.entries()) {
    assert.ok(y > -0.003, `body ${b} ends with a corner at y = ${y}, under the floor`);
    assert.ok(y < TABLE_TOP + 0.01, `body ${b} is still in the air at y = ${y}`);
    if (Math.abs(y - TABLE_TOP) < 0.005) onTable++;
  }
  assert.ok(onTable > 0, 'no shard lies on the box');
  assert.ok(onTable < lowest.length, 'every shard lies on the box');
  assert.ok(w.sleepingCount > 0.8 * w.bodyCount, `${w.sleepingCount} of ${w.bodyCount} asleep after 5 s`);
  t.diagnostic(JSON.stringify({ bodies: w.bodyCount, onTable, asleep: w.sleepingCount, lowest: Math.min(...lowest), highest: Math.max(...lowest) }));
  const pane = w.pane;
  w.free();
  pane.free();
});

test('a shaped pane falls as itself: its copy in the physics module has its outline', () => {
  const pane = new core.Pane({ outline: 'ellipse', width: 1.0, height: 0.8 });
  const w = world({ pane });
  const report = w.strike(STRIKE);
  assert.ok(report.broke && report.falling > 5, `${report.falling} pieces fell`);
  // The world checks its copy against the pane by fingerprint on every strike: a second one passes.
  w.strike({ x: 0.5, y: 0.2, velocity: 40, seed: 6 });
  // A point in the box's corner is off the glass for both.
  assert.throws(() => w.strike({ x: 0.02, y: 0.02, velocity: 30 }), (e) => e.constructor === RangeError && /outside the outline/.test(e.message));
  w.step(60);
  assert.equal(w.poses().length, 7 * w.bodyCount);
  w.free();
  pane.free();
});

test('the same inputs give bit-identical poses twice', () => {
  const run = () => {
    const w = world();
    w.strike(STRIKE);
    w.step(90);
    w.strike({ x: 0.2, y: 0.6, velocity: 40, seed: 5 });
    w.step(60);
    const poses = w.poses();
    const pane = w.pane;
    w.free();
    pane.free();
    return poses;
  };
  const a = run();
  const b = run();
  assert.ok(a.length > 70);
  assert.equal(Buffer.compare(Buffer.from(a.buffer, a.byteOffset, a.byteLength), Buffer.from(b.buffer, b.byteOffset, b.byteLength)), 0);
});

test('bad environments, poses and strikes throw TypeError or RangeError, and the world keeps working', () => {
  const pane = new core.Pane({ width: 1.0, height: 0.8 });
  const make = (over) => () => new physics.GlassWorld({ pane, pose: POSE, environment: ENVIRONMENT, ...over });
  const cases = [
    [() => new physics.GlassWorld(), TypeError, /GlassWorld options must be an object/],
    [() => new physics.GlassWorld({ pane: [] }), TypeError, /'pane' must be a Pane/],
    [make({ colour: 1 }), TypeError, /unknown option 'colour'/],
    [make({ pose: { position: [0, 1] } }), TypeError, /pose.position must be an array of 3 numbers/],
    [make({ pose: { position: [0, '1', 0] } }), TypeError, /pose.position\[1\] must be a number/],
    [make({ pose: { rotation: [0, 0, 0, 2] } }), RangeError, /pose.rotation .*unit quaternion/],
    [make({ pose: { position: [0, NaN, 0] } }), RangeError, /pose.position\[1\] must be a finite number/],
    [make({ pose: { position: [0, 2e4, 0] } }), RangeError, /pose.position\[1\] = 20000 is out of range/],
    [make({ environment: { boxes: {} } }), TypeError, /environment.boxes must be an array/],
    [make({ environment: { boxes: [{ center: [0, 0, 0] }] } }), TypeError, /environment.boxes\[0\].halfExtents must be an array/],
    [make({ environment: { boxes: [{ center: [0, 0, 0], halfExtents: [1, 0, 1] }] } }), RangeError, /boxes\[0\].halfExtents\[1\] = 0 is out of range/],
    [make({ environment: { planes: [{ point: [0, 0, 0], normal: [0, 0, 0] }] } }), RangeError, /planes\[0\].normal = 0 is out of range/],
    [make({ environment: { meshes: [{ vertices: [0, 0, 0, 1, 0, 0, 0, 0, 1], indices: [0, 1, 3] }] } }), RangeError, /meshes\[0\]: triangle 0 uses vertex 3/],
    [make({ environment: { meshes: [{ vertices: [0, 0, 0], indices: [0, 0] }] } }), RangeError, /must come in threes/],
    [make({ environment: { meshes: [{ vertices: 'abc', indices: [] }] } }), TypeError, /vertices must be an array or a typed array/],
    [make({ environment: { gravity: [0, -2000, 0] } }), RangeError, /gravity = 2000 is out of range/],
    [make({ physics: { solverIterations: 0 } }), RangeError, /solverIterations/],
    [make({ physics: { bounce: 1 } }), TypeError, /bounce/],
  ];
  for (const [thunk, kind, message] of cases) {
    assert.throws(thunk, (e) => e instanceof kind && message.test(e.message), `expected ${kind.name} ${message}`);
  }
  const w = make({})();
  assert.throws(() => w.strike({ x: 5, y: 0.4, velocity: 25 }), (e) => e instanceof RangeError && /off the pane/.test(e.message));
  assert.throws(() => w.strike({ x: 0.5, y: 0.4, velocity: '25' }), TypeError);
  assert.throws(() => w.step(-1), RangeError);
  assert.throws(() => w.knockOut({ push: [0, 1] }), TypeError);
  assert.equal(w.bodyCount, 0);
  assert.equal(pane.strikeCount, 0, 'a refused strike changes nothing');
  assert.ok(w.strike(STRIKE).falling > 10, 'the world still works');
  // A pane struck behind the world's back is refused, not followed wrongly.
  pane.strike({ x: 0.8, y: 0.7, velocity: 30, seed: 1 });
  assert.throws(() => w.strike(STRIKE), (e) => e.constructor === Error && /other than through this world/.test(e.message));
  // An intact pane is needed to start.
  assert.throws(make({}), (e) => e instanceof RangeError && /must be intact/.test(e.message));
  w.free();
  w.free();
  assert.throws(() => w.step(), /freed/);
  pane.free();
});

test('the core entry does not load the physics module', () => {
  const dist = join(project, 'node_modules/splitter-glass/dist');
  const imports = (file) => [...readFileSync(join(dist, file), 'utf8').matchAll(/from\s*['"]([^'"]+)['"]/g)].map((m) => m[1]);
  const seen = new Set();
  const walk = (file) => {
    if (seen.has(file)) return;
    seen.add(file);
    for (const spec of imports(file)) if (spec.startsWith('.')) walk(join(file, '..', spec));
  };
  walk('index.js');
  assert.ok(seen.has('engine.js') && seen.has('wasm/inline.js'), [...seen].join(' '));
  assert.ok(![...seen].some((f) => f.startsWith('physics')), [...seen].join(' '));
});

test('a TypeScript user of splitter-glass/physics type-checks with tsc --strict and runs', async () => {
  cpSync(join(here, 'consumer-physics'), join(project, 'consumer-physics'), { recursive: true });
  execFileSync(join(own, '.bin/tsc'), ['-p', join(project, 'consumer-physics/tsconfig.json')], { stdio: 'inherit' });
  const { run, room } = await import(pathToFileURL(join(project, 'consumer-physics/out/falling.js')).href);
  const result = run();
  assert.ok(result.falling > 10, JSON.stringify(result));
  assert.equal(result.bodies, result.falling);
  assert.equal(result.poses, 7 * result.bodies);
  assert.equal(result.ids, result.bodies);
  assert.ok(result.lowestOrigin < 0.9);
  assert.equal(result.options.projectileMass, 0.1);
  assert.equal(result.options.floorGuard, true, 'the floor plane is guarded');
  const r = room();
  assert.deepEqual([...new Set(r.kinds)].sort(), ['ceiling', 'floor', 'frame', 'wall'], JSON.stringify(r));
  assert.ok(r.falling > 10, JSON.stringify(r));
  assert.equal(r.followed, r.secondHit === 'loose' ? 1 : 0, `onKnockOut: only a struck loose piece falls (${JSON.stringify(r)})`);
  assert.equal(r.release, 'onKnockOut');
  assert.ok(r.loose > 0, JSON.stringify(r));
  assert.equal(r.fallen, r.falling + r.followed);
  assert.equal(r.afterReset, 0);
});
