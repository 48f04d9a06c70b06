// The cracks are splitter-glass/three's (crackMaterial.ts, crackLines.ts:
// thin walls through the glass that catch the light, one draw call). The
// simulator's falling pieces carry their cracks on the GPU body transforms
// (bodyTransforms.ts): those are given to the package's material here.
import type * as THREE from 'three';
import { crackMaterial as packageCrackMaterial, type CrackLook, type CrackUniforms } from 'splitter-glass/three';
import { BODY_HEAD, type BodyTransforms } from './bodyTransforms';

export { CrackLines, crackUniforms, MIN_PX } from 'splitter-glass/three';
export type { CrackLook, CrackUniforms } from 'splitter-glass/three';

export interface CrackMaterialOptions {
  look: CrackLook;
  /** Front and back face of the glass, pane frame z (m). */
  faces: [number, number];
  /** Draw only where the pane's glass marked the stencil (see glassMaterials.ts). */
  onGlassOnly: boolean;
  uniforms: CrackUniforms;
  /** Segments ride these bodies (one body index per segment, see CrackLines.set). */
  bodies?: BodyTransforms;
}

/** The package's crack material, its segments riding `bodies` when given. */
export function crackMaterial(o: CrackMaterialOptions): THREE.ShaderMaterial {
  const bodies = o.bodies ? { head: BODY_HEAD.replace('attribute float aBody;', ''), uniform: o.bodies.uniform } : undefined;
  return packageCrackMaterial({ look: o.look, faces: o.faces, onGlassOnly: o.onGlassOnly, uniforms: o.uniforms, bodies });
}
