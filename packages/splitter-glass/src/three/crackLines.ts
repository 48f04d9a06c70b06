// A set of crack segments in a frame (the pane's, or a falling piece's),
// drawn by a crack material (crackMaterial.ts) in one draw call: the
// segments go into a float texture, the quads are expanded on the GPU.
import * as THREE from 'three';

/** Texels per row of the segment texture (two per segment). */
const SEGMENT_TEXELS = 2048;

/** 0, 1, 2, 0, 2, 3 for each quad: the corners of segment k are 4k…4k+3. */
function quadIndex(quads: number): THREE.BufferAttribute {
  const index = new Uint32Array(6 * quads);
  for (let k = 0; k < quads; k++) {
    const v = 4 * k;
    index.set([v, v + 1, v + 2, v, v + 2, v + 3], 6 * k);
  }
  return new THREE.BufferAttribute(index, 1);
}

/** Whether the renderer's drawing buffer has a stencil (asked once per renderer). */
const stencilOf = new WeakMap<THREE.WebGLRenderer, boolean>();
function hasStencil(renderer: THREE.WebGLRenderer): boolean {
  let known = stencilOf.get(renderer);
  if (known === undefined) {
    const gl = renderer.getContext() as unknown as { getContextAttributes(): { stencil?: boolean } | null };
    known = gl.getContextAttributes()?.stencil === true;
    stencilOf.set(renderer, known);
  }
  return known;
}

const scratchSize = new THREE.Vector2();
const scratchEye = new THREE.Vector3();
const scratchInverse = new THREE.Matrix4();

/**
 * A set of crack segments in a frame (the pane's, or a falling piece's):
 * one draw call. `set` swaps the arrays in (the engine's arrays as they
 * come); lights are directions in that frame, towards the light.
 */
export class CrackLines {
  readonly object: THREE.Mesh<THREE.BufferGeometry, THREE.ShaderMaterial>;
  private segments = 0;
  private texture: THREE.DataTexture | null = null;
  /** Quads the index buffer has room for. */
  private quads = 0;
  /** Width the cracks aim for, CSS pixels. */
  cssWidth = 1.1;

  constructor(material: THREE.ShaderMaterial, bounds: THREE.Sphere) {
    const geometry = new THREE.BufferGeometry();
    geometry.boundingSphere = bounds.clone();
    this.object = new THREE.Mesh(geometry, material);
    this.object.name = 'cracks';
    this.object.renderOrder = 3;
    // The vertex shader places every segment: bounds by hand.
    this.object.frustumCulled = false;
    this.object.onBeforeRender = (renderer, _scene, camera) => this.prepare(renderer, camera);
    this.set(new Float32Array(0));
  }

  /**
   * Shows these segments (x0, y0, x1, y1 each), with the times the break's
   * front reached each end (t0, t1, s), the strike of each (default: all
   * formed, strike 0) and, for cracks riding bodies, each one's body.
   */
  set(segments: ArrayLike<number>, times?: ArrayLike<number>, strikes?: ArrayLike<number>, bodies?: ArrayLike<number>): void {
    const n = Math.floor(segments.length / 4);
    const rows = Math.max(1, Math.ceil((2 * n) / SEGMENT_TEXELS));
    const data = new Float32Array(4 * SEGMENT_TEXELS * rows);
    const hasTimes = times !== undefined && times.length >= 2 * n;
    const hasStrikes = strikes !== undefined && strikes.length >= n;
    const hasBodies = bodies !== undefined && bodies.length >= n;
    for (let k = 0; k < n; k++) {
      const o = 8 * k;
      data[o] = segments[4 * k];
      data[o + 1] = segments[4 * k + 1];
      data[o + 2] = segments[4 * k + 2];
      data[o + 3] = segments[4 * k + 3];
      data[o + 4] = hasTimes ? times[2 * k] : 0;
      data[o + 5] = hasTimes ? times[2 * k + 1] : 0;
      data[o + 6] = hasStrikes ? strikes[k] : 0;
      data[o + 7] = hasBodies ? bodies[k] : 0;
    }
    const texture = new THREE.DataTexture(data, SEGMENT_TEXELS, rows, THREE.RGBAFormat, THREE.FloatType);
    texture.minFilter = THREE.NearestFilter;
    texture.magFilter = THREE.NearestFilter;
    texture.generateMipmaps = false;
    texture.needsUpdate = true;
    this.texture?.dispose();
    this.texture = texture;
    this.object.material.uniforms.uSegments.value = texture;
    const g = this.object.geometry;
    if (n > this.quads) {
      this.quads = Math.max(n, 2 * this.quads, 256);
      g.setIndex(quadIndex(this.quads));
    }
    g.setDrawRange(0, 6 * n);
    this.object.visible = n > 0;
    this.segments = n;
  }

  get count(): number {
    return this.segments;
  }

  /** Points the glints at these lights (directions towards them, this frame). */
  setLights(key: THREE.Vector3, fill: THREE.Vector3): void {
    const u = this.object.material.uniforms;
    (u.uLight0.value as THREE.Vector3).copy(key).normalize();
    (u.uLight1.value as THREE.Vector3).copy(fill).normalize();
  }

  private prepare(renderer: THREE.WebGLRenderer, camera: THREE.Camera): void {
    const u = this.object.material.uniforms;
    renderer.getDrawingBufferSize(scratchSize);
    (u.uViewport.value as THREE.Vector2).copy(scratchSize);
    u.uCssPx.value = this.cssWidth * renderer.getPixelRatio();
    scratchInverse.copy(this.object.matrixWorld).invert();
    const eye = (u.uEye.value as THREE.Vector3).copy(scratchEye.setFromMatrixPosition(camera.matrixWorld).applyMatrix4(scratchInverse));
    const m = this.object.material;
    if (m.userData['splitterOnGlassOnly'] === true) {
      // Cracks drawn over the held glass's stencil mark need a stencil
      // buffer; without one (three's default renderer) the stencil test
      // passes everywhere, so they are depth-tested instead, their front
      // line on the face towards the eye.
      const stencil = hasStencil(renderer);
      m.depthTest = !stencil;
      // Pulled towards the eye a little: 0.3 mm off the face is within a
      // 16-bit depth step a few metres away.
      m.polygonOffset = !stencil;
      m.polygonOffsetFactor = -2;
      m.polygonOffsetUnits = -8;
      const faces = u.uFaces.value as THREE.Vector2;
      const near = Math.max(Math.abs(faces.x), Math.abs(faces.y));
      if (!stencil) faces.set(eye.z >= 0 ? near : -near, eye.z >= 0 ? -near : near);
    }
  }

  dispose(): void {
    this.object.geometry.dispose();
    this.texture?.dispose();
  }
}
