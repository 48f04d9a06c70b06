// The simulator: ties the engine to the views, the input and the frame
// loop. One App per page; a pane-size change swaps the engine and the
// views that depend on it.

import * as THREE from 'three';
import { Engine, type Room, type Vec3 } from './engine';
import { Hud } from './hud';
import { rayDistance, type Aabb } from './input/collide';
import { Controls, isTyping } from './input/controls';
import { Panel, type PanelParams } from './panel';
import type { Quality } from './quality';
import { readFracture, type Fracture } from './scene/fracture';
import { PaneView } from './scene/glass';
import { glassMaterials } from './scene/glassMaterials';
import { buildRoom, type RoomView } from './scene/room';
import { ShardsView } from './scene/shards';
import { Stage } from './scene/stage';
import { Recent } from './stats';

export const THICKNESS = 0.006;
export const MAX_VELOCITY = 40;
const STEP = 1 / 60;
const MAX_STEPS_PER_FRAME = 8;
/**
 * Physics time per frame (ms) after which the rest waits for the next frame:
 * at least 14 ms, up to 60 % of a slow frame (so slow rendering does not
 * also slow the fall to a crawl), at most 120 ms.
 */
function stepBudgetMs(frameMs: number): number {
  return Math.min(120, Math.max(14, 0.6 * frameMs));
}
/** Simulated time the physics may lag behind before it slows down instead. */
const MAX_LAG = 0.25;

export interface StrikeTiming {
  /** From the input event to the end of the first frame that shows the cracks. */
  totalMs: number;
  /** Engine: strike + rebuilding the held glass in the physics. */
  engineMs: number;
  /** Reading the fragments and cracks, building and uploading geometry. */
  geometryMs: number;
  /** The render of that frame (with a GPU finish). */
  renderMs: number;
  velocity: number;
  fragments: number;
}

interface PendingStrike {
  t0: number;
  engineMs: number;
  geometryMs: number;
  velocity: number;
}

export type HitResult =
  | { kind: 'miss' }
  | { kind: 'error'; message: string }
  | { kind: 'held'; limit: number }
  | { kind: 'broke'; fragments: number; loose: number };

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
    shadows: true,
  };
  private readonly mats = glassMaterials();
  private engine: Engine;
  private roomView: RoomView;
  private paneView: PaneView;
  private shardsView: ShardsView;
  private fracture: Fracture;
  private fallen = new Set<number>();
  private colliders: Aabb[] = [];
  private readonly raycaster = new THREE.Raycaster();
  private pending: PendingStrike | null = null;
  private lastTime = -1;
  private acc = 0;
  private frames = 0;
  private fpsTime = 0;
  /** Frames per second over the last full second. */
  fps = 0;
  readonly stepTimes = new Recent(120);
  lastStrike: StrikeTiming | null = null;
  /** Frames rendered so far. */
  frameCount = 0;

  constructor(canvas: HTMLCanvasElement, hudRoot: HTMLElement, quality: Quality) {
    this.stage = new Stage(canvas, quality);
    this.params.shadows = quality.shadows;
    this.hud = new Hud(hudRoot, () => this.controls.lock());
    this.controls = new Controls(this.stage.camera, canvas, {
      hit: (x, y, t) => this.hitScreen(x, y, t),
      knock: () => this.knockOut(),
    });
    this.panel = new Panel(this.params, {
      velocityChanged: (v) => this.setVelocity(v),
      applySize: (w, h) => this.rebuild(w, h),
      shadowsChanged: (on) => (this.stage.shadows = on),
      knockOut: () => this.knockOut(),
      reset: () => this.reset(),
      exportGlb: () => this.downloadGlb(),
    });
    this.engine = new Engine(this.params.width, this.params.height, THICKNESS);
    this.roomView = buildRoom(this.engine.room);
    this.paneView = new PaneView(this.engine.room.paneOrigin, THICKNESS, this.mats);
    this.shardsView = new ShardsView(this.mats, THICKNESS);
    this.fracture = readFracture(this.engine);
    this.attach();
    this.bindKeys();
    window.addEventListener('resize', () => this.stage.resize());
  }

  // ---- state read by the HUD and the debug hooks ----

  get room(): Room {
    return this.engine.room;
  }

  get paneSize(): { width: number; height: number; thickness: number } {
    return { width: this.engine.width, height: this.engine.height, thickness: this.engine.thickness };
  }

  get fragmentCount(): number {
    return this.fracture.shards.length;
  }

  get looseCount(): number {
    return this.fracture.looseCount;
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

  /** World y of each body's centre of mass. */
  bodyHeights(): number[] {
    return this.shardsView.heights();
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

  exportGlb(): Uint8Array {
    return this.engine.exportGlb();
  }

  fingerprint(): string {
    return this.engine.fingerprint();
  }

  // ---- actions ----

  setVelocity(v: number): void {
    this.params.velocity = Math.round(Math.min(MAX_VELOCITY, Math.max(0, v)));
    this.panel.showVelocity();
  }

  /** A hit at a screen point (NDC), from a mouse event at time t. */
  hitScreen(ndcX: number, ndcY: number, t: number): HitResult {
    this.raycaster.setFromCamera(new THREE.Vector2(ndcX, ndcY), this.stage.camera);
    this.paneView.group.updateMatrixWorld();
    const hit = this.raycaster.intersectObject(this.paneView.mesh, false)[0];
    if (!hit) {
      this.hud.say('missed the glass');
      return { kind: 'miss' };
    }
    const o = this.engine.room.paneOrigin;
    return this.strikeAt(hit.point.x - o[0], hit.point.y - o[1], this.params.velocity, t);
  }

  /** A strike at a pane-frame point; t is when it was asked for. */
  strikeAt(x: number, y: number, velocity: number, t = performance.now()): HitResult {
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
    if (!outcome.broke) {
      this.hud.say(`the glass held (it needed more than ${outcome.limit.toFixed(1)} m/s here)`);
      return { kind: 'held', limit: outcome.limit };
    }
    const g0 = performance.now();
    this.refreshFracture();
    const geometryMs = performance.now() - g0;
    this.pending = { t0: t, engineMs: outcome.ms, geometryMs, velocity };
    return { kind: 'broke', fragments: this.fragmentCount, loose: this.looseCount };
  }

  /** Every loose piece not yet falling falls, pushed along the view. */
  knockOut(): number {
    const dir = new THREE.Vector3();
    this.stage.camera.getWorldDirection(dir);
    const speed = 0.5 + 0.05 * this.params.velocity;
    const push: Vec3 = [dir.x * speed, dir.y * speed, dir.z * speed];
    const n = this.engine.knockOut(push);
    if (n === 0) {
      if (this.fragmentCount > 1) this.hud.say('no loose pieces left: hit the glass again');
      return 0;
    }
    const bodies = this.engine.bodies();
    this.shardsView.addNew(bodies, this.fracture);
    this.shardsView.sync(bodies);
    this.fallen = new Set(bodies.fragmentIds);
    this.paneView.update(this.fracture, this.fallen);
    this.acc = 0;
    this.stage.shadowsDirty();
    return n;
  }

  /** Takes n physics steps at once, timing each (ms); for benchmarks. */
  stepTimed(n: number): number[] {
    const times: number[] = [];
    for (let i = 0; i < n; i++) {
      const t0 = performance.now();
      this.engine.step();
      times.push(performance.now() - t0);
    }
    for (const t of times) this.stepTimes.push(t);
    this.shardsView.sync(this.engine.bodies());
    this.stage.shadowsDirty();
    return times;
  }

  /** An intact pane again. */
  reset(): void {
    this.engine.reset();
    this.shardsView.clear();
    this.fallen = new Set();
    this.pending = null;
    this.refreshFracture();
    this.stage.shadowsDirty();
  }

  /** A new pane of this size (and a room for it). Keeps the old one on error. */
  rebuild(width: number, height: number): boolean {
    let engine: Engine;
    try {
      engine = new Engine(width, height, THICKNESS);
    } catch (err) {
      this.hud.say(err instanceof Error ? err.message : String(err));
      return false;
    }
    this.detach();
    this.engine.dispose();
    this.roomView.dispose();
    this.paneView.dispose();
    this.shardsView.clear();
    this.engine = engine;
    this.roomView = buildRoom(engine.room);
    this.paneView = new PaneView(engine.room.paneOrigin, THICKNESS, this.mats);
    this.shardsView = new ShardsView(this.mats, THICKNESS);
    this.fallen = new Set();
    this.pending = null;
    this.fracture = readFracture(engine);
    this.attach();
    this.params.width = engine.width;
    this.params.height = engine.height;
    this.panel.refresh();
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
    this.stepPhysics(dt);

    const pending = this.pending;
    const r0 = performance.now();
    this.stage.render();
    if (pending) {
      this.stage.finish();
      const end = performance.now();
      this.lastStrike = {
        totalMs: end - pending.t0,
        engineMs: pending.engineMs,
        geometryMs: pending.geometryMs,
        renderMs: end - r0,
        velocity: pending.velocity,
        fragments: this.fragmentCount,
      };
      this.pending = null;
    }
    this.frameCount++;
    this.frames++;
    if (now - this.fpsTime >= 1000) {
      this.fps = (this.frames * 1000) / (now - this.fpsTime);
      if (this.fpsTime > 0) this.stage.adapt(this.fps);
      this.frames = 0;
      this.fpsTime = now;
    }
    this.hud.update({
      velocity: this.params.velocity,
      fps: this.fps,
      fragments: this.fragmentCount,
      loose: this.looseCount,
      bodies: this.shardsView.count,
      sleeping: this.shardsView.count > 0 ? this.engine.sleepingCount() : 0,
      locked: this.controls.locked,
    });
  }

  private stepPhysics(dt: number): void {
    if (this.shardsView.count === 0 || this.engine.sleepingCount() >= this.shardsView.count) {
      this.acc = 0;
      return;
    }
    this.acc = Math.min(this.acc + dt, MAX_LAG);
    let steps = 0;
    const start = performance.now();
    while (this.acc >= STEP && steps < MAX_STEPS_PER_FRAME) {
      const t0 = performance.now();
      this.engine.step();
      const t1 = performance.now();
      this.stepTimes.push(t1 - t0);
      this.acc -= STEP;
      steps++;
      if (t1 - start > stepBudgetMs(dt * 1000)) break;
    }
    if (steps > 0) {
      this.shardsView.sync(this.engine.bodies());
      this.stage.shadowsDirty();
    }
  }

  // ---- wiring ----

  private refreshFracture(): void {
    this.fracture = readFracture(this.engine);
    this.paneView.update(this.fracture, this.fallen);
  }

  private attach(): void {
    const room = this.engine.room;
    this.stage.scene.add(this.roomView.group, this.paneView.group, this.shardsView.group);
    this.paneView.update(this.fracture, this.fallen);
    this.stage.fitLights(room);
    this.colliders = colliders(room, this.paneSize);
    this.controls.setColliders(this.colliders);
    this.placeCamera();
  }

  private detach(): void {
    this.stage.scene.remove(this.roomView.group, this.paneView.group, this.shardsView.group);
  }

  /** A few steps in front of the window, looking at its centre. */
  private placeCamera(): void {
    const o = this.engine.room.paneOrigin;
    const { width, height, thickness } = this.paneSize;
    const cx = o[0] + width / 2;
    const front = o[2] + thickness / 2;
    const free = rayDistance(this.colliders, [cx, 1.2, front + 0.05], [0, 0, 1]);
    const dist = Math.max(0.6, Math.min(1.6, free - 0.6));
    this.controls.place(
      new THREE.Vector3(cx, 0, front + dist),
      new THREE.Vector3(cx, o[1] + height / 2, front),
    );
    this.controls.settle();
  }

  private bindKeys(): void {
    window.addEventListener('keydown', (e) => {
      if (isTyping(e)) return;
      if (e.code === 'Space') {
        e.preventDefault();
        if (!e.repeat) this.reset();
      } else if (e.code === 'KeyR') {
        if (!e.repeat) this.knockOut();
      } else if (e.code === 'KeyL') {
        this.controls.lock();
      } else if (e.code === 'Escape') {
        this.controls.unlock(); // browsers do it themselves; this is for the rest
      } else if (e.key === '+' || e.key === '=' || e.code === 'NumpadAdd') {
        this.setVelocity(this.params.velocity + 1);
      } else if (e.key === '-' || e.code === 'NumpadSubtract') {
        this.setVelocity(this.params.velocity - 1);
      }
    });
    this.stage.renderer.domElement.addEventListener(
      'wheel',
      (e) => {
        e.preventDefault();
        if (e.deltaY !== 0) this.setVelocity(this.params.velocity + (e.deltaY < 0 ? 1 : -1));
      },
      { passive: false },
    );
  }
}

/** The room's boxes and the glass itself, as walker colliders. */
function colliders(room: Room, pane: { width: number; height: number; thickness: number }): Aabb[] {
  const out: Aabb[] = room.boxes.map((b) => ({
    min: [b.center[0] - b.half[0], b.center[1] - b.half[1], b.center[2] - b.half[2]],
    max: [b.center[0] + b.half[0], b.center[1] + b.half[1], b.center[2] + b.half[2]],
  }));
  const o = room.paneOrigin;
  out.push({
    min: [o[0], o[1], o[2] - pane.thickness / 2],
    max: [o[0] + pane.width, o[1] + pane.height, o[2] + pane.thickness / 2],
  });
  return out;
}
