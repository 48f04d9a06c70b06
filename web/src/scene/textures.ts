// Small procedural textures of the room drawn on a 2D canvas: no image
// files to load.

import * as THREE from 'three';
import { seeded } from '../random';

type Painter = (g: CanvasRenderingContext2D, size: number, rand: () => number) => void;

function canvasTexture(size: number, seed: number, paint: Painter): THREE.CanvasTexture {
  const canvas = document.createElement('canvas');
  canvas.width = size;
  canvas.height = size;
  const g = canvas.getContext('2d');
  if (!g) throw new Error('2D canvas unavailable');
  paint(g, size, seeded(seed));
  const tex = new THREE.CanvasTexture(canvas);
  tex.wrapS = THREE.RepeatWrapping;
  tex.wrapT = THREE.RepeatWrapping;
  tex.colorSpace = THREE.SRGBColorSpace;
  tex.anisotropy = 4;
  return tex;
}

function speckle(g: CanvasRenderingContext2D, size: number, rand: () => number, n: number, alpha: number): void {
  for (let i = 0; i < n; i++) {
    const v = Math.floor(rand() * 255);
    g.fillStyle = `rgba(${v},${v},${v},${alpha})`;
    g.fillRect(rand() * size, rand() * size, 1 + rand() * 2, 1 + rand() * 2);
  }
}

/** Oak floor boards, one texture = 1 m × 1 m (four boards, staggered joints). */
export function woodFloor(): THREE.CanvasTexture {
  return canvasTexture(256, 7, (g, s, rand) => {
    const boards = 4;
    const bw = s / boards;
    for (let b = 0; b < boards; b++) {
      const tone = 120 + rand() * 40;
      g.fillStyle = `rgb(${tone + 40},${tone}, ${tone * 0.6})`;
      g.fillRect(b * bw, 0, bw, s);
      for (let k = 0; k < 40; k++) {
        const x = b * bw + rand() * bw;
        g.strokeStyle = `rgba(70,40,20,${0.08 + rand() * 0.12})`;
        g.lineWidth = 0.5 + rand();
        g.beginPath();
        g.moveTo(x, 0);
        g.bezierCurveTo(x + rand() * 6 - 3, s / 3, x + rand() * 6 - 3, (2 * s) / 3, x, s);
        g.stroke();
      }
      g.fillStyle = 'rgba(40,25,10,0.7)';
      g.fillRect(b * bw, 0, 1.5, s);
      g.fillRect(b * bw, ((b * 0.37) % 1) * s, bw, 1.5);
    }
  });
}

/** Off-white plaster, 1 m per repeat. */
export function plaster(): THREE.CanvasTexture {
  return canvasTexture(128, 11, (g, s, rand) => {
    g.fillStyle = '#d9d4c8';
    g.fillRect(0, 0, s, s);
    speckle(g, s, rand, 1800, 0.05);
  });
}

/** Ceiling tiles (0.5 m squares), 1 m per repeat. */
export function ceilingTiles(): THREE.CanvasTexture {
  return canvasTexture(128, 13, (g, s, rand) => {
    g.fillStyle = '#eeeeea';
    g.fillRect(0, 0, s, s);
    speckle(g, s, rand, 900, 0.05);
    g.fillStyle = '#b8b8b0';
    g.fillRect(0, 0, s, 2);
    g.fillRect(0, s / 2, s, 2);
    g.fillRect(0, 0, 2, s);
    g.fillRect(s / 2, 0, 2, s);
  });
}

/** Painted wood for the window frame, 1 m per repeat. */
export function paintedWood(): THREE.CanvasTexture {
  return canvasTexture(64, 17, (g, s, rand) => {
    g.fillStyle = '#f2f0ea';
    g.fillRect(0, 0, s, s);
    for (let k = 0; k < 20; k++) {
      g.fillStyle = `rgba(120,110,90,${0.03 + rand() * 0.05})`;
      g.fillRect(0, rand() * s, s, 1);
    }
  });
}

/** A bright sky seen through a window: deep blue above, hazy towards the horizon, a few soft clouds. */
export function sky(): THREE.CanvasTexture {
  const t = canvasTexture(256, 23, (g, s, rand) => {
    const grad = g.createLinearGradient(0, 0, 0, s);
    grad.addColorStop(0, '#6f9fd8');
    grad.addColorStop(0.65, '#b9d3ee');
    grad.addColorStop(1, '#e8eef2');
    g.fillStyle = grad;
    g.fillRect(0, 0, s, s);
    for (let k = 0; k < 14; k++) {
      const x = rand() * s;
      const y = s * (0.15 + 0.45 * rand());
      const r = s * (0.05 + 0.08 * rand());
      const c = g.createRadialGradient(x, y, 0, x, y, r);
      c.addColorStop(0, 'rgba(255,255,255,0.55)');
      c.addColorStop(1, 'rgba(255,255,255,0)');
      g.fillStyle = c;
      g.beginPath();
      g.ellipse(x, y, r * 1.8, r, 0, 0, 2 * Math.PI);
      g.fill();
    }
    // Distant trees along the bottom.
    g.fillStyle = 'rgba(70,95,70,0.85)';
    for (let x = 0; x < s; x += 3) {
      const h = s * (0.06 + 0.05 * rand());
      g.fillRect(x, s - h, 3, h);
    }
  });
  t.wrapS = THREE.ClampToEdgeWrapping;
  t.wrapT = THREE.ClampToEdgeWrapping;
  return t;
}

// The glass's own traces texture is splitter-glass/three's glassTraces().
