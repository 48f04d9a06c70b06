// A clean window's faint traces (wiping arcs, prints, dust), drawn on a 2D
// canvas: no image file to load. Without a DOM (Node) there is no canvas,
// and the glass is drawn perfectly clean instead.
import * as THREE from 'three';
import { seeded } from './random.js';

/** Texels along each side of the traces texture (1 m of glass per repeat). */
const SIZE = 512;

/** What this draws with of a 2D canvas context (the package needs no DOM types). */
interface Painter {
  fillStyle: unknown;
  strokeStyle: unknown;
  lineWidth: number;
  fillRect(x: number, y: number, w: number, h: number): void;
  beginPath(): void;
  arc(x: number, y: number, r: number, a0: number, a1: number): void;
  stroke(): void;
  fill(): void;
}

/** What this needs of `document` (present in browsers, absent in Node). */
interface CanvasMaker {
  createElement(tag: 'canvas'): {
    width: number;
    height: number;
    getContext(kind: '2d'): Painter | null;
  };
}

/**
 * The traces texture, 1 m per repeat: red is the share of light the glass
 * lets through (0.93–1), green its roughness (0.02–0.27). Barely there, as
 * on real glass, but it catches the light. `null` where there is no DOM
 * canvas (Node, workers): materials then go without it.
 */
export function glassTraces(): THREE.Texture | null {
  const doc = (globalThis as { document?: CanvasMaker }).document;
  const canvas = doc?.createElement('canvas');
  if (!canvas) return null;
  canvas.width = SIZE;
  canvas.height = SIZE;
  const g = canvas.getContext('2d');
  if (!g) return null;
  paintTraces(g, SIZE, seeded(29));
  const t = new THREE.CanvasTexture(canvas as never);
  t.name = 'splitter-glass traces';
  t.wrapS = THREE.RepeatWrapping;
  t.wrapT = THREE.RepeatWrapping;
  t.colorSpace = THREE.NoColorSpace;
  t.anisotropy = 4;
  return t;
}

function paintTraces(g: Painter, s: number, rand: () => number): void {
  g.fillStyle = 'rgb(255,6,0)';
  g.fillRect(0, 0, s, s);
  // Wiping arcs.
  for (let k = 0; k < 22; k++) {
    const x = rand() * s;
    const y = rand() * s;
    const r = s * (0.12 + 0.3 * rand());
    const a0 = rand() * Math.PI * 2;
    g.strokeStyle = `rgba(${244 + Math.floor(rand() * 8)},${20 + Math.floor(rand() * 25)},0,${0.15 + 0.25 * rand()})`;
    g.lineWidth = 4 + rand() * 14;
    g.beginPath();
    g.arc(x, y, r, a0, a0 + 0.6 + rand() * 1.4);
    g.stroke();
  }
  // Prints and dust.
  for (let k = 0; k < 1400; k++) {
    const v = 242 + Math.floor(rand() * 12);
    g.fillStyle = `rgba(${v},${30 + Math.floor(rand() * 40)},0,${0.25 + 0.45 * rand()})`;
    const d = rand() < 0.985 ? 0.5 + rand() * 1 : 2 + rand() * 4;
    g.beginPath();
    g.arc(rand() * s, rand() * s, d, 0, Math.PI * 2);
    g.fill();
  }
}
