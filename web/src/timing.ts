// Strike latency: from the click event to the cracks on screen, split into
// its parts, plus the deferred work that follows (physics sync and the
// merged pane mesh), filled in when it lands.

export interface StrikeTiming {
  /** From the input event to the end of the synchronous render of the cracks (fenced when `fenced`). */
  totalMs: number;
  /** From the input event to the handler (event dispatch, picking). */
  inputMs: number;
  /** The engine's strike. */
  engineMs: number;
  /** Reading the crack segments and swapping the crack attribute. */
  cracksMs: number;
  /** renderer.render (and the readPixels fence when fenced). */
  renderMs: number;
  /** True when the GPU was fenced (readPixels) before the clock stopped (?fence=1). */
  fenced: boolean;
  velocity: number;
  fragments: number;
  segments: number;
  /** Deferred, after the handler: physics sync of the held glass, ms (NaN until done). */
  syncMs: number;
  /** Deferred: reading new fragments and merging the pane mesh, ms over every slice (NaN until done). */
  meshMs: number;
  /** Fragments the deferred build read from wasm (the rest came from the cache). */
  meshRead: number;
  /** Frames the deferred work spanned. */
  meshFrames: number;
  /**
   * Deferred, in the frame the mesh landed: the freed pieces leaving the
   * pane (`World.struck`, which syncs the held glass too; their merged
   * mesh; the pane's mesh merged again), ms. 0 when nothing is released
   * at the strike (release "onKnockOut", tempered dice); NaN until done.
   */
  releaseMs: number;
  /** Pieces that started to fall then. */
  released: number;
}

/** Blocks until the GPU drew what was submitted: reads one pixel back. */
export function fence(gl: WebGLRenderingContext | WebGL2RenderingContext): void {
  const px = new Uint8Array(4);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
}
