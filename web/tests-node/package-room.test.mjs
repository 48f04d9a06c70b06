// The simulator's physics on the npm package equals the raw World it ran on
// before: the same strikes in `GlassWorld({ pane: options, environment:
// 'room' })` (splitter-glass/physics, built by scripts/npm.sh into
// packages/splitter-glass/dist) and in the raw API's room World
// (scripts/build-wasm.sh) give the same fracture, the same falling pieces
// and the same poses after 3 s, bit for bit.
//   bash scripts/build-wasm.sh && bash scripts/npm.sh && node --test web/tests-node/package-room.test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import api from './wasm-module.mjs';

const dist = new URL('../../packages/splitter-glass/dist/physics/index.js', import.meta.url);

const CASES = [
  { glass: 'annealed', shape: 'rectangle', x: 0.7, y: 0.7, velocity: 25, seed: 3 },
  { glass: 'laminated', shape: 'rectangle', x: 0.5, y: 0.9, velocity: 30, seed: 1 },
  { glass: 'annealed', shape: 'arch', x: 0.7, y: 0.6, velocity: 20, seed: 7 },
];

test("the package's room world moves the pieces exactly as the raw World", async () => {
  assert.ok(existsSync(dist), 'packages/splitter-glass/dist is missing: run scripts/npm.sh first');
  const { GlassWorld } = await import(dist.href);
  for (const c of CASES) {
    const raw = c.shape === 'rectangle' ? new api.Pane(1.4, 1.4, 0.006, c.glass) : api.Pane.shaped(c.shape, 1.4, 1.4, 0.006, c.glass);
    const world = new api.World(raw, { release: 'onStrike' });
    raw.strike(c.x, c.y, c.velocity, c.seed).free();
    const fell = world.struck(raw);
    for (let i = 0; i < 180; i++) world.step();
    const pane = c.shape === 'rectangle' ? { glass: c.glass } : { glass: c.glass, outline: c.shape, width: 1.4, height: 1.4 };
    const glassWorld = new GlassWorld({ pane, environment: 'room' });
    const falling = glassWorld.strike({ x: c.x, y: c.y, velocity: c.velocity, seed: c.seed }).falling;
    glassWorld.step(180);
    assert.equal(glassWorld.pane.fingerprint(), raw.fingerprint(), `${c.glass} ${c.shape}: fracture`);
    assert.ok(fell > 10, `${fell} fell`);
    assert.equal(falling, fell);
    assert.deepEqual([...glassWorld.ids()], [...world.bodyFragmentIds()]);
    assert.deepEqual([...glassWorld.poses()], [...world.bodyTransforms()], `${c.glass} ${c.shape}: poses after 3 s`);
    const layout = world.room();
    assert.deepEqual([...glassWorld.room.paneOrigin], [...layout.paneOrigin]);
    assert.equal(glassWorld.room.boxes.length * 7, layout.boxes.length);
    assert.deepEqual([...glassWorld.room.fill], [...layout.fill]);
    layout.free();
    world.free();
    raw.free();
    glassWorld.free();
  }
});
