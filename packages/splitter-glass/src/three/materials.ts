// Default materials of a GlassPane: plain soda-lime glass that needs no
// environment map or transmission pass (any renderer, any scene).
import * as THREE from 'three';

/** The materials a `GlassPane` draws with; any of them can be replaced. */
export interface GlassMaterials {
  /** Front and back faces of the glass (geometry group 0). */
  face: THREE.Material;
  /** Broken side walls, the green edges of float glass (group 1). */
  edge: THREE.Material;
  /** Crack lines on both faces. */
  crack: THREE.LineBasicMaterial;
}

/** Soda-lime glass: refractive index. */
export const GLASS_IOR = 1.52;

/** New default materials: faint, double-sided faces; green edges; white cracks. */
export function defaultMaterials(): GlassMaterials {
  return {
    face: new THREE.MeshPhysicalMaterial({
      name: 'splitter-glass face',
      color: new THREE.Color(0.93, 0.97, 0.95),
      metalness: 0,
      roughness: 0.04,
      ior: GLASS_IOR,
      reflectivity: 0.5,
      transparent: true,
      opacity: 0.22,
      side: THREE.DoubleSide,
      depthWrite: false,
    }),
    edge: new THREE.MeshPhysicalMaterial({
      name: 'splitter-glass edge',
      color: new THREE.Color(0.35, 0.7, 0.55),
      metalness: 0,
      roughness: 0.2,
      ior: GLASS_IOR,
      transparent: true,
      opacity: 0.85,
      side: THREE.DoubleSide,
    }),
    crack: new THREE.LineBasicMaterial({
      name: 'splitter-glass crack',
      color: 0xffffff,
      transparent: true,
      opacity: 0.8,
    }),
  };
}
