// Browser tests of the simulator: the production build in headless
// Chromium (software WebGL), driven by real mouse and keyboard input.
// `splitterDebug` is only read (plus paneRegion() to know where to click).

import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { readFile } from 'node:fs/promises';
import validator from 'gltf-validator';
import { clickPane, debugFields, frames, openPanel, sleep, useApp } from './harness.mjs';
import { decodePng, diffShare } from './png.mjs';

// A fixed, reduced render scale: cheap in software GL, and no dynamic
// resolution changes between the screenshots compared.
const QUERY = '?scale=0.5';
const VIEW = { width: 800, height: 500 };

let page;
let problems;

const state = () => debugFields(page, ['fragments', 'loose', 'bodies', 'sleeping', 'strikes', 'velocity']);

/** Presses + or − until the HUD velocity is v. */
async function setVelocity(v) {
  for (let i = 0; i < 60; i++) {
    const now = await page.evaluate(() => window.splitterDebug.velocity);
    if (now === v) return;
    await page.keyboard.press(now < v ? 'Equal' : 'Minus');
  }
  throw new Error(`velocity did not reach ${v}`);
}

async function screenshotPane() {
  const png = decodePng(await page.screenshot());
  return png;
}

useApp({
  query: QUERY,
  view: VIEW,
  opened: (app) => ({ page, problems } = app),
});

describe('simulator', () => {
  test('loads: an intact pane, no bodies, the HUD shows 20 m/s, no console errors', async () => {
    const s = await state();
    assert.equal(s.fragments, 1);
    assert.equal(s.bodies, 0);
    assert.equal(s.velocity, 20);
    assert.match(await page.textContent('#velocity'), /impact 20 m\/s/);
    const r = await page.evaluate(() => window.splitterDebug.paneRegion());
    // The pane is in view, around the crosshair at the screen centre.
    assert.ok(r.width > 100 && r.height > 100, `pane region ${JSON.stringify(r)}`);
    assert.ok(r.x < VIEW.width / 2 && r.x + r.width > VIEW.width / 2);
    assert.ok(r.y < VIEW.height / 2 && r.y + r.height > VIEW.height / 2);
    assert.deepEqual(problems, []);
  });

  test('velocity: + and − (main and keypad) and the wheel, clamped to 0–40', async () => {
    await page.keyboard.press('Equal');
    assert.equal((await state()).velocity, 21);
    await page.keyboard.press('NumpadSubtract');
    await page.keyboard.press('Minus');
    assert.equal((await state()).velocity, 19);
    await page.keyboard.press('NumpadAdd');
    assert.equal((await state()).velocity, 20);
    await page.mouse.move(VIEW.width / 2, VIEW.height / 2);
    await page.mouse.wheel(0, -100);
    await page.waitForFunction(() => window.splitterDebug.velocity === 21);
    await page.mouse.wheel(0, 100);
    await page.waitForFunction(() => window.splitterDebug.velocity === 20);
    for (let i = 0; i < 25; i++) await page.keyboard.press('Equal');
    assert.equal((await state()).velocity, 40);
    for (let i = 0; i < 45; i++) await page.keyboard.press('Minus');
    assert.equal((await state()).velocity, 0);
    await setVelocity(20);
    await frames(page, 1);
    assert.match(await page.textContent('#velocity'), /impact 20 m\/s/);
  });

  test('a click on the pane cracks it at once, and only the pane region changes', async () => {
    const region = await page.evaluate(() => window.splitterDebug.paneRegion());
    const before = await screenshotPane();
    await clickPane(page, 0.5, 0.5);
    const s = await state();
    assert.ok(s.fragments > 1, `fragments after a 20 m/s hit: ${s.fragments}`);
    assert.equal(s.strikes, 1);
    await page.waitForFunction(() => Number.isFinite(window.splitterDebug.lastStrikeMs));
    await frames(page, 1);
    const after = await screenshotPane();
    const inside = diffShare(before, after, region);
    // A band of wall left of the window, clear of the HUD and the panel.
    const wall = { x: region.x - 90, y: region.y + region.height * 0.3, width: 60, height: region.height * 0.4 };
    const outside = diffShare(before, after, wall);
    assert.ok(inside > 0.01, `pane pixels changed: ${(inside * 100).toFixed(2)} %`);
    assert.ok(outside < 0.005, `wall pixels changed: ${(outside * 100).toFixed(2)} %`);
    assert.deepEqual(problems, []);
  });

  test('a drag looks around without striking; a click off the glass is a miss', async () => {
    const cam0 = await page.evaluate(() => window.splitterDebug.camera);
    const strikes0 = (await state()).strikes;
    await page.mouse.move(400, 250);
    await page.mouse.down();
    await page.mouse.move(430, 250, { steps: 3 });
    await page.mouse.move(460, 250, { steps: 3 });
    await page.mouse.up();
    const cam1 = await page.evaluate(() => window.splitterDebug.camera);
    assert.ok(Math.abs(cam1.yaw - cam0.yaw) > 0.1, `yaw ${cam0.yaw} → ${cam1.yaw}`);
    assert.equal((await state()).strikes, strikes0);
    // Look back at the pane's centre; a click on the wall far left misses.
    await page.evaluate(() => window.splitterDebug.aim(window.splitterDebug.pane.width / 2, window.splitterDebug.pane.height / 2));
    await page.mouse.click(20, 250);
    assert.equal((await state()).strikes, strikes0);
    assert.match(await page.textContent('#message'), /missed/);
  });

  test('the loose pieces fall right after the strike, rest on the floor, and right click finds none left', async () => {
    // The 20 m/s hit above: once its pane mesh has landed, the pieces it
    // cut loose have left the pane (release "onStrike", the default).
    await page.waitForFunction(() => !window.splitterDebug.building);
    let s = await state();
    assert.equal(s.loose, 0, 'no loose piece waits in the pane');
    assert.ok(s.bodies > 0, 'the pieces the hit cut loose fall');
    const start = await page.evaluate(() => window.splitterDebug.paneOrigin[1]);
    const h0 = await page.evaluate(() => window.splitterDebug.bodyHeights());
    assert.equal(h0.length, s.bodies);
    await clickPane(page, 0.5, 0.5, 'right');
    assert.equal((await state()).bodies, s.bodies, 'nothing was left to knock out');
    assert.match(await page.textContent('#message'), /no loose pieces left/);
    // They fall: every body ends lower than it started.
    let settled = false;
    let last = h0;
    const end = Date.now() + 240_000;
    while (Date.now() < end) {
      await sleep(2000);
      const h = await page.evaluate(() => window.splitterDebug.bodyHeights());
      s = await state();
      const still = h.every((y, i) => Math.abs(y - last[i]) < 0.002);
      last = h;
      if (s.sleeping === s.bodies || still) {
        settled = true;
        break;
      }
    }
    assert.ok(settled, `pieces still moving after 4 min (${s.sleeping}/${s.bodies} asleep)`);
    const bottoms = await page.evaluate(() => window.splitterDebug.bodyBottoms());
    const heights = await page.evaluate(() => window.splitterDebug.bodyHeights());
    // They started in the pane (above its lower edge, at paneOrigin y).
    const fell = heights.filter((y) => y < start - 0.3).length;
    console.log(JSON.stringify({ bodies: heights.length, fell, h0: [Math.min(...h0), Math.max(...h0)], h: [Math.min(...heights), Math.max(...heights)] }));
    assert.ok(fell >= 0.9 * heights.length, `${fell} of ${heights.length} pieces fell at least 30 cm below the pane`);
    assert.ok(Math.min(...bottoms) > -0.01, `nothing below the floor (lowest ${Math.min(...bottoms)})`);
    assert.ok(Math.min(...bottoms) < 0.02, `the lowest piece lies on the floor (${Math.min(...bottoms)})`);
    // Resting pieces lie on the floor or on each other, never hang in the air.
    const median = [...bottoms].sort((a, b) => a - b)[bottoms.length >> 1];
    assert.ok(median < 0.05, `median piece bottom ${median.toFixed(3)} m`);
    assert.deepEqual(problems, []);
  });

  test('Space brings back an intact pane', async () => {
    await page.keyboard.press('Space');
    const s = await state();
    assert.equal(s.fragments, 1);
    assert.equal(s.bodies, 0);
    assert.equal(s.strikes, 0);
  });

  test('Export glTF downloads the shards; GLTFLoader reads one node per fragment', async () => {
    await clickPane(page, 0.4, 0.6);
    // The loose pieces leave the pane once the strike's mesh has landed.
    await page.waitForFunction(() => !window.splitterDebug.building);
    const s = await state();
    assert.ok(s.fragments > 1);
    const download = page.waitForEvent('download');
    await openPanel(page);
    await page.getByText('Export glTF').click();
    await openPanel(page, false);
    const file = await download;
    assert.equal(file.suggestedFilename(), 'splitter-shards.glb');
    const bytes = await readFile(await file.path());
    const report = await validator.validateBytes(new Uint8Array(bytes));
    assert.equal(report.issues.numErrors, 0, JSON.stringify(report.issues.messages.slice(0, 5)));
    const summary = await page.evaluate((b) => window.splitterDebug.parseGlb(b), [...bytes]);
    assert.equal(summary.nodeCount, s.fragments);
    assert.equal(summary.meshCount, s.fragments);
    const held = summary.nodeNames.filter((n) => /-held$/.test(n)).length;
    const loose = summary.nodeNames.filter((n) => /-loose$/.test(n)).length;
    assert.equal(held + loose, s.fragments, 'every node is marked held or loose');
    assert.equal(loose, s.loose);
    assert.deepEqual(problems, []);
  });

  test('walking: W moves towards the window but not through it', async () => {
    await page.keyboard.press('Space');
    const origin = await page.evaluate(() => window.splitterDebug.paneOrigin);
    const z0 = (await page.evaluate(() => window.splitterDebug.camera)).position[2];
    await page.keyboard.down('KeyW');
    await sleep(2500);
    const zMid = (await page.evaluate(() => window.splitterDebug.camera)).position[2];
    await sleep(2500);
    await page.keyboard.up('KeyW');
    const z1 = (await page.evaluate(() => window.splitterDebug.camera)).position[2];
    assert.ok(zMid < z0 - 0.2, `walked forward: z ${z0} → ${zMid}`);
    assert.ok(z1 > origin[2] + 0.2, `stopped in front of the wall: z ${z1}`);
    await page.keyboard.down('KeyS');
    await sleep(800);
    await page.keyboard.up('KeyS');
    assert.ok((await page.evaluate(() => window.splitterDebug.camera)).position[2] > z1, 'S walks back');
  });

  test('pointer lock: the look button or L locks, the mouse turns the view, a click hits at the crosshair', async () => {
    await page.keyboard.press('Space');
    await page.click('#look');
    await page.waitForFunction(() => window.splitterDebug.locked);
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => !window.splitterDebug.locked);
    await page.keyboard.press('KeyL');
    await page.waitForFunction(() => window.splitterDebug.locked);
    await page.mouse.move(400, 250);
    const yaw0 = (await page.evaluate(() => window.splitterDebug.camera)).yaw;
    await page.mouse.move(450, 250);
    const yaw1 = (await page.evaluate(() => window.splitterDebug.camera)).yaw;
    assert.ok(yaw1 < yaw0 - 0.05, `moving right turns right: yaw ${yaw0} → ${yaw1}`);
    // Crosshair on a point left of the centre; the mouse stays put while clicking.
    await page.evaluate(() => window.splitterDebug.aim(0.3, window.splitterDebug.pane.height / 2));
    await page.mouse.click(450, 250);
    const s = await state();
    assert.equal(s.strikes, 1);
    assert.ok(s.fragments > 1);
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => !window.splitterDebug.locked);
    assert.deepEqual(problems, []);
  });

  test('the panel rebuilds the pane at a new size', async () => {
    await openPanel(page);
    const row = page.locator('.lil-controller', { hasText: 'width (m)' });
    const input = row.locator('input');
    await input.fill('1');
    await input.press('Enter');
    await page.getByText('apply size').click();
    await page.waitForFunction(() => Math.abs(window.splitterDebug.pane.width - 1) < 1e-9);
    assert.equal((await state()).fragments, 1);
    await frames(page, 1);
    await clickPane(page, 0.5, 0.5);
    assert.ok((await state()).fragments > 1, 'the new pane breaks');
    assert.deepEqual(problems, []);
  });
});
