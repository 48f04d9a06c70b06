// splitter-glass/three from the packed tarball, in Node without WebGL: the
// scene graph, poses, hits (by point and by Raycaster), meshes, events,
// errors and disposal; and a TypeScript user of it under tsc --strict.
//   bash scripts/npm.sh && node --test packages/splitter-glass/tests/
// `three` (and @types/three) are the user's: linked from the package's own
// devDependencies into the fresh project, as an installed peer would be.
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

let project;
let THREE;
let api; // splitter-glass/three
let core; // splitter-glass

before(async () => {
  assert.ok(existsSync(tarball), `no tarball at ${tarball}: run scripts/npm.sh first`);
  project = mkdtempSync(join(tmpdir(), 'splitter-glass-three-'));
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'user', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--loglevel=error', tarball], { cwd: project, stdio: 'inherit' });
  mkdirSync(join(project, 'node_modules/@types'), { recursive: true });
  symlinkSync(join(own, 'three'), join(project, 'node_modules/three'));
  symlinkSync(join(own, '@types/three'), join(project, 'node_modules/@types/three'));
  writeFileSync(join(project, 'entry.mjs'), [
    "export * as THREE from 'three';",
    "export * as api from 'splitter-glass/three';",
    "export * as core from 'splitter-glass';",
  ].join('\n'));
  ({ THREE, api, core } = await import(pathToFileURL(join(project, 'entry.mjs')).href));
});

after(() => {
  if (project) rmSync(project, { recursive: true, force: true });
});

/** A pane at a tilted, scaled pose in a scene. */
function posed(options = {}) {
  const scene = new THREE.Scene();
  const holder = new THREE.Group();
  holder.position.set(-1, 0.5, 2);
  holder.rotation.set(0, 0.4, 0);
  const glass = new api.GlassPane({ width: 1.2, height: 0.9, ...options });
  glass.position.set(0.3, 1.1, -0.4);
  glass.rotation.set(0.35, -0.8, 0.25, 'YXZ');
  glass.scale.set(1.5, 0.75, 2);
  holder.add(glass);
  scene.add(holder);
  scene.updateMatrixWorld(true);
  return { scene, glass };
}

/** The world position of pane-frame point (x, y) on the front face. */
function onFront(glass, x, y) {
  return glass.frame.localToWorld(new THREE.Vector3(x, y, glass.thickness / 2));
}

/** The crack end reached first (the impact), world frame. */
function firstCrackEnd(glass) {
  const { segments, times } = glass.pane.cracks();
  let best = 0;
  for (let k = 1; k < times.length; k++) if (times[k] < times[best]) best = k;
  const s = best >> 1;
  const e = best & 1;
  return glass.frame.localToWorld(new THREE.Vector3(segments[4 * s + 2 * e], segments[4 * s + 2 * e + 1], glass.thickness / 2));
}

/** Vertices of the shards of `shards` with loose flag `flag`. */
function verticesOf(shards, flag) {
  let n = 0;
  for (let i = 0; i < shards.count; i++) if (shards.loose[i] === flag) n += shards.vertexOffsets[i + 1] - shards.vertexOffsets[i];
  return n;
}

test('a posed GlassPane breaks where its world point is, and its meshes hold every piece', () => {
  const { glass } = posed();
  assert.ok(glass instanceof THREE.Object3D);
  assert.equal(glass.glass.geometry.getAttribute('position').count, glass.pane.shards().positions.length / 3, 'intact: one slab');
  const events = [];
  glass.addEventListener('break', (e) => events.push(['break', e.report.broke]));
  glass.addEventListener('shardsloose', (e) => events.push(['shardsloose', e.count]));
  const target = onFront(glass, 0.35, 0.6);
  const report = glass.hit(target, 80, { seed: 11 });
  assert.equal(report.hit, 'glass');
  assert.equal(report.broke, true);
  assert.ok(glass.pane.fragmentCount > 10);
  // The cracks start at the point hit, in the world.
  assert.ok(firstCrackEnd(glass).distanceTo(target) < 1e-5, `impact at ${firstCrackEnd(glass).toArray()}, hit at ${target.toArray()}`);
  // The held glass and the loose pieces are the pane's shards, split by their flag.
  const shards = glass.pane.shards();
  assert.ok(glass.pane.looseCount > 0, 'an 80 m/s hit frees pieces');
  assert.equal(glass.glass.geometry.getAttribute('position').count, verticesOf(shards, 0));
  assert.equal(glass.loose.geometry.getAttribute('position').count, verticesOf(shards, 1));
  for (const mesh of [glass.glass, glass.loose]) {
    const [faces, walls] = mesh.geometry.groups;
    assert.equal(faces.start + faces.count, walls.start);
    assert.equal(walls.start + walls.count, mesh.geometry.index.count);
    assert.ok(faces.count > 0 && walls.count > 0);
  }
  // The cracks: one quad per segment, the segments in the crack material's texture.
  const cracks = glass.pane.cracks();
  assert.equal(glass.crackLines.count, cracks.count);
  assert.equal(glass.cracks.geometry.drawRange.count, 6 * cracks.count);
  const texels = glass.cracks.material.uniforms.uSegments.value.image.data;
  const last = cracks.count - 1;
  assert.deepEqual([...texels.subarray(8 * last, 8 * last + 7)], [...cracks.segments.subarray(4 * last, 4 * last + 4), cracks.times[2 * last], cracks.times[2 * last + 1], cracks.strikes[last]]);
  // One crushed spot where it was hit, as large as the crack energy makes it.
  assert.equal(glass.impacts.size, 1);
  assert.ok(Math.abs(glass.impacts.radii()[0] - api.crushRadius(report.energy, false)) < 1e-7);
  // Decorations are not raycast: a recursive Raycaster meets the glass only.
  const from = target.clone().add(new THREE.Vector3(0, 0, 1).transformDirection(glass.frame.matrixWorld));
  const hitsAfter = new THREE.Raycaster(from, target.clone().sub(from).normalize()).intersectObject(glass, true);
  assert.ok(hitsAfter.every((h) => h.object === glass.glass || h.object === glass.loose), hitsAfter.map((h) => h.object.name).join());
  assert.deepEqual(events, [['break', true], ['shardsloose', glass.pane.looseCount]]);
  // The same strike on a plain Pane, at the pane-frame point the pose maps to.
  const local = glass.frame.worldToLocal(target.clone());
  const plain = new core.Pane({ width: 1.2, height: 0.9 });
  plain.strike({ x: local.x, y: local.y, velocity: 80, seed: 11 });
  assert.equal(glass.pane.fingerprint(), plain.fingerprint());
  plain.free();
  glass.dispose();
});

test('a shaped GlassPane (an ellipse): the held glass is its outline, centred on the object, and breaks inside it', () => {
  const { glass } = posed({ outline: 'ellipse', width: 1, height: 0.8 });
  glass.glass.geometry.computeBoundingBox();
  const box = glass.glass.geometry.boundingBox;
  // The geometry is in the pane frame; the frame puts the box's centre at the object's origin.
  assert.ok(Math.abs(box.min.x) < 1e-6 && Math.abs(box.max.x - 1) < 1e-6 && Math.abs(box.max.y - 0.8) < 1e-6);
  assert.deepEqual(glass.frame.position.toArray(), [-0.5, -0.4, 0]);
  // Every vertex of the intact slab lies on or inside the ellipse.
  const p = glass.glass.geometry.getAttribute('position');
  for (let i = 0; i < p.count; i++) {
    const r = ((p.getX(i) - 0.5) / 0.5) ** 2 + ((p.getY(i) - 0.4) / 0.4) ** 2;
    assert.ok(r < 1 + 1e-5, `vertex ${i} at ${r}`);
  }
  const target = onFront(glass, 0.5, 0.4);
  assert.equal(glass.hit(target, 40, { seed: 3 }).broke, true);
  assert.ok(firstCrackEnd(glass).distanceTo(target) < 1e-5);
  // The box's corner is not glass.
  assert.throws(() => glass.hit(onFront(glass, 0.02, 0.02), 40), (e) => e.constructor === RangeError && /outside the outline/.test(e.message));
  glass.dispose();
});

test('a hit from a Raycaster intersection, with the ray as direction', () => {
  const { scene, glass } = posed({ glass: 'laminated' });
  const target = onFront(glass, 0.9, 0.3);
  const normal = new THREE.Vector3(0, 0, 1).transformDirection(glass.frame.matrixWorld);
  // At 60° from the normal: the engine takes the normal part, 100 × cos 60° = 50 m/s.
  const tangent = new THREE.Vector3(1, 0, 0).transformDirection(glass.frame.matrixWorld);
  const along = normal.clone().multiplyScalar(-Math.cos(Math.PI / 3)).addScaledVector(tangent, Math.sin(Math.PI / 3));
  const raycaster = new THREE.Raycaster(target.clone().addScaledVector(along, -2), along.clone().normalize());
  const hits = raycaster.intersectObject(scene, true);
  assert.ok(hits.length > 0 && hits[0].object === glass.glass, 'the ray meets the held glass');
  const report = glass.hitIntersection(hits[0], 100, { ray: raycaster.ray, seed: 2 });
  assert.equal(report.broke, true);
  assert.ok(firstCrackEnd(glass).distanceTo(target) < 1e-4);
  // energy = the normal speed − the limit there.
  assert.ok(Math.abs(report.limit + report.energy - 50) < 1e-6, `normal speed ${report.limit + report.energy}`);
  // A grazing hit (along the pane) has no normal speed: nothing breaks.
  const { glass: other } = posed();
  const grazing = other.hit(onFront(other, 0.5, 0.5), 500, { direction: tangent.clone(), seed: 1 });
  assert.equal(grazing.broke, false);
  assert.ok(Math.abs(grazing.limit + grazing.energy) < 1e-9);
  for (const g of [glass, other]) g.dispose();
});

test('bad arguments throw TypeError or RangeError and the pane keeps working', () => {
  const kind = (fn, type, pattern) => assert.throws(fn, (e) => e.constructor === type && pattern.test(e.message));
  kind(() => new api.GlassPane({ colour: 'green' }), TypeError, /unknown option 'colour'/);
  kind(() => new api.GlassPane({ width: -1 }), RangeError, /width/);
  kind(() => new api.GlassPane({ materials: 3 }), TypeError, /materials/);
  kind(() => new api.GlassPane({ materials: { face: 'glass' } }), TypeError, /'face' must be a THREE.Material/);
  kind(() => new api.GlassPane({ materials: { rim: new THREE.MeshBasicMaterial() } }), TypeError, /unknown option 'rim'/);
  kind(() => new api.GlassPane({ materials: { crack: new THREE.LineBasicMaterial() } }), TypeError, /'crack' must be a THREE.ShaderMaterial/);
  kind(() => new api.GlassPane({ tier: 'ultra' }), TypeError, /'tier' must be 'high' or 'fast'/);
  kind(() => new api.GlassPane({ environment: 3 }), TypeError, /'environment' must be a THREE.Texture or null/);
  const { glass } = posed();
  kind(() => glass.hit({ x: 0, y: 0, z: 0 }, 30), TypeError, /Vector3/);
  kind(() => glass.hit(onFront(glass, 0.5, 0.5), '30'), TypeError, /velocity/);
  kind(() => glass.hit(onFront(glass, 2, 0.5), 30), RangeError, /\bx\b/);
  kind(() => glass.hit(onFront(glass, 0.5, 0.5), 30, { direction: new THREE.Vector3() }), RangeError, /direction/);
  kind(() => glass.hit(onFront(glass, 0.5, 0.5), 30, { speed: 2 }), TypeError, /unknown option 'speed'/);
  assert.equal(glass.pane.strikeCount, 0);
  assert.equal(glass.hit(onFront(glass, 0.5, 0.5), 40).broke, true);
  glass.dispose();
});

/** A stand-in for a browser's `document` in Node: canvases whose 2D context takes every call. */
function fakeDocument() {
  const context = new Proxy({}, { get: (_t, key) => (key === 'then' ? undefined : () => {}), set: () => true });
  return { createElement: () => ({ width: 0, height: 0, getContext: () => context }) };
}

/** Every geometry, material and texture a GlassPane holds: in its tree, its material set, their maps and uniforms. */
function resourcesOf(glass) {
  const found = new Set();
  const material = (m) => {
    found.add(m);
    for (const key of ['map', 'transmissionMap', 'roughnessMap', 'envMap']) if (m[key]) found.add(m[key]);
    for (const u of Object.values(m.uniforms ?? {})) if (u.value instanceof THREE.Texture) found.add(u.value);
  };
  glass.traverse((o) => {
    if (o.geometry) found.add(o.geometry);
    if (o.material) [o.material].flat().forEach(material);
  });
  for (const m of [...glass.materialSet.pair, ...glass.materialSet.panePair, ...Object.values(glass.materials)]) material(m);
  return found;
}

test('without a DOM or WebGL the default look degrades: clean glass, the studio environment made on first draw', () => {
  const { scene, glass } = posed();
  assert.equal(glass.materialSet.traces, null, 'no canvas in Node: no traces texture');
  assert.equal(glass.materialSet.tier, 'high');
  assert.equal(glass.materialSet.panePair[0].transmission, 1);
  assert.equal(glass.materials.face, glass.materialSet.panePair[0]);
  assert.equal(glass.materials.shardFace, glass.materialSet.face);
  // Before the held glass draws: the scene has no environment, so the studio.
  assert.equal(glass.materialSet.face.envMap, null);
  glass.glass.onBeforeRender(undefined, scene);
  const studio = glass.materialSet.face.envMap;
  assert.ok(studio instanceof THREE.DataTexture && studio.mapping === THREE.EquirectangularReflectionMapping);
  assert.equal(glass.materialSet.panePair[1].envMap, studio);
  // The studio is HDR: its box light is far brighter than its walls.
  const px = studio.image.data;
  const red = [];
  for (let k = 0; k < px.length; k += 4) red.push(THREE.DataUtils.fromHalfFloat(px[k]));
  red.sort((a, b) => a - b);
  const [median, peak] = [red[red.length >> 1], red[red.length - 1]];
  assert.ok(peak > 1 && peak > 8 * median, `brightest texel ${peak}, median ${median}`);
  // A scene with an environment of its own: three uses it (envMap null).
  scene.environment = new THREE.Texture();
  glass.glass.onBeforeRender(undefined, scene);
  assert.equal(glass.materialSet.face.envMap, null);
  const disposed = [];
  studio.addEventListener('dispose', () => disposed.push(studio));
  glass.dispose();
  assert.deepEqual(disposed, [studio], 'the studio made on first draw is freed by dispose()');
  // An environment given: used whatever the scene has; a tier given: used.
  const own = new THREE.Texture();
  const { scene: other, glass: given } = posed({ environment: own, tier: 'fast' });
  given.glass.onBeforeRender(undefined, other);
  assert.equal(given.materialSet.face.envMap, own);
  assert.equal(given.materialSet.tier, 'fast');
  assert.equal(given.materialSet.panePair[0].transmission, 0);
  given.materialSet.setTier('high');
  assert.equal(given.materialSet.panePair[0].transmission, 1, 'setTier switches in place');
  given.dispose();
});

test('dispose frees every geometry, material and texture it made (not given ones) and the pane', () => {
  globalThis.document = fakeDocument();
  let glass;
  const face = new THREE.MeshBasicMaterial();
  try {
    glass = new api.GlassPane({ materials: { face, edge: undefined } });
  } finally {
    delete globalThis.document;
  }
  assert.equal(glass.glass.material[0], face);
  assert.ok(glass.materials.edge instanceof THREE.Material, 'an undefined material is the default');
  assert.ok(glass.materialSet.traces instanceof THREE.CanvasTexture, 'with a canvas: the traces texture');
  assert.equal(glass.materialSet.panePair[0].transmissionMap, glass.materialSet.traces);
  glass.hit(onFront(glass, 0.7, 0.7), 40, { seed: 5 });
  glass.glass.onBeforeRender(undefined, new THREE.Scene()); // makes the studio environment
  const things = resourcesOf(glass);
  const count = (type) => [...things].filter((t) => t instanceof type && t !== face).length;
  // glass, loose, cracks, impacts; pane face and edge, shard face and
  // edge, crack, impact; traces, studio, crack segments.
  assert.deepEqual([count(THREE.BufferGeometry), count(THREE.Material), count(THREE.Texture)], [4, 6, 3]);
  const disposed = new Set();
  for (const thing of things) thing.addEventListener('dispose', () => disposed.add(thing));
  glass.dispose();
  assert.equal(disposed.size, things.size - 1, [...things].filter((t) => !disposed.has(t) && t !== face).map((t) => t.name || t.type).join());
  assert.ok(!disposed.has(face));
  assert.throws(() => glass.pane.width, /freed/);
});

test('a TypeScript user of splitter-glass/three type-checks with tsc --strict and runs', async () => {
  cpSync(join(here, 'consumer-three'), join(project, 'consumer-three'), { recursive: true });
  execFileSync(join(own, '.bin/tsc'), ['-p', join(project, 'consumer-three/tsconfig.json')], { stdio: 'inherit' });
  const { run } = await import(pathToFileURL(join(project, 'consumer-three/out/pane-in-scene.js')).href);
  const s = run();
  assert.equal(s.report.hit, 'glass');
  assert.equal(s.report.broke, true);
  assert.equal(s.breaks, 1);
  assert.deepEqual(s.groups, [0, 1]);
  assert.equal(s.disposed, true);
});
