// Render quality: what the GPU can afford. Software WebGL (SwiftShader,
// llvmpipe) is fill-rate bound, so there the defaults drop antialiasing and
// draw at a reduced internal resolution. URL parameters override:
// ?aa=0|1, ?scale=0.25…1 (fixed render scale), ?shadows=0|1; ?fence=1 for tests.

export interface Quality {
  antialias: boolean;
  /** Internal resolution relative to the CSS size. */
  renderScale: number;
  /** Lower the render scale when frames are slow (software GL, no ?scale). */
  adaptive: boolean;
  shadows: boolean;
  software: boolean;
  renderer: string;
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

export function chooseQuality(search = window.location.search): Quality {
  const params = new URLSearchParams(search);
  const renderer = rendererName();
  const software = /swiftshader|llvmpipe|softpipe|software/i.test(renderer);
  const scale = Number(params.get('scale'));
  return {
    antialias: flag(params, 'aa', !software),
    renderScale: scale > 0 ? Math.min(1, Math.max(0.25, scale)) : software ? 0.6 : 1,
    adaptive: !(scale > 0) && software,
    shadows: flag(params, 'shadows', true),
    software,
    renderer,
    fence: flag(params, 'fence', false),
  };
}
