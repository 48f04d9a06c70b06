// Shard sounds from the physics' contact events. The physics hands over
// what happened since it was last asked as one Float32Array, four floats
// per contact: fragment id, impulse (N·s), the piece's area (m²) and what
// it hit (0 the room: floor, walls, sill; 1 another piece; 2 held glass or
// the frame) — `World.takeImpacts()`. This adapter picks the contacts
// worth a sound: audible ones, the loudest few per call, and not the same
// piece again within a short time (a piece coming to rest reports contact
// after contact).

import type { ImpactKind, ImpactSound } from './synth';

/** Softest contact that makes a sound, N·s. */
export const MIN_IMPULSE = 0.004;
/** Most sounds started per call (the loudest win). */
export const MAX_VOICES = 8;
/** A piece sounds at most once in this many seconds. */
export const COOLDOWN = 0.07;

export interface PickedImpact extends ImpactSound {
  fragment: number;
}

function kindOf(k: number): ImpactKind {
  return k === 1 ? 1 : k === 2 ? 2 : 0;
}

export class ImpactFeed {
  /** When each fragment last made a sound, seconds. */
  private readonly last = new Map<number, number>();
  private readonly picked: PickedImpact[] = [];

  /**
   * The contacts of `groups` (4 floats each) that should sound at time
   * `now` (seconds), loudest first. The returned array is reused.
   */
  pick(groups: Float32Array, now: number): readonly PickedImpact[] {
    const out = this.picked;
    out.length = 0;
    const n = Math.floor(groups.length / 4);
    for (let i = 0; i < n; i++) {
      const fragment = groups[4 * i];
      const impulse = groups[4 * i + 1];
      const area = groups[4 * i + 2];
      if (!(impulse >= MIN_IMPULSE) || !Number.isFinite(impulse) || !(area > 0)) continue;
      const before = this.last.get(fragment);
      if (before !== undefined && now - before < COOLDOWN) continue;
      // Keep the loudest MAX_VOICES, and one contact per piece (its loudest).
      const same = out.findIndex((p) => p.fragment === fragment);
      if (same >= 0) {
        if (out[same].impulse >= impulse) continue;
        out.splice(same, 1);
      }
      if (out.length === MAX_VOICES && out[MAX_VOICES - 1].impulse >= impulse) continue;
      const entry = { fragment, impulse, area, kind: kindOf(groups[4 * i + 3]) };
      let at = out.length;
      while (at > 0 && out[at - 1].impulse < impulse) at--;
      out.splice(at, 0, entry);
      if (out.length > MAX_VOICES) out.length = MAX_VOICES;
    }
    for (const p of out) this.last.set(p.fragment, now);
    return out;
  }

  /** A new pane: fragment ids start again. */
  clear(): void {
    this.last.clear();
  }
}
