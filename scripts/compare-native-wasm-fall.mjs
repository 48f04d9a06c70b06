// Do native and WebAssembly physics agree bit for bit? Replays the fall of
// `splitter simulate` (default pane, one strike at the centre; pass the same
// --velocity, --seed and --seconds) through the wasm World under Node and
// compares it with the native run's .glb: every 30 Hz rotation keyframe
// (stored as the simulator's own f32 bits) and every body's final pose
// (the nodes' `extras.end_pose`). Prints when the runs first differ and by
// how much they differ at the end. Build the module first
// (scripts/build-wasm.sh).
//   splitter simulate --velocity V --seed N --seconds S -o fall.glb
//   node scripts/compare-native-wasm-fall.mjs fall.glb V N S [shardContacts convexParts]
import { readFileSync } from 'node:fs';

const api = (await import('../web/tests-node/wasm-module.mjs')).default;
const [file, velocity, seed, seconds, contacts, parts] = process.argv.slice(2);
if (!file || !velocity || !seed || !seconds) {
  console.error('usage: node scripts/compare-native-wasm-fall.mjs FALL.glb V SEED SECONDS [shardContacts convexParts]');
  process.exit(2);
}
const TIME_STEP = 1 / 60;

/** The glTF JSON and binary chunk of a .glb. */
function readGlb(path) {
  const bytes = readFileSync(path);
  const jsonLength = bytes.readUInt32LE(12);
  const json = JSON.parse(bytes.subarray(20, 20 + jsonLength).toString('utf8'));
  const bin = bytes.subarray(28 + jsonLength);
  return { json, bin };
}

/** Accessor `i` of a .glb as a Float32Array. */
function floats({ json, bin }, i) {
  const a = json.accessors[i];
  const v = json.bufferViews[a.bufferView];
  const width = { SCALAR: 1, VEC3: 3, VEC4: 4 }[a.type];
  const copy = bin.buffer.slice(bin.byteOffset + v.byteOffset, bin.byteOffset + v.byteOffset + v.byteLength);
  return new Float32Array(copy, 0, a.count * width);
}

const glb = readGlb(file);
const anim = glb.json.animations[0];
/** fragment id → { end_pose, rotations: Map(f32 time → [x, y, z, w]) } */
const native = new Map();
for (const channel of anim.channels) {
  const node = glb.json.nodes[channel.target.node];
  if (channel.target.path !== 'rotation') continue;
  const sampler = anim.samplers[channel.sampler];
  const times = floats(glb, sampler.input);
  const values = floats(glb, sampler.output);
  const rotations = new Map();
  times.forEach((t, k) => rotations.set(t, Array.from(values.subarray(4 * k, 4 * k + 4))));
  native.set(node.extras.id, { end: node.extras.end_pose, rotations });
}

const pane = new api.Pane(1.4, 1.4, 0.006);
const world = new api.World(pane, { shardContacts: contacts === 'true', convexParts: parts === 'true' });
pane.strike(0.7, 0.7, Number(velocity), Number(seed));
world.struck(pane);
const ids = world.bodyFragmentIds();
if (ids.length !== native.size) {
  console.log(`bodies: wasm ${ids.length}, native ${native.size}: the fractures differ`);
  process.exit(1);
}
const steps = Math.round(Number(seconds) / TIME_STEP);
let firstDiff = null;
let compared = 0;
/** fragment id → the first step its rotation differed at */
const differing = new Map();
const started = performance.now();
for (let step = 0; step <= steps; step++) {
  if (step > 0) world.step();
  const t = Math.fround(step * TIME_STEP);
  const poses = world.bodyTransforms();
  ids.forEach((id, i) => {
    const want = native.get(id)?.rotations.get(t);
    if (!want) return; // a repeat the .glb left out, or not a keyframe step
    compared++;
    const got = Array.from(poses.subarray(7 * i + 3, 7 * i + 7));
    if (got.some((v, k) => v !== want[k])) {
      if (firstDiff === null) firstDiff = { step, t, id, got, want };
      if (!differing.has(id)) differing.set(id, step);
    }
  });
}
const ms = (performance.now() - started) / steps;
const poses = world.bodyTransforms();
let same = 0;
let dt = 0;
let dq = 0;
ids.forEach((id, i) => {
  const end = native.get(id).end;
  const t = Array.from(poses.subarray(7 * i, 7 * i + 3));
  const q = Array.from(poses.subarray(7 * i + 3, 7 * i + 7));
  if (t.every((v, k) => v === end.translation[k]) && q.every((v, k) => v === end.rotation[k])) same++;
  dt = Math.max(dt, Math.hypot(...t.map((v, k) => v - end.translation[k])));
  dq = Math.max(dq, ...q.map((v, k) => Math.abs(v - end.rotation[k])));
});
console.log(
  `${ids.length} bodies, ${steps} steps (${ms.toFixed(2)} ms a step in wasm), ${compared} rotation keyframes compared`,
);
console.log(
  firstDiff === null
    ? 'every compared rotation keyframe is bit-identical'
    : `first difference at step ${firstDiff.step} (${firstDiff.t.toFixed(3)} s), fragment ${firstDiff.id}: ` +
        `wasm [${firstDiff.got}] native [${firstDiff.want}]; ` +
        `${[...differing.values()].filter((s) => s === firstDiff.step).length} bodies differ there, ` +
        `${differing.size} ever (first steps: ${[...new Set(differing.values())].sort((a, b) => a - b).slice(0, 8)})`,
);
console.log(
  `at the end: ${same} of ${ids.length} final poses bit-identical; ` +
    `largest translation difference ${dt.toExponential(2)} m, largest quaternion component difference ${dq.toExponential(2)}`,
);
