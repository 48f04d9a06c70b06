// Loose pieces fall at the strike that frees them (issue 9), at 960×600 in
// the fast tier, seen from the room behind the window (where they land):
//  - once a strike's pane mesh has landed, the pieces it cut loose are
//    bodies, not pieces in the pane, and they move into the room;
//  - the shards are drawn where their bodies are: at rest, the screen
//    changed around most bodies' centres (a mesh moved by another body's
//    transform would be drawn tens of centimetres away);
//  - "loose pieces: wait for knock-out" in the panel keeps the report's
//    behaviour, and R still knocks out what is left loose.
// Screenshots go to target/screenshots/fall-*.png.

import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { before, describe, test } from 'node:test';
import { clickPane, debugFields, frames, openPanel, sleep, useApp } from './harness.mjs';
import { decodePng } from './png.mjs';

const VIEW = { width: 960, height: 600 };
const OUT = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'target', 'screenshots');

let page;
let problems;

const state = () => debugFields(page, ['fragments', 'loose', 'bodies', 'fallen', 'sleeping', 'release']);

before(() => mkdirSync(OUT, { recursive: true }));

useApp({
  query: '?scale=1',
  view: VIEW,
  opened: (app) => ({ page, problems } = app),
});

/** Stands at `eye` looking at `at` (world) and waits for that view to be drawn. */
async function look(eye, at) {
  const r = await page.evaluate(() => window.splitterDebug.renders);
  await page.evaluate(([e, a]) => window.splitterDebug.look(e, a), [eye, at]);
  await page.waitForFunction((n) => window.splitterDebug.renders > n, r, { timeout: 60_000 });
  await frames(page, 2);
}

async function shot(name) {
  const png = await page.screenshot();
  writeFileSync(join(OUT, `fall-${name}.png`), png);
  return decodePng(png);
}

/** The views: in front of the window, behind it looking back at it, and down at the floor behind it. */
async function views() {
  const o = await page.evaluate(() => window.splitterDebug.paneOrigin);
  const p = await page.evaluate(() => window.splitterDebug.pane);
  const cx = o[0] + p.width / 2;
  return {
    front: { eye: [cx, 1.6, o[2] + 1.8], at: [cx, o[1] + p.height / 2, o[2]] },
    behind: { eye: [cx + 0.9, 1.5, o[2] - 2.3], at: [cx, 0.95, o[2] - 0.2] },
    floor: { eye: [cx + 0.5, 1.1, o[2] - 1.7], at: [cx, 0, o[2] - 0.55] },
  };
}

async function landed() {
  await page.waitForFunction(() => !window.splitterDebug.building, null, { timeout: 60_000 });
}

describe('loose pieces fall at the strike', () => {
  test('a strike’s loose pieces fall right after it, into the room, and are drawn where their bodies lie', async () => {
    assert.equal((await state()).release, 'onStrike', 'the default');
    const v = await views();
    // Struck from behind the window (the pick is the pane's plane): the
    // projectile still comes from the player's side, so the pieces fly
    // towards this camera and land in view.
    await look(v.floor.eye, v.floor.at);
    const empty = await shot('floor-before');
    await look(v.behind.eye, v.behind.at);
    await shot('before');
    await clickPane(page, 0.5, 0.5); // 20 m/s
    await landed();
    await shot('released');
    const s = await state();
    const timing = await page.evaluate(() => window.splitterDebug.lastStrike);
    assert.equal(timing.released, s.bodies, 'the strike released every piece that falls');
    assert.ok(Number.isFinite(timing.releaseMs));
    assert.ok(s.fragments > 1);
    assert.equal(s.loose, 0, 'no loose piece waits in the pane');
    assert.ok(s.bodies > 10, `${s.bodies} pieces fall`);
    assert.equal(s.fallen, s.bodies, 'every piece that left the pane is a body');
    const o = await page.evaluate(() => window.splitterDebug.paneOrigin);
    // Two thirds of a second of physics at once (the loop's own steps come on top).
    await page.evaluate(() => window.splitterDebug.advance(40));
    await frames(page, 2);
    await shot('falling');
    const flying = await page.evaluate(() => window.splitterDebug.bodyCenters());
    const into = flying.filter((c) => c[2] < o[2] - 0.1).length;
    const dropped = flying.filter((c) => c[1] < o[1]).length;
    assert.ok(into >= 0.9 * s.bodies, `${into} of ${s.bodies} pieces are 10 cm or more into the room`);
    assert.ok(dropped >= 0.9 * s.bodies, `${dropped} of ${s.bodies} pieces dropped below the pane's lower edge`);
    // Ten seconds of physics: at rest on the floor.
    await page.evaluate(() => window.splitterDebug.advance(600));
    await look(v.floor.eye, v.floor.at);
    const rest = await shot('at-rest');
    const bottoms = await page.evaluate(() => window.splitterDebug.bodyBottoms());
    const median = [...bottoms].sort((a, b) => a - b)[bottoms.length >> 1];
    assert.ok(Math.min(...bottoms) > -0.01 && median < 0.05, `bottoms: lowest ${Math.min(...bottoms)}, median ${median}`);
    // Each body's centre on screen: did the picture change there?
    const centers = await page.evaluate(() => window.splitterDebug.bodyCenters());
    let seen = 0;
    let changed = 0;
    for (const c of centers) {
      const p = await page.evaluate(([x, y, z]) => window.splitterDebug.screenOf(x, y, z), [c[0] - o[0], c[1] - o[1], c[2] - o[2]]);
      const [x, y] = [Math.round(p.x), Math.round(p.y)];
      if (x < 3 || y < 3 || x >= VIEW.width - 3 || y >= VIEW.height - 3) continue;
      seen++;
      let diff = 0;
      for (let dy = -2; dy <= 2; dy++) {
        for (let dx = -2; dx <= 2; dx++) {
          const i = 4 * ((y + dy) * rest.width + x + dx);
          diff = Math.max(diff, Math.abs(rest.rgba[i] - empty.rgba[i]) + Math.abs(rest.rgba[i + 1] - empty.rgba[i + 1]) + Math.abs(rest.rgba[i + 2] - empty.rgba[i + 2]));
        }
      }
      if (diff > 12) changed++;
    }
    console.log(JSON.stringify({ fall: { bodies: s.bodies, releaseMs: timing.releaseMs, meshMs: timing.meshMs, into, dropped, onScreen: seen, changedAtCentre: changed, medianBottom: median } }));
    assert.ok(seen >= 0.5 * s.bodies, `${seen} of ${s.bodies} resting pieces in view`);
    assert.ok(changed >= 0.7 * seen, `the picture changed at ${changed} of ${seen} resting pieces' centres`);
    assert.deepEqual(problems, []);
  });

  test('“loose pieces: wait for knock-out” keeps them in the pane; R knocks out what is left', async () => {
    const v = await views();
    await look(v.front.eye, v.front.at);
    await page.keyboard.press('Space');
    await openPanel(page);
    await page.locator('.lil-controller', { hasText: 'loose pieces' }).locator('select').selectOption({ label: 'wait for knock-out (R)' });
    await openPanel(page, false);
    assert.equal((await state()).release, 'onKnockOut');
    await clickPane(page, 0.5, 0.5);
    await landed();
    await sleep(300);
    const s0 = await state();
    assert.ok(s0.loose > 0, 'the hit cut loose pieces');
    assert.equal(s0.bodies, 0, 'they wait in the pane');
    await shot('waiting');
    await page.keyboard.press('KeyR');
    const s1 = await state();
    assert.equal(s1.bodies, s0.loose, 'R knocks out every loose piece');
    assert.equal(s1.loose, 0);
    // Back to the default: the next strike's pieces fall at once.
    await openPanel(page);
    await page.locator('.lil-controller', { hasText: 'loose pieces' }).locator('select').selectOption({ label: 'fall at once' });
    await openPanel(page, false);
    assert.equal((await state()).release, 'onStrike');
    await clickPane(page, 0.2, 0.3);
    await landed();
    const s2 = await state();
    assert.equal(s2.loose, 0);
    assert.equal(s2.bodies, s2.fallen);
    assert.deepEqual(problems, []);
  });

  test('hits that free more than 512 pieces on one pane: every one is drawn, no WebGL error', async () => {
    // The body transforms' texture starts with room for 512 bodies and grows.
    await page.keyboard.press('Space');
    for (let i = 0; i < 20; i++) await page.keyboard.press('Equal'); // 40 m/s
    const spots = [[0.5, 0.5], [0.25, 0.3], [0.75, 0.7], [0.3, 0.75], [0.7, 0.25]];
    for (const [fx, fy] of spots) {
      await clickPane(page, fx, fy);
      await landed();
      if ((await state()).bodies > 512) break;
    }
    const s = await state();
    assert.ok(s.bodies > 512, `${s.bodies} pieces fall`);
    await page.evaluate(() => window.splitterDebug.advance(120));
    await frames(page, 3);
    const bottoms = await page.evaluate(() => window.splitterDebug.bodyBottoms());
    assert.equal(bottoms.length, s.bodies);
    assert.deepEqual(problems, []);
  });
});
