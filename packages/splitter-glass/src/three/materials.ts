// The materials a GlassPane draws with, by default the simulator's glass
// (glassMaterials.ts) and cracks (crackMaterial.ts); any can be replaced.
import * as THREE from 'three';
import { crackMaterial, crackUniforms, type CrackUniforms } from './crackMaterial.js';
import { glassMaterials, type GlassMaterialSet } from './glassMaterials.js';
import type { Tier } from './glassLook.js';

/** The materials a `GlassPane` draws with; any of them can be replaced. */
export interface GlassMaterials {
  /** Faces of the glass in the frame, held or loose (geometry group 0). */
  face: THREE.Material;
  /** Broken side walls of the glass in the frame, the green edges of float glass (group 1). */
  edge: THREE.Material;
  /** Faces of pieces that fell out (splitter-glass/rapier's shard meshes). */
  shardFace: THREE.Material;
  /** Broken walls of pieces that fell out. */
  shardEdge: THREE.Material;
  /**
   * The cracks: a `ShaderMaterial` made by `crackMaterial()` (its vertex
   * shader places one quad per segment from a texture: see CrackLines).
   */
  crack: THREE.ShaderMaterial;
}

/** Default materials and the set that makes them. */
export interface DefaultMaterials extends GlassMaterials {
  /** The glass materials (tier, environment, pane size: see GlassMaterialSet). */
  set: GlassMaterialSet;
  /** The replay clock and strike of the crack material. */
  uniforms: CrackUniforms;
  /** Frees every material and texture made here. */
  dispose(): void;
}

/** Options of `defaultMaterials`. */
export interface DefaultMaterialOptions {
  /** Glass thickness, metres (default 0.006). */
  thickness?: number | undefined;
  /** Laminated glass: cracks held in a whitened film (default false). */
  laminated?: boolean | undefined;
  /** Quality tier: 'high' (transmission, default) or 'fast' (blended, no transmission pass). */
  tier?: Tier | undefined;
}

/** New default materials: the simulator's glass, and its cracks on the held glass only. */
export function defaultMaterials(options: DefaultMaterialOptions = {}): DefaultMaterials {
  const thickness = options.thickness ?? 0.006;
  const set = glassMaterials(options.tier ?? 'high', thickness);
  const uniforms = crackUniforms();
  const z = thickness / 2 + CRACK_OFFSET;
  const crack = crackMaterial({
    look: options.laminated === true ? 'laminated' : 'glass',
    faces: [z, -z],
    onGlassOnly: true,
    uniforms,
  });
  const [face, edge] = set.panePair as [THREE.Material, THREE.Material];
  return {
    face,
    edge,
    shardFace: set.face,
    shardEdge: set.edge,
    crack,
    set,
    uniforms,
    dispose() {
      set.dispose();
      crack.dispose();
    },
  };
}

/** Cracks are drawn this far outside the faces, metres (no z-fighting). */
export const CRACK_OFFSET = 0.0003;
