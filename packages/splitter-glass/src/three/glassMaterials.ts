// The glass as a set of three.js physical materials, shared by the held
// pane and every falling piece, switchable between quality tiers in place.
// The pane's own materials mark the stencil where its glass is (its cracks
// are drawn there only); falling pieces clear it where they pass in front,
// and are double-sided so that three's transmission pass draws them into
// what the pane shows behind it.
import * as THREE from 'three';
import { glassLook, type Tier } from './glassLook.js';
import { glassTraces } from './glassTraces.js';
import { slabPath } from './slabPath.js';
import { GLASS_STENCIL, markStencil } from './stencil.js';

/** A set of glass materials that follow one quality tier and environment. */
export interface GlassMaterialSet {
  /** Front and back faces of falling pieces (double-sided, clears the stencil). */
  face: THREE.MeshPhysicalMaterial;
  /** Broken side walls of falling pieces: the green edges of soda-lime glass. */
  edge: THREE.MeshPhysicalMaterial;
  /** [face, edge], indexed by the geometry groups (FACE_GROUP, EDGE_GROUP). */
  pair: THREE.Material[];
  /** The pane's own [face, edge]: front side only, marking the stencil. */
  panePair: THREE.Material[];
  /** The traces texture on the faces, or null (no DOM canvas: clean glass). */
  readonly traces: THREE.Texture | null;
  readonly tier: Tier;
  /** Switches every material to a quality tier (in place: meshes keep them). */
  setTier(tier: Tier): void;
  /**
   * A new material like `face` or `edge` that follows the tier too, for
   * views that change its shader (e.g. pieces moved on the GPU); freed by
   * `dispose()`.
   */
  derive(kind: 'face' | 'edge'): THREE.MeshPhysicalMaterial;
  /** The pane's size, metres (face UVs run 0–1 across it; the traces keep their size). */
  setPaneSize(width: number, height: number): void;
  /** What the glass reflects (an environment map, or null: the scene's `environment`). */
  setEnvironment(map: THREE.Texture | null): void;
  /** Frees every material and the traces texture. */
  dispose(): void;
}

type Kind = 'face' | 'edge';

/** The materials of glass `thickness` metres thick, in quality `tier`. */
export function glassMaterials(tier: Tier, thickness: number): GlassMaterialSet {
  const traces = glassTraces();
  const make = (name: string, side: THREE.Side, stencilRef: number): THREE.MeshPhysicalMaterial => {
    const m = new THREE.MeshPhysicalMaterial({ name, metalness: 0, side });
    markStencil(m, stencilRef);
    slabPath(m);
    return m;
  };
  const face = make('glass-face', THREE.DoubleSide, 0);
  const edge = make('glass-edge', THREE.DoubleSide, 0);
  const paneFace = make('pane-face', THREE.FrontSide, GLASS_STENCIL);
  const paneEdge = make('pane-edge', THREE.FrontSide, GLASS_STENCIL);
  const all: [THREE.MeshPhysicalMaterial, Kind][] = [
    [face, 'face'],
    [paneFace, 'face'],
    [edge, 'edge'],
    [paneEdge, 'edge'],
  ];
  let environment: THREE.Texture | null = null;
  let current: Tier = tier;
  const apply = (t: Tier): void => {
    const look = glassLook(t, thickness, traces);
    for (const [m, kind] of all) {
      m.setValues(look[kind]);
      m.needsUpdate = true;
    }
    current = t;
  };
  apply(tier);
  return {
    face,
    edge,
    pair: [face, edge],
    panePair: [paneFace, paneEdge],
    traces,
    get tier() {
      return current;
    },
    setTier: apply,
    derive(kind: Kind) {
      const m = make(`glass-${kind}-derived`, THREE.DoubleSide, 0);
      m.setValues(glassLook(current, thickness, traces)[kind]);
      m.envMap = environment;
      all.push([m, kind]);
      return m;
    },
    setEnvironment(map: THREE.Texture | null) {
      environment = map;
      for (const [m] of all) {
        m.envMap = map;
        m.needsUpdate = true;
      }
    },
    setPaneSize(width: number, height: number) {
      traces?.repeat.set(width, height);
    },
    dispose() {
      traces?.dispose();
      for (const [m] of all) m.dispose();
    },
  };
}
