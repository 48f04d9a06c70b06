// Materials shared by the pane and the falling shards.

import * as THREE from 'three';

export interface GlassMaterials {
  /** Front and back faces: clear, with a sheen from the environment. */
  face: THREE.MeshPhysicalMaterial;
  /** Broken side walls: brighter and greenish, like real glass edges. */
  edge: THREE.MeshPhysicalMaterial;
  /** Cracks: thin bright lines just in front of the glass. */
  crack: THREE.LineBasicMaterial;
  /** [face, edge], indexed by the geometry groups of shardGeometry.ts. */
  pair: THREE.Material[];
  /**
   * The pane's own [face, edge]: as `pair`, and they mark the stencil
   * buffer where there is glass in place.
   */
  panePair: THREE.Material[];
  /** The pane's cracks: drawn only where the stencil says there is glass. */
  paneCrack: THREE.LineBasicMaterial;
  dispose(): void;
}

/** Stencil value of the pane's glass (the renderer clears it every frame). */
const GLASS_STENCIL = 1;

function markGlass<M extends THREE.Material>(m: M): M {
  m.stencilWrite = true;
  m.stencilRef = GLASS_STENCIL;
  m.stencilFunc = THREE.AlwaysStencilFunc;
  m.stencilZPass = THREE.ReplaceStencilOp;
  m.stencilZFail = THREE.ReplaceStencilOp;
  m.stencilFail = THREE.ReplaceStencilOp;
  return m;
}

/**
 * Lines drawn only over the pane's glass: the engine's crack segments
 * include those around pieces that fell, and those vanish with them without
 * sorting segments by fragment.
 */
function onGlassOnly<M extends THREE.Material>(m: M): M {
  m.stencilWrite = true;
  m.stencilRef = GLASS_STENCIL;
  m.stencilFunc = THREE.EqualStencilFunc;
  m.stencilZPass = THREE.KeepStencilOp;
  m.stencilZFail = THREE.KeepStencilOp;
  m.stencilFail = THREE.KeepStencilOp;
  return m;
}

export function glassMaterials(): GlassMaterials {
  const face = new THREE.MeshPhysicalMaterial({
    name: 'glass-face',
    color: 0xcdebe0,
    metalness: 0,
    roughness: 0.03,
    transparent: true,
    opacity: 0.12,
    specularIntensity: 1,
    envMapIntensity: 0.9,
    clearcoat: 0.3,
    clearcoatRoughness: 0.03,
    side: THREE.DoubleSide,
    depthWrite: false,
  });
  const edge = new THREE.MeshPhysicalMaterial({
    name: 'glass-edge',
    color: 0x7fd8a8,
    emissive: 0x1d5a3c,
    metalness: 0,
    roughness: 0.12,
    transparent: true,
    opacity: 0.9,
    envMapIntensity: 1.5,
    side: THREE.DoubleSide,
  });
  const crack = new THREE.LineBasicMaterial({
    name: 'crack',
    color: 0xf6fffb,
    transparent: true,
    opacity: 0.9,
    depthWrite: false,
  });
  const paneFace = markGlass(face.clone());
  const paneEdge = markGlass(edge.clone());
  const paneCrack = onGlassOnly(crack.clone());
  return {
    face,
    edge,
    crack,
    pair: [face, edge],
    panePair: [paneFace, paneEdge],
    paneCrack,
    dispose() {
      for (const m of [face, edge, crack, paneFace, paneEdge, paneCrack]) m.dispose();
    },
  };
}

/** Cracks are drawn this far in front of the pane's front face (m). */
export const CRACK_OFFSET = 0.0005;
