// The look of soda-lime float glass as three.js physical-material values,
// in two quality tiers:
//  - high: transmission (the scene behind is seen through the glass,
//    refracted by its thickness), IOR 1.52, Beer–Lambert attenuation
//    towards soda-lime's iron green: faint through the faces (6 mm,
//    stronger at grazing angles), deep through the broken edges (light runs
//    along the glass there), and Fresnel reflections of the environment.
//  - fast: no transmission pass; the faces are blended with a faint tint
//    and the same reflections, the edges nearly opaque green.
import * as THREE from 'three';

/** Quality tier of the glass: `'high'` (transmission) or `'fast'` (blended). */
export type Tier = 'high' | 'fast';

/** Soda-lime glass: refractive index. */
export const GLASS_IOR = 1.52;
/** The iron-green colour light takes on after `ATTENUATION_DISTANCE` of glass (linear RGB). */
const ATTENUATION_COLOR = new THREE.Color(0.52, 0.83, 0.7);
/** Metres of glass after which light has ATTENUATION_COLOR. */
const ATTENUATION_DISTANCE = 0.09;
/** Along the glass (through a broken wall) light meets far more iron: metres. */
const EDGE_ATTENUATION_DISTANCE = 0.03;
/** Light crossing a broken edge runs along the glass this far, metres. */
const EDGE_PATH = 0.05;
/** What a broken edge gives off of the light piped through the glass (linear RGB). */
const EDGE_GLOW = new THREE.Color(0.035, 0.1, 0.065);

/** Material values of the faces and of the broken walls. */
export interface GlassLook {
  face: THREE.MeshPhysicalMaterialParameters;
  edge: THREE.MeshPhysicalMaterialParameters;
}

/**
 * The values of glass `thickness` metres thick in `tier`; `traces` (see
 * `glassTraces`) modulates transmission and roughness of the faces, or
 * none (clean glass).
 */
export function glassLook(tier: Tier, thickness: number, traces: THREE.Texture | null): GlassLook {
  if (tier === 'high') {
    return {
      face: {
        color: 0xffffff,
        transmission: 1,
        transmissionMap: traces,
        roughnessMap: traces,
        opacity: 1,
        transparent: false,
        depthWrite: true,
        blending: THREE.NormalBlending,
        // With the traces' green channel (0.02–0.27); without them, polished.
        roughness: traces ? 1 : 0.02,
        ior: GLASS_IOR,
        thickness,
        attenuationColor: ATTENUATION_COLOR,
        attenuationDistance: ATTENUATION_DISTANCE,
        // A pane reflects from both faces: 2R / (1 + R) of one face's R.
        specularIntensity: 1.85,
        // Low-dynamic-range environments (a room's capture) are lifted to
        // where a lit room's reflections would be.
        envMapIntensity: 1.7,
      },
      edge: {
        // A broken wall is glass too: everything seen in it is light
        // through it (along the glass, so deep green) or reflected off it,
        // plus a faint glow of light caught between the faces (emissive).
        color: 0xffffff,
        transmission: 1,
        opacity: 1,
        transparent: false,
        depthWrite: true,
        // Broken walls are not polished: each edge is lit or dark by its angle.
        roughness: 0.22,
        ior: GLASS_IOR,
        thickness: EDGE_PATH,
        attenuationColor: ATTENUATION_COLOR,
        attenuationDistance: EDGE_ATTENUATION_DISTANCE,
        specularIntensity: 1.85,
        envMapIntensity: 1.6,
        emissive: EDGE_GLOW,
        emissiveIntensity: 1,
      },
    };
  }
  return {
    // Blended: what is behind loses `opacity` of its light, and the
    // reflections are added whole (premultiplied: a plain blend would scale
    // them by the opacity too and the glass would all but vanish).
    face: {
      color: 0x0b1410,
      transmission: 0,
      transmissionMap: null,
      roughnessMap: null,
      opacity: 0.1,
      transparent: true,
      depthWrite: false,
      blending: THREE.CustomBlending,
      blendSrc: THREE.OneFactor,
      blendDst: THREE.OneMinusSrcAlphaFactor,
      roughness: 0.02,
      ior: GLASS_IOR,
      thickness: 0,
      specularIntensity: 1.85,
      envMapIntensity: 0.6,
    },
    edge: {
      color: 0x4f9c7c,
      emissive: EDGE_GLOW,
      emissiveIntensity: 1,
      transmission: 0,
      transmissionMap: null,
      roughnessMap: null,
      opacity: 0.85,
      transparent: true,
      depthWrite: true,
      roughness: 0.15,
      ior: GLASS_IOR,
      thickness: 0,
      specularIntensity: 1,
      envMapIntensity: 1.2,
    },
  };
}
