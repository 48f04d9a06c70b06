// A physics benchmark in the page: break the pane into at least N loose
// shards (strikes on a grid, harder when needed; the loose pieces wait in
// the pane meanwhile, release "onKnockOut"), knock them all out, and time
// that many fixed steps while they fall.

import type { App } from './app';
import { median } from './stats';

export interface BenchOptions {
  minShards?: number;
  steps?: number;
  velocity?: number;
}

export interface BenchResult {
  shards: number;
  strikes: number;
  velocity: number;
  steps: number;
  medianMs: number;
  meanMs: number;
  p90Ms: number;
  maxMs: number;
  strikeMs: number;
}

export function benchPhysics(app: App, opts: BenchOptions = {}): BenchResult {
  const minShards = opts.minShards ?? 300;
  const steps = opts.steps ?? 60;
  let velocity = opts.velocity ?? 40;
  app.reset();
  const release = app.params.release;
  app.setRelease('onKnockOut');
  const { width, height } = app.read.paneSize;
  let strikes = 0;
  const t0 = performance.now();
  // The centre first (one hit at 40 m/s gives about 300 loose pieces on the
  // default pane), then points of a 5 × 5 grid, each pass shifted.
  app.strikeAt(width / 2, height / 2, velocity);
  strikes++;
  for (let pass = 0; pass < 8 && app.read.looseCount < minShards; pass++) {
    for (let k = 0; k < 25 && app.read.looseCount < minShards; k++) {
      const gx = ((k % 5) + 0.5 + 0.31 * pass) % 5;
      const gy = (Math.floor(k / 5) + 0.5 + 0.17 * pass) % 5;
      app.strikeAt(width * (0.1 + 0.16 * gx), height * (0.1 + 0.16 * gy), velocity);
      strikes++;
    }
    if (app.read.looseCount < minShards) velocity = Math.min(2000, velocity * 2);
  }
  const strikeMs = performance.now() - t0;
  const shards = app.knockOut();
  app.setRelease(release);
  const times = app.stepTimed(steps);
  const sorted = [...times].sort((a, b) => a - b);
  return {
    shards,
    strikes,
    velocity,
    steps,
    medianMs: median(times),
    meanMs: times.reduce((a, b) => a + b, 0) / Math.max(1, times.length),
    p90Ms: sorted[Math.floor(0.9 * (sorted.length - 1))] ?? NaN,
    maxMs: sorted[sorted.length - 1] ?? NaN,
    strikeMs,
  };
}
