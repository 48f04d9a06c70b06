// splitter-glass/three: the glass pane as a three.js object, and the glass
// rendering it is drawn with (needs the peer dependency `three`).
export { GlassPane, CRACK_OFFSET } from './glassPane.js';
export type { GlassPaneEventMap, GlassPaneOptions, HitOptions } from './glassPane.js';
export { mergedGeometry, crackGeometry, FACE_GROUP, EDGE_GROUP } from './geometry.js';
export { defaultMaterials } from './materials.js';
export type { DefaultMaterialOptions, DefaultMaterials, GlassMaterials } from './materials.js';
export { glassMaterials } from './glassMaterials.js';
export type { GlassMaterialSet } from './glassMaterials.js';
export { glassLook, GLASS_IOR } from './glassLook.js';
export type { GlassLook, Tier } from './glassLook.js';
export { glassTraces } from './glassTraces.js';
export { slabPath, SLAB_PATH_APPLIES } from './slabPath.js';
export { GLASS_STENCIL, markStencil, onGlassOnly } from './stencil.js';
export { crackMaterial, crackUniforms, MIN_PX } from './crackMaterial.js';
export type { CrackBodies, CrackLook, CrackMaterialOptions, CrackUniforms } from './crackMaterial.js';
export { CrackLines } from './crackLines.js';
export { ImpactMarks, crushRadius } from './impactMarks.js';
export { RoomReflections } from './roomReflections.js';
export { studioEnvironment } from './studioEnvironment.js';
