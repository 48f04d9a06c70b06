// Renderer, scene, camera and lights. Light is a soft hemisphere (sky and
// floor bounce), a warm directional "sun" through the window side with a
// modest shadow map (redrawn only when something moves), and the room
// itself as the environment the glass reflects (environment.ts, captured
// once per room).

import * as THREE from 'three';
import type { Room } from '../engine';
import type { Quality } from '../quality';
import { RoomReflections } from './environment';
import type { Tier } from './glassMaterials';
import { roomBounds } from './room';

/** Draw calls and triangles of a full render (every pass: shadows, transmission). */
export interface RenderInfo {
  calls: number;
  triangles: number;
}

export class Stage {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(62, 1, 0.02, 60);
  private readonly sun = new THREE.DirectionalLight(0xfff1dc, 2.2);
  private readonly reflections: RoomReflections;
  private scale: number;
  /** What the last full render drew. */
  readonly lastRender: RenderInfo = { calls: 0, triangles: 0 };
  /** Something other than the camera changed since the last render. */
  private dirty = true;
  private readonly lastView = new THREE.Matrix4();
  private readonly lastProjection = new THREE.Matrix4();
  /** Full renders so far. */
  renders = 0;
  /** One fence per full render the GPU may still be drawing (WebGL 2), oldest first. */
  private readonly inFlight: WebGLSync[] = [];

  constructor(
    canvas: HTMLCanvasElement,
    readonly quality: Quality,
  ) {
    // A stencil buffer: the pane's cracks are drawn only over its glass.
    // The drawing buffer is preserved so that a strike can draw its cracks
    // over the last frame at once (`overlay`) instead of a whole new frame.
    this.renderer = new THREE.WebGLRenderer({
      canvas,
      antialias: quality.antialias,
      stencil: true,
      preserveDrawingBuffer: true,
      powerPreference: 'high-performance',
    });
    this.scale = quality.renderScale;
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 1.5) * this.scale);
    this.renderer.toneMapping = THREE.ACESFilmicToneMapping;
    this.renderer.toneMappingExposure = 1.0;
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    this.renderer.shadowMap.autoUpdate = false;
    this.scene.background = new THREE.Color(0x9fb4c8);

    this.reflections = new RoomReflections(this.renderer);
    this.setTier(quality.tier);

    this.scene.add(new THREE.HemisphereLight(0xe4ecff, 0x5a4a3a, 1.1));
    this.sun.castShadow = quality.shadows;
    this.sun.shadow.mapSize.set(1024, 1024);
    this.sun.shadow.bias = -0.0005;
    this.sun.shadow.normalBias = 0.02;
    this.scene.add(this.sun, this.sun.target);
    this.resize();
  }

  /**
   * The room as the glass's environment, seen from in front of the pane
   * (the glass and `hide` left out).
   */
  captureRoom(room: Room, pane: { width: number; height: number }, hide: readonly THREE.Object3D[]): THREE.Texture {
    const o = room.paneOrigin;
    const at = new THREE.Vector3(o[0] + pane.width / 2, o[1] + pane.height / 2, o[2] + 0.4);
    const map = this.reflections.capture(this.scene, at, hide);
    this.dirty = true;
    return map;
  }

  /** The tier's renderer settings. */
  setTier(tier: Tier): void {
    this.renderer.transmissionResolutionScale = 1;
    this.scene.environmentIntensity = tier === 'high' ? 1 : 0.9;
    this.dirty = true;
  }

  /** Direction towards the sun (world). */
  sunDirection(out: THREE.Vector3): THREE.Vector3 {
    return out.copy(this.sun.position).sub(this.sun.target.position).normalize();
  }

  /** Aims the sun and its shadow camera over the room. */
  fitLights(room: Room): void {
    const { min, max } = roomBounds(room);
    const c = new THREE.Vector3((min[0] + max[0]) / 2, 0, (min[2] + max[2]) / 2);
    const span = Math.max(max[0] - min[0], max[2] - min[2]);
    this.sun.position.set(c.x + span * 0.35, max[1] + span * 0.6, c.z + span * 0.5);
    this.sun.target.position.copy(c);
    this.sun.target.updateMatrixWorld();
    const cam = this.sun.shadow.camera;
    const r = span * 0.75;
    cam.left = -r;
    cam.right = r;
    cam.top = r;
    cam.bottom = -r;
    cam.near = 0.1;
    cam.far = span * 3 + max[1] * 2;
    cam.updateProjectionMatrix();
    this.shadowsDirty();
  }

  set shadows(on: boolean) {
    this.sun.castShadow = on;
    this.shadowsDirty();
  }

  get shadows(): boolean {
    return this.sun.castShadow;
  }

  shadowsDirty(): void {
    this.renderer.shadowMap.needsUpdate = true;
    this.dirty = true;
  }

  /** The next frame must be drawn (the scene changed). */
  invalidate(): void {
    this.dirty = true;
  }

  /** Current internal resolution relative to the CSS size. */
  get renderScale(): number {
    return this.scale;
  }

  /**
   * Dynamic resolution: with an adaptive quality, a slow second (< 15 fps)
   * lowers the render scale, a fast one (> 40 fps) raises it back.
   */
  adapt(fps: number): void {
    if (!this.quality.adaptive) return;
    let s = this.scale;
    if (fps < 15) s = Math.max(0.35, s * 0.85);
    else if (fps > 40) s = Math.min(this.quality.renderScale, s * 1.1);
    if (Math.abs(s - this.scale) < 1e-3) return;
    this.scale = s;
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 1.5) * s);
    this.resize();
  }

  resize(): void {
    const w = window.innerWidth;
    const h = window.innerHeight;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / Math.max(1, h);
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  /**
   * Renders only when the scene changed or the camera moved since the last
   * render: a still view costs nothing, so the GPU (software GL: ~100 ms a
   * frame) is idle when a click comes. 'still': nothing to draw; 'waiting':
   * a frame is due but the GPU is still on the last `maxInFlight`; 'drawn'.
   */
  renderIfNeeded(maxInFlight = 1): 'still' | 'waiting' | 'drawn' {
    this.camera.updateMatrixWorld();
    if (!this.dirty && this.lastView.equals(this.camera.matrixWorld) && this.lastProjection.equals(this.camera.projectionMatrix)) {
      return 'still';
    }
    if (this.framesInFlight() >= maxInFlight) return 'waiting';
    this.render();
    return 'drawn';
  }

  /**
   * Full frames the GPU is still drawing. The loop keeps this at one while
   * only the view moves: with software GL a queue of frames builds up
   * otherwise, and a click's cracks (like every input) wait behind it.
   * (A fence's status only changes between tasks, so a loop whose frames
   * are long anyway, e.g. busy with physics, allows two.)
   */
  private framesInFlight(): number {
    const gl = this.renderer.getContext();
    if (!(gl instanceof WebGL2RenderingContext)) return 0;
    while (this.inFlight.length > 0) {
      const sync = this.inFlight[0];
      if (gl.getSyncParameter(sync, gl.SYNC_STATUS) !== gl.SIGNALED) break;
      gl.deleteSync(sync);
      this.inFlight.shift();
    }
    return this.inFlight.length;
  }

  render(): void {
    this.renderer.render(this.scene, this.camera);
    this.lastRender.calls = this.renderer.info.render.calls;
    this.lastRender.triangles = this.renderer.info.render.triangles;
    this.dirty = false;
    this.lastView.copy(this.camera.matrixWorld);
    this.lastProjection.copy(this.camera.projectionMatrix);
    this.renders++;
    const gl = this.renderer.getContext();
    if (gl instanceof WebGL2RenderingContext && this.inFlight.length < 4) {
      const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
      if (sync) this.inFlight.push(sync);
      gl.flush();
    }
  }

  /**
   * Draws `object` (and its children) over the last frame, keeping its
   * colour, depth and stencil: a few draw calls instead of the whole room
   * (a full frame costs ~100 ms in software GL). The next frame redraws
   * everything.
   */
  overlay(object: THREE.Object3D): void {
    const r = this.renderer;
    const autoClear = r.autoClear;
    const shadows = r.shadowMap.needsUpdate;
    r.autoClear = false;
    r.shadowMap.needsUpdate = false;
    try {
      r.render(object, this.camera);
    } finally {
      r.autoClear = autoClear;
      r.shadowMap.needsUpdate = shadows;
    }
  }

  dispose(): void {
    this.reflections.dispose();
    this.renderer.dispose();
  }
}
