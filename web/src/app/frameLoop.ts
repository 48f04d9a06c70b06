// The frame loop: input, the deferred pane mesh, the physics at a fixed
// step, the effects, a render only when something changed, and the HUD.

import type { HudState } from '../hud';
import type { Controls } from '../input/controls';
import type { AppCore } from './core';
import { FrameRates } from './frameRates';
import type { PaneMesh } from './paneMesh';

export class FrameLoop {
  readonly rates = new FrameRates();
  private lastTime = -1;
  /** Filled in place each frame (no allocation in the loop). */
  private readonly hudState: HudState = {
    velocity: 0,
    glass: '',
    renderFps: 0,
    fragments: 0,
    loose: 0,
    bodies: 0,
    sleeping: 0,
    locked: false,
    sound: 'waiting',
    slowdown: 0,
    replaying: false,
  };

  constructor(
    private readonly core: AppCore,
    private readonly controls: Controls,
    private readonly mesh: PaneMesh,
  ) {}

  /** Runs a frame on every animation frame from now on. */
  start(): void {
    const frame = (now: number): void => {
      requestAnimationFrame(frame);
      this.frame(now);
    };
    requestAnimationFrame(frame);
  }

  private frame(now: number): void {
    const { stage, fx, scene } = this.core;
    const dt = this.lastTime < 0 ? 0 : Math.min(0.1, (now - this.lastTime) / 1000);
    this.lastTime = now;
    this.controls.update(dt);
    this.mesh.slice(dt * 1000);
    const stepped = this.stepPhysics(dt);
    fx.impacts(scene.engine.takeImpacts());
    if (scene.debris.advance(dt)) stage.invalidate();
    if (fx.advance(dt)) stage.invalidate();
    const drawn = stage.renderIfNeeded(stepped ? 2 : 1);
    // Resolution follows the render rate while the view keeps changing.
    this.rates.count(now, drawn, (fps) => stage.adapt(fps));
    this.showHud();
  }

  /** Steps the falling bodies; true when it took a step. */
  private stepPhysics(dt: number): boolean {
    const { scene, clock, stage } = this.core;
    const { engine, shardsView } = scene;
    if (shardsView.count === 0 || engine.sleepingCount() >= shardsView.count) {
      clock.reset();
      return false;
    }
    const steps = clock.advance(dt, () => engine.step());
    // Only a piece that moved is worth a new frame.
    const moved = steps > 0 && shardsView.sync({ transforms: engine.bodyTransforms() });
    if (moved) stage.shadowsDirty();
    return moved;
  }

  private showHud(): void {
    const { scene, params, fx, hud } = this.core;
    const { engine, shardsView, debris } = scene;
    const h = this.hudState;
    h.velocity = params.velocity;
    h.glass = engine.glass;
    h.renderFps = this.rates.renderFps;
    h.fragments = engine.fragmentCount();
    h.loose = engine.looseCount();
    h.bodies = shardsView.count + debris.count;
    h.sleeping = (shardsView.count > 0 ? engine.sleepingCount() : 0) + debris.resting;
    h.locked = this.controls.locked;
    h.sound = fx.audio.state;
    h.slowdown = fx.replay.enabled ? fx.replay.slowdown : 0;
    h.replaying = fx.replay.active;
    hud.update(h);
  }
}
