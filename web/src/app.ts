// The simulator: ties the engine to the views, the input and the frame
// loop (its parts with one job each are in app/). One App per page; a pane-size or glass change swaps the engine and
// the views that depend on it.
//
// A strike is handled in two parts. In the click handler: the engine's
// strike, the crack lines from its segment array, and one synchronous
// render, so the cracks are on screen before the handler returns. In the
// following frame(s): the physics' held glass is synced and the merged pane
// mesh is rebuilt from the fragments whose ids are new (the rest come from a
// cache by id), a time slice per frame. When that mesh has landed, the
// pieces the strike freed leave the pane (release "onStrike", the default;
// not tempered dice): `World.struck` makes them bodies pushed by the
// projectile, their solids come from the cache, and the pane mesh is
// merged again without them.

import * as THREE from 'three';
import { Engine, type GlassKind, type HitKind, type Release, type Room, type ShapeName, type Vec3 } from './engine';
import { BreakFx, crackLook } from './fx';
import { Hud, type HudState } from './hud';
import type { Aabb } from './input/collide';
import { Controls } from './input/controls';
import { Panel, type PanelParams } from './panel';
import type { Quality } from './quality';
import { DebrisView } from './scene/debris';
import { PaneView } from './scene/glass';
import { buildRoom, type RoomView } from './scene/room';
import { PaneBuild, ShardCache } from './scene/shardCache';
import { splitShard, type SplitShard } from './scene/shardGeometry';
import { ShardsView } from './scene/shards';
import { Stage } from './scene/stage';
import { fence, type StrikeTiming } from './timing';
import { FrameRates } from './app/frameRates';
import { bindKeys } from './app/keys';
import { MeshSchedule } from './app/meshSchedule';
import { PhysicsClock, STEP } from './app/physicsClock';
import { placeBeforePane, walkerColliders } from './app/walkerView';

export type { StrikeTiming } from './timing';

export const THICKNESS = 0.006;
/** Velocity range of the panel and keys, m/s, by glass. */
export function maxVelocity(glass: GlassKind): number {
  // Tempered glass is about 4.5 times as strong (a mean limit near 45 m/s
  // at the centre, some seeds above 55): 40 m/s would rarely break it.
  return glass === 'tempered' ? 120 : 40;
}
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

export class App {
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
  private readonly hideGlass: boolean;
  private engine: Engine;
  private roomView: RoomView;
  private paneView: PaneView;
  private shardsView: ShardsView;
  private debris: DebrisView;
  private readonly cache = new ShardCache();
  /** The pane mesh being rebuilt after a strike, a slice per frame. */
  private readonly meshBuild = new MeshSchedule();
  /** A strike broke the glass and the pieces it freed leave the pane when its build lands. */
  private releasePending = false;
  private colliders: Aabb[] = [];
  private readonly raycaster = new THREE.Raycaster();
  private readonly fenced: boolean;
  private lastTime = -1;
  private readonly clock = new PhysicsClock();
  private readonly rates = new FrameRates();
  lastStrike: StrikeTiming | null = null;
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
  lastHit: LastHit | null = null;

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
    this.panel = new Panel(this.params, {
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
    this.engine = new Engine(this.params.width, this.params.height, THICKNESS, this.params.glass, this.params.release, this.params.shape);
    this.roomView = buildRoom(this.engine.room);
    this.paneView = this.newPaneView();
    this.shardsView = new ShardsView(this.fx.mats, THICKNESS, this.fx.uniforms);
    this.debris = new DebrisView(this.fx.mats, this.engine.room);
    this.attach();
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
    window.addEventListener('resize', () => this.stage.resize());
  }

  // ---- state read by the HUD and the debug hooks ----

  /** Frames (of the loop) per second over the last full second. */
  get fps(): number {
    return this.rates.fps;
  }

  /** Full renders per second over the last full second (0 while the view is still). */
  get renderFps(): number {
    return this.rates.renderFps;
  }

  /** Frames of the loop so far. */
  get frameCount(): number {
    return this.rates.frameCount;
  }

  /** Duration of the recent physics steps, ms. */
  get stepTimes(): PhysicsClock['stepTimes'] {
    return this.clock.stepTimes;
  }

  get room(): Room {
    return this.engine.room;
  }

  get glass(): GlassKind {
    return this.engine.glass;
  }

  get maxVelocity(): number {
    return maxVelocity(this.engine.glass);
  }

  get paneSize(): { width: number; height: number; thickness: number } {
    return { width: this.engine.width, height: this.engine.height, thickness: this.engine.thickness };
  }

  /** Fragments still in the pane (held or loose), from the engine. */
  get fragmentCount(): number {
    return this.engine.fragmentCount();
  }

  get looseCount(): number {
    return this.engine.looseCount();
  }

  get bodyCount(): number {
    return this.engine.bodyCount();
  }

  get sleepingCount(): number {
    return this.engine.sleepingCount();
  }

  get strikeCount(): number {
    return this.engine.strikeCount();
  }

  /** Pieces that left the pane: bodies, plus tempered dice falling without physics. */
  get fallenCount(): number {
    return this.engine.fallenIds().length;
  }

  /** Tempered dice falling (or lying) without physics bodies. */
  get debrisCount(): number {
    return this.debris.count;
  }

  /** Fragments in the pane's merged mesh (lags the engine while a build runs). */
  get meshFragments(): number {
    return this.paneView.fragmentsShown;
  }

  get crackSegments(): number {
    return this.paneView.crackSegmentCount();
  }

  /** True while the merged pane mesh is behind the engine. */
  get building(): boolean {
    return this.meshBuild.pending;
  }

  /** Centre of mass (pane frame x, y) of every loose piece still in place. */
  looseCenters(): [number, number][] {
    this.finishBuild();
    const loose = this.engine.fragmentLoose();
    const ids = this.engine.fragmentIds();
    const out: [number, number][] = [];
    for (let i = 0; i < ids.length; i++) {
      if (!loose[i]) continue;
      const c = this.cache.get(ids[i])?.mesh.center;
      if (c) out.push([c[0], c[1]]);
    }
    return out;
  }

  /**
   * For shape checks, pane frame: the outline (x0, y0, …; empty for a
   * rectangle), the crack segments (x0, y0, x1, y1, …) and the x, y of every
   * vertex of the glass's merged mesh (the mesh built first).
   */
  shapeGeometry(): { outline: number[]; cracks: number[]; glass: number[] } {
    this.finishBuild();
    const pos = this.paneView.mesh.geometry.getAttribute('position');
    const glass: number[] = [];
    for (let i = 0; pos && i < pos.count; i++) glass.push(pos.getX(i), pos.getY(i));
    return { outline: [...this.engine.outline()], cracks: [...this.engine.cracks()], glass };
  }

  /** Fragment id of each physics body, in the order they started to fall. */
  bodyIds(): number[] {
    return [...this.engine.bodies().fragmentIds];
  }

  /** World y of each body's centre of mass. */
  bodyHeights(): number[] {
    return this.shardsView.heights();
  }

  /** World centre of mass of each body, from the transforms the meshes are drawn with. */
  bodyCenters(): [number, number, number][] {
    return this.shardsView.centers();
  }

  /** Lowest world y of each body's mesh. */
  bodyBottoms(): number[] {
    return this.shardsView.bottoms();
  }

  /** CSS-pixel rectangle of the pane's front face on the page. */
  paneRegion(): { x: number; y: number; width: number; height: number } {
    const { width, height, thickness } = this.paneSize;
    const pts = [
      [0, 0],
      [width, 0],
      [0, height],
      [width, height],
    ].map(([x, y]) => this.screenOf(x, y, thickness / 2));
    const xs = pts.map((p) => p.x);
    const ys = pts.map((p) => p.y);
    const x = Math.min(...xs);
    const y = Math.min(...ys);
    return { x, y, width: Math.max(...xs) - x, height: Math.max(...ys) - y };
  }

  /** CSS-pixel position on the page of a pane-frame point. */
  screenOf(x: number, y: number, z = this.paneSize.thickness / 2): { x: number; y: number } {
    const o = this.engine.room.paneOrigin;
    const p = new THREE.Vector3(o[0] + x, o[1] + y, o[2] + z).project(this.stage.camera);
    const r = this.stage.renderer.domElement.getBoundingClientRect();
    return { x: r.left + ((p.x + 1) / 2) * r.width, y: r.top + ((1 - p.y) / 2) * r.height };
  }

  /** Turns the camera to a pane-frame point (the crosshair on it). */
  aim(x: number, y: number): void {
    const o = this.engine.room.paneOrigin;
    this.controls.lookAt(new THREE.Vector3(o[0] + x, o[1] + y, o[2] + this.paneSize.thickness / 2));
  }

  /** Stands at `eye` (world, the eyes' height included), looking at `at`. */
  lookFrom(eye: Vec3, at: Vec3): void {
    this.controls.place(new THREE.Vector3(eye[0], eye[1] - this.controls.eyeHeight, eye[2]), new THREE.Vector3(...at));
  }

  /** Shows or hides the pane's glass, cracks and spots (to see what the glass changes). */
  setGlassVisible(on: boolean): void {
    this.paneView.group.visible = on;
    this.stage.invalidate();
  }

  get glassVisible(): boolean {
    return this.paneView.group.visible;
  }

  /** Crushed spots on the pane. */
  get impactCount(): number {
    return this.paneView.impactCount;
  }

  /** Radius of each crushed spot on the pane, metres, oldest first. */
  impactRadii(): number[] {
    return this.paneView.impactRadii();
  }

  exportGlb(): Uint8Array {
    return this.engine.exportGlb();
  }

  fingerprint(): string {
    return this.engine.fingerprint();
  }

  // ---- actions ----

  setVelocity(v: number): void {
    this.params.velocity = Math.round(Math.min(this.maxVelocity, Math.max(0, v)));
    this.panel.showVelocity();
  }

  /** When freed pieces leave the pane, from the next strike on. */
  setRelease(mode: Release): void {
    this.params.release = mode;
    this.engine.release = mode;
    this.panel.refresh();
  }

  /** A hit at a screen point (NDC), from a mouse event at time t. */
  hitScreen(ndcX: number, ndcY: number, t: number): HitResult {
    this.raycaster.setFromCamera(new THREE.Vector2(ndcX, ndcY), this.stage.camera);
    const p = this.paneView.pick(this.raycaster.ray);
    if (!p) {
      this.hud.say('missed the glass');
      return { kind: 'miss' };
    }
    return this.strikeAt(p.x, p.y, this.params.velocity, t);
  }

  /** A strike at a pane-frame point; t is when it was asked for. */
  strikeAt(x: number, y: number, velocity: number, t = performance.now()): HitResult {
    // The last strike's freed pieces leave first, with its own push.
    if (this.releasePending) this.finishBuild();
    const h0 = performance.now();
    const { width, height } = this.paneSize;
    const px = Math.min(width, Math.max(0, x));
    const py = Math.min(height, Math.max(0, y));
    const seed = this.params.randomSeed
      ? Math.floor(Math.random() * 2 ** 32)
      : Math.max(0, Math.floor(this.params.seed)) + this.engine.strikeCount();
    let outcome;
    try {
      outcome = this.engine.strike(px, py, velocity, seed);
    } catch (err) {
      const message = err instanceof Error ? err.message : String(err);
      this.hud.say(message);
      return { kind: 'error', message };
    }
    this.lastHit = { x: px, y: py, velocity, hit: outcome.hit, fragment: outcome.fragment, broke: outcome.broke };
    if (outcome.hit === 'hole') {
      this.hud.say('missed: hole');
      return { kind: 'hole' };
    }
    if (outcome.hit === 'loose') {
      // The piece left the pane: it falls now, pushed by the projectile
      // (with release "onKnockOut" the other loose pieces stay until they
      // are struck or knocked out).
      const falling = this.fall('struck');
      const left = this.looseCount;
      const rest = left > 0 ? ` (${left} loose ${left === 1 ? 'piece' : 'pieces'} still in place)` : '';
      this.hud.say(`knocked out a loose piece: it falls${rest}`);
      return { kind: 'loose', fragment: outcome.fragment, falling };
    }
    if (!outcome.broke) {
      const limit = outcome.limit;
      this.hud.say(Number.isFinite(limit) ? `the glass held (it needed more than ${limit.toFixed(1)} m/s here)` : 'the glass held');
      return { kind: 'held', limit };
    }
    // The cracks, on screen before the handler returns: drawn over the
    // last frame (the next frame redraws everything).
    const c0 = performance.now();
    const times = this.engine.crackTimes();
    const strikes = this.engine.crackStrikes();
    this.paneView.setCracks(this.engine.cracks(), times, strikes);
    const strike = this.engine.strikeCount() - 1;
    const pieces = this.fragmentCount + this.fallenCount;
    const made = { x: px, y: py, glass: this.glass, energy: outcome.energy, strike, pieces, times, strikes };
    this.fx.broke(this.paneView, made);
    const r0 = performance.now();
    this.stage.overlay(this.paneView.crackObject);
    if (this.fenced) fence(this.stage.renderer.getContext());
    const end = performance.now();
    this.fx.sound(made);
    const timing: StrikeTiming = {
      totalMs: end - t,
      inputMs: h0 - t,
      engineMs: outcome.ms,
      cracksMs: r0 - c0,
      renderMs: end - r0,
      fenced: this.fenced,
      velocity,
      fragments: this.fragmentCount,
      segments: this.paneView.crackSegmentCount(),
      syncMs: NaN,
      meshMs: NaN,
      meshRead: 0,
      meshFrames: 0,
      releaseMs: NaN,
      released: 0,
    };
    this.lastStrike = timing;
    this.startBuild(timing);
    this.releasePending = this.releasesOnStrike;
    return { kind: 'broke', fragments: this.fragmentCount, loose: this.looseCount };
  }

  /** Freed pieces leave the pane right after the strike (not tempered dice: see `fall`). */
  private get releasesOnStrike(): boolean {
    return this.params.release === 'onStrike' && this.engine.glass !== 'tempered';
  }

  /** Every loose piece not yet falling falls, pushed along the view. */
  knockOut(): number {
    const n = this.fall('knockOut');
    if (n === 0 && this.fragmentCount > 1) this.hud.say('no loose pieces left: hit the glass again');
    return n;
  }

  /**
   * The pieces that left the pane (the engine's fallen list) and are not
   * falling yet fall. `knockOut` first knocks every loose piece out of the
   * pane and pushes them along the view; `struck` follows the last strike
   * (`Engine.struck`: with release "onStrike" every loose piece leaves,
   * else only a struck one; the projectile pushes them). With the physics
   * (annealed, laminated) they become bodies; tempered dice fall without
   * it (tens of thousands of bodies would stall the page for many
   * seconds), and only a struck die or a knock-out lets them fall.
   */
  private fall(how: 'knockOut' | 'struck'): number {
    const all = how === 'knockOut';
    // The solids of the pieces about to fall, and the cracks on them.
    this.finishBuild();
    const cracks = this.engine.cracks();
    const { width, height } = this.paneSize;
    const dir = new THREE.Vector3();
    this.stage.camera.getWorldDirection(dir);
    const speed = 0.5 + 0.05 * Math.min(40, this.params.velocity);
    const push: Vec3 = [dir.x * speed, dir.y * speed, dir.z * speed];
    let n: number;
    if (this.engine.glass === 'tempered') {
      const before = this.debris.count;
      if (all) this.engine.knockOutLoose();
      const ids = this.engine.fallenIds();
      const shards: SplitShard[] = [];
      for (let i = before; i < ids.length; i++) shards.push(this.fallenShard(ids, i));
      this.debris.add(shards, push);
      n = shards.length;
    } else {
      n = all ? this.engine.knockOut(push) : this.engine.struck();
      if (n > 0) {
        const bodies = this.engine.bodies();
        const fallen = this.fallenIndex();
        this.shardsView.addNew(bodies, {
          shard: (id) => this.cache.get(id) ?? this.fallenShardById(fallen, id),
          cracks,
          width,
          height,
        });
        this.shardsView.sync(bodies);
        this.clock.reset();
      }
    }
    if (n > 0) {
      this.stage.shadowsDirty();
      this.startBuild(null);
      this.finishBuild();
    }
    return n;
  }

  private fallenIndex(): Map<number, number> {
    const m = new Map<number, number>();
    this.engine.fallenIds().forEach((id, i) => m.set(id, i));
    return m;
  }

  private fallenShardById(index: Map<number, number>, id: number): SplitShard | undefined {
    const i = index.get(id);
    return i === undefined ? undefined : this.fallenShard(this.engine.fallenIds(), i);
  }

  private fallenShard(ids: Uint32Array, i: number): SplitShard {
    return this.cache.get(ids[i]) ?? splitFallen(this.engine, i);
  }

  /** Takes n physics steps at once, timing each (ms); for benchmarks. */
  stepTimed(n: number): number[] {
    const times = this.clock.timed(n, () => this.engine.step());
    this.shardsView.sync(this.engine.bodies());
    this.debris.advance(n * STEP);
    this.stage.shadowsDirty();
    return times;
  }

  /** An intact pane again. */
  reset(): void {
    this.releasePending = false;
    this.engine.reset();
    this.shardsView.clear();
    this.debris.clear();
    this.cache.clear();
    this.fx.reset(this.paneView);
    this.paneView.setCracks(new Float32Array(0));
    this.stage.invalidate();
    this.startBuild(null);
    this.finishBuild();
    this.stage.shadowsDirty();
  }

  /** A new pane of this size and glass (and a room for it). Keeps the old one on error. */
  rebuild(width: number, height: number, glass: GlassKind, shape: ShapeName = this.params.shape): boolean {
    let engine: Engine;
    try {
      engine = new Engine(width, height, THICKNESS, glass, this.params.release, shape);
    } catch (err) {
      this.hud.say(err instanceof Error ? err.message : String(err));
      return false;
    }
    this.detach();
    this.engine.dispose();
    this.roomView.dispose();
    this.fx.reset(this.paneView);
    this.paneView.dispose();
    this.shardsView.dispose();
    this.debris.dispose();
    this.cache.clear();
    this.meshBuild.clear();
    this.releasePending = false;
    this.engine = engine;
    this.roomView = buildRoom(engine.room);
    this.paneView = this.newPaneView();
    this.shardsView = new ShardsView(this.fx.mats, THICKNESS, this.fx.uniforms);
    this.debris = new DebrisView(this.fx.mats, engine.room);
    this.attach();
    this.params.width = engine.width;
    this.params.height = engine.height;
    this.params.glass = engine.glass;
    this.params.shape = engine.shape;
    this.panel.setVelocityMax(this.maxVelocity);
    this.setVelocity(this.params.velocity);
    this.panel.refresh();
    this.hud.say(engine.shape === 'rectangle' ? `a new ${engine.glass} pane` : `a new ${engine.glass} ${engine.shape} pane`);
    return true;
  }

  downloadGlb(): void {
    const bytes = this.engine.exportGlb();
    const blob = new Blob([bytes.slice().buffer], { type: 'model/gltf-binary' });
    const url = URL.createObjectURL(blob);
    const a = document.createElement('a');
    a.href = url;
    a.download = 'splitter-shards.glb';
    document.body.append(a);
    a.click();
    a.remove();
    window.setTimeout(() => URL.revokeObjectURL(url), 10_000);
    this.hud.say(`exported ${this.fragmentCount} shards (${(bytes.length / 1024).toFixed(0)} KiB)`);
  }

  // ---- deferred pane mesh ----

  /** Starts rebuilding the merged pane mesh from the engine's fragments. */
  private startBuild(timing: StrikeTiming | null): void {
    this.meshBuild.start(new PaneBuild(this.engine, this.cache), timing);
  }

  /** Syncs the held glass, unless a pending release does it itself (`Engine.struck`). */
  private get syncHeld(): (() => number) | null {
    return this.releasePending ? null : () => this.engine.syncWorld();
  }

  /** One frame's share of the deferred work. */
  private continueBuild(frameMs: number): void {
    const done = this.meshBuild.slice(frameMs, this.syncHeld);
    if (done) this.landBuild(done);
  }

  /** Finishes any deferred work now (before reading or dropping pieces). */
  private finishBuild(): void {
    const done = this.meshBuild.finish(this.syncHeld);
    if (done) this.landBuild(done);
  }

  private landBuild(build: PaneBuild): void {
    const t0 = performance.now();
    this.paneView.setShards(build.shards());
    this.cache.prune(build.ids);
    build.ms += performance.now() - t0;
    this.stage.invalidate();
    const timing = this.meshBuild.landed(build);
    if (this.releasePending) {
      // Every fragment's solid is in the cache now, the freed pieces' too.
      this.releasePending = false;
      const r0 = performance.now();
      const released = this.fall('struck');
      if (timing) {
        timing.releaseMs = performance.now() - r0;
        timing.released = released;
      }
    } else if (timing) {
      timing.releaseMs = 0;
    }
  }

  // ---- frame loop ----

  start(): void {
    const frame = (now: number): void => {
      requestAnimationFrame(frame);
      this.frame(now);
    };
    requestAnimationFrame(frame);
  }

  private frame(now: number): void {
    const dt = this.lastTime < 0 ? 0 : Math.min(0.1, (now - this.lastTime) / 1000);
    this.lastTime = now;
    this.controls.update(dt);
    this.continueBuild(dt * 1000);
    const stepped = this.stepPhysics(dt);
    this.fx.impacts(this.engine.takeImpacts());
    if (this.debris.advance(dt)) this.stage.invalidate();
    if (this.fx.advance(dt)) this.stage.invalidate();
    const drawn = this.stage.renderIfNeeded(stepped ? 2 : 1);
    // Resolution follows the render rate while the view keeps changing.
    this.rates.count(now, drawn, (fps) => this.stage.adapt(fps));
    const h = this.hudState;
    h.velocity = this.params.velocity;
    h.glass = this.engine.glass;
    h.renderFps = this.renderFps;
    h.fragments = this.fragmentCount;
    h.loose = this.looseCount;
    h.bodies = this.shardsView.count + this.debris.count;
    h.sleeping = (this.shardsView.count > 0 ? this.engine.sleepingCount() : 0) + this.debris.resting;
    h.locked = this.controls.locked;
    h.sound = this.fx.audio.state;
    h.slowdown = this.fx.replay.enabled ? this.fx.replay.slowdown : 0;
    h.replaying = this.fx.replay.active;
    this.hud.update(h);
  }

  /** Steps the falling bodies; true when it took a step. */
  private stepPhysics(dt: number): boolean {
    if (this.shardsView.count === 0 || this.engine.sleepingCount() >= this.shardsView.count) {
      this.clock.reset();
      return false;
    }
    const steps = this.clock.advance(dt, () => this.engine.step());
    // Only a piece that moved is worth a new frame.
    const moved = steps > 0 && this.shardsView.sync({ transforms: this.engine.bodyTransforms() });
    if (moved) this.stage.shadowsDirty();
    return moved;
  }

  // ---- wiring ----

  private newPaneView(): PaneView {
    const { width, height, thickness } = this.paneSize;
    const view = new PaneView(this.engine.room.paneOrigin, width, height, thickness, this.engine.outline(), this.fx.mats, crackLook(this.glass), this.fx.uniforms);
    view.group.visible = !this.hideGlass;
    return view;
  }

  private attach(): void {
    const room = this.engine.room;
    this.stage.scene.add(this.roomView.group, this.paneView.group, this.shardsView.group, this.debris.object);
    this.startBuild(null);
    this.finishBuild();
    this.stage.fitLights(room);
    this.fx.dressRoom(room, this.paneView, this.paneSize, [this.paneView.group, this.shardsView.group, this.debris.object]);
    // Shader programs and the crack lines' pipeline now, not in the first
    // strike's handler (a sub-pixel segment, drawn once over nothing).
    this.stage.renderer.compile(this.stage.scene, this.stage.camera);
    this.shardsView.compile(this.stage.renderer, this.stage.camera, this.stage.scene);
    this.paneView.setCracks(new Float32Array([0, 0, 1e-5, 1e-5]));
    this.paneView.addImpact(0, 0, 0, -2);
    this.stage.overlay(this.paneView.crackObject);
    this.paneView.setCracks(new Float32Array(0));
    this.paneView.clearImpacts();
    this.stage.invalidate();
    this.colliders = walkerColliders(room, this.paneSize);
    this.controls.setColliders(this.colliders);
    placeBeforePane(this.controls, this.stage.camera, room, this.paneSize, this.colliders);
  }

  private detach(): void {
    this.stage.scene.remove(this.roomView.group, this.paneView.group, this.shardsView.group, this.debris.object);
  }
}

function splitFallen(engine: Engine, index: number): SplitShard {
  return splitShard(engine.fallen(index));
}
