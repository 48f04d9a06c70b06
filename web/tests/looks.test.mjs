// What the simulator looks like, at 1280×720 in the high quality tier
// (transmission, room reflections, antialiasing), in headless Chromium.
//  - A fixed set of screenshots goes to target/screenshots/ (PNG, and a
//    JPEG copy that scripts/readme-pictures.sh puts into docs/looks/ for
//    the README), with the draw calls and triangles of each scene in
//    target/screenshots/scenes.json.
//  - The glass is really there: the same view with and without the pane
//    (the `showGlass` switch) differs clearly inside the pane's screen
//    rectangle, and nowhere else.
//  - The slow-motion replay grows the cracks from the impact: the pane
//    changes more and more as the break's clock runs.

import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { after, before, describe, test } from 'node:test';
import { clickPane, frames, openPanel, sleep, useApp } from './harness.mjs';
import { decodePng } from './png.mjs';

const VIEW = { width: 1280, height: 720 };
// The report's behaviour (loose pieces wait for a knock-out): the
// screenshots of pieces falling at the strike are fall.test.mjs's.
const QUERY = '?quality=high&scale=1&release=onKnockOut';
const OUT = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'target', 'screenshots');

let page;
let problems;
const scenes = {};


/** Stands at `eye` looking at `at` (world), then waits for the new view to be drawn. */
async function look(eye, at) {
  await change(() => page.evaluate(([e, a]) => window.splitterDebug.look(e, a), [eye, at]));
}

/** Does `act` and waits until the view has been drawn since (nothing is drawn while it is still). */
async function change(act) {
  const r = await page.evaluate(() => window.splitterDebug.renders);
  await act();
  await page.waitForFunction((n) => window.splitterDebug.renders > n, r, { timeout: 120_000 });
  await settled();
}

/** Waits for a few loop frames and for nothing to be left to draw. */
async function settled() {
  await frames(page, 2);
  await page.waitForFunction(() => !window.splitterDebug.building, null, { timeout: 180_000 });
  await sleep(300);
}

/** The pane's centre and a point `distance` m from it, `degrees` off its normal, at eye height `y`. */
async function poseAt(degrees, distance, y = 1.6, fx = 0.5, fy = 0.5) {
  const o = await page.evaluate(() => window.splitterDebug.paneOrigin);
  const p = await page.evaluate(() => window.splitterDebug.pane);
  const c = [o[0] + p.width * fx, o[1] + p.height * fy, o[2]];
  const a = (degrees * Math.PI) / 180;
  return { eye: [c[0] + distance * Math.sin(a), y, c[2] + distance * Math.cos(a)], at: c };
}

async function screenshot(name, note) {
  const png = await page.screenshot();
  writeFileSync(join(OUT, `${name}.png`), png);
  // The README's copies (scripts/readme-pictures.sh): the same frame, smaller.
  writeFileSync(join(OUT, `${name}.jpg`), await page.screenshot({ type: 'jpeg', quality: 84 }));
  const info = await page.evaluate(() => ({
    ...window.splitterDebug.renderInfo,
    fragments: window.splitterDebug.fragments,
    crackSegments: window.splitterDebug.crackSegments,
    bodies: window.splitterDebug.bodies,
    debris: window.splitterDebug.debris,
  }));
  scenes[name] = { ...info, note };
  return decodePng(png);
}

async function setVelocity(v) {
  for (let i = 0; i < 150; i++) {
    const now = await page.evaluate(() => window.splitterDebug.velocity);
    if (now === v) return;
    await page.keyboard.press(now < v ? 'Equal' : 'Minus');
  }
  throw new Error(`velocity did not reach ${v}`);
}

async function chooseGlass(kind) {
  await openPanel(page);
  await page.locator('.lil-controller', { hasText: /^glass/ }).locator('select').selectOption(kind);
  await openPanel(page, false);
  await page.waitForFunction((k) => window.splitterDebug.glass === k, kind);
  await frames(page, 2);
}

async function landed() {
  await page.waitForFunction(() => !window.splitterDebug.building, null, { timeout: 180_000 });
}

/** Mean absolute difference (0–255, over RGB) of two screenshots inside `r`, and the share of pixels changed by more than 4. */
function difference(a, b, r) {
  let sum = 0;
  let n = 0;
  let changed = 0;
  for (let y = Math.ceil(r.y); y < Math.floor(r.y + r.height); y++) {
    for (let x = Math.ceil(r.x); x < Math.floor(r.x + r.width); x++) {
      const i = 4 * (y * a.width + x);
      const d = (Math.abs(a.rgba[i] - b.rgba[i]) + Math.abs(a.rgba[i + 1] - b.rgba[i + 1]) + Math.abs(a.rgba[i + 2] - b.rgba[i + 2])) / 3;
      sum += d;
      n++;
      if (d > 4) changed++;
    }
  }
  return { mean: sum / n, changed: changed / n };
}

before(() => mkdirSync(OUT, { recursive: true }));

useApp({
  query: QUERY,
  view: VIEW,
  opened: async (app) => {
    ({ page, problems } = app);
    assert.equal(await page.evaluate(() => window.splitterDebug.quality), 'high');
  },
});

after(() => {
  writeFileSync(join(OUT, 'scenes.json'), JSON.stringify(scenes, null, 2) + '\n');
  console.log(JSON.stringify({ scenes }));
});

describe('the look, in the high tier at 1280×720', () => {
  test('intact glass at 30°: the pane changes its screen rectangle clearly, and only there', async () => {
    const { eye, at } = await poseAt(30, 1.8);
    await look(eye, at);
    const region = await page.evaluate(() => window.splitterDebug.paneRegion());
    const withGlass = await screenshot('intact-angle', 'intact pane, 30° off its normal, 1.8 m away');
    await change(() => page.evaluate(() => window.splitterDebug.showGlass(false)));
    const without = decodePng(await page.screenshot());
    await change(() => page.evaluate(() => window.splitterDebug.showGlass(true)));
    const inside = difference(withGlass, without, region);
    const wall = { x: region.x + region.width + 40, y: region.y + region.height * 0.3, width: 80, height: region.height * 0.4 };
    const outside = difference(withGlass, without, wall);
    console.log(JSON.stringify({ hiddenGlass: { meanDifference: inside.mean, changedShare: inside.changed, outsideMean: outside.mean, region } }));
    assert.ok(inside.mean > 5, `mean difference inside the pane ${inside.mean.toFixed(2)} (0–255)`);
    assert.ok(inside.changed > 0.25, `share of pane pixels changed ${(inside.changed * 100).toFixed(1)} %`);
    assert.ok(outside.mean < 0.5, `the wall beside it did not change (${outside.mean.toFixed(2)})`);
    assert.deepEqual(problems, []);
  });

  test('a 20 m/s web, and a close-up of its cracks', async () => {
    const front = await poseAt(12, 1.5);
    await look(front.eye, front.at);
    await setVelocity(20);
    await clickPane(page, 0.5, 0.5);
    await landed();
    await settled();
    assert.ok((await page.evaluate(() => window.splitterDebug.fragments)) > 20);
    await screenshot('web-20', '20 m/s at the centre, 12° off the normal, 1.5 m away');
    const o = await page.evaluate(() => window.splitterDebug.paneOrigin);
    const hit = await page.evaluate(() => window.splitterDebug.lastHit);
    const c = [o[0] + hit.x, o[1] + hit.y, o[2]];
    await look([c[0] + 0.11, c[1] + 0.06, c[2] + 0.24], [c[0] + 0.02, c[1] - 0.01, c[2]]);
    await screenshot('cracks-close', 'the same web from 25 cm, at an angle: crack walls through the 6 mm glass, the crushed spot');
    assert.deepEqual(problems, []);
  });

  test('the break in slow motion: the pane changes more as the front runs out from the impact', async () => {
    const front = await poseAt(0, 1.3);
    await look(front.eye, front.at);
    const region = await page.evaluate(() => window.splitterDebug.paneRegion());
    await page.keyboard.press('Space');
    await settled();
    const intact = decodePng(await page.screenshot());
    await page.keyboard.press('KeyY');
    assert.equal((await page.evaluate(() => window.splitterDebug.replay)).enabled, true);
    await clickPane(page, 0.5, 0.5);
    const r = await page.evaluate(() => window.splitterDebug.replay);
    assert.ok(r.active && r.duration > 2e-4 && r.duration < 3e-3, JSON.stringify(r));
    await landed();
    const shares = [];
    for (const f of [0.08, 0.3, 0.6, 1]) {
      await change(() => page.evaluate((x) => window.splitterDebug.replayAt(x), f));
      const png = f === 0.3 ? await screenshot('slow-motion', 'a 20 m/s break at 30 % of its 0.5 ms, slowed 2000 times') : decodePng(await page.screenshot());
      shares.push(difference(intact, png, region).changed);
    }
    console.log(JSON.stringify({ replayChangedShares: shares }));
    for (let i = 1; i < shares.length; i++) assert.ok(shares[i] > shares[i - 1], `the cracks grow: ${shares.join(', ')}`);
    await page.keyboard.press('KeyY');
    assert.deepEqual(problems, []);
  });

  test('shards on the floor', async () => {
    await page.keyboard.press('Space');
    await setVelocity(30);
    const front = await poseAt(0, 1.4);
    await look(front.eye, front.at);
    await clickPane(page, 0.5, 0.5);
    await landed();
    // Knocked out towards the player (the push follows the view): look back into the room.
    const o = await page.evaluate(() => window.splitterDebug.paneOrigin);
    const p = await page.evaluate(() => window.splitterDebug.pane);
    const cx = o[0] + p.width / 2;
    await look(front.eye, [cx, 1.0, o[2] + 3]);
    await page.keyboard.press('KeyR');
    const bodies = await page.evaluate(() => window.splitterDebug.bodies);
    assert.ok(bodies > 100, `${bodies} pieces fall`);
    await page.evaluate(() => window.splitterDebug.advance(480));
    await look([cx + 0.3, 0.42, o[2] + 1.45], [cx - 0.12, 0.0, o[2] + 0.85]);
    await screenshot('shards-floor', `${bodies} pieces of a 30 m/s hit at rest on the floor (one merged mesh)`);
    const shardCalls = await page.evaluate(() => window.splitterDebug.drawCalls('shards'));
    scenes['shards-floor'].shardCalls = shardCalls;
    assert.ok(shardCalls <= 10, `${bodies} falling pieces take ${shardCalls} draw calls`);
    assert.deepEqual(problems, []);
  });

  test('a laminated punch', async () => {
    await chooseGlass('laminated');
    const view = await poseAt(25, 1.1, 1.5);
    await look(view.eye, view.at);
    // A first hit cracks the web (the film holds it), a hard second one
    // at the same spot punches through.
    await setVelocity(18);
    await clickPane(page, 0.5, 0.5);
    await landed();
    assert.equal(await page.evaluate(() => window.splitterDebug.loose), 0, 'the film holds every piece');
    await setVelocity(34);
    await clickPane(page, 0.5, 0.5);
    await landed();
    assert.ok((await page.evaluate(() => window.splitterDebug.loose)) > 0, 'the second hit punches a hole');
    await page.keyboard.press('KeyR');
    await change(() => page.evaluate(() => window.splitterDebug.advance(240)));
    assert.ok((await page.evaluate(() => window.splitterDebug.fragments)) > 20, 'the film holds the cracked glass around the hole');
    await screenshot('laminated-punch', 'laminated glass hit at 18 m/s, then at 34 m/s at the same spot: the web held in the film, the punched disc knocked out');
    assert.deepEqual(problems, []);
  });

  test('tempered glass', async () => {
    await chooseGlass('tempered');
    await setVelocity(100);
    const view = await poseAt(20, 1.5);
    await look(view.eye, view.at);
    await clickPane(page, 0.45, 0.55);
    await landed();
    await settled();
    assert.ok((await page.evaluate(() => window.splitterDebug.fragments)) > 20_000);
    await screenshot('tempered', '100 m/s on tempered glass: the whole pane diced, still in the frame');
    // The diced pane's own draw calls, and those of the dice falling (one
    // merged mesh moved on the GPU); the transmission pass that draws the
    // room again for all glass is the room's.
    const paneCalls = await page.evaluate(() => window.splitterDebug.drawCalls('pane'));
    await change(() => page.keyboard.press('KeyR'));
    const dice = await page.evaluate(() => window.splitterDebug.debris);
    const debrisCalls = await page.evaluate(() => window.splitterDebug.drawCalls('debris'));
    const scene = await page.evaluate(() => window.splitterDebug.renderInfo);
    console.log(JSON.stringify({ temperedCalls: { pane: paneCalls, fallingDice: debrisCalls, dice, scene } }));
    assert.ok(paneCalls <= 10, `the 40 000-dice pane takes ${paneCalls} draw calls`);
    assert.ok(dice > 20_000 && debrisCalls <= 10, `${dice} falling dice take ${debrisCalls} draw calls`);
    assert.deepEqual(problems, []);
  });
});
