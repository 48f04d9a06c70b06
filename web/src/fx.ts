// What a break looks and sounds like beyond its geometry: the glass's
// quality tier, the room it reflects, the crushed spot at each impact, the
// slow-motion replay of the crack front and the synthesized sound. The app
// calls in at a strike, each frame and on its keys; everything here works
// from the engine's plain arrays.

import * as THREE from 'three';
import { GlassAudio } from './audio/glassAudio';
import type { GlassKind, Room } from './engine';
import type { Quality } from './quality';
import { Replay } from './replay';
import { crackUniforms, type CrackLook } from './scene/crackLines';
import type { PaneView } from './scene/glass';
import { glassMaterials, type GlassMaterials, type Tier } from './scene/glassMaterials';
import { crushRadius } from './scene/impactMarks';
import type { Stage } from './scene/stage';

/** A strike that broke the glass, as the effects need it. */
export interface Break {
  /** Where, pane frame (m). */
  x: number;
  y: number;
  glass: GlassKind;
  /** Crack energy: m/s above the break limit. */
  energy: number;
  /** The strike's number (its index in the engine's strikes). */
  strike: number;
  /** Pieces in the pane now, and knocked out. */
  pieces: number;
  /** The engine's crack times (t0, t1 per segment) and strikes. */
  times: Float32Array;
  strikes: Float32Array;
}

/** The last crack's time of strike `strike`, seconds. */
export function lastCrackTime(times: Float32Array, strikes: Float32Array, strike: number): number {
  let last = 0;
  for (let s = 0; s < strikes.length; s++) {
    if (strikes[s] !== strike) continue;
    last = Math.max(last, times[2 * s], times[2 * s + 1]);
  }
  return last;
}

export function crackLook(glass: GlassKind): CrackLook {
  return glass === 'laminated' ? 'laminated' : 'glass';
}

export class BreakFx {
  readonly mats: GlassMaterials;
  readonly uniforms = crackUniforms();
  readonly replay = new Replay(this.uniforms);
  readonly audio = new GlassAudio();

  constructor(
    private readonly stage: Stage,
    quality: Quality,
    thickness: number,
  ) {
    this.mats = glassMaterials(quality.tier, thickness);
  }

  get tier(): Tier {
    return this.mats.tier;
  }

  setTier(tier: Tier): void {
    this.mats.setTier(tier);
    this.stage.setTier(tier);
  }

  /**
   * A new room: the glass reflects it (captured without `hide`, the glass
   * and the pieces), and the cracks glint towards its lights.
   */
  dressRoom(room: Room, pane: PaneView, size: { width: number; height: number }, hide: readonly THREE.Object3D[]): void {
    this.mats.setPaneSize(size.width, size.height);
    this.mats.setEnvironment(this.stage.captureRoom(room, size, hide));
    const sun = this.stage.sunDirection(new THREE.Vector3());
    pane.setLights(sun, new THREE.Vector3(0, 1, 0.35));
  }

  /** A strike broke the glass: its crushed spot, and its replay when slow motion is on. */
  broke(pane: PaneView, b: Break): void {
    pane.addImpact(b.x, b.y, crushRadius(b.energy, b.glass === 'laminated'), b.strike);
    this.replay.noteBreak(b.strike, lastCrackTime(b.times, b.strikes, b.strike));
  }

  /** The sound of that break (after its cracks are on screen: scheduling it takes a few ms). */
  sound(b: Break): void {
    this.audio.break({ glass: b.glass, energy: b.energy, pieces: b.pieces });
  }

  /** Contact events from the physics (null: none reported). */
  impacts(groups: Float32Array | null): void {
    if (groups) this.audio.impacts(groups);
  }

  /** One frame of `dt` seconds; true while the view must be redrawn. */
  advance(dt: number): boolean {
    return this.replay.advance(dt);
  }

  /** M mutes, T replays the last break, Y turns slow motion on or off; true when the key was one of them. */
  key(e: KeyboardEvent): boolean {
    if (e.repeat) return e.code === 'KeyM' || e.code === 'KeyT' || e.code === 'KeyY';
    switch (e.code) {
      case 'KeyM':
        this.audio.muted = !this.audio.muted;
        return true;
      case 'KeyT':
        this.replay.play();
        return true;
      case 'KeyY':
        this.replay.enabled = !this.replay.enabled;
        return true;
      default:
        return false;
    }
  }

  /** A new pane. */
  reset(pane: PaneView): void {
    pane.clearImpacts();
    this.replay.forget();
    this.audio.reset();
  }

  dispose(): void {
    this.audio.dispose();
    this.mats.dispose();
  }
}
