// GlassPane: a breakable pane of glass as a three.js object, at any pose.
import * as THREE from 'three';
import { optionsObject } from '../options.js';
import { Pane } from '../pane.js';
import type { Shards } from '../shards.js';
import type { PaneOptions, StrikeReport } from '../types.js';
import { CrackLines } from './crackLines.js';
import type { CrackUniforms } from './crackMaterial.js';
import { mergedGeometry } from './geometry.js';
import type { GlassMaterialSet } from './glassMaterials.js';
import type { Tier } from './glassLook.js';
import { crushRadius, ImpactMarks } from './impactMarks.js';
import { CRACK_OFFSET, defaultMaterials, type GlassMaterials } from './materials.js';
import { studioEnvironment } from './studioEnvironment.js';

export { CRACK_OFFSET };

/** The options of `new GlassPane(options)`: the pane's (see `PaneOptions`:
 * metres, defaults 1.4 × 1.4 × 0.006 m annealed), and materials to use
 * instead of the defaults. */
export interface GlassPaneOptions extends PaneOptions {
  /** Any of the materials; the rest are the defaults. Materials given
   * here are the caller's: `dispose()` leaves them alone. */
  materials?: Partial<GlassMaterials> | undefined;
  /** Quality tier of the default glass: 'high' (transmission; default) or
   * 'fast' (blended, no transmission pass: cheaper on weak GPUs). */
  tier?: Tier | undefined;
  /** What the default glass reflects. Default: the scene's `environment`,
   * or where the scene has none a small built-in studio (studioEnvironment).
   * `null`: the scene's environment only (none: just the lights' highlights). */
  environment?: THREE.Texture | null | undefined;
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

const OPTIONS = ['width', 'height', 'thickness', 'glass', 'outline', 'materials', 'tier', 'environment'] as const;
const MATERIALS = ['face', 'edge', 'shardFace', 'shardEdge', 'crack'] as const;
const HIT_OPTIONS = ['direction', 'seed'] as const;

/**
 * A pane of glass as a `THREE.Object3D`: put it anywhere (position,
 * rotation, scale), `hit` it, and its meshes follow the fracture.
 *
 * Its local frame has the pane's centre at the origin, x along the width,
 * y along the height, the front face at z = +thickness/2 (metres, before
 * the object's scale). Children (in `frame`): `glass`, the held glass, and
 * `loose`, the pieces that came loose but are still in place, each one
 * merged mesh (two draw calls: faces and walls); `cracks`, the crack walls
 * (one draw call), and `impacts`, the crushed spots (one draw call).
 *
 * The default look is the simulator's: transmission glass with iron-green
 * edges, reflections of the environment, cracks that mirror the light.
 * Cracks are drawn only over glass still in the frame where the renderer
 * has a stencil buffer (`new THREE.WebGLRenderer({ stencil: true })`);
 * without one they are depth-tested, and dead-end cracks stay visible
 * where pieces fell out.
 *
 * Needs no renderer: it works in Node (geometry and matrices only); what
 * needs a canvas (the traces texture) is skipped there.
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
  /** The cracks: one quad per segment, placed by the crack material's vertex shader. */
  readonly cracks: THREE.Mesh<THREE.BufferGeometry, THREE.ShaderMaterial>;
  /** The crack segments behind `cracks` (`count`, `cssWidth`, `setLights`). */
  readonly crackLines: CrackLines;
  /** The crushed spots of the hits (`impacts.object` is the mesh). */
  readonly impacts: ImpactMarks;
  /** The default glass materials (tier, environment): used where not replaced. */
  readonly materialSet: GlassMaterialSet;
  /** The replay clock and strike of the default cracks and the crushed spots. */
  readonly crackUniforms: CrackUniforms;
  /** The pane frame (the lower-left corner), parent of the meshes. */
  readonly frame = new THREE.Group();
  readonly #owned: { dispose(): void }[] = [];
  readonly #environment: THREE.Texture | null | undefined;
  #studio: THREE.Texture | null = null;
  #reflected: THREE.Texture | null | undefined = undefined;
  #impactsShown = 0;

  /** An intact pane; throws a TypeError or RangeError for bad options. */
  constructor(options?: GlassPaneOptions) {
    super();
    const o = optionsObject('GlassPane options', options, OPTIONS, true);
    const { materials, tier, environment, ...paneOptions } = o;
    // Options are checked before the engine's pane is made (nothing to free on a throw).
    const given = optionsObject('GlassPane materials', materials, MATERIALS, true);
    for (const [key, material] of Object.entries(given)) {
      if (material !== undefined && !(material instanceof THREE.Material)) {
        throw new TypeError(`GlassPane materials: '${key}' must be a THREE.Material`);
      }
    }
    if (given['crack'] !== undefined && !(given['crack'] instanceof THREE.ShaderMaterial)) {
      throw new TypeError("GlassPane materials: 'crack' must be a THREE.ShaderMaterial (see crackMaterial)");
    }
    if (tier !== undefined && tier !== 'high' && tier !== 'fast') {
      throw new TypeError("GlassPane options: 'tier' must be 'high' or 'fast'");
    }
    if (!(environment === undefined || environment === null || environment instanceof THREE.Texture)) {
      throw new TypeError("GlassPane options: 'environment' must be a THREE.Texture or null");
    }
    this.pane = new Pane(paneOptions as PaneOptions);
    const { width, height, thickness } = this.pane;
    const laminated = this.pane.glass === 'laminated';
    const defaults = defaultMaterials({ thickness, laminated, tier: tier as Tier | undefined });
    this.#owned.push(defaults);
    this.materialSet = defaults.set;
    this.materialSet.setPaneSize(width, height);
    this.crackUniforms = defaults.uniforms;
    this.#environment = environment as THREE.Texture | null | undefined;
    const pick = <K extends keyof GlassMaterials>(k: K): GlassMaterials[K] =>
      (given[k] as GlassMaterials[K] | undefined) ?? defaults[k];
    this.materials = {
      face: pick('face'),
      edge: pick('edge'),
      shardFace: pick('shardFace'),
      shardEdge: pick('shardEdge'),
      crack: pick('crack'),
    };
    const pair = [this.materials.face, this.materials.edge];
    this.glass = new THREE.Mesh(new THREE.BufferGeometry(), pair);
    this.glass.name = 'glass';
    this.glass.renderOrder = 1;
    this.glass.onBeforeRender = (_renderer, scene) => this.#reflect(scene);
    this.loose = new THREE.Mesh(new THREE.BufferGeometry(), pair);
    this.loose.name = 'loose';
    this.loose.renderOrder = 1;
    const z = thickness / 2 + CRACK_OFFSET;
    const bounds = new THREE.Sphere(new THREE.Vector3(width / 2, height / 2, 0), Math.hypot(width, height) / 2);
    this.crackLines = new CrackLines(this.materials.crack, bounds);
    this.cracks = this.crackLines.object;
    this.impacts = new ImpactMarks(z, laminated, this.crackUniforms);
    this.impacts.object.name = 'impacts';
    // Drawn by their shaders from textures and instances: nothing for a
    // Raycaster to meet (the glass meshes are what it hits).
    this.cracks.raycast = () => {};
    this.impacts.object.raycast = () => {};
    this.frame.name = 'pane-frame';
    this.frame.position.set(-width / 2, -height / 2, 0);
    this.frame.add(this.glass, this.loose, this.cracks, this.impacts.object);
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
    if (report.broke && report.hit === 'glass') {
      this.impacts.add(at.x, at.y, crushRadius(report.energy, this.pane.glass === 'laminated'), this.pane.strikeCount - 1);
      this.#impactsShown = this.pane.strikeCount;
    }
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
    const cracks = this.pane.cracks();
    this.crackLines.set(cracks.segments, cracks.times, cracks.strikes);
    // After `pane.reset()` the crushed spots go with the cracks.
    if (this.pane.strikeCount < this.#impactsShown) {
      this.impacts.clear();
      this.#impactsShown = 0;
    }
  }

  /** Aims the cracks' glints at two lights (world directions towards them). */
  setLights(key: THREE.Vector3, fill: THREE.Vector3): void {
    this.updateWorldMatrix(true, false);
    const toFrame = new THREE.Matrix3().setFromMatrix4(this.frame.matrixWorld).invert();
    this.crackLines.setLights(key.clone().applyMatrix3(toFrame), fill.clone().applyMatrix3(toFrame));
  }

  /** Frees the geometries, the textures and the default materials (not
   * those given) and the engine's pane. The object is unusable afterwards. */
  dispose(): void {
    for (const o of [this.glass, this.loose]) o.geometry.dispose();
    this.crackLines.dispose();
    this.impacts.dispose();
    for (const m of this.#owned) m.dispose();
    this.#studio?.dispose();
    this.pane.free();
    this.removeFromParent();
  }

  /** Before the held glass draws: the default glass's environment, as the option says. */
  #reflect(scene: THREE.Scene): void {
    let map: THREE.Texture | null;
    if (this.#environment !== undefined) map = this.#environment;
    else if (scene.environment) map = null; // three uses the scene's
    else map = this.#studio ??= studioEnvironment();
    if (map === this.#reflected) return;
    this.#reflected = map;
    this.materialSet.setEnvironment(map);
  }

  #replace(object: THREE.Mesh, geometry: THREE.BufferGeometry): void {
    object.geometry.dispose();
    object.geometry = geometry;
  }
}
