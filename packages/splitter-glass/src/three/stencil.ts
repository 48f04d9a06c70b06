// The held glass marks the stencil buffer where it is; the cracks and the
// crushed spots are drawn only there, so they vanish with the glass that
// falls out, and a falling piece in front of the pane clears the mark.
// Needs a renderer with a stencil buffer (`new WebGLRenderer({ stencil: true })`);
// without one the stencil test always passes (see CrackLines for the fallback).
import * as THREE from 'three';

/** Stencil value of the held glass (the renderer clears it every frame). */
export const GLASS_STENCIL = 1;

/** Makes `m` write `ref` into the stencil wherever it draws. */
export function markStencil<M extends THREE.Material>(m: M, ref: number): M {
  m.stencilWrite = true;
  m.stencilRef = ref;
  m.stencilFunc = THREE.AlwaysStencilFunc;
  m.stencilZPass = THREE.ReplaceStencilOp;
  m.stencilZFail = THREE.KeepStencilOp;
  m.stencilFail = THREE.KeepStencilOp;
  return m;
}

/**
 * Makes `m` draw only where the held glass marked the stencil (cracks and
 * crushed spots: they vanish with the glass).
 */
export function onGlassOnly<M extends THREE.Material>(m: M): M {
  m.stencilWrite = true;
  m.stencilRef = GLASS_STENCIL;
  m.stencilFunc = THREE.EqualStencilFunc;
  m.stencilZPass = THREE.KeepStencilOp;
  m.stencilZFail = THREE.KeepStencilOp;
  m.stencilFail = THREE.KeepStencilOp;
  m.userData['splitterOnGlassOnly'] = true;
  return m;
}
