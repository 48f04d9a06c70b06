// The packed tarball, installed into a fresh project as a user would:
//   bash scripts/npm.sh && node --test packages/splitter-glass/tests/
// (SPLITTER_GLASS_TGZ points at another tarball). Needs Node 20 and npm;
// the toJSON test runs the CLI through cargo.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { nativeGoldens } from '../../../scripts/native-goldens.mjs';

const here = fileURLToPath(new URL('.', import.meta.url));
const repo = resolve(here, '../../..');
const version = JSON.parse(readFileSync(join(here, '../package.json'), 'utf8')).version;
const tarball = resolve(process.env.SPLITTER_GLASS_TGZ ?? join(repo, `target/npm/splitter-glass-${version}.tgz`));
const tsc = join(here, '../node_modules/.bin/tsc');

let project; // the fresh project's directory
let api; // the package, imported from there by its name

before(async () => {
  assert.ok(existsSync(tarball), `no tarball at ${tarball}: run scripts/npm.sh first`);
  project = mkdtempSync(join(tmpdir(), 'splitter-glass-user-'));
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'user', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--loglevel=error', tarball], { cwd: project, stdio: 'inherit' });
  writeFileSync(join(project, 'entry.mjs'), "export * from 'splitter-glass';\n");
  api = await import(pathToFileURL(join(project, 'entry.mjs')).href);
});

after(() => {
  if (project) rmSync(project, { recursive: true, force: true });
});

/** `fn` throws an instance of `kind` (exactly that class) whose message matches `pattern`. */
function throwsKind(fn, kind, pattern, what) {
  assert.throws(fn, (e) => {
    assert.equal(e?.constructor, kind, `${what}: ${e} is not a ${kind.name}`);
    assert.match(e.message, pattern, what);
    return true;
  });
}

test('the tarball installs with no dependencies and imports from Node ESM with no init call', () => {
  const installed = JSON.parse(readFileSync(join(project, 'node_modules/splitter-glass/package.json'), 'utf8'));
  assert.equal(installed.type, 'module');
  assert.deepEqual(installed.dependencies ?? {}, {});
  assert.ok(installed.exports['.'].types && installed.exports['.'].default);
  // The wasm is inlined: no .wasm file ships.
  const files = execFileSync('tar', ['-tzf', tarball], { encoding: 'utf8' }).split('\n');
  assert.ok(!files.some((f) => f.endsWith('.wasm')), files.join(' '));
  assert.ok(files.includes('package/dist/index.d.ts'));
  const pane = new api.Pane();
  assert.equal(pane.fragmentCount, 1);
  pane.free();
});

test('a TypeScript file using the whole API type-checks with tsc --strict and runs', async () => {
  cpSync(join(here, 'consumer'), join(project, 'consumer'), { recursive: true });
  execFileSync(tsc, ['-p', join(project, 'consumer/tsconfig.json')], { stdio: 'inherit' });
  const { run } = await import(pathToFileURL(join(project, 'consumer/out/everything.js')).href);
  const s = run();
  assert.equal(s.report.hit, 'glass');
  assert.ok(s.report.broke && s.fragments > 1 && s.cracks > 0);
  assert.ok(s.loose > 0 && s.fallen === s.loose && s.fallenShards === s.loose);
  assert.ok(Math.abs(s.massKg - 2500 * 1.4 * 1.4 * 0.006) < 1e-9, `mass ${s.massKg}`);
  assert.match(s.fingerprint, /^[0-9a-f]{16}$/);
  assert.ok(s.jsonBytes > 1000 && s.glbBytes > 1000);
  assert.equal(s.disposed, true, '`using` freed the pane at the end of its block');
});

/** Every per-shard value of `one` (pane.shard(i)) against shard `i` of `bulk`. */
function assertSameShard(bulk, i, one, what) {
  assert.equal(bulk.ids[i], one.id, `${what}: id`);
  assert.equal(bulk.loose[i], one.loose ? 1 : 0, `${what}: loose`);
  assert.equal(bulk.area[i], one.area, `${what}: area`);
  assert.equal(bulk.mass[i], one.mass, `${what}: mass`);
  assert.deepEqual(bulk.center.subarray(3 * i, 3 * i + 3), one.center, `${what}: center`);
  assert.deepEqual(bulk.inertia.subarray(6 * i, 6 * i + 6), one.inertia, `${what}: inertia`);
  const mesh = bulk.mesh(i);
  for (const key of ['positions', 'normals', 'uvs', 'indices']) {
    assert.deepEqual(mesh[key], one[key], `${what}: ${key}`);
  }
}

/** Shard `i`'s convex parts: each convex and counter-clockwise, and
 * together as large as the shard's face. */
function assertConvexParts(bulk, i, what) {
  const parts = bulk.convexParts(i);
  assert.ok(parts.length > 0, `${what}: no convex part`);
  let area = 0;
  for (const { corners: c } of parts) {
    const n = c.length / 2;
    assert.ok(n >= 3, `${what}: a part of ${n} corners`);
    for (let k = 0; k < n; k++) {
      const [a, b, d] = [k, (k + 1) % n, (k + 2) % n];
      const [ux, uy, wx, wy] = [c[2 * b] - c[2 * a], c[2 * b + 1] - c[2 * a + 1], c[2 * d] - c[2 * a], c[2 * d + 1] - c[2 * a + 1]];
      // Corners are f32 (about 6e-8 m apart near 1 m): collinear corners
      // may turn right by that much.
      const slack = 2.5e-7 * (Math.hypot(ux, uy) + Math.hypot(wx, wy));
      assert.ok(ux * wy - uy * wx > -slack, `${what}: a part turns right (${ux * wy - uy * wx})`);
      // Area as a fan from the first corner (no cancellation of large products).
      if (k > 0 && k < n - 1) {
        area += 0.5 * ((c[2 * k] - c[0]) * (c[2 * k + 3] - c[1]) - (c[2 * k + 1] - c[1]) * (c[2 * k + 2] - c[0]));
      }
    }
  }
  assert.ok(Math.abs(area - bulk.area[i]) <= 1e-5 * bulk.area[i] + 1e-9, `${what}: parts ${area} m², face ${bulk.area[i]} m²`);
}

test('bulk readout equals the per-shard data, in place and fallen', () => {
  const cases = [
    { options: {}, strikes: [{ x: 0.7, y: 0.7, velocity: 30, seed: 3 }] },
    { options: { glass: 'laminated' }, strikes: [{ x: 0.7, y: 0.7, velocity: 45, seed: 40 }] },
    { options: { glass: 'tempered', width: 0.4, height: 0.3 }, strikes: [{ x: 0.15, y: 0.1, velocity: 100, seed: 30 }] },
  ];
  for (const { options, strikes } of cases) {
    const what = options.glass ?? 'annealed';
    const pane = new api.Pane(options);
    for (const s of strikes) pane.strike(s);
    const bulk = pane.shards();
    assert.equal(bulk.count, pane.fragmentCount, what);
    assert.ok(bulk.count > 10, `${what}: ${bulk.count} shards`);
    assert.equal(bulk.vertexOffsets.length, bulk.count + 1);
    assert.equal(bulk.vertexOffsets[bulk.count], bulk.positions.length / 3);
    assert.equal(bulk.indexOffsets[bulk.count], bulk.indices.length);
    for (let i = 0; i < bulk.count; i++) assertSameShard(bulk, i, pane.shard(i), `${what} shard ${i}`);
    assert.equal(bulk.convexPartOffsets.length, bulk.count + 1);
    assert.equal(bulk.convexPointOffsets.at(-1), bulk.convexPoints.length / 2);
    for (let i = 0; i < bulk.count; i++) assertConvexParts(bulk, i, `${what} shard ${i}`);
    const ids = pane.knockOutLoose();
    assert.ok(ids.length > 0, `${what}: something falls`);
    const fallen = pane.fallen();
    assert.deepEqual(fallen.ids, ids);
    for (let i = 0; i < fallen.count; i++) assertSameShard(fallen, i, pane.fallenShard(i), `${what} fallen ${i}`);
    for (let i = 0; i < fallen.count; i++) assertConvexParts(fallen, i, `${what} fallen ${i}`);
    pane.free();
  }
});

test('view readouts hold the same bytes as copies, and read empty (never other data) once freed', () => {
  const names = ['positions', 'normals', 'uvs', 'indices', 'vertexOffsets', 'indexOffsets', 'ids', 'loose',
    'area', 'mass', 'center', 'inertia', 'convexPoints', 'convexPointOffsets', 'convexPartOffsets'];
  const pane = new api.Pane({ glass: 'laminated' });
  pane.strike({ x: 0.7, y: 0.7, velocity: 45, seed: 40 });
  const copies = pane.shards();
  const views = pane.shards({ view: true });
  assert.equal(copies.isView, false);
  assert.equal(views.isView, true);
  assert.equal(views.count, copies.count);
  for (const name of names) {
    assert.equal(views[name].constructor, copies[name].constructor, name);
    assert.ok(copies[name].length > 0, name);
    assert.deepEqual(views[name], copies[name], name);
  }
  const mesh = views.mesh(3);
  assert.deepEqual(mesh.positions, copies.mesh(3).positions);
  assert.deepEqual(views.convexParts(3), copies.convexParts(3));
  const kept = views.copy();
  assert.equal(kept.isView, false);
  views.free();
  views.free(); // twice is harmless
  for (const name of names) assert.equal(views[name].length, 0, `${name} after free`);
  assert.equal(mesh.positions.length, 0, 'a mesh view after free');
  for (const name of names) assert.deepEqual(kept[name], copies[name], `${name} of the copy`);
  // Fallen pieces too; a view set left to the garbage collector is fine.
  const ids = pane.knockOutLoose();
  const fallenCopies = pane.fallen();
  const fallen = pane.fallen({ view: true }); // holds until the next call into the engine
  assert.deepEqual(fallen.ids, ids);
  assert.deepEqual(fallen.inertia, fallenCopies.inertia);
  // The copies outlive the pane; the engine's memory grew or was
  // detached meanwhile, which copies never notice.
  pane.free();
  assert.deepEqual(kept.positions, copies.positions);
});

test('fingerprints equal the native goldens (crates/splitter/tests/goldens.rs)', () => {
  for (const g of nativeGoldens()) {
    const [width, height, thickness, glass] = g.pane;
    const pane = new api.Pane({ width, height, thickness, glass });
    g.hits.forEach(({ at: [x, y], velocity, seed }, i) => {
      if (g.knockOutAfter === i) pane.knockOutLoose();
      pane.strike({ x, y, velocity, seed });
    });
    assert.equal(pane.cracks().count, g.cracks, `${g.name}: cracks`);
    assert.equal(pane.fragmentCount, g.fragments, `${g.name}: fragments`);
    assert.equal(pane.fingerprint(), g.fingerprint, `${g.name}: fingerprint`);
    pane.free();
  }
});

test("toJSON() is the CLI's JSON, byte for byte", () => {
  const cases = [
    { args: ['--velocity', '25', '--seed', '7'], options: {}, strikes: [[0.7, 0.7, 25]], seed: 7 },
    {
      args: ['--strike', '0.7,0.7,30', '--strike', '0.3,1.1,8', '--strike', '0.7,0.7,10', '--seed', '12'],
      options: {},
      strikes: [[0.7, 0.7, 30], [0.3, 1.1, 8], [0.7, 0.7, 10]],
      seed: 12,
    },
    {
      args: ['--glass', 'laminated', '--width', '1', '--height', '1.2', '--thickness', '0.0068', '--at', '0.5,0.6', '--velocity', '45', '--seed', '40'],
      options: { glass: 'laminated', width: 1, height: 1.2, thickness: 0.0068 },
      strikes: [[0.5, 0.6, 45]],
      seed: 40,
    },
    {
      args: ['--glass', 'tempered', '--width', '0.4', '--height', '0.3', '--at', '0.15,0.1', '--velocity', '100', '--seed', '30'],
      options: { glass: 'tempered', width: 0.4, height: 0.3 },
      strikes: [[0.15, 0.1, 100]],
      seed: 30,
    },
    {
      args: ['--shape', 'ellipse', '--width', '1', '--height', '0.8', '--strike', '0.5,0.4,30', '--strike', '0.8,0.5,15', '--seed', '3'],
      options: { outline: 'ellipse', width: 1, height: 0.8 },
      strikes: [[0.5, 0.4, 30], [0.8, 0.5, 15]],
      seed: 3,
    },
    {
      args: ['--outline', '0,0 1,0 1,1 0.5,0.6 0,1', '--glass', 'tempered', '--at', '0.5,0.3', '--velocity', '100', '--seed', '9'],
      options: { outline: [[0, 0], [1, 0], [1, 1], [0.5, 0.6], [0, 1]], glass: 'tempered' },
      strikes: [[0.5, 0.3, 100]],
      seed: 9,
    },
  ];
  for (const [n, c] of cases.entries()) {
    const file = join(project, `cli-${n}.json`);
    execFileSync('cargo', ['run', '--release', '-q', '-p', 'splitter-cli', '--', 'break', ...c.args, '-o', file], {
      cwd: repo,
      stdio: ['ignore', 'ignore', 'inherit'],
    });
    const pane = new api.Pane(c.options);
    // Strike i uses seed N + i, as the CLI does.
    c.strikes.forEach(([x, y, velocity], i) => pane.strike({ x, y, velocity, seed: c.seed + i }));
    const ours = Buffer.from(pane.toJSON(), 'utf8');
    assert.ok(ours.equals(readFileSync(file)), `case ${n} (${c.args.join(' ')}): the bytes differ`);
    pane.free();
  }
});

test('a pane of any shape: a preset in its box, or a polygon whose box is the pane\'s', () => {
  const { Pane } = api;
  const ellipse = new Pane({ outline: 'ellipse', width: 1, height: 0.8 });
  assert.equal(ellipse.width, 1);
  assert.equal(ellipse.height, 0.8);
  const ring = ellipse.outline;
  assert.ok(ring.length > 32, `${ring.length} vertices`);
  for (const [x, y] of ring) assert.ok(Math.abs(((x - 0.5) / 0.5) ** 2 + ((y - 0.4) / 0.4) ** 2 - 1) < 1e-9);
  // The corner of the box is off the glass, even though it is in the box.
  throwsKind(() => ellipse.strike({ x: 0.02, y: 0.02, velocity: 30 }), RangeError, /inside the bounding box but outside the outline/, 'corner');
  assert.equal(ellipse.strikeCount, 0);
  assert.ok(ellipse.strike({ x: 0.5, y: 0.4, velocity: 30, seed: 1 }).broke);
  const area = ellipse.shards().area.reduce((a, b) => a + b, 0);
  assert.ok(Math.abs(area - Math.PI * 0.5 * 0.4) < 2e-3, `area ${area}`);
  ellipse.free();
  // A clockwise polygon anywhere: normalised to counter-clockwise at the origin.
  const notched = new Pane({ outline: [[2, 1], [2, 2], [2.5, 1.6], [3, 2], [3, 1]] });
  assert.equal(notched.width, 1);
  assert.equal(notched.height, 1);
  const points = notched.outline;
  const expected = [[0, 0], [1, 0], [1, 1], [0.5, 0.6], [0, 1]];
  assert.equal(points.length, expected.length);
  for (const [x, y] of expected) {
    assert.ok(points.some(([px, py]) => Math.abs(px - x) < 1e-12 && Math.abs(py - y) < 1e-12), `${x}, ${y}`);
  }
  let twiceArea = 0;
  points.forEach(([x, y], i) => {
    const [nx, ny] = points[(i + 1) % points.length];
    twiceArea += x * ny - nx * y;
  });
  assert.ok(Math.abs(twiceArea / 2 - 0.8) < 1e-12, `counter-clockwise, area 0.8: ${twiceArea / 2}`);
  throwsKind(() => notched.strike({ x: 0.5, y: 0.9, velocity: 30 }), RangeError, /outside the outline/, 'notch');
  notched.free();
  // The rectangle's corners as an outline: the default pane's fracture.
  const rect = new Pane({ outline: [[0, 0], [1.4, 0], [1.4, 1.4], [0, 1.4]] });
  const plain = new Pane();
  assert.equal(rect.outline, undefined);
  rect.strike({ x: 0.7, y: 0.7, velocity: 30, seed: 4 });
  plain.strike({ x: 0.7, y: 0.7, velocity: 30, seed: 4 });
  assert.equal(rect.fingerprint(), plain.fingerprint());
  rect.free();
  plain.free();
});

test('bad options throw TypeError or RangeError with a clear message, and the module keeps working', () => {
  const { Pane } = api;
  const pane = new Pane();
  const before = pane.fingerprint();
  const bad = [
    [() => new Pane(5), TypeError, /Pane options must be an object/],
    [() => new Pane(null), TypeError, /Pane options must be an object/],
    [() => new Pane({ widht: 1 }), TypeError, /unknown option 'widht'/],
    [() => new Pane({ width: '1.4' }), TypeError, /width must be a number, got the string '1.4'/],
    [() => new Pane({ height: null }), TypeError, /height must be a number, got null/],
    [() => new Pane({ glass: 42 }), TypeError, /glass must be a string, got the number 42/],
    [() => new Pane({ width: 0 }), RangeError, /pane width = 0 is out of range/],
    [() => new Pane({ thickness: -0.006 }), RangeError, /thickness/],
    [() => new Pane({ width: 1e9 }), RangeError, /out of range/],
    [() => new Pane({ width: NaN }), RangeError, /finite/],
    [() => new Pane({ width: 10, height: 0.05 }), RangeError, /aspect ratio/],
    [() => new Pane({ glass: 'plexiglass' }), RangeError, /unknown glass 'plexiglass'/],
    [() => new Pane({ outline: 'hexagon' }), RangeError, /unknown shape "hexagon"/],
    [() => new Pane({ outline: 'arch', width: 1, height: 0.4 }), RangeError, /arch's height must exceed half its width/],
    [() => new Pane({ outline: [[0, 0], [1, 1], [1, 0], [0, 1]] }), RangeError, /intersects itself: edge \d+ .* and edge \d+/],
    [() => new Pane({ outline: [[0, 0], [1, 0]] }), RangeError, /it needs at least 3/],
    [() => new Pane({ outline: [[0, 0], [1, 0], [NaN, 1]] }), RangeError, /vertex 2 has a coordinate that is not a finite number/],
    [() => new Pane({ outline: 5 }), TypeError, /outline must be a shape name or an array of \[x, y\] points/],
    [() => new Pane({ outline: [[0, 0], [1], [0, 1]] }), TypeError, /outline\[1\] must be an \[x, y\] pair/],
    [() => new Pane({ outline: [[0, 0], [1, 0], [0, 1]], width: 1 }), TypeError, /leave them out/],
    [() => pane.strike(), TypeError, /strike options must be an object/],
    [() => pane.strike({ x: 0.7, y: 0.7 }), TypeError, /velocity must be a number, got undefined/],
    [() => pane.strike({ x: 0.7, y: 0.7, velocity: 20, speed: 3 }), TypeError, /unknown option 'speed'/],
    [() => pane.strike({ x: 7n, y: 0.7, velocity: 20 }), TypeError, /x must be a number/],
    [() => pane.strike({ x: 2, y: 0.7, velocity: 20 }), RangeError, /off the pane/],
    [() => pane.strike({ x: 0.7, y: Infinity, velocity: 20 }), RangeError, /finite/],
    [() => pane.strike({ x: 0.7, y: 0.7, velocity: 5000 }), RangeError, /velocity/],
    [() => pane.strike({ x: 0.7, y: 0.7, velocity: 20, seed: -1 }), RangeError, /seed must be a non-negative integer/],
    [() => pane.strike({ x: 0.7, y: 0.7, velocity: 20, seed: 0.5 }), RangeError, /seed/],
    [() => pane.shard(1), RangeError, /out of range/],
    [() => pane.shard('0'), TypeError, /index must be a number/],
    [() => pane.fallenShard(0), RangeError, /there are none/],
    [() => pane.shards(true), TypeError, /shards options must be an object/],
    [() => pane.shards({ views: true }), TypeError, /unknown option 'views'/],
    [() => pane.fallen({ view: 1 }), TypeError, /fallen options: view must be a boolean, got number/],
  ];
  for (const [fn, kind, pattern] of bad) throwsKind(fn, kind, pattern, fn.toString());
  // Nothing changed, and the module works on.
  assert.equal(pane.fingerprint(), before);
  assert.equal(pane.strikeCount, 0);
  const report = pane.strike({ x: 0.7, y: 0.7, velocity: 20, seed: 1 });
  assert.ok(report.broke);
  const fresh = new Pane();
  fresh.strike({ x: 0.7, y: 0.7, velocity: 20, seed: 1 });
  assert.equal(fresh.fingerprint(), pane.fingerprint());
  fresh.free();
  pane.free();
});

test('free() and Symbol.dispose release a pane; using it afterwards throws', () => {
  const pane = new api.Pane();
  pane.strike({ x: 0.7, y: 0.7, velocity: 20 });
  assert.equal(api.Pane.prototype[Symbol.dispose], api.Pane.prototype.free);
  pane.free();
  pane.free(); // twice is fine
  throwsKind(() => pane.fingerprint(), Error, /freed/, 'fingerprint after free');
  throwsKind(() => pane.shards(), Error, /freed/, 'shards after free');
});

test('the FinalizationRegistry frees panes the garbage collector takes', () => {
  // In a child with --expose-gc: 400 broken panes dropped unfreed leave the
  // wasm memory where 40 of them left it, as freed ones do; without the
  // registry it would grow by about ten times that.
  const script = join(project, 'gc.mjs');
  writeFileSync(
    script,
    `import { Pane } from 'splitter-glass';
const glue = await import(new URL('./node_modules/splitter-glass/dist/wasm/splitter_wasm.js', import.meta.url));
const memory = () => glue.initSync().memory.buffer.byteLength;
const tick = () => new Promise((r) => setTimeout(r, 0));
async function churn(n) {
  for (let i = 0; i < n; i++) {
    new Pane().strike({ x: 0.7, y: 0.7, velocity: 40, seed: i });
    if (i % 20 === 19) { globalThis.gc(); await tick(); }
  }
  globalThis.gc(); await tick();
}
await churn(40);
const warm = memory();
await churn(400);
process.stdout.write(JSON.stringify({ warm, after: memory() }));
`,
  );
  const out = execFileSync(process.execPath, ['--expose-gc', script], { cwd: project, encoding: 'utf8' });
  const { warm, after } = JSON.parse(out);
  assert.ok(after <= 2 * warm, `wasm memory grew from ${warm} to ${after} bytes`);
});
