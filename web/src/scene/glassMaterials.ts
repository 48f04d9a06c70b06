// The glass: soda-lime float glass as three.js physical materials, shared
// by the pane and every falling piece, in two quality tiers.
//
//  - high: MeshPhysicalMaterial with transmission (the scene behind is
//    seen through it, refracted by its thickness), IOR 1.52, Beer-Lambert
//    attenuation towards soda-lime's iron green: faint through the faces
//    (6 mm, stronger at grazing angles: the path through a slab grows as
//    1/cos of the refracted angle), deep through the broken edges (light
//    runs along the glass there), and Fresnel reflections of the room.
//  - fast: no transmission pass; the faces are blended with a faint tint
//    and the same reflections, the edges nearly opaque green.
//
// The pane's own materials mark the stencil buffer where its glass is in
// place (its cracks are drawn there only); falling pieces clear it where
// they pass in front, and are double-sided so that three's transmission
// pass draws them into what the pane shows behind it.

import * as THREE from 'three';
import { glassTraces } from './textures';

export type Tier = 'high' | 'fast';

/** Soda-lime glass: refractive index. */
export const GLASS_IOR = 1.52;
/** The iron-green colour light takes on after `ATTENUATION_DISTANCE` of glass. */
const ATTENUATION_COLOR = new THREE.Color(0.52, 0.83, 0.7);
/** Metres of glass after which light has ATTENUATION_COLOR (linear). */
const ATTENUATION_DISTANCE = 0.09;
/**
 * Along the glass (through a broken wall) light meets the iron of the
 * whole pane's width, not 6 mm: the edges of float glass look deep green.
 */
const EDGE_ATTENUATION_DISTANCE = 0.03;
/** Light crossing a broken edge runs along the glass: this far, metres. */
const EDGE_PATH = 0.05;
/** What a broken edge gives off of the light piped through the glass (linear). */
const EDGE_GLOW = new THREE.Color(0.035, 0.1, 0.065);

export interface GlassMaterials {
  /** Front and back faces of falling pieces (double-sided). */
  face: THREE.MeshPhysicalMaterial;
  /** Broken side walls of falling pieces: the green edges of soda-lime glass. */
  edge: THREE.MeshPhysicalMaterial;
  /** [face, edge], indexed by the geometry groups of shardGeometry.ts. */
  pair: THREE.Material[];
  /** The pane's own [face, edge]: front side only, marking the stencil. */
  panePair: THREE.Material[];
  readonly tier: Tier;
  /** Switches every material to a quality tier (in place: meshes keep them). */
  setTier(tier: Tier): void;
  /**
   * A new material like `face` or `edge` that follows the tier too, for
   * views that change its shader (e.g. pieces moved on the GPU).
   */
  derive(kind: 'face' | 'edge'): THREE.MeshPhysicalMaterial;
  /** The pane's size, metres (the glass's traces keep their size). */
  setPaneSize(width: number, height: number): void;
  /** What the glass reflects (a prefiltered environment map; per-material strength). */
  setEnvironment(map: THREE.Texture | null): void;
  dispose(): void;
}

/** Stencil value of the pane's glass (the renderer clears it every frame). */
export const GLASS_STENCIL = 1;

/**
 * Makes `m` draw only where the pane's visible glass marked the stencil
 * (the pane's cracks and crushed spots: they vanish with the glass).
 */
export function onGlassOnly<M extends THREE.Material>(m: M): M {
  m.stencilWrite = true;
  m.stencilRef = GLASS_STENCIL;
  m.stencilFunc = THREE.EqualStencilFunc;
  m.stencilZPass = THREE.KeepStencilOp;
  m.stencilZFail = THREE.KeepStencilOp;
  m.stencilFail = THREE.KeepStencilOp;
  return m;
}

function stencil<M extends THREE.Material>(m: M, ref: number): M {
  m.stencilWrite = true;
  m.stencilRef = ref;
  m.stencilFunc = THREE.AlwaysStencilFunc;
  m.stencilZPass = THREE.ReplaceStencilOp;
  m.stencilZFail = THREE.KeepStencilOp;
  m.stencilFail = THREE.KeepStencilOp;
  return m;
}

/**
 * three's slab model takes the path through the glass as its thickness
 * whatever the angle; through a flat pane it is thickness / cos(refracted
 * angle), which is why glass looks greener seen obliquely.
 */
const SLAB_RAY = 'return normalize( refractionVector ) * thickness * modelScale;';
/**
 * three reads what is behind the glass with a smoothing cubic filter even
 * on smooth glass, which softens the view through a clean window: a
 * smooth surface reads it plainly (rough traces keep the filter).
 */
const SAMPLE = 'return textureBicubic( transmissionSamplerMap, fragCoord.xy, lod );';
const SLAB_CHUNK = THREE.ShaderChunk.transmission_pars_fragment
  .replace(
    SLAB_RAY,
    'vec3 slabDir = normalize( refractionVector );\n' +
      '\t\treturn slabDir * thickness / max( abs( dot( slabDir, normalize( n ) ) ), 0.2 ) * modelScale;',
  )
  .replace(SAMPLE, 'return lod < 0.5 ? textureLod( transmissionSamplerMap, fragCoord.xy, 0.0 ) : textureBicubic( transmissionSamplerMap, fragCoord.xy, lod );');
if (!SLAB_CHUNK.includes('slabDir') || !SLAB_CHUNK.includes('lod < 0.5')) {
  console.warn('glassMaterials: three changed its transmission chunk; the slab path is not applied');
}
function slabPath(m: THREE.MeshPhysicalMaterial): void {
  m.onBeforeCompile = (shader) => {
    shader.fragmentShader = shader.fragmentShader.replace('#include <transmission_pars_fragment>', SLAB_CHUNK);
  };
  m.customProgramCacheKey = () => 'splitter-slab';
}

interface Look {
  face: THREE.MeshPhysicalMaterialParameters;
  edge: THREE.MeshPhysicalMaterialParameters;
}

function look(tier: Tier, thickness: number, traces: THREE.Texture): Look {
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
        roughness: 1,
        ior: GLASS_IOR,
        thickness,
        attenuationColor: ATTENUATION_COLOR,
        attenuationDistance: ATTENUATION_DISTANCE,
        // A pane reflects from both faces: 2R / (1 + R) of one face's R.
        specularIntensity: 1.85,
        // The room's capture is low dynamic range (its light panel clipped
        // near white), so its reflections are lifted to where a lit room's
        // would be.
        envMapIntensity: 1.7,
      },
      edge: {
        // A broken wall is glass too: no paint, everything seen in it is
        // light through it (along the glass, so deep green) or reflected
        // off it. Light caught between the faces leaves there as well: a
        // faint green glow (the emissive stands for that light).
        color: 0xffffff,
        transmission: 1,
        opacity: 1,
        transparent: false,
        depthWrite: true,
        // Broken walls are not polished: the sun's highlight spreads over
        // them, so each edge is lit or dark by its own angle.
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

/** The materials of glass `thickness` metres thick, in quality `tier`. */
export function glassMaterials(tier: Tier, thickness: number): GlassMaterials {
  const traces = glassTraces();
  const face = new THREE.MeshPhysicalMaterial({ name: 'glass-face', metalness: 0, side: THREE.DoubleSide });
  const edge = new THREE.MeshPhysicalMaterial({ name: 'glass-edge', metalness: 0, side: THREE.DoubleSide });
  const paneFace = new THREE.MeshPhysicalMaterial({ name: 'pane-face', metalness: 0, side: THREE.FrontSide });
  const paneEdge = new THREE.MeshPhysicalMaterial({ name: 'pane-edge', metalness: 0, side: THREE.FrontSide });
  stencil(paneFace, GLASS_STENCIL);
  stencil(paneEdge, GLASS_STENCIL);
  // A falling piece in front of the pane hides the pane's cracks there.
  stencil(face, 0);
  stencil(edge, 0);
  for (const m of [face, edge, paneFace, paneEdge]) slabPath(m);
  const derived: [THREE.MeshPhysicalMaterial, 'face' | 'edge'][] = [];
  let environment: THREE.Texture | null = null;
  let current: Tier = tier;
  const apply = (t: Tier): void => {
    const l = look(t, thickness, traces);
    const all: [THREE.MeshPhysicalMaterial, 'face' | 'edge'][] = [
      [face, 'face'],
      [paneFace, 'face'],
      [edge, 'edge'],
      [paneEdge, 'edge'],
      ...derived,
    ];
    for (const [m, kind] of all) {
      m.setValues(l[kind]);
      m.needsUpdate = true;
    }
    current = t;
  };
  apply(tier);
  const derive = (kind: 'face' | 'edge'): THREE.MeshPhysicalMaterial => {
    const m = new THREE.MeshPhysicalMaterial({ name: `glass-${kind}-derived`, metalness: 0, side: THREE.DoubleSide });
    stencil(m, 0);
    slabPath(m);
    m.setValues(look(current, thickness, traces)[kind]);
    m.envMap = environment;
    derived.push([m, kind]);
    return m;
  };
  return {
    face,
    edge,
    pair: [face, edge],
    panePair: [paneFace, paneEdge],
    get tier() {
      return current;
    },
    setTier: apply,
    derive,
    setEnvironment(map: THREE.Texture | null) {
      environment = map;
      for (const [m] of [[face], [edge], [paneFace], [paneEdge], ...derived]) {
        m.envMap = map;
        m.needsUpdate = true;
      }
    },
    setPaneSize(width: number, height: number) {
      // Face UVs run 0–1 across the pane: the traces keep their size in metres.
      traces.repeat.set(width, height);
    },
    dispose() {
      traces.dispose();
      for (const m of [face, edge, paneFace, paneEdge]) m.dispose();
      for (const [m] of derived) m.dispose();
    },
  };
}
