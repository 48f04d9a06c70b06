// Scheduling the merged pane mesh after a change: rebuilt over the next
// frames a slice at a time (MeshSchedule), the physics' held glass synced
// on the way, and, for a strike that freed pieces, their release once the
// mesh has landed (every solid is in the cache then).

import { PaneBuild } from '../scene/shardCache';
import type { StrikeTiming } from '../timing';
import type { AppCore } from './core';
import { MeshSchedule } from './meshSchedule';

export class PaneMesh {
  private readonly schedule = new MeshSchedule();
  /** A strike broke the glass and the pieces it freed leave the pane when its build lands. */
  releasePending = false;

  /** `release` drops the freed pieces (returns how many fell). */
  constructor(
    private readonly core: AppCore,
    private readonly release: () => number,
  ) {}

  /** True while the merged pane mesh is behind the engine. */
  get pending(): boolean {
    return this.schedule.pending;
  }

  /** Starts rebuilding the merged pane mesh from the engine's fragments. */
  start(timing: StrikeTiming | null): void {
    const scene = this.core.scene;
    this.schedule.start(new PaneBuild(scene.engine, scene.cache), timing);
  }

  /** One frame's share of the deferred work. */
  slice(frameMs: number): void {
    const done = this.schedule.slice(frameMs, this.syncHeld);
    if (done) this.land(done);
  }

  /** Finishes any deferred work now (before reading or dropping pieces). */
  finish(): void {
    const done = this.schedule.finish(this.syncHeld);
    if (done) this.land(done);
  }

  /** Forgets the unfinished work (the pane it was for is gone or reset). */
  clear(): void {
    this.schedule.clear();
    this.releasePending = false;
  }

  /** Syncs the held glass, unless a pending release does it itself (`Engine.struck`). */
  private get syncHeld(): (() => number) | null {
    if (this.releasePending) return null;
    const engine = this.core.scene.engine;
    return () => engine.syncWorld();
  }

  private land(build: PaneBuild): void {
    const { scene, stage } = this.core;
    const t0 = performance.now();
    scene.paneView.setShards(build.shards());
    scene.cache.prune(build.ids);
    build.ms += performance.now() - t0;
    stage.invalidate();
    const timing = this.schedule.landed(build);
    if (this.releasePending) {
      this.releasePending = false;
      const r0 = performance.now();
      const released = this.release();
      if (timing) {
        timing.releaseMs = performance.now() - r0;
        timing.released = released;
      }
    } else if (timing) {
      timing.releaseMs = 0;
    }
  }
}
