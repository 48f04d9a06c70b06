// How long the pieces a strike frees take to fall asleep in wasm, with the
// simulator's physics (World defaults, release "onStrike"): one JSON line
// per break, then a summary. Measures only (no assertions). Build first:
//   scripts/build-wasm.sh && node web/tests-node/rest.mjs [seconds]
// REST_BREAKS="20:1,30:1,40:2" picks the breaks (velocity:seed at the
// centre of the default 1.4 m pane); REST_KNOCK=1 knocks the loose pieces
// out instead (the report's behaviour, right click); REST_OPTIONS='{"ccdSubsteps":4}'
// sets World options. `outside`: pieces whose centre of mass ended outside
// the room's inside (they went through a wall or the ceiling).
import api from './wasm-module.mjs';

const { Pane, World } = api;
const seconds = Number(process.argv[2] ?? 60);
const breaks = (process.env.REST_BREAKS ?? '20:1,20:2,30:1,30:2,40:1,40:2')
  .split(',')
  .map((s) => s.split(':').map(Number));
const knock = process.env.REST_KNOCK === '1';
const options = JSON.parse(process.env.REST_OPTIONS ?? '{}');

/** `q` (x, y, z, w) applied to `v`. */
function rotate(q, v) {
  const [x, y, z, w] = q;
  const c = [y * v[2] - z * v[1], z * v[0] - x * v[2], x * v[1] - y * v[0]];
  const cc = [y * c[2] - z * c[1], z * c[0] - x * c[2], x * c[1] - y * c[0]];
  return [0, 1, 2].map((k) => v[k] + 2 * w * c[k] + 2 * cc[k]);
}

const results = [];
for (const [velocity, seed] of breaks) {
  const pane = new Pane(1.4, 1.4, 0.006);
  const world = new World(pane, options);
  pane.strike(0.7, 0.7, velocity, seed);
  const bodies = knock ? (world.sync(pane), world.knockOut(pane, 0, -0.3, -1.5)) : world.struck(pane);
  let allAsleepAt = null;
  let last = 0;
  const awakeAt = {};
  const steps = Math.round(seconds * 60);
  for (let s = 1; s <= steps; s++) {
    world.step();
    const asleep = world.sleepingCount();
    if (asleep === bodies && allAsleepAt === null) allAsleepAt = s / 60;
    if (asleep !== bodies) allAsleepAt = null;
    if (s % 600 === 0) awakeAt[`${s / 60}s`] = bodies - asleep;
    last = asleep;
  }
  const room = world.room();
  const [lo, hi] = [room.innerMin, room.innerMax];
  const t = world.bodyTransforms();
  let outside = 0;
  for (let i = 0; i < bodies; i++) {
    const mesh = pane.fallenMesh(i);
    const c = rotate(t.subarray(7 * i + 3, 7 * i + 7), mesh.center).map((x, k) => x + t[7 * i + k]);
    mesh.free();
    if (c.some((x, k) => x < lo[k] - 0.01 || x > hi[k] + 0.01)) outside++;
  }
  const r = { velocity, seed, bodies, asleepAtEnd: last, awakeAt, allAsleepSinceS: allAsleepAt, outside };
  console.log(JSON.stringify(r));
  results.push(r);
  world.free();
  pane.free();
}
console.log(
  JSON.stringify({
    seconds,
    knock,
    options,
    breaks: results.length,
    allAsleep: results.filter((r) => r.allAsleepSinceS !== null).length,
    outside: results.reduce((n, r) => n + r.outside, 0),
    bodies: results.reduce((n, r) => n + r.bodies, 0),
  }),
);
