// Fragment solids by id. Ids last across strikes (a fragment a strike leaves
// alone keeps its id and its solid), so after a strike only the new
// fragments are read from wasm; a PaneBuild does that a slice at a time so
// that a tempered pane's 40 000 dice do not freeze the page.

import type { Engine } from '../engine';
import { splitShard, type SplitShard } from './shardGeometry';

export class ShardCache {
  private readonly byId = new Map<number, SplitShard>();

  get(id: number): SplitShard | undefined {
    return this.byId.get(id);
  }

  has(id: number): boolean {
    return this.byId.has(id);
  }

  set(shard: SplitShard): void {
    this.byId.set(shard.mesh.id, shard);
  }

  get size(): number {
    return this.byId.size;
  }

  /** Forgets every solid whose id is not in `keep`. */
  prune(keep: Uint32Array): void {
    if (this.byId.size === keep.length) return;
    const live = new Set(keep);
    for (const id of this.byId.keys()) if (!live.has(id)) this.byId.delete(id);
  }

  /** Ids start again after a reset: forget everything. */
  clear(): void {
    this.byId.clear();
  }
}

/** Reads the solids of the fragments in place that the cache lacks. */
export class PaneBuild {
  readonly ids: Uint32Array;
  private next = 0;
  /** Fragments read from wasm (not found in the cache). */
  read = 0;
  /** Time spent so far, ms, over every slice. */
  ms = 0;

  constructor(
    private readonly engine: Engine,
    private readonly cache: ShardCache,
  ) {
    this.ids = engine.fragmentIds();
  }

  get done(): boolean {
    return this.next >= this.ids.length;
  }

  /** Works for about `budgetMs` (Infinity: to the end); true when done. */
  step(budgetMs: number): boolean {
    const t0 = performance.now();
    const end = t0 + budgetMs;
    const { ids, cache, engine } = this;
    while (this.next < ids.length) {
      const i = this.next++;
      if (!cache.has(ids[i])) {
        cache.set(splitShard(engine.fragment(i)));
        this.read++;
      }
      if ((i & 31) === 31 && performance.now() > end) break;
    }
    this.ms += performance.now() - t0;
    return this.done;
  }

  /** The solids in fragment order (after `step` returned true). */
  shards(): SplitShard[] {
    const out: SplitShard[] = [];
    for (const id of this.ids) {
      const s = this.cache.get(id);
      if (s) out.push(s);
    }
    return out;
  }
}
