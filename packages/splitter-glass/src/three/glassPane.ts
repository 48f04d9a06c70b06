// GlassPane: a breakable pane of glass as a three.js object, at any pose.
import * as THREE from 'three';
import { optionsObject } from '../options.js';
import { Pane } from '../pane.js';
import type { Shards } from '../shards.js';
import type { PaneOptions, StrikeReport } from '../types.js';
import { crackGeometry, mergedGeometry } from './geometry.js';
import { defaultMaterials, type GlassMaterials } from './materials.js';

/** Cracks are drawn this far outside the faces, metres (no z-fighting). */
export const CRACK_OFFSET = 0.0003;

/** The options of `new GlassPane(options)`: the pane's (see `PaneOptions`:
 * metres, defaults 1.4 × 1.4 × 0.006 m annealed), and materials to use
 * instead of the defaults. */
export interface GlassPaneOptions extends PaneOptions {
  /** Any of the three materials; the rest are the defaults. Materials
   * given here are the caller's: `dispose()` leaves them alone. */
  materials?: Partial<GlassMaterials> | undefined;
}

/** The options of `hit`. */
export interface HitOptions {
  /** Where the projectile travels, world frame (any length; default:
   * straight into the pane). The engine takes the part of the velocity
   * along the pane's normal in the world: `velocity × |cos θ|`. */
  direction?: THREE.Vector3 | undefined;
  /** Seed of the strike's random stream (see `StrikeOptions.seed`). */
  seed?: number | undefined;
}

/** Events of a GlassPane (`addEventListener`). */
export interface GlassPaneEventMap extends THREE.Object3DEventMap {
  /** A hit cracked the glass. */
  break: { report: StrikeReport };
  /** Pieces came loose (they fall once knocked out: `pane.knockOutLoose()`);
   * `count` is how many are loose now. */
  shardsloose: { count: number };
}

const OPTIONS = ['width', 'height', 'thickness', 'glass', 'outline', 'materials'] as const;
const HIT_OPTIONS = ['direction', 'seed'] as const;

/**
 * A pane of glass as a `THREE.Object3D`: put it anywhere (position,
 * rotation, scale), `hit` it, and its meshes follow the fracture.
 *
 * Its local frame has the pane's centre at the origin, x along the width,
 * y along the height, the front face at z = +thickness/2 (metres, before
 * the object's scale). Children: `glass`, the held glass, and `loose`, the
 * pieces that came loose but are still in place, each one merged mesh
 * (two draw calls: faces and walls), and `cracks`, one line set.
 *
 * Needs no renderer: it works in Node (geometry and matrices only).
 */
export class GlassPane extends THREE.Object3D<GlassPaneEventMap> {
  /** The engine's pane (pane frame: origin at the lower-left corner). */
  readonly pane: Pane;
  /** The materials in use (replace `glass.material` etc. to change them). */
  readonly materials: GlassMaterials;
  /** The held glass: every piece the frame holds. */
  readonly glass: THREE.Mesh<THREE.BufferGeometry, THREE.Material[]>;
  /** Loose pieces still in place (knocked out by a hit or `knockOutLoose`). */
  readonly loose: THREE.Mesh<THREE.BufferGeometry, THREE.Material[]>;
  /** The crack lines on both faces. */
  readonly cracks: THREE.LineSegments<THREE.BufferGeometry, THREE.LineBasicMaterial>;
  /** The pane frame (the lower-left corner), parent of the meshes. */
  readonly frame = new THREE.Group();
  readonly #owned: THREE.Material[];

  /** An intact pane; throws a TypeError or RangeError for bad options. */
  constructor(options?: GlassPaneOptions) {
    super();
    const o = optionsObject('GlassPane options', options, OPTIONS, true);
    const { materials, ...paneOptions } = o;
    // Materials are checked before the engine's pane is made (nothing to free on a throw).
    const given = optionsObject('GlassPane materials', materials, ['face', 'edge', 'crack'], true);
    for (const [key, material] of Object.entries(given)) {
      if (material !== undefined && !(material instanceof THREE.Material)) {
        throw new TypeError(`GlassPane materials: '${key}' must be a THREE.Material`);
      }
    }
    this.pane = new Pane(paneOptions as PaneOptions);
    const defaults = defaultMaterials();
    const pick = <K extends keyof GlassMaterials>(k: K): GlassMaterials[K] =>
      (given[k] as GlassMaterials[K] | undefined) ?? defaults[k];
    this.materials = { face: pick('face'), edge: pick('edge'), crack: pick('crack') };
    this.#owned = [];
    for (const k of ['face', 'edge', 'crack'] as const) {
      if (given[k] === undefined) this.#owned.push(defaults[k]);
      else defaults[k].dispose();
    }
    const pair = [this.materials.face, this.materials.edge];
    this.glass = new THREE.Mesh(new THREE.BufferGeometry(), pair);
    this.glass.name = 'glass';
    this.loose = new THREE.Mesh(new THREE.BufferGeometry(), pair);
    this.loose.name = 'loose';
    this.cracks = new THREE.LineSegments(new THREE.BufferGeometry(), this.materials.crack);
    this.cracks.name = 'cracks';
    this.frame.name = 'pane-frame';
    this.frame.position.set(-this.pane.width / 2, -this.pane.height / 2, 0);
    this.frame.add(this.glass, this.loose, this.cracks);
    this.add(this.frame);
    this.name = 'GlassPane';
    this.refresh();
  }

  /** Width, height, thickness: metres (the pane's own, before scale). */
  get width(): number {
    return this.pane.width;
  }
  get height(): number {
    return this.pane.height;
  }
  get thickness(): number {
    return this.pane.thickness;
  }

  /**
   * Strikes the pane at `worldPoint` (world frame; taken onto the pane's
   * plane) at `velocity` m/s along `options.direction`, updates the meshes
   * and returns the strike's report. Fires `break` when it cracked the
   * glass and `shardsloose` when pieces came loose. Throws a RangeError
   * for a point off the pane (the message names x or y, pane frame) or a
   * velocity out of range, a TypeError for values of the wrong type.
   */
  hit(worldPoint: THREE.Vector3, velocity: number, options?: HitOptions): StrikeReport {
    const o = optionsObject('hit options', options, HIT_OPTIONS, true);
    if (!(worldPoint instanceof THREE.Vector3)) {
      throw new TypeError('hit: worldPoint must be a THREE.Vector3');
    }
    if (typeof velocity !== 'number') throw new TypeError('hit: velocity must be a number (m/s)');
    const direction = o.direction;
    if (direction !== undefined && !(direction instanceof THREE.Vector3)) {
      throw new TypeError('hit: direction must be a THREE.Vector3 (world frame)');
    }
    this.updateWorldMatrix(true, true);
    const at = this.frame.worldToLocal(worldPoint.clone());
    let speed = velocity;
    if (direction !== undefined) {
      const length = direction.length();
      if (!(length > 0)) throw new RangeError('hit: direction must not be zero');
      // The pane's normal in the world (the normal matrix keeps it normal
      // under any scale), and the part of the velocity along it.
      const normal = new THREE.Vector3(0, 0, 1).applyNormalMatrix(new THREE.Matrix3().getNormalMatrix(this.frame.matrixWorld));
      speed = (velocity * Math.abs(direction.dot(normal))) / length;
    }
    const looseBefore = this.pane.looseCount;
    const report = this.pane.strike({ x: at.x, y: at.y, velocity: speed, seed: o.seed as number | undefined });
    this.refresh();
    if (report.broke) this.dispatchEvent({ type: 'break', report });
    if (this.pane.looseCount > looseBefore) this.dispatchEvent({ type: 'shardsloose', count: this.pane.looseCount });
    return report;
  }

  /**
   * Strikes where a Raycaster met this pane (`intersection.point`), at
   * `velocity` m/s; the direction defaults to the ray's when
   * `options.direction` is not given and `ray` is. As `hit`.
   */
  hitIntersection(
    intersection: THREE.Intersection,
    velocity: number,
    options?: HitOptions & { ray?: THREE.Ray | undefined },
  ): StrikeReport {
    const o = optionsObject('hitIntersection options', options, [...HIT_OPTIONS, 'ray'], true);
    const ray = o.ray;
    if (!(ray === undefined || ray instanceof THREE.Ray)) throw new TypeError('hitIntersection: ray must be a THREE.Ray');
    const direction = (o.direction as THREE.Vector3 | undefined) ?? ray?.direction;
    return this.hit(intersection.point, velocity, { direction, seed: o.seed as number | undefined });
  }

  /** Rebuilds the meshes from the engine's pane (after changing `pane`
   * directly, e.g. `pane.knockOutLoose()` or `pane.reset()`). */
  refresh(): void {
    const shards: Shards = this.pane.shards();
    const { width, height, thickness } = this.pane;
    const bounds = new THREE.Box3(new THREE.Vector3(0, 0, -thickness / 2), new THREE.Vector3(width, height, thickness / 2));
    this.#replace(this.glass, mergedGeometry(shards, (i) => shards.loose[i] === 0, bounds));
    this.#replace(this.loose, mergedGeometry(shards, (i) => shards.loose[i] === 1, bounds));
    const z = this.pane.thickness / 2 + CRACK_OFFSET;
    this.#replace(this.cracks, crackGeometry(this.pane.cracks().segments, z));
  }

  /** Frees the geometries, the default materials (not those given) and the
   * engine's pane. The object is unusable afterwards. */
  dispose(): void {
    for (const o of [this.glass, this.loose, this.cracks]) o.geometry.dispose();
    for (const m of this.#owned) m.dispose();
    this.pane.free();
    this.removeFromParent();
  }

  #replace(object: THREE.Mesh | THREE.LineSegments, geometry: THREE.BufferGeometry): void {
    object.geometry.dispose();
    object.geometry = geometry;
  }
}
