// Fixed-step physics under a variable frame rate: simulated time is
// accumulated each frame and spent in whole 1/60 s steps, within a step
// count and a time budget, so a slow frame slows the fall rather than
// stalling the page.

import { Recent } from '../stats';

/** The physics step, s. */
export const STEP = 1 / 60;
/** Most physics steps taken in one frame. */
const MAX_STEPS_PER_FRAME = 8;
/** Simulated time the physics may lag behind before it slows down instead, s. */
const MAX_LAG = 0.25;

/**
 * Physics time per frame (ms) after which the rest waits for the next frame:
 * at least 14 ms, up to 60 % of a slow frame (so slow rendering does not
 * also slow the fall to a crawl), at most 120 ms.
 */
function stepBudgetMs(frameMs: number): number {
  return Math.min(120, Math.max(14, 0.6 * frameMs));
}

export class PhysicsClock {
  /** Simulated time not yet stepped, s. */
  private lag = 0;
  /** Duration of the recent steps, ms. */
  readonly stepTimes = new Recent(120);

  /** Forgets the time not yet stepped (nothing to step, or new bodies). */
  reset(): void {
    this.lag = 0;
  }

  /** Spends a frame of `dt` seconds in whole steps; returns how many were taken. */
  advance(dt: number, step: () => void): number {
    this.lag = Math.min(this.lag + dt, MAX_LAG);
    let steps = 0;
    const start = performance.now();
    while (this.lag >= STEP && steps < MAX_STEPS_PER_FRAME) {
      const t0 = performance.now();
      step();
      const t1 = performance.now();
      this.stepTimes.push(t1 - t0);
      this.lag -= STEP;
      steps++;
      if (t1 - start > stepBudgetMs(dt * 1000)) break;
    }
    return steps;
  }

  /** Takes n steps at once, timing each (ms); for benchmarks. */
  timed(n: number, step: () => void): number[] {
    const times: number[] = [];
    for (let i = 0; i < n; i++) {
      const t0 = performance.now();
      step();
      times.push(performance.now() - t0);
    }
    for (const t of times) this.stepTimes.push(t);
    return times;
  }
}
