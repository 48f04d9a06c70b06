// splitter-glass/three: the glass pane as a three.js object (needs the
// peer dependency `three`).
export { GlassPane, CRACK_OFFSET } from './glassPane.js';
export type { GlassPaneEventMap, GlassPaneOptions, HitOptions } from './glassPane.js';
export { mergedGeometry, crackGeometry, FACE_GROUP, EDGE_GROUP } from './geometry.js';
export { defaultMaterials, GLASS_IOR } from './materials.js';
export type { GlassMaterials } from './materials.js';
