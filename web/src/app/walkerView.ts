// Where the walker can go and where it starts: the room's boxes and the
// glass as colliders, and a first view of the whole pane.

import * as THREE from 'three';
import type { Room } from '../engine';
import { rayDistance, type Aabb } from '../input/collide';
import type { Controls } from '../input/controls';

export interface PaneSize {
  /** m */
  width: number;
  /** m */
  height: number;
  /** m */
  thickness: number;
}

/** The room's boxes and the glass itself, as walker colliders (world frame, m). */
export function walkerColliders(room: Room, pane: PaneSize): Aabb[] {
  const out: Aabb[] = room.boxes.map((b) => ({
    min: [b.center[0] - b.half[0], b.center[1] - b.half[1], b.center[2] - b.half[2]],
    max: [b.center[0] + b.half[0], b.center[1] + b.half[1], b.center[2] + b.half[2]],
  }));
  const o = room.paneOrigin;
  out.push({
    min: [o[0], o[1], o[2] - pane.thickness / 2],
    max: [o[0] + pane.width, o[1] + pane.height, o[2] + pane.thickness / 2],
  });
  return out;
}

/**
 * Puts the walker a few steps in front of the window, looking at its
 * centre, far enough back that the whole pane is in view below the HUD's
 * top strip (and not past the room's back wall).
 */
export function placeBeforePane(controls: Controls, camera: THREE.PerspectiveCamera, room: Room, pane: PaneSize, colliders: Aabb[]): void {
  const o = room.paneOrigin;
  const { width, height, thickness } = pane;
  const cx = o[0] + width / 2;
  const front = o[2] + thickness / 2;
  const free = rayDistance(colliders, [cx, 1.2, front + 0.05], [0, 0, 1]);
  const tanV = Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
  const fit = Math.max(height / 2 / (0.74 * tanV), width / 2 / (0.9 * tanV * camera.aspect));
  const dist = Math.max(0.6, Math.min(Math.max(1.6, fit), free - 0.6));
  controls.place(new THREE.Vector3(cx, 0, front + dist), new THREE.Vector3(cx, o[1] + height / 2, front));
  controls.settle();
}
