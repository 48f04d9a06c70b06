// The glass's materials are splitter-glass/three's (the package's
// glassMaterials.ts: transmission glass in two tiers, Beer–Lambert edge
// green, stencil marking); the simulator uses them as every user does.
export { glassMaterials, GLASS_IOR, GLASS_STENCIL, onGlassOnly } from 'splitter-glass/three';
export type { GlassMaterialSet as GlassMaterials, Tier } from 'splitter-glass/three';
