// A snapshot of the pane's fracture after a strike: every fragment's solid
// (split into faces and edges), the crack segments and which fragments they
// lie between. Rebuilt after each strike, read by the pane and shard views.

import type { Engine } from '../engine';
import { crackOwners } from './crackOwners';
import { splitShard, type SplitShard } from './shardGeometry';

export interface Fracture {
  shards: SplitShard[];
  /** Fragment index by fragment id. */
  indexById: Map<number, number>;
  /** x0, y0, x1, y1 per crack segment (pane frame). */
  cracks: Float32Array;
  /** Two fragment indices per crack segment (−1 = none). */
  owners: Int32Array;
  looseCount: number;
}

export function readFracture(engine: Engine): Fracture {
  const shards = engine.fragments().map(splitShard);
  const indexById = new Map<number, number>();
  shards.forEach((s, i) => indexById.set(s.mesh.id, i));
  const cracks = engine.cracks();
  const owners = crackOwners(cracks, shards, engine.width, engine.height);
  let looseCount = 0;
  for (const s of shards) if (s.mesh.loose) looseCount++;
  return { shards, indexById, cracks, owners, looseCount };
}
