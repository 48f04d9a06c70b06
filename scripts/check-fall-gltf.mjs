// Plays an animated fall (`splitter simulate -o fall.glb`) in three.js
// under Node: three's GLTFLoader parses it, the file must hold one
// AnimationClip with a position and a quaternion track for every falling
// shard and none for the held glass, and at the clip's end an
// AnimationMixer must put every shard where the simulator left it (the
// node's `extras.end_pose`, World::motion after the last step): the
// rotation exactly, the mesh's corners within 1 µm. Exits 1 on a mismatch.
//   node scripts/check-fall-gltf.mjs FALL.glb [...]
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { dirname } from 'node:path';
import { pathToFileURL } from 'node:url';

const require = createRequire(new URL('../web/package.json', import.meta.url));
// The file three's `exports` give `import 'three'`, so that GLTFLoader
// (which imports 'three') and this script share one module.
const threeDir = pathToFileURL(dirname(dirname(require.resolve('three'))) + '/');
const THREE = await import(new URL('build/three.module.js', threeDir).href);
const { GLTFLoader } = await import(new URL('examples/jsm/loaders/GLTFLoader.js', threeDir).href);

/** Applies a pane-frame pose (world = q · p + t) to point `p`. */
function applyPose(pose, p) {
  const q = new THREE.Quaternion(...pose.rotation);
  return new THREE.Vector3(...p).applyQuaternion(q).add(new THREE.Vector3(...pose.translation));
}

function check(file) {
  const bytes = readFileSync(file);
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(buffer, '', resolve, reject);
  }).then((gltf) => {
    const problems = [];
    if (gltf.animations.length !== 1) problems.push(`${gltf.animations.length} clips, expected 1`);
    const clip = gltf.animations[0];
    const falling = [];
    const held = [];
    gltf.scene.traverse((o) => {
      if (o.userData.end_pose) falling.push(o);
      else if (o.userData.id !== undefined) held.push(o);
    });
    const tracks = new Map(clip.tracks.map((t) => [t.name, t]));
    for (const node of falling) {
      for (const path of ['position', 'quaternion']) {
        if (!tracks.has(`${node.name}.${path}`)) problems.push(`${node.name}: no ${path} track`);
      }
    }
    for (const node of held) {
      if ([...tracks.keys()].some((k) => k.startsWith(`${node.name}.`))) {
        problems.push(`${node.name} is held but animated`);
      }
    }
    if (clip.tracks.length !== 2 * falling.length) {
      problems.push(`${clip.tracks.length} tracks for ${falling.length} falling shards`);
    }
    const mixer = new THREE.AnimationMixer(gltf.scene);
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    mixer.setTime(clip.duration);
    gltf.scene.updateMatrixWorld(true);
    let worst = 0;
    for (const node of falling) {
      const pose = node.userData.end_pose;
      const q = node.quaternion.toArray();
      if (q.some((v, i) => v !== pose.rotation[i])) {
        problems.push(`${node.name}: final rotation ${q} is not the simulator's ${pose.rotation}`);
      }
      const center = node.userData.center_of_mass_m;
      const mesh = node.isMesh ? node : node.children.find((c) => c.isMesh);
      const local = mesh.geometry.getAttribute('position');
      for (let i = 0; i < local.count; i++) {
        const v = new THREE.Vector3().fromBufferAttribute(local, i);
        const seen = v.clone().applyMatrix4(mesh.matrixWorld);
        const want = applyPose(pose, [v.x + center[0], v.y + center[1], v.z + center[2]]);
        worst = Math.max(worst, seen.distanceTo(want));
      }
    }
    if (!(worst <= 1e-6)) problems.push(`a corner is ${worst} m from the simulator's final pose`);
    if (falling.length === 0) problems.push('no falling shard');
    console.log(
      `${file}: ${falling.length} falling shards, ${held.length} held, clip "${clip.name}" ` +
        `${clip.duration.toFixed(3)} s with ${clip.tracks.length} tracks; worst corner ${worst.toExponential(2)} m`,
    );
    for (const p of problems) console.log(`  ${p}`);
    return problems.length === 0;
  });
}

if (process.argv.length < 3) {
  console.error('usage: node scripts/check-fall-gltf.mjs FALL.glb [...]');
  process.exit(2);
}
let ok = true;
for (const file of process.argv.slice(2)) ok = (await check(file)) && ok;
process.exit(ok ? 0 : 1);
