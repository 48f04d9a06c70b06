// `window.splitterDebug`: a read-only view of the simulator for tests and
// curious users. State getters, screen geometry of the pane, and a few
// hooks (aim the camera, a physics benchmark, parse an exported .glb).

import type { App, LastHit, StrikeTiming } from './app';
import { renderBreak, renderImpacts, type Rendered } from './audio/offline';
import { benchPhysics, type BenchOptions, type BenchResult } from './bench';
import { isGlassKind, probeStrike } from './engine';
import { FILL_STRIDE } from './scene/room';
import type { RenderInfo } from './scene/stage';

export interface GlbSummary {
  nodeCount: number;
  nodeNames: string[];
  meshCount: number;
}

export interface SplitterDebug {
  readonly ready: boolean;
  readonly error: string | null;
  readonly fragments: number;
  readonly loose: number;
  readonly bodies: number;
  readonly sleeping: number;
  readonly strikes: number;
  /** When freed pieces leave the pane: "onStrike" or "onKnockOut" (the panel's "loose pieces"). */
  readonly release: string;
  /** Pieces knocked out of the pane so far (bodies and tempered dice). */
  readonly fallen: number;
  /** Tempered dice falling without physics bodies. */
  readonly debris: number;
  readonly velocity: number;
  readonly maxVelocity: number;
  readonly glass: string;
  /** The pane's shape (rectangle, circle, …). */
  readonly shape: string;
  /** Triangles of the room's fill around a shaped pane (its frame and the wall; 0 for a rectangle). */
  readonly fillTriangles: number;
  /** The room's fill, 8 numbers per triangle (`Room.fill`). */
  roomFill(): number[];
  /** Pane frame: outline, crack segments, the glass mesh's vertices (x, y each). */
  shapeGeometry(): { outline: number[]; cracks: number[]; glass: number[] };
  /** Fragments in the pane's merged mesh (catches up with `fragments` a frame or more after a strike). */
  readonly meshFragments: number;
  /** True while the merged pane mesh is being rebuilt after a strike. */
  readonly building: boolean;
  /** Crack segments given to the pane's lines. */
  readonly crackSegments: number;
  /** What the last strike landed on, where (pane frame) and how hard. */
  readonly lastHit: LastHit | null;
  /** Frames of the loop per second (the view is only redrawn when it changed). */
  readonly fps: number;
  /** Full renders per second (0 while nothing moves). */
  readonly renderFps: number;
  /** Frames of the loop so far. */
  readonly frames: number;
  /** Full renders so far. */
  readonly renders: number;
  readonly locked: boolean;
  /** Internal resolution relative to the CSS size (dynamic in software GL). */
  readonly renderScale: number;
  /** The WebGL renderer's name (e.g. SwiftShader). */
  readonly renderer: string;
  /** Median of the recent physics steps, ms (NaN before any). */
  readonly stepMs: number;
  /** Click to cracks rendered for the last strike that broke, ms (see lastStrike for the split). */
  readonly lastStrikeMs: number;
  readonly lastStrike: StrikeTiming | null;
  readonly pane: { width: number; height: number; thickness: number };
  readonly paneOrigin: [number, number, number];
  readonly camera: { position: [number, number, number]; yaw: number; pitch: number };
  /** Pane-frame centre (x, y) of every loose piece still in place. */
  looseCenters(): [number, number][];
  /** Fragment id of each physics body, in the order they started to fall. */
  bodyIds(): number[];
  bodyHeights(): number[];
  /** World position of each body's centre of mass, as drawn (x, y, z). */
  bodyCenters(): [number, number, number][];
  bodyBottoms(): number[];
  paneRegion(): { x: number; y: number; width: number; height: number };
  /** CSS-pixel position of a pane-frame point (z: the front face when omitted). */
  screenOf(x: number, y: number, z?: number): { x: number; y: number };
  aim(x: number, y: number): void;
  fingerprint(): string;
  benchPhysics(opts?: BenchOptions): BenchResult;
  /** Runs n physics steps at once (ms per step returned), e.g. for screenshots. */
  advance(steps: number): number[];
  parseGlb(bytes: ArrayLike<number>): Promise<GlbSummary>;
  /** Draw calls and triangles of the last full render (all passes). */
  readonly renderInfo: RenderInfo;
  /**
   * Draw calls one full render makes for the objects under the scene
   * object named `name` (e.g. "pane", "shards", "debris"), shadow and
   * transmission passes included.
   */
  drawCalls(name: string): Promise<number>;
  /** The glass's quality tier, and a switch. */
  readonly quality: string;
  setQuality(tier: 'high' | 'fast'): void;
  /** Shows or hides the glass (as ?glass=0 does at load). */
  showGlass(on: boolean): void;
  readonly glassVisible: boolean;
  /** Stands at `eye` (world, eye height included) looking at `at`. */
  look(eye: [number, number, number], at: [number, number, number]): void;
  /** Crushed impact spots on the pane. */
  readonly impacts: number;
  /** Radius of each crushed spot on the pane, metres, oldest first. */
  impactRadii(): number[];
  /** The slow-motion replay: playing, the break's clock and length (s), the strike. */
  readonly replay: { active: boolean; clock: number; duration: number; strike: number; enabled: boolean; slowdown: number };
  /** Shows the last break at this fraction of its length, paused. */
  replayAt(fraction: number): void;
  /** Sound: its state and how many sounds were started. */
  readonly audio: { state: string; played: number; volume: number; muted: boolean };
  /** Renders offline the sound of a strike at the centre of a default pane of `glass` (engine outcome, seed). */
  renderBreakSound(opts: { glass?: string; velocity: number; seed?: number }): Promise<Rendered & { energy: number; pieces: number }>;
  /** Renders offline the sounds the impact adapter makes of these contact events (4 numbers each). */
  renderImpactSound(groups: number[]): Promise<Rendered>;
}

declare global {
  interface Window {
    splitterDebug: SplitterDebug;
  }
}

async function parseGlb(bytes: ArrayLike<number>): Promise<GlbSummary> {
  const { GLTFLoader } = await import('three/addons/loaders/GLTFLoader.js');
  const data = Uint8Array.from(bytes);
  const gltf = await new GLTFLoader().parseAsync(data.buffer, '');
  const json = gltf.parser.json as { nodes?: { name?: string }[] };
  let meshCount = 0;
  gltf.scene.traverse((o) => {
    if ((o as { isMesh?: boolean }).isMesh) meshCount++;
  });
  return {
    nodeCount: json.nodes?.length ?? 0,
    nodeNames: (json.nodes ?? []).map((n) => n.name ?? ''),
    meshCount,
  };
}

export function installDebug(getApp: () => App | null, getError: () => string | null): void {
  const need = (): App => {
    const app = getApp();
    if (!app) throw new Error('splitter is not ready');
    return app;
  };
  const num = (f: (a: App) => number): number => {
    const app = getApp();
    return app ? f(app) : 0;
  };
  const api: SplitterDebug = {
    get ready() {
      return getApp() !== null && (getApp()?.read.frameCount ?? 0) > 0;
    },
    get error() {
      return getError();
    },
    get fragments() {
      return num((a) => a.read.fragmentCount);
    },
    get loose() {
      return num((a) => a.read.looseCount);
    },
    get bodies() {
      return num((a) => a.read.bodyCount);
    },
    get sleeping() {
      return num((a) => a.read.sleepingCount);
    },
    get strikes() {
      return num((a) => a.read.strikeCount);
    },
    get release() {
      return getApp()?.params.release ?? '';
    },
    get fallen() {
      return num((a) => a.read.fallenCount);
    },
    get debris() {
      return num((a) => a.read.debrisCount);
    },
    get velocity() {
      return num((a) => a.params.velocity);
    },
    get maxVelocity() {
      return num((a) => a.read.maxVelocity);
    },
    get glass() {
      return getApp()?.read.glass ?? '';
    },
    get shape() {
      return getApp()?.params.shape ?? '';
    },
    get fillTriangles() {
      return num((a) => a.read.room.fill.length / FILL_STRIDE);
    },
    get meshFragments() {
      return num((a) => a.read.meshFragments);
    },
    get building() {
      return getApp()?.read.building ?? false;
    },
    get crackSegments() {
      return num((a) => a.read.crackSegments);
    },
    get lastHit() {
      const h = getApp()?.lastHit;
      return h ? { ...h } : null;
    },
    get fps() {
      return num((a) => a.read.fps);
    },
    get renderFps() {
      return num((a) => a.read.renderFps);
    },
    get frames() {
      return num((a) => a.read.frameCount);
    },
    get renders() {
      return num((a) => a.stage.renders);
    },
    get locked() {
      return getApp()?.controls.locked ?? false;
    },
    get renderScale() {
      return num((a) => a.stage.renderScale);
    },
    get renderer() {
      return getApp()?.stage.quality.renderer ?? '';
    },
    get stepMs() {
      return getApp()?.read.stepTimes.median() ?? NaN;
    },
    get lastStrikeMs() {
      return getApp()?.lastStrike?.totalMs ?? NaN;
    },
    get lastStrike() {
      const s = getApp()?.lastStrike;
      return s ? { ...s } : null;
    },
    get pane() {
      return { ...need().read.paneSize };
    },
    get paneOrigin() {
      const o = need().read.room.paneOrigin;
      return [o[0], o[1], o[2]] as [number, number, number];
    },
    get camera() {
      const app = need();
      const p = app.stage.camera.position;
      return { position: [p.x, p.y, p.z] as [number, number, number], yaw: app.controls.yaw, pitch: app.controls.pitch };
    },
    looseCenters: () => need().read.looseCenters(),
    roomFill: () => [...need().read.room.fill],
    shapeGeometry: () => need().read.shapeGeometry(),
    bodyIds: () => need().read.bodyIds(),
    bodyHeights: () => need().read.bodyHeights(),
    bodyCenters: () => need().read.bodyCenters(),
    bodyBottoms: () => need().read.bodyBottoms(),
    paneRegion: () => need().read.paneRegion(),
    screenOf: (x, y, z) => need().read.screenOf(x, y, z),
    aim: (x, y) => need().aim(x, y),
    fingerprint: () => need().read.fingerprint(),
    benchPhysics: (opts) => benchPhysics(need(), opts),
    advance: (steps) => need().stepTimed(Math.max(0, Math.min(6000, Math.floor(steps)))),
    parseGlb,
    get renderInfo() {
      return { ...need().stage.lastRender };
    },
    drawCalls: async (name) => {
      const app = need();
      const root = app.stage.scene.getObjectByName(name);
      if (!root) return 0;
      let calls = 0;
      const restore: (() => void)[] = [];
      root.traverse((o) => {
        const { onBeforeRender, onBeforeShadow } = o;
        o.onBeforeRender = (...a) => {
          calls++;
          onBeforeRender.apply(o, a);
        };
        o.onBeforeShadow = (...a) => {
          calls++;
          onBeforeShadow.apply(o, a);
        };
        restore.push(() => {
          o.onBeforeRender = onBeforeRender;
          o.onBeforeShadow = onBeforeShadow;
        });
      });
      const renders = app.stage.renders;
      app.stage.shadowsDirty();
      try {
        while (app.stage.renders === renders) await new Promise((r) => requestAnimationFrame(r));
      } finally {
        restore.forEach((f) => f());
      }
      return calls;
    },
    get quality() {
      return getApp()?.fx.tier ?? '';
    },
    setQuality: (tier) => need().fx.setTier(tier === 'fast' ? 'fast' : 'high'),
    showGlass: (on) => need().setGlassVisible(on),
    get glassVisible() {
      return getApp()?.read.glassVisible ?? false;
    },
    look: (eye, at) => need().lookFrom(eye, at),
    get impacts() {
      return num((a) => a.read.impactCount);
    },
    impactRadii: () => getApp()?.read.impactRadii() ?? [],
    get replay() {
      const r = need().fx.replay;
      return { active: r.active, ...r.position, strike: r.lastStrike, enabled: r.enabled, slowdown: r.slowdown };
    },
    replayAt: (fraction) => {
      const app = need();
      app.fx.replay.seek(fraction);
      app.stage.invalidate();
    },
    get audio() {
      const a = need().fx.audio;
      return { state: a.state, played: a.played, volume: a.volume, muted: a.muted };
    },
    renderBreakSound: async ({ glass = 'annealed', velocity, seed = 1 }) => {
      const kind = isGlassKind(glass) ? glass : 'annealed';
      const probe = probeStrike(kind, velocity, seed);
      const energy = probe.broke ? probe.energy : 0;
      const rendered = await renderBreak({ glass: kind, energy, pieces: probe.broke ? probe.fragments : 0 }, 2.5, seed);
      return { ...rendered, energy, pieces: probe.fragments };
    },
    renderImpactSound: (groups) => renderImpacts(Float32Array.from(groups)),
  };
  Object.defineProperty(window, 'splitterDebug', { value: Object.freeze(api), writable: false, configurable: false });
}
