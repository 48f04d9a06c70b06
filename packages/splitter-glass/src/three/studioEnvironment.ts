// A default environment for glass in a scene that has none: without
// anything to reflect, glass shows only the lights' highlights and looks
// like nothing. A small procedural studio as an equirectangular HDR image
// (half floats, no image file, no GPU needed to make it): a soft, bright
// box light above in front, a tall strip light to the left, a dim panel
// behind, a pale ceiling and a dark floor. three.js prefilters it for the
// physical materials on first use (PMREM).
import * as THREE from 'three';

/** Texels around (longitude) and from pole to pole (latitude). */
const WIDTH = 256;
const HEIGHT = 128;

/** A light of the studio: a direction (towards it), an angular size (rad), a radiance. */
interface Panel {
  dir: THREE.Vector3;
  /** Half-angle across x, y of the panel's own frame, radians. */
  size: [number, number];
  radiance: number;
}

const PANELS: Panel[] = [
  { dir: new THREE.Vector3(0.35, 0.75, 0.55).normalize(), size: [0.4, 0.25], radiance: 2.6 },
  { dir: new THREE.Vector3(-0.9, 0.15, 0.4).normalize(), size: [0.1, 0.55], radiance: 1.6 },
  { dir: new THREE.Vector3(0.1, 0.25, -1).normalize(), size: [0.5, 0.25], radiance: 0.6 },
];

/** Radiance seen along `d` (unit, world frame), linear RGB into `out`. */
function radiance(d: THREE.Vector3, out: THREE.Color): THREE.Color {
  // Walls: pale above the horizon, a dark floor below, a soft horizon line.
  const up = d.y;
  if (up >= 0) out.setRGB(0.16 + 0.1 * up, 0.17 + 0.1 * up, 0.19 + 0.12 * up);
  else out.setRGB(0.05 - 0.02 * up, 0.048 - 0.02 * up, 0.045 - 0.02 * up);
  for (const p of PANELS) {
    const along = d.dot(p.dir);
    if (along <= 0) continue;
    // The panel's frame: x horizontal, y up the panel.
    const x = new THREE.Vector3(-p.dir.z, 0, p.dir.x).normalize();
    const y = new THREE.Vector3().crossVectors(p.dir, x);
    const u = Math.atan2(d.dot(x), along) / p.size[0];
    const v = Math.atan2(d.dot(y), along) / p.size[1];
    // A soft-edged rectangle.
    const edge = Math.max(Math.abs(u), Math.abs(v));
    const k = 1 - THREE.MathUtils.smoothstep(edge, 0.85, 1.05);
    if (k > 0) out.addScalar(p.radiance * k);
  }
  return out;
}

/**
 * The studio environment: a new equirectangular `DataTexture` (half float
 * RGBA, 256 × 128), to be set as `envMap` or `scene.environment`; the
 * caller disposes it.
 */
export function studioEnvironment(): THREE.DataTexture {
  const data = new Uint16Array(4 * WIDTH * HEIGHT);
  const d = new THREE.Vector3();
  const c = new THREE.Color();
  for (let row = 0; row < HEIGHT; row++) {
    // three's equirectangular lookup: v = asin(y) / π + 0.5, row 0 at the bottom.
    const lat = ((row + 0.5) / HEIGHT - 0.5) * Math.PI;
    for (let col = 0; col < WIDTH; col++) {
      // u = atan2(z, x) / 2π + 0.5.
      const lon = ((col + 0.5) / WIDTH - 0.5) * 2 * Math.PI;
      d.set(Math.cos(lat) * Math.cos(lon), Math.sin(lat), Math.cos(lat) * Math.sin(lon));
      radiance(d, c);
      const o = 4 * (row * WIDTH + col);
      data[o] = THREE.DataUtils.toHalfFloat(c.r);
      data[o + 1] = THREE.DataUtils.toHalfFloat(c.g);
      data[o + 2] = THREE.DataUtils.toHalfFloat(c.b);
      data[o + 3] = THREE.DataUtils.toHalfFloat(1);
    }
  }
  const t = new THREE.DataTexture(data, WIDTH, HEIGHT, THREE.RGBAFormat, THREE.HalfFloatType);
  t.name = 'splitter-glass studio';
  t.mapping = THREE.EquirectangularReflectionMapping;
  t.colorSpace = THREE.LinearSRGBColorSpace;
  t.magFilter = THREE.LinearFilter;
  t.minFilter = THREE.LinearFilter;
  t.generateMipmaps = false;
  t.needsUpdate = true;
  return t;
}
