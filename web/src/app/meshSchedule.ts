// The merged pane mesh after a strike is rebuilt over the following
// frames, a time slice per frame, and the strike's timing is completed
// when it lands.

import type { PaneBuild } from '../scene/shardCache';
import type { StrikeTiming } from '../timing';

/** Time per frame for reading new fragments after a strike, ms. */
function buildBudgetMs(frameMs: number): number {
  return Math.min(60, Math.max(8, 0.5 * frameMs));
}

/**
 * `sync` (when given) syncs the physics' held glass with the pane and
 * returns the time it took, ms: done once per slice before reading.
 */
export type Sync = (() => number) | null;

export class MeshSchedule {
  private build: PaneBuild | null = null;
  private frames = 0;
  private syncMs = 0;
  /** The strike whose deferred work this is (completed when it lands). */
  private timing: StrikeTiming | null = null;

  /** True while the merged pane mesh is behind the engine. */
  get pending(): boolean {
    return this.build !== null;
  }

  /** Starts `build`, dropping any unfinished one. */
  start(build: PaneBuild, timing: StrikeTiming | null): void {
    this.build = build;
    this.frames = 0;
    this.syncMs = 0;
    this.timing = timing;
  }

  /** Forgets the unfinished build (the pane it was for is gone). */
  clear(): void {
    this.build = null;
    this.timing = null;
  }

  /** One frame's share of the work; the build when it is done. */
  slice(frameMs: number, sync: Sync): PaneBuild | null {
    const build = this.build;
    if (!build) return null;
    this.frames++;
    const t0 = performance.now();
    if (sync) this.syncMs += sync();
    const spent = performance.now() - t0;
    return build.step(Math.max(0, buildBudgetMs(frameMs) - spent)) ? build : null;
  }

  /** The rest of the work now; the build, or null when there was none. */
  finish(sync: Sync): PaneBuild | null {
    const build = this.build;
    if (!build) return null;
    if (sync) this.syncMs += sync();
    build.step(Infinity);
    return build;
  }

  /** The build has landed: its figures go into its strike's timing, which is returned. */
  landed(build: PaneBuild): StrikeTiming | null {
    const timing = this.timing;
    if (timing) {
      timing.syncMs = this.syncMs;
      timing.meshMs = build.ms;
      timing.meshRead = build.read;
      timing.meshFrames = this.frames;
    }
    this.clear();
    return timing;
  }
}
