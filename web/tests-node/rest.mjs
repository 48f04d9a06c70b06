// How long the pieces a strike frees take to fall asleep in wasm, with the
// simulator's physics (World defaults, release "onStrike"): one JSON line
// per break, then a summary. Measures only (no assertions). Build first:
//   scripts/build-wasm.sh && node web/tests-node/rest.mjs [seconds]
// REST_BREAKS="20:1,30:1,40:2" picks the breaks (velocity:seed at the
// centre of the default 1.4 m pane); REST_KNOCK=1 knocks the loose pieces
// out instead (the report's behaviour, right click).
import api from './wasm-module.mjs';

const { Pane, World } = api;
const seconds = Number(process.argv[2] ?? 60);
const breaks = (process.env.REST_BREAKS ?? '20:1,20:2,30:1,30:2,40:1,40:2')
  .split(',')
  .map((s) => s.split(':').map(Number));
const knock = process.env.REST_KNOCK === '1';

const results = [];
for (const [velocity, seed] of breaks) {
  const pane = new Pane(1.4, 1.4, 0.006);
  const world = new World(pane);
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
  const r = { velocity, seed, bodies, asleepAtEnd: last, awakeAt, allAsleepSinceS: allAsleepAt };
  console.log(JSON.stringify(r));
  results.push(r);
  world.free();
  pane.free();
}
console.log(JSON.stringify({ seconds, knock, breaks: results.length, allAsleep: results.filter((r) => r.allAsleepSinceS !== null).length }));
