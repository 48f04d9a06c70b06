// Wasm-side benchmark of a collapsing tempered pane under Node (not a
// test). Build first (scripts/build-wasm.sh), then:
//   node web/tests-node/dice-bench.mjs
// The default 1.4 m tempered pane (about 40 000 dice) struck at its centre
// at VELOCITY m/s (default 100), every die falling at the strike as
// clusters (World.struck); prints one JSON line with the step time's
// median and p90 over the fall (the first FALL steps, default 60: the
// clusters fall, land, break) and over the settling after it (to STEPS,
// default 300), and the cluster counts.
import api from './wasm-module.mjs';

const { Pane, World } = api;
const VELOCITY = Number(process.env.VELOCITY ?? 100);
const FALL = Number(process.env.FALL ?? 60);
const STEPS = Number(process.env.STEPS ?? 300);
const quantile = (xs, q) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * s.length))];
};
const round = (x) => Math.round(x * 1000) / 1000;

const pane = new Pane(1.4, 1.4, 0.006, 'tempered');
pane.strike(0.7, 0.7, VELOCITY, 1);
const world = new World(pane);
const t0 = performance.now();
const dice = world.struck(pane);
const struckMs = performance.now() - t0;
const clusters = world.clusterCount();
const times = [];
for (let i = 0; i < STEPS; i++) {
  const t = performance.now();
  world.step();
  times.push(performance.now() - t);
}
const fall = times.slice(0, FALL);
const settle = times.slice(FALL);
console.log(
  JSON.stringify({
    dice,
    clusters_at_strike: clusters,
    clusters_at_end: world.clusterCount(),
    breaks: world.clusterBreaks(),
    resting_at_end: world.clustersResting(),
    struck_ms: round(struckMs),
    fall_step_ms: { median: round(quantile(fall, 0.5)), p90: round(quantile(fall, 0.9)) },
    settle_step_ms: { median: round(quantile(settle, 0.5)), p90: round(quantile(settle, 0.9)) },
  }),
);
