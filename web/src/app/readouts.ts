// The simulator's state as the HUD, the debug view and the tests read it:
// counts, the pane's screen geometry, the bodies' places. Read only,
// except that readouts of solids finish a pending mesh build first.

import * as THREE from 'three';
import type { GlassKind, Room } from '../engine';
import type { AppCore } from './core';
import type { FrameLoop } from './frameLoop';
import type { PaneMesh } from './paneMesh';

/** Velocity range of the panel and keys, m/s, by glass. */
export function maxVelocity(glass: GlassKind): number {
  // Tempered glass is about 4.5 times as strong (a mean limit near 45 m/s
  // at the centre, some seeds above 55): 40 m/s would rarely break it.
  return glass === 'tempered' ? 120 : 40;
}

export class Readouts {
  constructor(
    private readonly core: AppCore,
    private readonly mesh: PaneMesh,
    private readonly loop: FrameLoop,
  ) {}

  /** Frames (of the loop) per second over the last full second. */
  get fps(): number {
    return this.loop.rates.fps;
  }

  /** Full renders per second over the last full second (0 while the view is still). */
  get renderFps(): number {
    return this.loop.rates.renderFps;
  }

  /** Frames of the loop so far. */
  get frameCount(): number {
    return this.loop.rates.frameCount;
  }

  /** Duration of the recent physics steps, ms. */
  get stepTimes(): AppCore['clock']['stepTimes'] {
    return this.core.clock.stepTimes;
  }

  get room(): Room {
    return this.core.scene.engine.room;
  }

  get glass(): GlassKind {
    return this.core.scene.engine.glass;
  }

  get maxVelocity(): number {
    return maxVelocity(this.glass);
  }

  get paneSize(): { width: number; height: number; thickness: number } {
    return this.core.scene.size;
  }

  /** Fragments still in the pane (held or loose), from the engine. */
  get fragmentCount(): number {
    return this.core.scene.engine.fragmentCount();
  }

  get looseCount(): number {
    return this.core.scene.engine.looseCount();
  }

  get bodyCount(): number {
    return this.core.scene.engine.bodyCount();
  }

  get sleepingCount(): number {
    return this.core.scene.engine.sleepingCount();
  }

  get strikeCount(): number {
    return this.core.scene.engine.strikeCount();
  }

  /** Pieces that left the pane: bodies, plus tempered dice falling without physics. */
  get fallenCount(): number {
    return this.core.scene.engine.fallenIds().length;
  }

  /** Tempered dice falling (or lying) without physics bodies. */
  get debrisCount(): number {
    return this.core.scene.debris.count;
  }

  /** Fragments in the pane's merged mesh (lags the engine while a build runs). */
  get meshFragments(): number {
    return this.core.scene.paneView.fragmentsShown;
  }

  get crackSegments(): number {
    return this.core.scene.paneView.crackSegmentCount();
  }

  /** True while the merged pane mesh is behind the engine. */
  get building(): boolean {
    return this.mesh.pending;
  }

  /** Centre of mass (pane frame x, y) of every loose piece still in place. */
  looseCenters(): [number, number][] {
    this.mesh.finish();
    const { engine, cache } = this.core.scene;
    const loose = engine.fragmentLoose();
    const ids = engine.fragmentIds();
    const out: [number, number][] = [];
    for (let i = 0; i < ids.length; i++) {
      if (!loose[i]) continue;
      const c = cache.get(ids[i])?.mesh.center;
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
    this.mesh.finish();
    const { engine, paneView } = this.core.scene;
    const pos = paneView.mesh.geometry.getAttribute('position');
    const glass: number[] = [];
    for (let i = 0; pos && i < pos.count; i++) glass.push(pos.getX(i), pos.getY(i));
    return { outline: [...engine.outline()], cracks: [...engine.cracks()], glass };
  }

  /** Fragment id of each physics body, in the order they started to fall. */
  bodyIds(): number[] {
    return [...this.core.scene.engine.bodies().fragmentIds];
  }

  /** World y of each body's centre of mass. */
  bodyHeights(): number[] {
    return this.core.scene.shardsView.heights();
  }

  /** World centre of mass of each body, from the transforms the meshes are drawn with. */
  bodyCenters(): [number, number, number][] {
    return this.core.scene.shardsView.centers();
  }

  /** Lowest world y of each body's mesh. */
  bodyBottoms(): number[] {
    return this.core.scene.shardsView.bottoms();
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
    const o = this.room.paneOrigin;
    const stage = this.core.stage;
    const p = new THREE.Vector3(o[0] + x, o[1] + y, o[2] + z).project(stage.camera);
    const r = stage.renderer.domElement.getBoundingClientRect();
    return { x: r.left + ((p.x + 1) / 2) * r.width, y: r.top + ((1 - p.y) / 2) * r.height };
  }

  get glassVisible(): boolean {
    return this.core.scene.paneView.group.visible;
  }

  /** Crushed spots on the pane. */
  get impactCount(): number {
    return this.core.scene.paneView.impactCount;
  }

  /** Radius of each crushed spot on the pane, metres, oldest first. */
  impactRadii(): number[] {
    return this.core.scene.paneView.impactRadii();
  }

  fingerprint(): string {
    return this.core.scene.engine.fingerprint();
  }
}
