// Rigid-body transforms on the GPU: one float texture with two texels per
// body (translation, then rotation quaternion), updated in place from the
// physics' array after each step. Meshes merged from many bodies carry a
// body index per vertex and move in the vertex shader, so every falling
// piece is drawn in one call and a step costs one texture upload, no
// per-body objects and no allocation.

import * as THREE from 'three';

/** GLSL: the body transform texture and a vertex's move (pane frame → world). */
export const BODY_HEAD = /* glsl */ `
uniform highp sampler2D uBodies;
attribute float aBody;
vec4 bodyTexel(int k) {
  int w = textureSize(uBodies, 0).x;
  return texelFetch(uBodies, ivec2(k % w, k / w), 0);
}
vec3 bodyRotate(vec4 q, vec3 v) {
  return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v);
}
`;

/** Texture width in texels (rows are added as bodies come). */
const WIDTH = 1024;

export class BodyTransforms {
  private data: Float32Array;
  readonly texture: THREE.DataTexture;
  readonly uniform: { value: THREE.DataTexture };
  private bodies = 0;

  constructor(capacity = 512) {
    this.data = new Float32Array(0);
    this.texture = this.makeTexture(capacity);
    this.uniform = { value: this.texture };
  }

  private makeTexture(capacity: number): THREE.DataTexture {
    const rows = Math.max(1, Math.ceil((2 * capacity) / WIDTH));
    this.data = new Float32Array(4 * WIDTH * rows);
    const t = new THREE.DataTexture(this.data, WIDTH, rows, THREE.RGBAFormat, THREE.FloatType);
    t.minFilter = THREE.NearestFilter;
    t.magFilter = THREE.NearestFilter;
    t.generateMipmaps = false;
    t.needsUpdate = true;
    return t;
  }

  /** Room for at least `n` bodies (a new, larger image when needed). */
  reserve(n: number): void {
    if (2 * n <= this.data.length / 4) return;
    const old = this.data;
    const capacity = Math.max(n, (this.data.length / 8) * 2);
    const rows = Math.ceil((2 * capacity) / WIDTH);
    this.data = new Float32Array(4 * WIDTH * rows);
    this.data.set(old);
    this.texture.image = { data: this.data, width: WIDTH, height: rows };
    // three.js allocates a texture's GPU storage once (texStorage2D) and
    // then only uploads into it: a taller image needs new storage, which
    // dispose() makes it allocate at the next use (else WebGL refuses the
    // upload: "Offset overflows texture dimensions").
    this.texture.dispose();
    this.texture.needsUpdate = true;
  }

  get count(): number {
    return this.bodies;
  }

  /**
   * Copies the physics' transforms (7 per body: tx, ty, tz, qx, qy, qz,
   * qw) in; returns true when any body moved by more than `epsilon`.
   */
  update(transforms: Float32Array, bodies: number, epsilon = 1e-6): boolean {
    this.reserve(bodies);
    const d = this.data;
    let moved = bodies !== this.bodies;
    for (let b = 0; b < bodies; b++) {
      const o = 7 * b;
      const k = 8 * b;
      for (let j = 0; j < 3; j++) {
        const v = transforms[o + j];
        if (Math.abs(d[k + j] - v) > epsilon) moved = true;
        d[k + j] = v;
      }
      d[k + 3] = 1;
      for (let j = 0; j < 4; j++) {
        const v = transforms[o + 3 + j];
        if (Math.abs(d[k + 4 + j] - v) > epsilon) moved = true;
        d[k + 4 + j] = v;
      }
    }
    this.bodies = bodies;
    if (moved) this.texture.needsUpdate = true;
    return moved;
  }

  /** Translation and rotation of body `b` as last updated. */
  read(b: number, position: THREE.Vector3, rotation: THREE.Quaternion): void {
    const d = this.data;
    const k = 8 * b;
    position.set(d[k], d[k + 1], d[k + 2]);
    rotation.set(d[k + 4], d[k + 5], d[k + 6], d[k + 7]);
  }

  clear(): void {
    this.bodies = 0;
    this.data.fill(0);
    this.texture.needsUpdate = true;
  }

  dispose(): void {
    this.texture.dispose();
  }
}

/**
 * Makes `material` move each vertex by its body's transform (attribute
 * `aBody`, texture `transforms`): positions and normals, so lighting,
 * reflections, transmission and shadows follow the piece.
 */
export function movedByBodies<M extends THREE.Material>(material: M, transforms: BodyTransforms, key: string): M {
  const before = material.onBeforeCompile;
  material.onBeforeCompile = (shader, renderer) => {
    before.call(material, shader, renderer);
    shader.uniforms.uBodies = transforms.uniform;
    shader.vertexShader = BODY_HEAD + shader.vertexShader
      .replace(
        '#include <beginnormal_vertex>',
        '#include <beginnormal_vertex>\nvec4 bodyQ = bodyTexel(2 * int(aBody) + 1);\nobjectNormal = bodyRotate(bodyQ, objectNormal);',
      )
      .replace(
        '#include <begin_vertex>',
        '#include <begin_vertex>\ntransformed = bodyRotate(bodyTexel(2 * int(aBody) + 1), transformed) + bodyTexel(2 * int(aBody)).xyz;',
      );
  };
  const baseKey = material.customProgramCacheKey.bind(material);
  material.customProgramCacheKey = () => `${baseKey()}|bodies-${key}`;
  return material;
}
