// A user's TypeScript over splitter-glass/three (type-checked with
// tsc --strict against the installed package, then run by three.test.mjs).
import * as THREE from 'three';
import { GlassPane, defaultMaterials, glassMaterials, studioEnvironment, crackUniforms, FACE_GROUP, EDGE_GROUP } from 'splitter-glass/three';
import type { DefaultMaterials, GlassMaterials, GlassMaterialSet, GlassPaneEventMap, GlassPaneOptions, HitOptions, Tier } from 'splitter-glass/three';
import type { StrikeReport } from 'splitter-glass';

export function run(): { report: StrikeReport; breaks: number; loose: number; groups: number[]; disposed: boolean } {
  const scene = new THREE.Scene();
  const materials: DefaultMaterials = defaultMaterials({ thickness: 0.005, tier: 'high' });
  const mine: Partial<GlassMaterials> = { crack: materials.crack, shardFace: materials.shardFace };
  const tier: Tier = 'fast';
  const set: GlassMaterialSet = glassMaterials(tier, 0.005);
  set.setTier('high');
  const environment: THREE.Texture = studioEnvironment();
  set.setEnvironment(environment);
  const uniforms = crackUniforms();
  uniforms.time.value = 0;
  const options: GlassPaneOptions = { width: 1, height: 0.8, thickness: 0.005, glass: 'annealed', materials: mine, environment, tier };
  const glass = new GlassPane(options);
  glass.position.set(0.5, 1.2, -2);
  glass.rotation.set(0.2, 0.9, -0.1);
  scene.add(glass);
  let breaks = 0;
  let loose = 0;
  glass.addEventListener('break', (e: GlassPaneEventMap['break']) => {
    breaks += e.report.broke ? 1 : 0;
  });
  glass.addEventListener('shardsloose', (e) => {
    loose = e.count;
  });
  scene.updateMatrixWorld(true);
  const target = glass.frame.localToWorld(new THREE.Vector3(0.4, 0.5, glass.thickness / 2));
  const from = target.clone().add(new THREE.Vector3(0, 0, 1).applyQuaternion(glass.quaternion));
  const ray = new THREE.Raycaster(from, target.clone().sub(from).normalize());
  const [first] = ray.intersectObject(glass, true);
  if (first === undefined) throw new Error('the ray misses the pane');
  const hitOptions: HitOptions & { ray: THREE.Ray } = { seed: 4, ray: ray.ray };
  const report: StrikeReport = glass.hitIntersection(first, 60, hitOptions);
  const groups = glass.glass.geometry.groups.map((g) => g.materialIndex ?? -1);
  if (groups[0] !== FACE_GROUP || groups[1] !== EDGE_GROUP) throw new Error('groups');
  glass.dispose();
  materials.dispose();
  set.dispose();
  environment.dispose();
  let disposed = false;
  try {
    void glass.pane.width;
  } catch {
    disposed = true;
  }
  return { report, breaks, loose, groups, disposed };
}
