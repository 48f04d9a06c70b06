// The fall policy: which pieces fall when, and how they are shown. With
// the physics (annealed, laminated) the pieces that left the pane become
// bodies; tempered dice fall without it (tens of thousands of bodies would
// stall the page for many seconds), and only a struck die or a knock-out
// lets them fall.

import * as THREE from 'three';
import type { Vec3 } from '../engine';
import { splitShard, type SplitShard } from '../scene/shardGeometry';
import type { AppCore } from './core';
import type { PaneMesh } from './paneMesh';

/** How pieces come to fall: a knock-out (right click, R) or a strike. */
export type FallCause = 'knockOut' | 'struck';

export class FallPolicy {
  constructor(
    private readonly core: AppCore,
    private readonly mesh: PaneMesh,
  ) {}

  /** Freed pieces leave the pane right after the strike (not tempered dice). */
  get releasesOnStrike(): boolean {
    return this.core.params.release === 'onStrike' && this.core.scene.engine.glass !== 'tempered';
  }

  /**
   * The pieces that left the pane (the engine's fallen list) and are not
   * falling yet fall. `knockOut` first knocks every loose piece out of the
   * pane and pushes them along the view; `struck` follows the last strike
   * (`Engine.struck`: with release "onStrike" every loose piece leaves,
   * else only a struck one; the projectile pushes them). Returns how many
   * started to fall.
   */
  fall(how: FallCause): number {
    const { scene, stage } = this.core;
    // The solids of the pieces about to fall, and the cracks on them.
    this.mesh.finish();
    const n = scene.engine.glass === 'tempered' ? this.dropDice(how === 'knockOut') : this.dropBodies(how === 'knockOut');
    if (n > 0) {
      stage.shadowsDirty();
      this.mesh.start(null);
      this.mesh.finish();
    }
    return n;
  }

  /** Along the view, faster for harder strikes, m/s. */
  private push(): Vec3 {
    const dir = new THREE.Vector3();
    this.core.stage.camera.getWorldDirection(dir);
    const speed = 0.5 + 0.05 * Math.min(40, this.core.params.velocity);
    return [dir.x * speed, dir.y * speed, dir.z * speed];
  }

  /** Tempered: the new fallen dice fall as debris, without physics. */
  private dropDice(all: boolean): number {
    const { engine, debris } = this.core.scene;
    const before = debris.count;
    if (all) engine.knockOutLoose();
    const ids = engine.fallenIds();
    const shards: SplitShard[] = [];
    for (let i = before; i < ids.length; i++) shards.push(this.fallenShard(ids, i));
    debris.add(shards, this.push());
    return shards.length;
  }

  /** Annealed, laminated: the pieces become bodies (their meshes follow them). */
  private dropBodies(all: boolean): number {
    const { engine, shardsView, cache } = this.core.scene;
    const cracks = engine.cracks();
    const n = all ? engine.knockOut(this.push()) : engine.struck();
    if (n > 0) {
      const bodies = engine.bodies();
      const fallen = new Map<number, number>();
      const ids = engine.fallenIds();
      ids.forEach((id, i) => fallen.set(id, i));
      shardsView.addNew(bodies, {
        shard: (id) => {
          const i = fallen.get(id);
          return cache.get(id) ?? (i === undefined ? undefined : this.fallenShard(ids, i));
        },
        cracks,
        width: engine.width,
        height: engine.height,
      });
      shardsView.sync(bodies);
      this.core.clock.reset();
    }
    return n;
  }

  /** Fallen piece `i`'s solid, from the cache or read from the engine. */
  private fallenShard(ids: Uint32Array, i: number): SplitShard {
    return this.core.scene.cache.get(ids[i]) ?? splitShard(this.core.scene.engine.fallen(i));
  }
}
