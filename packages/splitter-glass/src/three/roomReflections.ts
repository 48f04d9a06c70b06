// What the glass reflects: the room itself. The scene (without the glass
// and whatever is given to hide) is rendered into a cube map from a point
// in front of the pane and prefiltered by three's PMREMGenerator, so the
// physical materials' Fresnel reflections show the walls, the floor and the
// lights around, sharp on smooth glass and blurred on rough edges. Done
// once per room (call again when the room changes). Needs a WebGLRenderer.
import * as THREE from 'three';

/** Captures a scene as the environment its glass reflects. */
export class RoomReflections {
  private target: THREE.WebGLRenderTarget | null = null;

  constructor(private readonly renderer: THREE.WebGLRenderer) {}

  /**
   * Captures `scene` seen from `at` (world, metres) with `hide` hidden and
   * sets it as the scene's environment; returns the texture.
   */
  capture(scene: THREE.Scene, at: THREE.Vector3, hide: readonly THREE.Object3D[]): THREE.Texture {
    const shown = hide.map((o) => o.visible);
    const environment = scene.environment;
    hide.forEach((o) => (o.visible = false));
    scene.environment = null;
    const pmrem = new THREE.PMREMGenerator(this.renderer);
    try {
      const target = pmrem.fromScene(scene, 0, 0.05, 40, { size: 256, position: at });
      this.target?.dispose();
      this.target = target;
    } finally {
      pmrem.dispose();
      hide.forEach((o, i) => (o.visible = shown[i]));
      scene.environment = environment;
    }
    scene.environment = this.target.texture;
    return this.target.texture;
  }

  /** Frees the captured environment. */
  dispose(): void {
    this.target?.dispose();
    this.target = null;
  }
}
