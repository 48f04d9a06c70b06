// Benchmark (not a test) of the bulk readout: `pane.shards()` of the
// default tempered pane diced whole by a 100 m/s hit (about 39 650 pieces,
// 1.42 million vertices, 55 MB of arrays). Build first (scripts/npm.sh),
// then:  nice node packages/splitter-glass/bench/readout.mjs
// RUNS (default 9) fresh panes, seeds 0..RUNS-1, after two warm-up runs.
// Prints one JSON line of medians, in ms:
//   strike       pane.strike({ x: 0.7, y: 0.7, velocity: 100, seed })
//   shards       pane.shards(): every solid built in wasm and copied out
//   view         pane.shards({ view: true }): built in wasm, handed out as
//                views of the module's memory (no copy); null for a build
//                without the option
//   strike_view  strike + view: what a user waits from the hit to arrays
//   build        the engine's part alone: the flat arrays built in wasm
//   copy         the rest: the arrays copied into JS typed arrays
//   plain_copy   a plain JS copy of as many bytes (new Float32Array(a)),
//                the floor a copying readout cannot go under, measured
//                in the same loop
//   per_shard    one pane.shard(i) call per piece, the old way (first
//                PER_SHARD pieces, scaled to all; default 4000)
// PKG: another staged package to measure (default target/npm/package),
// e.g. a copy of main's build, to compare in one interleaved run.
const PKG = new URL(`${process.env.PKG ?? '../../../target/npm/package'}/`, process.env.PKG ? `file://${process.cwd()}/` : import.meta.url);
const { Pane } = await import(new URL('dist/index.js', PKG).href);
const { RawPane } = await import(new URL('dist/engine.js', PKG).href);

const RUNS = Number(process.env.RUNS ?? 9);
const PER_SHARD = Number(process.env.PER_SHARD ?? 4000);
const median = (xs) => {
  if (xs.length === 0) return null;
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]);
};
const round = (x) => Math.round(x * 100) / 100;
const time = (f) => {
  const t0 = performance.now();
  const value = f();
  return [performance.now() - t0, value];
};
const strike = { x: 0.7, y: 0.7, velocity: 100 };
const options = { width: 1.4, height: 1.4, thickness: 0.006, glass: 'tempered' };

const t = { strike: [], shards: [], view: [], strike_view: [], build: [], copy: [], plain_copy: [], per_shard: [] };
let pieces = 0;
let vertices = 0;
let bytes = 0;
for (let run = -2; run < RUNS; run++) {
  const seed = Math.max(run, 0);
  const pane = new Pane(options);
  const [strikeMs] = time(() => pane.strike({ ...strike, seed }));
  const [shardsMs, shards] = time(() => pane.shards());
  const arrays = Object.values(shards).filter(ArrayBuffer.isView);
  bytes = arrays.reduce((sum, a) => sum + a.byteLength, 0);
  const [plainMs] = time(() => arrays.map((a) => new a.constructor(a)));
  let viewMs = null;
  try {
    const [ms, views] = time(() => pane.shards({ view: true }));
    if (views.positions.length !== shards.positions.length) throw new Error('views differ in length');
    views.free();
    viewMs = ms;
  } catch (e) {
    if (!(e instanceof TypeError)) throw e; // a build without views
  }
  let perShardMs = 0;
  const n = Math.min(PER_SHARD, shards.count);
  if (run === 0) {
    perShardMs = time(() => {
      for (let i = 0; i < n; i++) pane.shard(i);
    })[0] * (shards.count / n);
  }
  pieces = shards.count;
  vertices = shards.positions.length / 3;
  pane.free();

  // The same strike through the engine's raw API: building alone.
  const raw = new RawPane(1.4, 1.4, 0.006, 'tempered');
  raw.strike(0.7, 0.7, 100, seed);
  const [buildMs, buffers] = time(() => raw.shardBuffers());
  buffers.free();
  raw.free();

  if (run < 0) continue;
  t.strike.push(strikeMs);
  t.shards.push(shardsMs);
  if (viewMs !== null) {
    t.view.push(viewMs);
    t.strike_view.push(strikeMs + viewMs);
  }
  t.build.push(buildMs);
  t.copy.push(shardsMs - buildMs);
  t.plain_copy.push(plainMs);
  if (run === 0) t.per_shard.push(perShardMs);
}

console.log(JSON.stringify({
  ...Object.fromEntries(Object.entries(t).map(([k, v]) => [`${k}_ms`, median(v) === null ? null : round(median(v))])),
  shards_ms_all: t.shards.map(round),
  view_ms_all: t.view.map(round),
  runs: RUNS,
  pieces,
  vertices,
  megabytes: round(bytes / 1e6),
  node: process.version,
}));
