// The room: exactly the static boxes of `World.room()` (floor, ceiling,
// walls, the wall around the window, frame bars), so what is drawn is what
// the shards collide with; a shaped pane's frame along its outline and the
// wall around it (`RoomLayout.fill`) as the prisms the shards hit; plus,
// drawn only (flush with the ceiling and the wall), a ceiling light on each side of the window and a window to a
// bright sky behind the player: what the glass mirrors.

import * as THREE from 'three';
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js';
import { BoxKind, type Room, type RoomBox } from '../engine';
import { ceilingTiles, paintedWood, plaster, sky, woodFloor } from './textures';

export interface RoomView {
  group: THREE.Group;
  dispose(): void;
}

type RoomMaterial = THREE.MeshLambertMaterial | THREE.MeshPhongMaterial;
type Look = BoxKind | 'farWall';

/** Cheap shading for the big surfaces (software GL is fill-rate bound). */
function materials(): Record<Look, RoomMaterial> {
  return {
    // The room behind the window is painted a cooler colour, so the glass
    // reads against it.
    farWall: new THREE.MeshLambertMaterial({ map: plaster(), color: 0x8aa0b8 }),
    [BoxKind.Floor]: new THREE.MeshPhongMaterial({ map: woodFloor(), shininess: 18, specular: 0x222018 }),
    [BoxKind.Ceiling]: new THREE.MeshLambertMaterial({ map: ceilingTiles() }),
    [BoxKind.Wall]: new THREE.MeshLambertMaterial({ map: plaster() }),
    [BoxKind.Frame]: new THREE.MeshPhongMaterial({ map: paintedWood(), shininess: 40, specular: 0x333333 }),
  };
}

/**
 * A box whose UVs are world coordinates (1 texture repeat per metre), so
 * one material per kind tiles evenly over boxes of every size.
 */
function boxGeometry(box: RoomBox): THREE.BoxGeometry {
  const [hx, hy, hz] = box.half;
  const [cx, cy, cz] = box.center;
  const geo = new THREE.BoxGeometry(2 * hx, 2 * hy, 2 * hz);
  const pos = geo.getAttribute('position');
  const nrm = geo.getAttribute('normal');
  const uv = geo.getAttribute('uv');
  for (let i = 0; i < pos.count; i++) {
    const x = pos.getX(i) + cx;
    const y = pos.getY(i) + cy;
    const z = pos.getZ(i) + cz;
    const ax = Math.abs(nrm.getX(i));
    const ay = Math.abs(nrm.getY(i));
    if (ay > 0.5) uv.setXY(i, x, z);
    else if (ax > 0.5) uv.setXY(i, z, y);
    else uv.setXY(i, x, y);
  }
  uv.needsUpdate = true;
  return geo;
}

/** A box of the given size, centred at `center` (world), with world-space UVs. */
function placedBox(center: Vec3Like, half: Vec3Like): THREE.BufferGeometry {
  const geo = boxGeometry({ center, half, kind: BoxKind.Frame });
  geo.translate(...center);
  return geo;
}

/** Numbers per triangle of `Room.fill`: x0, y0, x1, y1, x2, y2, halfDepth, kind. */
export const FILL_STRIDE = 8;

/**
 * The prisms of a shaped pane's fill of one kind (frame or wall): each
 * triangle (world x, y) a prism from z = -halfDepth to +halfDepth, with its
 * two faces and three sides; UVs are world x, y (faces) or x + y and z
 * (sides), 1 repeat per metre as for the boxes. Null when there is none.
 */
export function fillGeometry(fill: Float64Array, kind: BoxKind): THREE.BufferGeometry | null {
  const pos: number[] = [];
  const uv: number[] = [];
  for (let t = 0; t + FILL_STRIDE <= fill.length; t += FILL_STRIDE) {
    if (toFillKind(fill[t + 7]) !== kind) continue;
    const half = fill[t + 6];
    const p = [0, 1, 2].map((k) => [fill[t + 2 * k], fill[t + 2 * k + 1]]);
    // Front (+z, counter-clockwise seen from +z) and back (reversed).
    for (const [x, y] of p) pos.push(x, y, half), uv.push(x, y);
    for (const [x, y] of [p[0], p[2], p[1]]) pos.push(x, y, -half), uv.push(x, y);
    for (let k = 0; k < 3; k++) {
      const [ax, ay] = p[k];
      const [bx, by] = p[(k + 1) % 3];
      // The side's outward quad (a counter-clockwise ring's right-hand side).
      const quad = [
        [ax, ay, -half],
        [bx, by, -half],
        [bx, by, half],
        [ax, ay, -half],
        [bx, by, half],
        [ax, ay, half],
      ];
      for (const [x, y, z] of quad) pos.push(x, y, z), uv.push(x + y, z);
    }
  }
  if (pos.length === 0) return null;
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
  geo.setAttribute('uv', new THREE.Float32BufferAttribute(uv, 2));
  // Indexed like the boxes, for mergeGeometries; no vertex is shared, so
  // the normals stay flat.
  geo.setIndex([...Array(pos.length / 3).keys()]);
  geo.computeVertexNormals();
  return geo;
}

/** The kind of a fill triangle (its 8th number): frame (3) or wall. */
export function toFillKind(k: number): BoxKind {
  return Math.round(k) === 3 ? BoxKind.Frame : BoxKind.Wall;
}

/**
 * The room as few meshes as it has looks (one draw call each; the glass's
 * transmission pass draws the room a second time): the boxes merged by
 * material, the lamps, the sky behind the player's window.
 */
export function buildRoom(room: Room): RoomView {
  const group = new THREE.Group();
  group.name = 'room';
  const mats = materials();
  const parts = new Map<Look, THREE.BufferGeometry[]>();
  const add = (look: Look, geo: THREE.BufferGeometry): void => {
    const list = parts.get(look) ?? [];
    list.push(geo);
    parts.set(look, list);
  };
  for (const box of room.boxes) {
    const far = box.kind === BoxKind.Wall && box.center[2] + box.half[2] < room.paneOrigin[2] - 0.01;
    add(far ? 'farWall' : box.kind, placedBox(box.center, box.half));
  }
  // A shaped pane's frame along its outline and the wall closing in on it.
  for (const kind of [BoxKind.Frame, BoxKind.Wall]) {
    const fill = fillGeometry(room.fill, kind);
    if (fill) add(kind, fill);
  }
  // A window behind the player: a frame around the sky seen through it.
  const back = room.innerMax[2] - 0.004;
  const midX = 0.5 * (room.innerMin[0] + room.innerMax[0]);
  for (const [w, h, x, y] of [
    [2.5, 0.06, 0, 2.18],
    [2.5, 0.08, 0, 0.92],
    [0.06, 1.3, -1.22, 1.55],
    [0.06, 1.3, 1.22, 1.55],
    [0.04, 1.25, 0, 1.55],
  ]) {
    add(BoxKind.Frame, placedBox([midX + x, y, back - 0.02], [w / 2, h / 2, 0.025]));
  }
  const geos: THREE.BufferGeometry[] = [];
  const merged = (list: THREE.BufferGeometry[]): THREE.BufferGeometry => {
    const geo = mergeGeometries(list);
    for (const g of list) g.dispose();
    geos.push(geo);
    return geo;
  };
  for (const [look, list] of parts) {
    const mesh = new THREE.Mesh(merged(list), mats[look]);
    // Shadows land on the floor (where the shards rest) only: receiving
    // shadows costs every pixel of a surface, and software GL is slow.
    mesh.receiveShadow = look === BoxKind.Floor;
    mesh.castShadow = look === BoxKind.Frame;
    mesh.name = `room-${look}`;
    mesh.matrixAutoUpdate = false;
    group.add(mesh);
  }
  // Ceiling lights on both sides of the window.
  const top = room.innerMax[1] - 0.006;
  const o = room.paneOrigin;
  const lamps = [0.5 * (o[2] + room.innerMax[2]), 0.5 * (o[2] + room.innerMin[2])].map((z) =>
    new THREE.BoxGeometry(1.1, 0.012, 0.42).translate(midX, top, z),
  );
  const lamp = new THREE.MeshBasicMaterial({ color: new THREE.Color(5, 4.8, 4.3), name: 'lamp' });
  const lampMesh = new THREE.Mesh(merged(lamps), lamp);
  lampMesh.name = 'room-lamps';
  lampMesh.matrixAutoUpdate = false;
  group.add(lampMesh);
  const skyMat = new THREE.MeshBasicMaterial({ map: sky(), color: new THREE.Color(4, 4, 4), name: 'sky' });
  const skyGeo = new THREE.PlaneGeometry(2.4, 1.25).rotateY(Math.PI).translate(midX, 1.55, back);
  geos.push(skyGeo);
  const view = new THREE.Mesh(skyGeo, skyMat);
  view.name = 'room-sky';
  view.matrixAutoUpdate = false;
  group.add(view);
  return {
    group,
    dispose() {
      lamp.dispose();
      skyMat.map?.dispose();
      skyMat.dispose();
      for (const g of geos) g.dispose();
      for (const m of Object.values(mats)) {
        m.map?.dispose();
        m.dispose();
      }
    },
  };
}

/** The room's inside bounds (between the walls), from its boxes. */
export interface RoomBounds {
  min: Vec3Like;
  max: Vec3Like;
}
type Vec3Like = [number, number, number];

export function roomBounds(room: Room): RoomBounds {
  const min: Vec3Like = [Infinity, Infinity, Infinity];
  const max: Vec3Like = [-Infinity, -Infinity, -Infinity];
  for (const b of room.boxes) {
    for (let a = 0; a < 3; a++) {
      min[a] = Math.min(min[a], b.center[a] - b.half[a]);
      max[a] = Math.max(max[a], b.center[a] + b.half[a]);
    }
  }
  return { min, max };
}
