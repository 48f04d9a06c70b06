// three.js's transmission takes the path through the glass as its
// thickness whatever the angle; through a flat pane it is thickness /
// cos(refracted angle), which is why glass looks greener seen obliquely.
// It also reads what is behind with a smoothing cubic filter even on
// smooth glass, which softens the view through a clean window: smooth
// glass reads it plainly (rough traces keep the filter).
import * as THREE from 'three';

const SLAB_RAY = 'return normalize( refractionVector ) * thickness * modelScale;';
const SAMPLE = 'return textureBicubic( transmissionSamplerMap, fragCoord.xy, lod );';

/** three's transmission chunk with the slab path and the plain read. */
const SLAB_CHUNK = THREE.ShaderChunk.transmission_pars_fragment
  .replace(
    SLAB_RAY,
    'vec3 slabDir = normalize( refractionVector );\n' +
      '\t\treturn slabDir * thickness / max( abs( dot( slabDir, normalize( n ) ) ), 0.2 ) * modelScale;',
  )
  .replace(
    SAMPLE,
    'return lod < 0.5 ? textureLod( transmissionSamplerMap, fragCoord.xy, 0.0 ) : textureBicubic( transmissionSamplerMap, fragCoord.xy, lod );',
  );

/** True when this three.js's transmission chunk took both changes. */
export const SLAB_PATH_APPLIES = SLAB_CHUNK.includes('slabDir') && SLAB_CHUNK.includes('lod < 0.5');

/**
 * Gives `m` the slab path (a no-op, three's own transmission, if three
 * changed its chunk: see `SLAB_PATH_APPLIES`).
 */
export function slabPath(m: THREE.MeshPhysicalMaterial): void {
  if (!SLAB_PATH_APPLIES) return;
  m.onBeforeCompile = (shader) => {
    shader.fragmentShader = shader.fragmentShader.replace('#include <transmission_pars_fragment>', SLAB_CHUNK);
  };
  m.customProgramCacheKey = () => 'splitter-slab';
}
