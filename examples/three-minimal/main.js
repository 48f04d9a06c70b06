// A pane of glass at a tilted pose in a three.js scene: click it to break
// it; its shards fall onto the floor through rapier.js and splitter-glass/rapier.
import * as THREE from 'three';
import RAPIER from '@dimforge/rapier3d-compat';
import { GlassPane } from 'splitter-glass/three';
import { RapierGlass } from 'splitter-glass/rapier';

await RAPIER.init();
const world = new RAPIER.World({ x: 0, y: -9.81, z: 0 }); // steps of 1/60 s

const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1d2229);
const camera = new THREE.PerspectiveCamera(45, innerWidth / innerHeight, 0.05, 50);
camera.position.set(1.3, 1.6, 2.4);
camera.lookAt(0, 0.7, 0);
const renderer = new THREE.WebGLRenderer({ antialias: true, stencil: true }); // stencil: cracks only on glass
renderer.setPixelRatio(devicePixelRatio);
renderer.setSize(innerWidth, innerHeight);
document.body.append(renderer.domElement);
scene.add(new THREE.HemisphereLight(0xdde8ff, 0x2a2a2a, 2));
const sun = new THREE.DirectionalLight(0xffffff, 2);
sun.position.set(2, 4, 3);
scene.add(sun);

// The floor: a box to see and a collider for rapier, its top at y = 0.
const floor = new THREE.Mesh(new THREE.BoxGeometry(12, 0.1, 12), new THREE.MeshStandardMaterial({ color: 0x6f7782 }));
floor.position.y = -0.05;
scene.add(floor);
world.createCollider(RAPIER.ColliderDesc.cuboid(6, 0.05, 6).setTranslation(0, -0.05, 0));

// The pane (metres), tilted back and turned; the adapter fixes its held
// glass in the world and gives every piece that falls a body.
const glass = new GlassPane({ width: 1.2, height: 0.9, thickness: 0.006, glass: 'annealed' });
glass.position.set(0, 1.0, 0);
glass.rotation.set(-0.3, -0.25, 0.12);
scene.add(glass);
const physics = new RapierGlass(RAPIER, world, glass);
scene.add(physics.shards);

// Click: a ray from the camera; where it meets the held glass, a stone at 30 m/s.
const raycaster = new THREE.Raycaster();
renderer.domElement.addEventListener('pointerdown', (event) => {
  const box = renderer.domElement.getBoundingClientRect();
  const x = ((event.clientX - box.left) / box.width) * 2 - 1;
  const y = 1 - ((event.clientY - box.top) / box.height) * 2;
  raycaster.setFromCamera(new THREE.Vector2(x, y), camera);
  const [hit] = raycaster.intersectObject(glass.glass);
  if (hit) physics.hitIntersection(hit, 30, { ray: raycaster.ray, seed: glass.pane.strikeCount });
});

addEventListener('resize', () => {
  camera.aspect = innerWidth / innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(innerWidth, innerHeight);
});

renderer.setAnimationLoop(() => {
  world.step();
  physics.update(); // the shard meshes follow their bodies
  renderer.render(scene, camera);
});

window.example = { THREE, scene, camera, glass, physics, world }; // for the console (and the test)
