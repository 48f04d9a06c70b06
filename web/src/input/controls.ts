// First-person camera: look with the mouse (pointer lock, or drag without
// it), walk with W/A/S/D or the arrow keys, never through the room's boxes.
// A left click is a hit: at the screen centre when the pointer is locked,
// where the mouse points otherwise. A right click knocks the loose pieces out.

import * as THREE from 'three';
import { resolve, type Aabb, type Body } from './collide';
import { isTyping } from './focus';

export interface PointerActions {
  /** ndc: normalised device coordinates of the aim; t: the event's timeStamp. */
  hit(ndcX: number, ndcY: number, t: number): void;
  knock(): void;
}

const BODY: Body = { radius: 0.25, step: 0.3, height: 1.8 };
const EYE = 1.6;
const WALK = 2.2; // m/s
const LOOK_LOCKED = 0.0022; // rad per pixel
const LOOK_DRAG = 0.005;
const DRAG_START = 5; // px before a press counts as a drag, not a click

const MOVE_KEYS: Record<string, [number, number]> = {
  KeyW: [1, 0],
  ArrowUp: [1, 0],
  KeyS: [-1, 0],
  ArrowDown: [-1, 0],
  KeyA: [0, -1],
  ArrowLeft: [0, -1],
  KeyD: [0, 1],
  ArrowRight: [0, 1],
};


export class Controls {
  yaw = 0;
  pitch = 0;
  /** Feet position (y = floor under them). */
  readonly feet = new THREE.Vector3();
  private boxes: Aabb[] = [];
  private readonly held = new Set<string>();
  private press: { x: number; y: number; dragging: boolean } | null = null;
  private readonly abort = new AbortController();

  constructor(
    private readonly camera: THREE.PerspectiveCamera,
    private readonly canvas: HTMLCanvasElement,
    private readonly actions: PointerActions,
  ) {
    const opts = { signal: this.abort.signal };
    canvas.addEventListener('mousedown', (e) => this.onDown(e), opts);
    window.addEventListener('mousemove', (e) => this.onMove(e), opts);
    window.addEventListener('mouseup', (e) => this.onUp(e), opts);
    canvas.addEventListener('contextmenu', (e) => e.preventDefault(), opts);
    window.addEventListener('keydown', (e) => this.onKey(e, true), opts);
    window.addEventListener('keyup', (e) => this.onKey(e, false), opts);
    window.addEventListener('blur', () => this.held.clear(), opts);
  }

  get locked(): boolean {
    return document.pointerLockElement === this.canvas;
  }

  /** Asks for pointer lock; a refusal (e.g. headless) is not an error. */
  lock(): void {
    if (this.locked) return;
    try {
      const p: unknown = this.canvas.requestPointerLock();
      if (p instanceof Promise) p.catch(() => undefined);
    } catch {
      // Not available here: the unlocked mode keeps working.
    }
  }

  unlock(): void {
    if (this.locked) document.exitPointerLock();
  }

  setColliders(boxes: Aabb[]): void {
    this.boxes = boxes;
  }

  /** Stands at `feet`, looking at `target`. */
  place(feet: THREE.Vector3, target: THREE.Vector3): void {
    this.feet.copy(feet);
    this.lookAt(target);
  }

  /** Turns the view towards a world point. */
  lookAt(target: THREE.Vector3): void {
    const eye = this.eye();
    const d = target.clone().sub(eye);
    this.yaw = Math.atan2(-d.x, -d.z);
    this.pitch = Math.atan2(d.y, Math.hypot(d.x, d.z));
    this.apply();
  }

  /** Height of the eyes above the feet, m. */
  get eyeHeight(): number {
    return EYE;
  }

  eye(): THREE.Vector3 {
    return new THREE.Vector3(this.feet.x, this.feet.y + EYE, this.feet.z);
  }

  /** Walks for dt seconds with the held keys, sliding along the boxes. */
  update(dt: number): void {
    let fwd = 0;
    let side = 0;
    for (const k of this.held) {
      const m = MOVE_KEYS[k];
      if (m) {
        fwd += m[0];
        side += m[1];
      }
    }
    const len = Math.hypot(fwd, side);
    if (len > 0) {
      const speed = (WALK * dt) / len;
      const sy = Math.sin(this.yaw);
      const cy = Math.cos(this.yaw);
      const dx = (-sy * fwd + cy * side) * speed;
      const dz = (-cy * fwd - sy * side) * speed;
      const steps = Math.max(1, Math.ceil(Math.hypot(dx, dz) / (BODY.radius / 2)));
      for (let i = 0; i < steps; i++) this.moveTo(this.feet.x + dx / steps, this.feet.z + dz / steps);
    }
    this.apply();
  }

  private moveTo(x: number, z: number): void {
    const [rx, rz] = resolve(this.boxes, BODY, this.feet.y, x, z);
    this.feet.x = rx;
    this.feet.z = rz;
  }

  /** Pushes the walker out of any box it stands in (after a room change). */
  settle(): void {
    this.moveTo(this.feet.x, this.feet.z);
    this.apply();
  }

  private apply(): void {
    this.pitch = Math.max(-1.5, Math.min(1.5, this.pitch));
    this.camera.position.set(this.feet.x, this.feet.y + EYE, this.feet.z);
    this.camera.rotation.set(this.pitch, this.yaw, 0, 'YXZ');
    this.camera.updateMatrixWorld();
  }

  private turn(dx: number, dy: number, rate: number): void {
    this.yaw -= dx * rate;
    this.pitch -= dy * rate;
    this.apply();
  }

  private onDown(e: MouseEvent): void {
    if (e.button === 2) {
      e.preventDefault();
      this.actions.knock();
      return;
    }
    if (e.button !== 0) return;
    if (this.locked) {
      this.actions.hit(0, 0, e.timeStamp);
      return;
    }
    this.press = { x: e.clientX, y: e.clientY, dragging: false };
  }

  private onMove(e: MouseEvent): void {
    if (this.locked) {
      this.turn(e.movementX, e.movementY, LOOK_LOCKED);
      return;
    }
    const p = this.press;
    if (!p) return;
    if (!p.dragging && Math.hypot(e.clientX - p.x, e.clientY - p.y) > DRAG_START) {
      p.dragging = true;
      this.turn(e.clientX - p.x, e.clientY - p.y, LOOK_DRAG);
    } else if (p.dragging) {
      this.turn(e.movementX, e.movementY, LOOK_DRAG);
    }
  }

  private onUp(e: MouseEvent): void {
    const p = this.press;
    if (e.button !== 0 || !p) return;
    this.press = null;
    if (p.dragging || this.locked) return;
    const r = this.canvas.getBoundingClientRect();
    const x = ((e.clientX - r.left) / r.width) * 2 - 1;
    const y = -((e.clientY - r.top) / r.height) * 2 + 1;
    this.actions.hit(x, y, e.timeStamp);
  }

  private onKey(e: KeyboardEvent, down: boolean): void {
    if (!(e.code in MOVE_KEYS)) return;
    if (down && isTyping(e)) return;
    if (down) this.held.add(e.code);
    else this.held.delete(e.code);
    if (e.code.startsWith('Arrow')) e.preventDefault();
  }

  dispose(): void {
    this.abort.abort();
  }
}
