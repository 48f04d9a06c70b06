// Wasm-side benchmark under Node (not a test). Build first
// (scripts/build-wasm.sh), then: node web/tests-node/bench.mjs
// Prints one JSON line:
//   strike_40_ms  median time of one 40 m/s strike at the default pane's
//                 centre (a fresh pane each time, seeds 0..STRIKES-1)
//   step_ms       median time of one World.step() with `bodies` falling
//                 shards (strikes at 40 m/s until at least 300 are loose,
//                 all knocked out with a push), over the first STEPS steps;
//                 also the slowest, the first, and the first 30 together
//                 (the shards start touching each other: the costly part)
import api from './wasm-module.mjs';

const { Pane, World } = api;
const STRIKES = Number(process.env.STRIKES ?? 30);
const STEPS = Number(process.env.STEPS ?? 240);
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]);
};
const round = (x) => Math.round(x * 1000) / 1000;

// One 40 m/s strike at the centre.
const strikeTimes = [];
let fragments = 0;
for (let seed = -2; seed < STRIKES; seed++) {
  const pane = new Pane(1.4, 1.4, 0.006);
  const t0 = performance.now();
  pane.strike(0.7, 0.7, 40, Math.max(seed, 0));
  const t1 = performance.now();
  if (seed >= 0) {
    strikeTimes.push(t1 - t0);
    fragments += pane.fragmentCount();
  }
  pane.free();
}

// World.step with at least 300 falling shards.
const pane = new Pane(1.4, 1.4, 0.006);
const spots = [[0.7, 0.7], [0.35, 0.35], [1.05, 1.05], [0.35, 1.05], [1.05, 0.35], [0.7, 0.25], [0.7, 1.15]];
let seed = 100;
for (const [x, y] of spots) {
  if (pane.looseCount() >= 300) break;
  pane.strike(x, y, 40, seed++);
}
const world = new World(pane);
world.sync(pane);
const bodies = world.knockOut(pane, 0, 0, -1.5);
const stepTimes = [];
for (let s = 0; s < STEPS; s++) {
  const t0 = performance.now();
  world.step();
  stepTimes.push(performance.now() - t0);
}
const transforms = world.bodyTransforms();
let meanY = 0;
for (let i = 0; i < bodies; i++) meanY += transforms[7 * i + 1] / bodies;

console.log(JSON.stringify({
  strike_40_ms: round(median(strikeTimes)),
  strikes: STRIKES,
  mean_fragments: Math.round(fragments / STRIKES),
  step_ms: round(median(stepTimes)),
  step_max_ms: round(Math.max(...stepTimes)),
  step_first_ms: round(stepTimes[0]),
  steps_first_30_ms: round(stepTimes.slice(0, 30).reduce((a, b) => a + b, 0)),
  steps: STEPS,
  bodies,
  strikes_for_bodies: seed - 100,
  sleeping_after: world.sleepingCount(),
  mean_body_y_after: round(meanY),
  node: process.version,
}));
