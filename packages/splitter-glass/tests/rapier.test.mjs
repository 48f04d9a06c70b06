// splitter-glass/rapier from the packed tarball, in Node with the real
// @dimforge/rapier3d-compat: a struck GlassPane at a tilted pose drops its
// shards into the user's world, onto the user's floor; the bodies carry
// the engine's mass properties and the projectile's push; bad arguments
// throw; and a TypeScript user type-checks under tsc --strict.
//   bash scripts/npm.sh && node --test packages/splitter-glass/tests/rapier.test.mjs
// `three`, `@types/three` and `@dimforge/rapier3d-compat` are the user's:
// linked from the package's own devDependencies into the fresh project.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = fileURLToPath(new URL('.', import.meta.url));
const repo = resolve(here, '../../..');
const version = JSON.parse(readFileSync(join(here, '../package.json'), 'utf8')).version;
const tarball = resolve(process.env.SPLITTER_GLASS_TGZ ?? join(repo, `target/npm/splitter-glass-${version}.tgz`));
const own = join(here, '../node_modules');
/** The engine's glass density, kg/m³. */
const DENSITY = 2500;

let project;
let THREE;
let RAPIER;
let api; // splitter-glass/rapier
let three; // splitter-glass/three

before(async () => {
  assert.ok(existsSync(tarball), `no tarball at ${tarball}: run scripts/npm.sh first`);
  project = mkdtempSync(join(tmpdir(), 'splitter-glass-rapier-'));
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'user', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--loglevel=error', tarball], { cwd: project, stdio: 'inherit' });
  mkdirSync(join(project, 'node_modules/@types'), { recursive: true });
  mkdirSync(join(project, 'node_modules/@dimforge'), { recursive: true });
  symlinkSync(join(own, 'three'), join(project, 'node_modules/three'));
  symlinkSync(join(own, '@types/three'), join(project, 'node_modules/@types/three'));
  symlinkSync(join(own, '@dimforge/rapier3d-compat'), join(project, 'node_modules/@dimforge/rapier3d-compat'));
  writeFileSync(join(project, 'entry.mjs'), [
    "export * as THREE from 'three';",
    "export { default as RAPIER } from '@dimforge/rapier3d-compat';",
    "export * as api from 'splitter-glass/rapier';",
    "export * as three from 'splitter-glass/three';",
  ].join('\n'));
  ({ THREE, RAPIER, api, three } = await import(pathToFileURL(join(project, 'entry.mjs')).href));
  await RAPIER.init();
});

after(() => {
  if (project) rmSync(project, { recursive: true, force: true });
});

/** A scene with a pane at a tilted pose under a rotated parent, and a
 * rapier world with gravity and a floor whose top is y = 0. */
function setup(paneOptions = {}, options) {
  const scene = new THREE.Scene();
  const holder = new THREE.Group();
  holder.position.set(0.2, 0.3, -0.5);
  holder.rotation.set(0, 0.5, 0);
  scene.add(holder);
  const glass = new three.GlassPane({ width: 1.0, height: 0.8, ...paneOptions });
  glass.position.set(0.4, 1.1, 0.2);
  glass.rotation.set(0.35, -0.7, 0.2, 'YXZ');
  holder.add(glass);
  scene.updateMatrixWorld(true);
  const world = new RAPIER.World({ x: 0, y: -9.81, z: 0 });
  const floor = world.createCollider(RAPIER.ColliderDesc.cuboid(50, 0.1, 50).setTranslation(0, -0.1, 0).setFriction(0.7));
  const physics = new api.RapierGlass(RAPIER, world, glass, options);
  scene.add(physics.shards);
  return { scene, glass, world, floor, physics };
}

/** The world position of pane-frame point (x, y) on the front face. */
function onFront(glass, x, y) {
  return glass.frame.localToWorld(new THREE.Vector3(x, y, glass.thickness / 2));
}

/** The pane's front normal, world frame. */
function frontNormal(glass) {
  return new THREE.Vector3(0, 0, 1).applyQuaternion(glass.frame.getWorldQuaternion(new THREE.Quaternion()));
}

/** The lowest world y of a shard's mesh, metres. */
function lowest(mesh) {
  mesh.updateMatrixWorld(true);
  const p = mesh.geometry.getAttribute('position');
  const v = new THREE.Vector3();
  let low = Infinity;
  for (let k = 0; k < p.count; k++) low = Math.min(low, v.fromBufferAttribute(p, k).applyMatrix4(mesh.matrixWorld).y);
  return low;
}

/** Thickness × the area of the convex hull, in the plane, of `vertices`
 * (x y z each), which must all lie at z = ±thickness/2: a prism's volume. */
function prismVolume(vertices, thickness) {
  const points = [];
  for (let k = 0; k < vertices.length; k += 3) {
    assert.ok(Math.abs(Math.abs(vertices[k + 2]) - thickness / 2) < 1e-7, 'a prism through the thickness');
    points.push([vertices[k], vertices[k + 1]]);
  }
  points.sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const half = (list) => {
    const h = [];
    for (const p of list) {
      while (h.length >= 2 && cross(h[h.length - 2], h[h.length - 1], p) <= 0) h.pop();
      h.push(p);
    }
    return h.slice(0, -1);
  };
  const hull = [...half(points), ...half([...points].reverse())];
  let area = 0;
  for (let k = 0; k < hull.length; k++) {
    const [a, b] = [hull[k], hull[(k + 1) % hull.length]];
    area += (a[0] * b[1] - b[0] * a[1]) / 2;
  }
  return area * thickness;
}

/** The tensor R diag(m) Rᵀ of rapier's principal inertia and frame, as
 * Ixx Iyy Izz Ixy Ixz Iyz. */
function tensorOf(moments, frame) {
  const r = new THREE.Matrix4().makeRotationFromQuaternion(new THREE.Quaternion(frame.x, frame.y, frame.z, frame.w)).elements;
  const col = (j) => [r[4 * j], r[4 * j + 1], r[4 * j + 2]];
  const m = [moments.x, moments.y, moments.z];
  const at = (a, b) => [0, 1, 2].reduce((s, j) => s + m[j] * col(j)[a] * col(j)[b], 0);
  return [at(0, 0), at(1, 1), at(2, 2), at(0, 1), at(0, 2), at(1, 2)];
}

test("a struck GlassPane's loose shards get bodies, fall onto the user's floor and come to rest above it", () => {
  const { glass, world, physics } = setup();
  const normal = frontNormal(glass);
  // 25 m/s: the pieces stay within 4 m (at 40 m/s crumbs at the impact
  // leave at up to 40 m/s and land 100 m away, as a stone would carry them).
  const report = physics.hit(onFront(glass, 0.5, 0.45), 25, { direction: normal.clone().negate(), seed: 3 });
  assert.equal(report.broke, true);
  const pane = glass.pane;
  assert.equal(pane.looseCount, 0, 'every loose piece was knocked out');
  const fallen = pane.fallen();
  const bodies = physics.bodies;
  assert.ok(bodies.length > 20, `${bodies.length} bodies`);
  assert.deepEqual(bodies.map((b) => b.id), Array.from(fallen.ids), 'one body per fallen piece, in order');
  // Each leaves through the back (the hit came from the front), at the release speed at least.
  for (const { body } of bodies) {
    const v = body.linvel();
    assert.ok(-(v.x * normal.x + v.y * normal.y + v.z * normal.z) >= 0.5 - 1e-4);
  }
  // The held glass: one fixed body, a collider per convex part of every held piece.
  const held = pane.shards();
  let parts = 0;
  for (let i = 0; i < held.count; i++) if (held.loose[i] === 0) parts += held.convexParts(i).length;
  assert.ok(physics.held.isFixed());
  assert.equal(physics.held.numColliders(), parts);
  const startHeight = Math.min(...bodies.map((b) => b.body.worldCom().y));
  assert.ok(startHeight > 0.5, `the pieces start in the pane, ${startHeight} m up`);
  for (let step = 0; step < 5 * 60; step++) {
    world.step();
    physics.update();
  }
  let resting = 0;
  for (const { body, mesh } of bodies) {
    const low = lowest(mesh);
    assert.ok(low > -2e-3, `shard ${mesh.name}: its lowest corner is ${low} m, under the floor`);
    assert.ok(low < 0.05, `shard ${mesh.name}: ${low} m up, not on the floor`);
    const speed = Math.hypot(...Object.values(body.linvel()));
    if (body.isSleeping() || speed < 0.02) resting++;
    // The mesh is where its body is.
    const t = body.translation();
    const origin = new THREE.Vector3().setFromMatrixPosition(mesh.matrixWorld);
    assert.ok(origin.distanceTo(new THREE.Vector3(t.x, t.y, t.z)) < 1e-6);
  }
  assert.equal(resting, bodies.length, `${resting} of ${bodies.length} at rest after 5 s`);
  physics.dispose();
  glass.dispose();
});

test("the colliders' volumes are the shards' mass over the glass density, and the bodies carry the engine's mass properties", () => {
  for (const [kind, velocity] of [['annealed', 60], ['tempered', 100], ['laminated', 200]]) {
    const pane = new three.GlassPane({ width: 0.6, height: 0.5, glass: kind });
    pane.hit(onFront(pane, 0.31, 0.22), velocity, { seed: 5 });
    const shards = pane.pane.shards();
    const thickness = pane.thickness;
    const world = new RAPIER.World({ x: 0, y: 0, z: 0 });
    const pose = { position: { x: 0.1, y: 2, z: -0.3 }, rotation: { x: 0.2, y: -0.3, z: 0.1, w: Math.sqrt(1 - 0.14) } };
    const count = Math.min(shards.count, 200);
    // Parts drawn in by the offset, which loses at most the perimeter ×
    // inset; parts thinner than twice the inset are scaled instead.
    let offset = 0;
    for (let i = 0; i < count; i++) {
      const volume = shards.mass[i] / DENSITY;
      const exact = api.shardColliderDescs(RAPIER, shards, i, thickness, { inset: 0, friction: 0.6, restitution: 0.2 });
      const inset = api.shardColliderDescs(RAPIER, shards, i, thickness, { inset: api.COLLIDER_INSET, friction: 0.6, restitution: 0.2 });
      assert.equal(exact.length, shards.convexParts(i).length);
      const body = world.createRigidBody(api.shardBodyDesc(RAPIER, shards, i, pose));
      const colliders = exact.map((d) => world.createCollider(d, body));
      // The volume of each collider's own vertices (a prism: thickness × the
      // area of their hull in the plane). Not rapier's `volume()`, which is
      // up to 0.6 % low for prisms with nearly collinear corners (see the
      // adapter's notes) while their shape holds every corner.
      let perimeter = 0;
      for (const { corners } of shards.convexParts(i)) {
        for (let k = 0; k < corners.length; k += 2) {
          perimeter += Math.hypot(corners[(k + 2) % corners.length] - corners[k], corners[(k + 3) % corners.length] - corners[k + 1]);
        }
      }
      const total = colliders.reduce((s, c) => s + prismVolume(c.shape.vertices, thickness), 0);
      // f32 corners (1 ulp is 6e-8 m under 1 m) move an edge by 2 ulps at most.
      const slack = 1e-5 * volume + perimeter * 1.2e-7 * thickness;
      assert.ok(Math.abs(total - volume) <= slack, `${kind} shard ${i}: colliders ${total} m³, mass/density ${volume} m³`);
      // Drawn in by d, a part loses at most its perimeter × d of area.
      const smaller = inset.map((d) => world.createCollider(d)).reduce((s, c) => s + prismVolume(c.shape.vertices, thickness), 0);
      assert.ok(smaller <= total * (1 + 1e-5), `${kind} shard ${i}: the inset colliders are larger`);
      if (total - smaller <= perimeter * api.COLLIDER_INSET * thickness + slack) offset++;
      else assert.ok(smaller >= 0.25 * total * (1 - 1e-3), `${kind} shard ${i}: a thin part scaled to less than half its size (${smaller / total} of its volume)`);
      assert.ok(colliders.every((c) => c.density() === 0), 'the body, not its colliders, carries the mass');
      // Mass, centre of mass (body frame = pane frame) and the inertia tensor.
      body.recomputeMassPropertiesFromColliders();
      assert.ok(Math.abs(body.mass() - shards.mass[i]) <= 1e-5 * shards.mass[i]);
      const com = body.localCom();
      for (const [k, c] of [com.x, com.y, com.z].entries()) assert.ok(Math.abs(c - shards.center[3 * i + k]) < 1e-6);
      const tensor = tensorOf(body.principalInertia(), body.principalInertiaLocalFrame());
      const engine = shards.inertia.subarray(6 * i, 6 * i + 6);
      const scale = engine[0] + engine[1] + engine[2];
      for (let k = 0; k < 6; k++) assert.ok(Math.abs(tensor[k] - engine[k]) <= 1e-4 * scale, `${kind} shard ${i}: inertia ${tensor} against ${Array.from(engine)}`);
    }
    assert.ok(offset >= 0.5 * count, `${kind}: only ${offset} of ${count} shards drawn in by the offset`);
    world.free();
    pane.dispose();
  }
});

test("the projectile's push is rapier's response to its impulse at the nearest point, and shares its momentum", () => {
  const options = { projectileMass: 0.02, pushFraction: 0.5, pushRadius: 0.1, releaseSpeed: 0 };
  const { glass, world, physics } = setup({ glass: 'annealed' }, options);
  const normal = frontNormal(glass);
  const at = onFront(glass, 0.3, 0.5);
  physics.hit(at, 50, { seed: 8 });
  const bodies = physics.bodies;
  assert.ok(bodies.length > 10);
  const fallen = glass.pane.fallen();
  const local = glass.frame.worldToLocal(at.clone());
  const kicks = api.pushes(fallen, bodies.map((_, i) => i), local.x, local.y, 50, options);
  // The momentum handed out: all of it (no piece was capped at 50 m/s here).
  let momentum = 0;
  for (const [k, { body, mass }] of bodies.entries()) {
    const v = body.linvel();
    const speed = -(v.x * normal.x + v.y * normal.y + v.z * normal.z);
    assert.ok(speed <= 50 + 1e-6, 'no piece faster than the projectile');
    assert.ok(kicks[k].impulse < mass * 50, 'not capped');
    momentum += mass * speed;
  }
  const expected = options.pushFraction * options.projectileMass * 50;
  assert.ok(Math.abs(momentum - expected) < 1e-4 * expected, `momentum ${momentum} N·s, expected ${expected}`);
  // Each body's velocity is what rapier gives a twin at rest for the
  // same impulse at the same point.
  const pose = { position: physics.held.translation(), rotation: physics.held.rotation() };
  const scratch = new RAPIER.World({ x: 0, y: 0, z: 0 });
  const maxSpin = 50; // the default
  let [spinning, capped] = [0, 0];
  for (const [k, { body, spin }] of bodies.entries()) {
    const twin = scratch.createRigidBody(api.shardBodyDesc(RAPIER, fallen, k, pose));
    twin.recomputeMassPropertiesFromColliders();
    const point = glass.frame.localToWorld(new THREE.Vector3(kicks[k].x, kicks[k].y, 0));
    const j = normal.clone().multiplyScalar(-kicks[k].impulse);
    twin.applyImpulseAtPoint({ x: j.x, y: j.y, z: j.z }, { x: point.x, y: point.y, z: point.z }, true);
    const [v, w] = [twin.linvel(), twin.angvel()];
    const near = (a, b, what) => {
      const size = Math.hypot(b.x, b.y, b.z);
      // rapier's f32 inverse inertia of a sliver (moments up to 10⁵ apart) is good
      // to about 1e-2; the exact check of the spin follows.
      assert.ok(Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z) <= 2e-2 * size + 1e-6, `piece ${k} ${what}: ${JSON.stringify(a)} against rapier's ${JSON.stringify(b)}`);
    };
    near(body.linvel(), v, 'linvel');
    // The spin rapier gives, at most maxSpin rad/s (same axis).
    const rate = Math.hypot(w.x, w.y, w.z);
    const keep = rate > maxSpin ? maxSpin / rate : 1;
    if (keep < 1) capped++;
    near(spin, { x: w.x * keep, y: w.y * keep, z: w.z * keep }, 'spin');
    // And exactly: I ω = r × J about the centre of mass, pane frame, in f64.
    const c = fallen.center.subarray(3 * k, 3 * k + 3);
    const r = [kicks[k].x - c[0], kicks[k].y - c[1], -c[2]];
    const jz = -kicks[k].impulse;
    const angular = [r[1] * jz, -r[0] * jz, 0];
    const q = glass.frame.getWorldQuaternion(new THREE.Quaternion()).invert();
    const local = new THREE.Vector3(spin.x, spin.y, spin.z).applyQuaternion(q).toArray();
    const [xx, yy, zz, xy, xz, yz] = fallen.inertia.subarray(6 * k, 6 * k + 6);
    const l = [xx * local[0] + xy * local[1] + xz * local[2], xy * local[0] + yy * local[1] + yz * local[2], xz * local[0] + yz * local[1] + zz * local[2]];
    const rateOurs = Math.hypot(spin.x, spin.y, spin.z);
    if (rateOurs < maxSpin * (1 - 1e-9)) {
      const size = Math.hypot(...angular);
      for (let a = 0; a < 3; a++) assert.ok(Math.abs(l[a] - angular[a]) <= 1e-6 * size + 1e-15, `piece ${k}: I ω = ${l}, r × J = ${angular}`);
    } else {
      // Capped: maxSpin rad/s, about the same axis (I ω ∥ r × J).
      assert.ok(Math.abs(rateOurs - maxSpin) < 1e-9 * maxSpin);
      const c = [l[1] * angular[2] - l[2] * angular[1], l[2] * angular[0] - l[0] * angular[2], l[0] * angular[1] - l[1] * angular[0]];
      const dot = l[0] * angular[0] + l[1] * angular[1] + l[2] * angular[2];
      assert.ok(dot > 0 && Math.hypot(...c) <= 1e-6 * Math.hypot(...l) * Math.hypot(...angular), `piece ${k}: I ω = ${l} not along r × J = ${angular}`);
    }
    if (Math.hypot(spin.x, spin.y, spin.z) > 0.1) spinning++;
  }
  assert.ok(spinning > 0, 'pushes off the centre of mass spin pieces');
  // Spin is given once a piece is clear of the pane's slab, within a few steps.
  for (let step = 0; step < 10; step++) {
    world.step();
    physics.update();
  }
  for (const { body, spin } of bodies) {
    const [w, s] = [body.angvel(), Math.hypot(spin.x, spin.y, spin.z)];
    assert.ok(Math.hypot(w.x, w.y, w.z) > 0 || s === 0, 'spun once clear');
  }
  scratch.free();
  physics.dispose();
  glass.dispose();
});

test('the held glass follows the pane when it moves, and a hit from behind pushes pieces out of the front', () => {
  const { glass, world, physics } = setup();
  glass.position.x += 0.25;
  glass.rotation.y += 0.3;
  physics.update();
  const frame = new THREE.Vector3().setFromMatrixPosition(glass.frame.matrixWorld);
  const t = physics.held.translation();
  assert.ok(frame.distanceTo(new THREE.Vector3(t.x, t.y, t.z)) < 1e-6);
  const q = glass.frame.getWorldQuaternion(new THREE.Quaternion());
  const r = physics.held.rotation();
  assert.ok(Math.abs(Math.abs(q.dot(new THREE.Quaternion(r.x, r.y, r.z, r.w))) - 1) < 1e-6);
  const normal = frontNormal(glass);
  const back = glass.frame.localToWorld(new THREE.Vector3(0.5, 0.4, -glass.thickness / 2));
  physics.hit(back, 40, { direction: normal.clone(), seed: 4 });
  assert.ok(physics.bodies.length > 0);
  for (const { body } of physics.bodies) {
    const v = body.linvel();
    assert.ok(v.x * normal.x + v.y * normal.y + v.z * normal.z >= 0.5 - 1e-4, 'out of the front');
  }
  world.step();
  physics.dispose();
  assert.equal(world.bodies.len(), 0, 'dispose takes its bodies out of the world');
  glass.dispose();
});

test('bad arguments throw TypeError or RangeError, and the world and pane keep working', () => {
  const kind = (fn, type, pattern) => assert.throws(fn, (e) => e.constructor === type && pattern.test(e.message));
  const glass = new three.GlassPane({ width: 0.8, height: 0.6 });
  const world = new RAPIER.World({ x: 0, y: -9.81, z: 0 });
  kind(() => new api.RapierGlass(undefined, world, glass), TypeError, /rapier must be the module/);
  kind(() => new api.RapierGlass({ World: RAPIER.World }, world, glass), TypeError, /rapier must be the module/);
  kind(() => new api.RapierGlass(RAPIER, {}, glass), TypeError, /world must be a World/);
  kind(() => new api.RapierGlass(RAPIER, world, new THREE.Object3D()), TypeError, /glass must be a GlassPane/);
  kind(() => new api.RapierGlass(RAPIER, world, glass, { density: 1 }), TypeError, /unknown option 'density'/);
  kind(() => new api.RapierGlass(RAPIER, world, glass, 3), TypeError, /must be an object/);
  kind(() => new api.RapierGlass(RAPIER, world, glass, { inset: '1' }), TypeError, /'inset' must be a number/);
  kind(() => new api.RapierGlass(RAPIER, world, glass, { inset: -1 }), RangeError, /'inset' is -1/);
  kind(() => new api.RapierGlass(RAPIER, world, glass, { pushFraction: NaN }), RangeError, /pushFraction/);
  glass.scale.set(2, 1, 1);
  kind(() => new api.RapierGlass(RAPIER, world, glass), RangeError, /scaled/);
  glass.scale.set(1, 1, 1);
  assert.equal(world.bodies.len(), 0, 'nothing was added to the world');
  const physics = new api.RapierGlass(RAPIER, world, glass);
  kind(() => physics.hit({ x: 0, y: 0, z: 0 }, 30), TypeError, /Vector3/);
  kind(() => physics.hit(onFront(glass, 0.4, 0.3), '30'), TypeError, /velocity/);
  kind(() => physics.hit(onFront(glass, 5, 0.3), 30), RangeError, /\bx\b/);
  kind(() => api.shardColliderDescs(RAPIER, glass.pane.shards(), 3, glass.thickness, { inset: 0, friction: 0, restitution: 0 }), RangeError, /out of range/);
  assert.equal(glass.pane.strikeCount, 0);
  assert.equal(physics.hit(onFront(glass, 0.4, 0.3), 60, { seed: 1 }).broke, true);
  assert.ok(physics.bodies.length > 0);
  world.step();
  physics.update();
  physics.dispose();
  glass.dispose();
});

test('a TypeScript user of splitter-glass/rapier type-checks with tsc --strict and runs', async () => {
  cpSync(join(here, 'consumer-rapier'), join(project, 'consumer-rapier'), { recursive: true });
  execFileSync(join(own, '.bin/tsc'), ['-p', join(project, 'consumer-rapier/tsconfig.json')], { stdio: 'inherit' });
  const { run } = await import(pathToFileURL(join(project, 'consumer-rapier/out/falling.js')).href);
  const s = await run();
  assert.equal(s.broke, true);
  assert.ok(s.bodies > 0);
  assert.ok(s.lowest > -2e-3 && s.lowest < 0.05, `lowest centre of mass at ${s.lowest} m`);
  assert.equal(s.descs, s.parts);
});
