// A user's TypeScript over splitter-glass/rapier (type-checked with
// tsc --strict against the installed package, then run by rapier.test.mjs).
import RAPIER from '@dimforge/rapier3d-compat';
import * as THREE from 'three';
import { GlassPane } from 'splitter-glass/three';
import { RapierGlass, shardBodyDesc, shardColliderDescs, COLLIDER_INSET } from 'splitter-glass/rapier';
import type { Impact, RapierGlassOptions, ShardBody, PaneFramePose, ColliderOptions } from 'splitter-glass/rapier';
import type { StrikeReport } from 'splitter-glass';

export async function run(): Promise<{ broke: boolean; bodies: number; lowest: number; descs: number; parts: number }> {
  await RAPIER.init();
  const world = new RAPIER.World({ x: 0, y: -9.81, z: 0 });
  world.createCollider(RAPIER.ColliderDesc.cuboid(50, 0.05, 50).setTranslation(0, -0.05, 0));
  const scene = new THREE.Scene();
  const glass = new GlassPane({ width: 1.0, height: 0.8, glass: 'annealed' });
  glass.position.set(0, 0.9, 0);
  glass.rotation.set(-0.4, 0.6, 0);
  scene.add(glass);
  const options: RapierGlassOptions = { inset: COLLIDER_INSET, releaseSpeed: 1 };
  const physics = new RapierGlass(RAPIER, world, glass, options);
  scene.add(physics.shards);
  const point = glass.frame.localToWorld(new THREE.Vector3(0.5, 0.45, glass.thickness / 2));
  const report: StrikeReport = physics.hit(point, 25, { seed: 3 });
  const impact: Impact = { point, velocity: 0 };
  physics.release(impact); // nothing new: every piece already fell
  for (let step = 0; step < 240; step++) {
    world.step();
    physics.update();
  }
  const bodies: readonly ShardBody[] = physics.bodies;
  const lowest = Math.min(...bodies.map((b: ShardBody) => b.body.worldCom().y));
  // The descriptions alone, for a world of one's own.
  const shards = glass.pane.fallen();
  const pose: PaneFramePose = { position: { x: 0, y: 2, z: 0 }, rotation: { x: 0, y: 0, z: 0, w: 1 } };
  const colliderOptions: ColliderOptions = { inset: 0, friction: 0.5, restitution: 0.1 };
  const desc: RAPIER.RigidBodyDesc = shardBodyDesc(RAPIER, shards, 0, pose);
  const descs: RAPIER.ColliderDesc[] = shardColliderDescs(RAPIER, shards, 0, glass.thickness, colliderOptions);
  world.createRigidBody(desc);
  const parts = shards.convexParts(0).length;
  physics.dispose();
  glass.dispose();
  return { broke: report.broke, bodies: bodies.length, lowest, descs: descs.length, parts };
}
