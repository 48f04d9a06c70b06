// One pane and what is drawn of it: the engine (pane and physics) and the
// views made for it (room, pane, falling shards, tempered debris, the
// shard cache). Made, put on stage and torn down together, so that a
// size or glass change swaps them as one.

import type * as THREE from 'three';
import { Engine, type GlassKind, type Release, type ShapeName } from '../engine';
import { crackLook, type BreakFx } from '../fx';
import { DebrisView } from '../scene/debris';
import { PaneView } from '../scene/glass';
import { buildRoom, type RoomView } from '../scene/room';
import { ShardCache } from '../scene/shardCache';
import { ShardsView } from '../scene/shards';
import type { Stage } from '../scene/stage';

/** What a pane is made of: size (m), glass, shape, and when pieces fall. */
export interface PaneSpec {
  width: number;
  height: number;
  thickness: number;
  glass: GlassKind;
  shape: ShapeName;
  release: Release;
}

export class PaneScene {
  readonly roomView: RoomView;
  readonly paneView: PaneView;
  readonly shardsView: ShardsView;
  readonly debris: DebrisView;
  readonly cache = new ShardCache();

  /** The views of `engine`, drawn with `fx`'s materials (not yet on stage). */
  constructor(
    readonly engine: Engine,
    fx: BreakFx,
    hideGlass: boolean,
  ) {
    const room = engine.room;
    this.roomView = buildRoom(room);
    this.paneView = new PaneView(room.paneOrigin, engine.width, engine.height, engine.thickness, engine.outline(), fx.mats, crackLook(engine.glass), fx.uniforms);
    this.paneView.group.visible = !hideGlass;
    this.shardsView = new ShardsView(fx.mats, engine.thickness, fx.uniforms);
    this.debris = new DebrisView(fx.mats, room);
  }

  /** A new engine for `spec`, with its views; throws the engine's message. */
  static make(spec: PaneSpec, fx: BreakFx, hideGlass: boolean): PaneScene {
    const engine = new Engine(spec.width, spec.height, spec.thickness, spec.glass, spec.release, spec.shape);
    return new PaneScene(engine, fx, hideGlass);
  }

  /** The pane's size, metres. */
  get size(): { width: number; height: number; thickness: number } {
    const e = this.engine;
    return { width: e.width, height: e.height, thickness: e.thickness };
  }

  /** The groups that carry glass (shadows and reflections follow them). */
  get glassGroups(): THREE.Object3D[] {
    return [this.paneView.group, this.shardsView.group, this.debris.object];
  }

  /** Puts every view into the stage's scene. */
  show(stage: Stage): void {
    stage.scene.add(this.roomView.group, this.paneView.group, this.shardsView.group, this.debris.object);
  }

  /** Takes the views off the stage and frees them, the engine's memory too. */
  dispose(stage: Stage, fx: BreakFx): void {
    stage.scene.remove(this.roomView.group, this.paneView.group, this.shardsView.group, this.debris.object);
    this.engine.dispose();
    this.roomView.dispose();
    fx.reset(this.paneView);
    this.paneView.dispose();
    this.shardsView.dispose();
    this.debris.dispose();
    this.cache.clear();
  }

  /** Back to the intact pane: no bodies, no debris, no cached solids. */
  clear(fx: BreakFx): void {
    this.engine.reset();
    this.shardsView.clear();
    this.debris.clear();
    this.cache.clear();
    fx.reset(this.paneView);
    this.paneView.setCracks(new Float32Array(0));
  }
}
