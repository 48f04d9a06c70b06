// Render quality: what the GPU can afford. Two tiers (see
// scene/glassMaterials.ts): "high" (transmission, room reflections,
// antialiasing) for real GPUs, "fast" (no transmission pass) for weak ones;
// software WebGL (SwiftShader, llvmpipe) gets "fast", a reduced internal
// resolution and no antialiasing. URL parameters override:
// ?quality=high|fast, ?aa=0|1, ?scale=0.25…1 (fixed render scale),
// ?shadows=0|1, ?glass=0 (hide the glass: what the pane changes);
// ?fence=1 for tests.

import type { Tier } from './scene/glassMaterials';

export interface Quality {
  tier: Tier;
  antialias: boolean;
  /** Internal resolution relative to the CSS size. */
  renderScale: number;
  /** Lower the render scale when frames are slow (software GL, no ?scale). */
  adaptive: boolean;
  shadows: boolean;
  software: boolean;
  renderer: string;
  /** ?glass=0: the pane and its cracks are not drawn (to see what the glass changes). */
  hideGlass: boolean;
  /**
   * ?fence=1 (tests): a strike's timing waits for the GPU (readPixels)
   * before it stops the clock.
   */
  fence: boolean;
}

function rendererName(): string {
  const canvas = document.createElement('canvas');
  const gl = canvas.getContext('webgl2');
  if (!gl) return 'none';
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return name;
}

function flag(params: URLSearchParams, key: string, fallback: boolean): boolean {
  const v = params.get(key);
  return v === null ? fallback : v !== '0' && v !== 'false';
}

/** The tier a GPU gets: high unless it renders in software. */
export function autoTier(software: boolean): Tier {
  return software ? 'fast' : 'high';
}

export function chooseQuality(search = window.location.search): Quality {
  const params = new URLSearchParams(search);
  const renderer = rendererName();
  const software = /swiftshader|llvmpipe|softpipe|software/i.test(renderer);
  const asked = params.get('quality');
  const tier: Tier = asked === 'high' || asked === 'fast' ? asked : autoTier(software);
  const scale = Number(params.get('scale'));
  return {
    tier,
    // Antialiasing is fixed when the context is made: it follows the tier
    // chosen at load (a later switch in the panel keeps it).
    antialias: flag(params, 'aa', tier === 'high'),
    renderScale: scale > 0 ? Math.min(1, Math.max(0.25, scale)) : software ? 0.6 : 1,
    adaptive: !(scale > 0) && software,
    shadows: flag(params, 'shadows', true),
    software,
    renderer,
    hideGlass: !flag(params, 'glass', true),
    fence: flag(params, 'fence', false),
  };
}
