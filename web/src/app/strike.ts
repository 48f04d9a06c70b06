// Strike handling: a strike at a pane-frame point, and what it did. In the
// click handler: the engine's strike, the crack lines from its segment
// array, and one synchronous render, so the cracks are on screen before
// the handler returns; the pane mesh and the release follow in later
// frames (PaneMesh).

import type { HitKind } from '../engine';
import { fence, type StrikeTiming } from '../timing';
import type { AppCore } from './core';
import type { FallPolicy } from './fall';
import type { PaneMesh } from './paneMesh';

export type HitResult =
  | { kind: 'miss' }
  | { kind: 'hole' }
  | { kind: 'loose'; fragment: number | undefined; falling: number }
  | { kind: 'error'; message: string }
  | { kind: 'held'; limit: number }
  | { kind: 'broke'; fragments: number; loose: number };

/** The last strike as the debug view reports it. */
export interface LastHit {
  x: number;
  y: number;
  velocity: number;
  hit: HitKind;
  fragment: number | undefined;
  broke: boolean;
}

export class Striker {
  /** Timing of the last strike that broke. */
  lastStrike: StrikeTiming | null = null;
  lastHit: LastHit | null = null;

  constructor(
    private readonly core: AppCore,
    private readonly mesh: PaneMesh,
    private readonly falls: FallPolicy,
  ) {}

  /** A strike at a pane-frame point; t is when it was asked for. */
  strikeAt(x: number, y: number, velocity: number, t = performance.now()): HitResult {
    const { scene, hud, params } = this.core;
    const engine = scene.engine;
    // The last strike's freed pieces leave first, with its own push.
    if (this.mesh.releasePending) this.mesh.finish();
    const h0 = performance.now();
    const px = Math.min(engine.width, Math.max(0, x));
    const py = Math.min(engine.height, Math.max(0, y));
    const seed = params.randomSeed ? Math.floor(Math.random() * 2 ** 32) : Math.max(0, Math.floor(params.seed)) + engine.strikeCount();
    let outcome;
    try {
      outcome = engine.strike(px, py, velocity, seed);
    } catch (err) {
      const message = err instanceof Error ? err.message : String(err);
      hud.say(message);
      return { kind: 'error', message };
    }
    this.lastHit = { x: px, y: py, velocity, hit: outcome.hit, fragment: outcome.fragment, broke: outcome.broke };
    if (outcome.hit === 'hole') {
      hud.say('missed: hole');
      return { kind: 'hole' };
    }
    if (outcome.hit === 'loose') {
      // The piece left the pane: it falls now, pushed by the projectile
      // (with release "onKnockOut" the other loose pieces stay until they
      // are struck or knocked out).
      const falling = this.falls.fall('struck');
      const left = engine.looseCount();
      const rest = left > 0 ? ` (${left} loose ${left === 1 ? 'piece' : 'pieces'} still in place)` : '';
      hud.say(`knocked out a loose piece: it falls${rest}`);
      return { kind: 'loose', fragment: outcome.fragment, falling };
    }
    if (!outcome.broke) {
      const limit = outcome.limit;
      hud.say(Number.isFinite(limit) ? `the glass held (it needed more than ${limit.toFixed(1)} m/s here)` : 'the glass held');
      return { kind: 'held', limit };
    }
    this.showBreak(px, py, velocity, outcome.energy, outcome.ms, t, h0);
    return { kind: 'broke', fragments: engine.fragmentCount(), loose: engine.looseCount() };
  }

  /** The cracks on screen now (drawn over the last frame; the next frame
   * redraws everything), the sound, the timing, and the deferred mesh. */
  private showBreak(x: number, y: number, velocity: number, energy: number, engineMs: number, t: number, h0: number): void {
    const { scene, stage, fx } = this.core;
    const { engine, paneView } = scene;
    const c0 = performance.now();
    const times = engine.crackTimes();
    const strikes = engine.crackStrikes();
    paneView.setCracks(engine.cracks(), times, strikes);
    const strike = engine.strikeCount() - 1;
    const pieces = engine.fragmentCount() + engine.fallenIds().length;
    const made = { x, y, glass: engine.glass, energy, strike, pieces, times, strikes };
    fx.broke(paneView, made);
    const r0 = performance.now();
    stage.overlay(paneView.crackObject);
    if (this.core.fenced) fence(stage.renderer.getContext());
    const end = performance.now();
    fx.sound(made);
    const timing: StrikeTiming = {
      totalMs: end - t,
      inputMs: h0 - t,
      engineMs,
      cracksMs: r0 - c0,
      renderMs: end - r0,
      fenced: this.core.fenced,
      velocity,
      fragments: engine.fragmentCount(),
      segments: paneView.crackSegmentCount(),
      syncMs: NaN,
      meshMs: NaN,
      meshRead: 0,
      meshFrames: 0,
      releaseMs: NaN,
      released: 0,
    };
    this.lastStrike = timing;
    this.mesh.start(timing);
    this.mesh.releasePending = this.falls.releasesOnStrike;
  }
}
