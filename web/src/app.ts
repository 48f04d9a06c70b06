// The simulator: ties the engine to the views, the input and the frame
// loop. One App per page; a pane-size or glass change swaps the pane scene
// (the engine and the views that depend on it). Its parts, one job each,
// are in app/: the pane scene and its teardown (paneScene), strike
// handling (strike), the fall policy (fall), the deferred pane mesh
// (paneMesh), the frame loop (frameLoop), the readouts for the HUD and the
// debug view (readouts).
//
// A strike: in the click handler, the engine's strike and the cracks on
// screen (Striker); in the following frames, the merged pane mesh from the
// new fragments, a time slice per frame (PaneMesh). When it has landed,
// the pieces the strike freed leave the pane (release "onStrike", the
// default; not tempered dice): bodies pushed by the projectile (FallPolicy).

import * as THREE from 'three';
import type { GlassKind, Release, ShapeName, Vec3 } from './engine';
import { BreakFx } from './fx';
import { Hud } from './hud';
import { Controls } from './input/controls';
import { Panel, type PanelParams } from './panel';
import type { Quality } from './quality';
import { Stage } from './scene/stage';
import type { AppCore } from './app/core';
import { FallPolicy } from './app/fall';
import { FrameLoop } from './app/frameLoop';
import { bindKeys } from './app/keys';
import { PaneMesh } from './app/paneMesh';
import { PaneScene } from './app/paneScene';
import { PhysicsClock, STEP } from './app/physicsClock';
import { Readouts } from './app/readouts';
import { Striker, type HitResult } from './app/strike';
import { placeBeforePane, walkerColliders } from './app/walkerView';

export type { StrikeTiming } from './timing';
export type { HitResult, LastHit } from './app/strike';
export { maxVelocity } from './app/readouts';

export const THICKNESS = 0.006;

export class App implements AppCore {
  readonly stage: Stage;
  readonly controls: Controls;
  readonly hud: Hud;
  readonly panel: Panel;
  readonly params: PanelParams = {
    velocity: 20,
    seed: 1,
    randomSeed: false,
    width: 1.4,
    height: 1.4,
    glass: 'annealed',
    shape: 'rectangle',
    shadows: true,
    quality: 'high',
    slowMotion: false,
    slowdown: 2000,
    volume: 0.7,
    muted: false,
    release: 'onStrike',
  };
  readonly fx: BreakFx;
  readonly clock = new PhysicsClock();
  readonly fenced: boolean;
  /** The simulator's state, read only (the HUD's, the debug view's). */
  readonly read: Readouts;
  private readonly hideGlass: boolean;
  private current: PaneScene;
  private readonly mesh: PaneMesh;
  private readonly falls: FallPolicy;
  private readonly striker: Striker;
  private readonly loop: FrameLoop;
  private readonly raycaster = new THREE.Raycaster();

  constructor(canvas: HTMLCanvasElement, hudRoot: HTMLElement, quality: Quality, release: Release = 'onStrike') {
    this.params.release = release;
    this.stage = new Stage(canvas, quality);
    this.fenced = quality.fence;
    this.hideGlass = quality.hideGlass;
    this.params.shadows = quality.shadows;
    this.params.quality = quality.tier;
    this.fx = new BreakFx(this.stage, quality, THICKNESS);
    this.params.slowMotion = this.fx.replay.enabled;
    this.params.slowdown = this.fx.replay.slowdown;
    this.hud = new Hud(hudRoot, () => this.controls.lock());
    this.controls = new Controls(this.stage.camera, canvas, {
      hit: (x, y, t) => this.hitScreen(x, y, t),
      knock: () => this.knockOut(),
    });
    this.panel = this.makePanel();
    this.current = PaneScene.make(this.spec(this.params.width, this.params.height, this.params.glass, this.params.shape), this.fx, this.hideGlass);
    this.mesh = new PaneMesh(this, () => this.falls.fall('struck'));
    this.falls = new FallPolicy(this, this.mesh);
    this.striker = new Striker(this, this.mesh, this.falls);
    this.loop = new FrameLoop(this, this.controls, this.mesh);
    this.read = new Readouts(this, this.mesh, this.loop);
    this.attach();
    this.bindKeys();
    window.addEventListener('resize', () => this.stage.resize());
  }

  /** The pane and its views now. */
  get scene(): PaneScene {
    return this.current;
  }

  /** The timing of the last strike that broke. */
  get lastStrike(): Striker['lastStrike'] {
    return this.striker.lastStrike;
  }

  /** What the last strike landed on. */
  get lastHit(): Striker['lastHit'] {
    return this.striker.lastHit;
  }

  start(): void {
    this.loop.start();
  }

  // ---- actions ----

  setVelocity(v: number): void {
    this.params.velocity = Math.round(Math.min(this.read.maxVelocity, Math.max(0, v)));
    this.panel.showVelocity();
  }

  /** When freed pieces leave the pane, from the next strike on. */
  setRelease(mode: Release): void {
    this.params.release = mode;
    this.current.engine.release = mode;
    this.panel.refresh();
  }

  /** A hit at a screen point (NDC), from a mouse event at time t. */
  hitScreen(ndcX: number, ndcY: number, t: number): HitResult {
    this.raycaster.setFromCamera(new THREE.Vector2(ndcX, ndcY), this.stage.camera);
    const p = this.current.paneView.pick(this.raycaster.ray);
    if (!p) {
      this.hud.say('missed the glass');
      return { kind: 'miss' };
    }
    return this.strikeAt(p.x, p.y, this.params.velocity, t);
  }

  /** A strike at a pane-frame point; t is when it was asked for. */
  strikeAt(x: number, y: number, velocity: number, t = performance.now()): HitResult {
    return this.striker.strikeAt(x, y, velocity, t);
  }

  /** Every loose piece not yet falling falls, pushed along the view. */
  knockOut(): number {
    const n = this.falls.fall('knockOut');
    if (n === 0 && this.read.fragmentCount > 1) this.hud.say('no loose pieces left: hit the glass again');
    return n;
  }

  /** Takes n physics steps at once, timing each (ms); for benchmarks. */
  stepTimed(n: number): number[] {
    const { engine, shardsView, debris } = this.current;
    const times = this.clock.timed(n, () => engine.step());
    shardsView.sync(engine.bodies());
    debris.advance(n * STEP);
    this.stage.shadowsDirty();
    return times;
  }

  /** An intact pane again. */
  reset(): void {
    this.mesh.clear();
    this.current.clear(this.fx);
    this.stage.invalidate();
    this.mesh.start(null);
    this.mesh.finish();
    this.stage.shadowsDirty();
  }

  /** A new pane of this size and glass (and a room for it). Keeps the old one on error. */
  rebuild(width: number, height: number, glass: GlassKind, shape: ShapeName = this.params.shape): boolean {
    let next: PaneScene;
    try {
      next = PaneScene.make(this.spec(width, height, glass, shape), this.fx, this.hideGlass);
    } catch (err) {
      this.hud.say(err instanceof Error ? err.message : String(err));
      return false;
    }
    this.current.dispose(this.stage, this.fx);
    this.mesh.clear();
    this.current = next;
    this.attach();
    const engine = next.engine;
    this.params.width = engine.width;
    this.params.height = engine.height;
    this.params.glass = engine.glass;
    this.params.shape = engine.shape;
    this.panel.setVelocityMax(this.read.maxVelocity);
    this.setVelocity(this.params.velocity);
    this.panel.refresh();
    this.hud.say(engine.shape === 'rectangle' ? `a new ${engine.glass} pane` : `a new ${engine.glass} ${engine.shape} pane`);
    return true;
  }

  /** Shows or hides the pane's glass, cracks and spots (to see what the glass changes). */
  setGlassVisible(on: boolean): void {
    this.current.paneView.group.visible = on;
    this.stage.invalidate();
  }

  /** Turns the camera to a pane-frame point (the crosshair on it). */
  aim(x: number, y: number): void {
    const o = this.read.room.paneOrigin;
    this.controls.lookAt(new THREE.Vector3(o[0] + x, o[1] + y, o[2] + this.read.paneSize.thickness / 2));
  }

  /** Stands at `eye` (world, the eyes' height included), looking at `at`. */
  lookFrom(eye: Vec3, at: Vec3): void {
    this.controls.place(new THREE.Vector3(eye[0], eye[1] - this.controls.eyeHeight, eye[2]), new THREE.Vector3(...at));
  }

  exportGlb(): Uint8Array {
    return this.current.engine.exportGlb();
  }

  downloadGlb(): void {
    const bytes = this.exportGlb();
    const blob = new Blob([bytes.slice().buffer], { type: 'model/gltf-binary' });
    const url = URL.createObjectURL(blob);
    const a = document.createElement('a');
    a.href = url;
    a.download = 'splitter-shards.glb';
    document.body.append(a);
    a.click();
    a.remove();
    window.setTimeout(() => URL.revokeObjectURL(url), 10_000);
    this.hud.say(`exported ${this.read.fragmentCount} shards (${(bytes.length / 1024).toFixed(0)} KiB)`);
  }

  // ---- wiring ----

  private spec(width: number, height: number, glass: GlassKind, shape: ShapeName) {
    return { width, height, thickness: THICKNESS, glass, shape, release: this.params.release };
  }

  /** Puts the pane scene on stage, its mesh built, shaders compiled, the walker placed. */
  private attach(): void {
    const scene = this.current;
    const { room } = scene.engine;
    const { paneView } = scene;
    scene.show(this.stage);
    this.mesh.start(null);
    this.mesh.finish();
    this.stage.fitLights(room);
    this.fx.dressRoom(room, paneView, scene.size, scene.glassGroups);
    // Shader programs and the crack lines' pipeline now, not in the first
    // strike's handler (a sub-pixel segment, drawn once over nothing).
    this.stage.renderer.compile(this.stage.scene, this.stage.camera);
    scene.shardsView.compile(this.stage.renderer, this.stage.camera, this.stage.scene);
    paneView.setCracks(new Float32Array([0, 0, 1e-5, 1e-5]));
    paneView.addImpact(0, 0, 0, -2);
    this.stage.overlay(paneView.crackObject);
    paneView.setCracks(new Float32Array(0));
    paneView.clearImpacts();
    this.stage.invalidate();
    const colliders = walkerColliders(room, scene.size);
    this.controls.setColliders(colliders);
    placeBeforePane(this.controls, this.stage.camera, room, scene.size, colliders);
  }

  private makePanel(): Panel {
    return new Panel(this.params, {
      velocityChanged: (v) => this.setVelocity(v),
      applySize: (w, h) => this.rebuild(w, h, this.params.glass),
      glassChanged: (g) => this.rebuild(this.params.width, this.params.height, g),
      shapeChanged: (s) => this.rebuild(this.params.width, this.params.height, this.params.glass, s),
      shadowsChanged: (on) => (this.stage.shadows = on),
      qualityChanged: (tier) => this.fx.setTier(tier),
      slowMotionChanged: (on, slowdown) => {
        this.fx.replay.enabled = on;
        this.fx.replay.slowdown = slowdown;
      },
      replay: () => this.fx.replay.play(),
      soundChanged: (volume, muted) => {
        this.fx.audio.volume = volume;
        this.fx.audio.muted = muted;
      },
      releaseChanged: (mode) => this.setRelease(mode),
      knockOut: () => this.knockOut(),
      reset: () => this.reset(),
      exportGlb: () => this.downloadGlb(),
    });
  }

  private bindKeys(): void {
    bindKeys(this.stage.renderer.domElement, {
      effectsKey: (e) => {
        if (!this.fx.key(e)) return false;
        this.params.slowMotion = this.fx.replay.enabled;
        this.params.muted = this.fx.audio.muted;
        this.panel.refresh();
        return true;
      },
      reset: () => this.reset(),
      knockOut: () => this.knockOut(),
      lock: () => this.controls.lock(),
      unlock: () => this.controls.unlock(),
      nudgeVelocity: (delta) => this.setVelocity(this.params.velocity + delta),
    });
  }
}
