// The crack material: cracks as what they are, thin walls through the
// glass's thickness that catch the light. One quad per crack segment, all
// in one draw call: the engine's arrays (segments x0,y0,x1,y1, times t0,t1,
// strikes) sit in a float texture, two texels per segment, and each quad's
// vertex shader reads its segment by its vertex number (no per-vertex
// attributes, no instancing: a diced tempered pane has 120 000 segments).
//
//  - The quad covers the crack's wall from the front face to the back face
//    as projected on screen, widened to at least MIN_PX device pixels: seen
//    head on it is a line, seen at an angle the wall shows. Pixels are
//    antialiased by their distance to the wall, and a wall thinner than
//    MIN_PX fades instead of thinning, so no render scale aliases it.
//  - Shading: a crack wall is a mirror tilted a little out of the
//    perpendicular (hackle), differently per segment; it reflects the
//    surroundings by Fresnel and total internal reflection (bright at
//    grazing angles: that is why cracks show head on) plus glints where it
//    mirrors a light. The bright segments move as the view moves.
//  - Slow motion: each segment grows from the end the break's front
//    reached first to the front's position at `time` (seconds after the
//    impact); only segments of the strike being replayed wait for it.
import * as THREE from 'three';
import { onGlassOnly } from './stencil.js';

/** Least on-screen width of a crack, device pixels (thinner fades instead). */
export const MIN_PX = 1.5;

/** How cracks look: annealed/tempered glass, or laminated (cracks held in a film). */
export type CrackLook = 'glass' | 'laminated';

/** Uniforms shared by every crack material of a pane (and its crushed spots). */
export interface CrackUniforms {
  /** Replay clock, seconds after the replayed strike's impact (huge: all formed). */
  time: { value: number };
  /** Strike being replayed (its index in the engine's crack strikes; −1: none). */
  replayStrike: { value: number };
}

/** A replay clock and strike with every crack formed. */
export function crackUniforms(): CrackUniforms {
  return { time: { value: 1e9 }, replayStrike: { value: -1 } };
}

/**
 * Cracks that ride moving bodies: GLSL declaring `uniform highp sampler2D
 * uBodies`, `vec4 bodyTexel(int k)` (texel 2b: translation, 2b + 1: the
 * rotation quaternion of body b) and `vec3 bodyRotate(vec4 q, vec3 v)`, and
 * the uniform holding that texture.
 */
export interface CrackBodies {
  head: string;
  uniform: { value: THREE.Texture | null };
}

const VERTEX = /* glsl */ `
uniform highp sampler2D uSegments;
uniform vec2 uViewport;
uniform float uCssPx;
uniform float uWorldWidth;
uniform vec2 uFaces;
uniform float uTime;
uniform float uReplayStrike;
uniform vec3 uEye;
uniform vec3 uLight0;
uniform vec3 uLight1;
varying vec2 vCoord;
varying vec3 vExtent;
varying float vShine;
varying float vTip;
varying float vLen;

float hash11(float n) {
  return fract(sin(n * 12.9898 + 4.1414) * 43758.5453);
}

// Cracks on falling pieces ride their body (BODIES: aBody per segment).
vec4 gBodyQ = vec4(0.0, 0.0, 0.0, 1.0);
vec3 gBodyT = vec3(0.0);
vec3 toFrame(vec3 local) {
#ifdef BODIES
  return bodyRotate(gBodyQ, local) + gBodyT;
#else
  return local;
#endif
}

vec4 clipOf(vec2 p, float z) {
  return projectionMatrix * modelViewMatrix * vec4(toFrame(vec3(p, z)), 1.0);
}

vec2 screenOf(vec4 c) {
  return c.xy / c.w * 0.5 * uViewport;
}

void main() {
  // This vertex's segment and corner: texel 2k holds x0, y0, x1, y1 and
  // texel 2k + 1 holds t0, t1, strike, body.
  int segment = gl_VertexID / 4;
  int cornerId = gl_VertexID - 4 * segment;
  int w = textureSize(uSegments, 0).x;
  vec4 aSegment = texelFetch(uSegments, ivec2((2 * segment) % w, (2 * segment) / w), 0);
  vec4 meta = texelFetch(uSegments, ivec2((2 * segment + 1) % w, (2 * segment + 1) / w), 0);
  vec2 aTimes = meta.xy;
  float aStrike = meta.z;
  // The corner: x along (0, 1), y across (−1, 1).
  vec2 position = vec2(cornerId == 1 || cornerId == 2 ? 1.0 : 0.0, cornerId >= 2 ? 1.0 : -1.0);
#ifdef BODIES
  gBodyQ = bodyTexel(2 * int(meta.w) + 1);
  gBodyT = bodyTexel(2 * int(meta.w)).xyz;
#endif
  vec2 p0 = aSegment.xy;
  vec2 p1 = aSegment.zw;
  vec2 t = aTimes;
  vTip = 0.0;
  if (aStrike == uReplayStrike) {
    if (t.y < t.x) {
      p0 = aSegment.zw;
      p1 = aSegment.xy;
      t = t.yx;
    }
    if (uTime < t.x) {
      gl_Position = vec4(0.0, 0.0, 2.0, 1.0); // not formed yet: clipped away
      return;
    }
    float f = t.y > t.x ? clamp((uTime - t.x) / (t.y - t.x), 0.0, 1.0) : 1.0;
    p1 = mix(p0, p1, f);
    vTip = f < 1.0 ? 1.0 : 0.0;
  }

  // The wall's four corners: front and back face at each end.
  vec4 f0 = clipOf(p0, uFaces.x), f1 = clipOf(p1, uFaces.x);
  vec4 b0 = clipOf(p0, uFaces.y), b1 = clipOf(p1, uFaces.y);
  // Keep the ends in front of the camera (a crack running past it).
  const float NEAR_W = 1e-3;
  if (max(f0.w, f1.w) < NEAR_W) {
    gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
    return;
  }
  if (f0.w < NEAR_W) { float k = (NEAR_W - f0.w) / (f1.w - f0.w); f0 = mix(f0, f1, k); b0 = mix(b0, b1, k); }
  if (f1.w < NEAR_W) { float k = (NEAR_W - f1.w) / (f0.w - f1.w); f1 = mix(f1, f0, k); b1 = mix(b1, b0, k); }
  b0.w = max(b0.w, NEAR_W);
  b1.w = max(b1.w, NEAR_W);

  vec2 sf0 = screenOf(f0), sf1 = screenOf(f1), sb0 = screenOf(b0), sb1 = screenOf(b1);
  vec2 m0 = 0.5 * (sf0 + sb0), m1 = 0.5 * (sf1 + sb1);
  vec2 d = m1 - m0;
  float len = length(d);
  vec2 dir = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 nrm = vec2(-dir.y, dir.x);

  bool second = position.x > 0.5;
  vec4 cf = second ? f1 : f0;
  vec2 m = second ? m1 : m0;
  // Half the wall's width across the line (the face's parallax), signed
  // towards the front face, and the line's own width at this end.
  float wall = 0.5 * dot((second ? sf1 - sb1 : sf0 - sb0), nrm);
  float worldPx = uWorldWidth * projectionMatrix[1][1] * 0.5 * uViewport.y / cf.w;
  float width = max(uCssPx, worldPx);
  float drawn = max(width, ${MIN_PX.toFixed(2)});
  float halfW = abs(wall) + 0.5 * drawn + 1.0;
  float ext = 0.5 * drawn + 1.0;
  vec2 corner = m + nrm * position.y * halfW + dir * (second ? ext : -ext);
  vCoord = vec2(second ? len + ext : -ext, position.y * halfW);
  vLen = len;
  // x: half the wall, y: half the line, z: coverage (a thin line fades).
  vExtent = vec3(wall, 0.5 * drawn, width / drawn);
  vec4 c = second ? f1 : f0;
  gl_Position = vec4(corner / (0.5 * uViewport) * c.w, c.z, c.w);

  // The wall's normal: across the crack, tilted out of the perpendicular
  // by up to ±35° (hackle), per segment.
  vec2 along = normalize(aSegment.zw - aSegment.xy + vec2(1e-9, 0.0));
  float seed = float(segment);
  float tilt = (hash11(seed) - 0.5) * 1.2;
  vec3 n = normalize(vec3(-along.y * cos(tilt), along.x * cos(tilt), sin(tilt)));
  vec3 face = vec3(0.0, 0.0, 1.0);
  vec3 mid = toFrame(vec3(0.5 * (p0 + p1), 0.5 * (uFaces.x + uFaces.y)));
#ifdef BODIES
  n = bodyRotate(gBodyQ, n);
  face = bodyRotate(gBodyQ, face);
#endif
  // The view ray enters the glass (refracted at its face) and meets the
  // wall from inside: beyond the critical angle it is mirrored whole
  // (total internal reflection, why cracks shine), else by Fresnel.
  vec3 toEye = normalize(uEye - mid);
  vec3 faceN = dot(toEye, face) >= 0.0 ? face : -face;
  vec3 inside = refract(-toEye, faceN, 1.0 / 1.52);
  float cosI = abs(dot(inside, n));
  float tir = step(1.0 / (1.52 * 1.52), 1.0 - cosI * cosI);
  float reflectance = mix(0.04 + 0.96 * pow(1.0 - cosI, 5.0), 1.0, tir);
  // What the wall mirrors: the ray leaves the glass towards the room or
  // through the window; the room's light (brighter above) and glints of
  // the lamp and the sun.
  vec3 r = reflect(inside, n);
  vec3 out1 = refract(r, dot(r, face) >= 0.0 ? -face : face, 1.52);
  vec3 seen = dot(out1, out1) > 0.0 ? normalize(out1) : r;
  float room = 0.6 + 0.35 * clamp(seen.y, 0.0, 1.0);
  float glint = 1.8 * pow(max(dot(seen, uLight0), 0.0), 40.0) + 1.2 * pow(max(dot(seen, uLight1), 0.0), 14.0);
  // Walls differ: some mirror more of the room than others.
  float grain = hash11(seed + 7.0);
  vShine = reflectance * (room + glint) * (0.55 + 0.9 * grain * grain);
}
`;

const FRAGMENT = /* glsl */ `
uniform vec3 uColor;
uniform vec3 uDeep;
uniform float uOpacity;
uniform float uHalo;
uniform float uBase;
varying vec2 vCoord;
varying vec3 vExtent;
varying float vShine;
varying float vTip;
varying float vLen;

void main() {
  float wall = vExtent.x;
  float halfLine = vExtent.y;
  float across = vCoord.y;
  // The crack's edge on the front face (at +wall across the line), its
  // edge on the back face (at -wall, seen through the glass), and the wall
  // between them: a bright line, a paler one, a faint sheet.
  float front = clamp(halfLine + 0.5 - abs(across - wall), 0.0, 1.0);
  float back = clamp(halfLine + 0.5 - abs(across + wall), 0.0, 1.0);
  float inWall = clamp(abs(wall) + 0.5 - abs(across), 0.0, 1.0) * step(0.75, abs(wall));
  float outside = max(abs(across) - abs(wall) - halfLine, 0.0);
  // Soft glow around it (laminated: the film whitens along the crack).
  float halo = uHalo * exp(-outside * outside / (9.0 * halfLine * halfLine + 1.0));
  // Soft ends (the next segment overlaps them).
  float beyond = max(-vCoord.x, vCoord.x - vLen);
  float ends = clamp(halfLine + 0.5 - beyond, 0.0, 1.0);
  float shine = 1.35 * vShine + uBase;
  float lines = max(front, 0.6 * back);
  float a = max(max(lines, 0.22 * inWall), halo) * vExtent.z * ends;
  if (a < 0.003) discard;
  float depth = front >= back ? 0.0 : 1.0;
  vec3 c = mix(uColor, uDeep, max(depth, 0.6 * inWall * (1.0 - front))) * shine;
  // The running front: a small round hot point at the growing end (round
  // in screen pixels, and no wider than the crack's own wall and lines: a
  // glow filling the quad would show its rectangle).
  float toFront = vLen - vCoord.x;
  float r2 = toFront * toFront + outside * outside;
  float hot = vTip * exp(-r2 / 5.0) * step(0.0, toFront + 1.0);
  c += vec3(1.0, 0.97, 0.88) * (vTip * 0.25 + hot * 1.6);
  a = max(a, hot * max(lines, inWall) * vExtent.z);
  float alpha = a * uOpacity * clamp(0.6 + 0.4 * shine, 0.0, 1.0);
  gl_FragColor = vec4(c, clamp(alpha + vTip * 0.15 * a, 0.0, 1.0));
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
}
`;

export interface CrackMaterialOptions {
  look: CrackLook;
  /** Front and back face of the glass, pane frame z (m). */
  faces: [number, number];
  /** Draw only where the held glass marked the stencil (see stencil.ts). */
  onGlassOnly: boolean;
  uniforms: CrackUniforms;
  /** Segments ride these bodies (one body index per segment, see CrackLines.set). */
  bodies?: CrackBodies | undefined;
}

/**
 * The crack material. `onGlassOnly` (the pane's cracks) draws without a
 * depth test wherever the held glass marked the stencil, so the wall shows
 * through the glass in front of it and cracks around fallen pieces vanish
 * with them (on a renderer without a stencil buffer, CrackLines turns the
 * depth test on instead); otherwise (cracks on a falling piece)
 * depth-tested.
 */
export function crackMaterial(o: CrackMaterialOptions): THREE.ShaderMaterial {
  const laminated = o.look === 'laminated';
  const m = new THREE.ShaderMaterial({
    name: `cracks-${o.look}`,
    vertexShader: o.bodies ? o.bodies.head + VERTEX : VERTEX,
    fragmentShader: FRAGMENT,
    defines: o.bodies ? { BODIES: '' } : {},
    uniforms: {
      uSegments: { value: null },
      uBodies: o.bodies ? o.bodies.uniform : { value: null },
      uViewport: { value: new THREE.Vector2(1, 1) },
      uCssPx: { value: 1 },
      uWorldWidth: { value: laminated ? 0.0005 : 0.00025 },
      uFaces: { value: new THREE.Vector2(o.faces[0], o.faces[1]) },
      uTime: o.uniforms.time,
      uReplayStrike: o.uniforms.replayStrike,
      uEye: { value: new THREE.Vector3() },
      uLight0: { value: new THREE.Vector3(0.3, 0.8, 0.5).normalize() },
      uLight1: { value: new THREE.Vector3(0, 1, 0.2).normalize() },
      uColor: { value: new THREE.Color(laminated ? 0xf6f6f0 : 0xf2fbfa) },
      uDeep: { value: new THREE.Color(laminated ? 0xdfe6e0 : 0xb6dccb) },
      uOpacity: { value: laminated ? 0.8 : 0.95 },
      uHalo: { value: laminated ? 0.22 : 0.06 },
      // Laminated: the film whitens along the cracks whatever they mirror.
      uBase: { value: laminated ? 0.55 : 0.25 },
    },
    transparent: true,
    depthWrite: false,
    depthTest: !o.onGlassOnly,
    blending: THREE.NormalBlending,
  });
  return o.onGlassOnly ? onGlassOnly(m) : m;
}
