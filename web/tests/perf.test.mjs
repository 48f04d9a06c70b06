// Performance figures, measured in the page with performance.now() and
// printed as one JSON line (not asserted against budgets: the machine is
// shared and noisy; the numbers go into the report).
//  - strike to screen at 40 m/s: from the click event to the end of the
//    synchronous render of the cracks in the click handler, fenced with a
//    readPixels (?fence=1), split into input, engine, cracks and render;
//    then the deferred work (physics sync, merged pane mesh) and the frames
//    it spanned; a second strike on the cracked pane too;
//  - one physics step with >= 300 falling shards (wasm);
//  - frames per second of headless software rendering with shards falling;
//  - the high quality tier (transmission, room reflections, antialiasing)
//    forced on: renders per second while the view turns, with a 40 m/s
//    web and with 300 shards falling, and the draw calls and triangles of
//    those scenes (SwiftShader draws what a GPU would, only slower).

import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { clickPane, frames, launch, openApp, serve, sleep } from './harness.mjs';

let server;
let chrome;

before(async () => {
  server = await serve();
  chrome = await launch({ width: 960, height: 600 });
});

after(async () => {
  await chrome?.stop();
  await server?.stop();
});

/** Loop frames and full renders per second over `ms`. */
async function fpsOver(page, ms) {
  const read = () => page.evaluate(() => [window.splitterDebug.frames, window.splitterDebug.renders]);
  const [f0, r0] = await read();
  const t0 = Date.now();
  await sleep(ms);
  const [f1, r1] = await read();
  const s = (Date.now() - t0) / 1000;
  return { loop: (f1 - f0) / s, renders: (r1 - r0) / s };
}

/** Renders per second while the view turns (a slow drag) for `ms`. */
async function turningRate(page, ms) {
  const r = await page.evaluate(() => window.splitterDebug.paneRegion());
  const x0 = r.x + r.width / 2;
  const y0 = r.y + r.height / 2;
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  await page.mouse.move(x0 + 10, y0, { steps: 2 });
  const read = () => page.evaluate(() => [window.splitterDebug.renders, performance.now()]);
  const [n0, t0] = await read();
  const steps = Math.max(4, Math.round(ms / 100));
  for (let i = 0; i < steps; i++) {
    await page.mouse.move(x0 + 10 + 3 * (i % 20) * (Math.floor(i / 20) % 2 ? -1 : 1), y0);
    await sleep(100);
  }
  const [n1, t1] = await read();
  await page.mouse.up();
  await page.evaluate(() => window.splitterDebug.aim(window.splitterDebug.pane.width / 2, window.splitterDebug.pane.height / 2));
  return { rendersPerS: ((n1 - n0) * 1000) / (t1 - t0), ...(await page.evaluate(() => window.splitterDebug.renderInfo)) };
}

test('performance figures', async () => {
  // Default quality (what a visitor gets): adaptive resolution in software GL.
  const { page, problems } = await openApp(chrome.context, server.url + '?fence=1');
  await frames(page, 3);
  const idleFps = await fpsOver(page, 3000);
  for (let i = 0; i < 20; i++) await page.keyboard.press('Equal');
  assert.equal(await page.evaluate(() => window.splitterDebug.velocity), 40);

  const strikes = [];
  const seconds = [];
  const landed = () => page.waitForFunction(() => !window.splitterDebug.building && Number.isFinite(window.splitterDebug.lastStrike?.meshMs));
  // The view stands still before each click (as when aiming): nothing is
  // being drawn, so the GPU is idle when the click comes.
  const still = async () => {
    await frames(page, 2);
    await sleep(400);
  };
  for (let k = 0; k < 5; k++) {
    await page.keyboard.press('Space');
    await still();
    await clickPane(page, 0.5, 0.5);
    await page.waitForFunction(() => window.splitterDebug.lastStrike && window.splitterDebug.strikes === 1);
    await landed();
    strikes.push(await page.evaluate(() => window.splitterDebug.lastStrike));
    await still();
    // A second hit on the cracked pane, away from the first.
    await clickPane(page, 0.25, 0.3);
    await page.waitForFunction(() => window.splitterDebug.strikes === 2);
    await landed();
    const second = await page.evaluate(() => window.splitterDebug.lastStrike);
    if (second.fragments > strikes[k].fragments) seconds.push(second);
  }
  for (const s of strikes) assert.ok(s.fragments > 1 && Number.isFinite(s.totalMs) && s.fenced);

  // Busy: the view keeps moving (walking sideways), so every frame is
  // drawn and the GPU has a frame in flight when the click comes.
  const busy = [];
  for (let k = 0; k < 3; k++) {
    await page.keyboard.press('Space');
    await still();
    await page.keyboard.down(k % 2 ? 'KeyA' : 'KeyD');
    await sleep(700);
    await clickPane(page, 0.5, 0.5);
    await page.keyboard.up(k % 2 ? 'KeyA' : 'KeyD');
    // The view moved between aiming and clicking: the click may land
    // beside the pane (a miss, no strike). Such a sample is skipped; this
    // loop only measures.
    const hit = await page
      .waitForFunction(() => window.splitterDebug.strikes === 1, null, { timeout: 5000 })
      .then(() => true, () => false);
    if (!hit) continue;
    await landed();
    const s = await page.evaluate(() => window.splitterDebug.lastStrike);
    if (s.fragments > 1) busy.push(s);
  }

  const bench = await page.evaluate(() => window.splitterDebug.benchPhysics({ minShards: 300, steps: 60 }));
  assert.ok(bench.shards >= 300, `bench made ${bench.shards} shards`);
  const fallingFps = await fpsOver(page, 5000);
  const loopStepMs = await page.evaluate(() => window.splitterDebug.stepMs);
  const renderScale = await page.evaluate(() => window.splitterDebug.renderScale);

  const med = (xs) => (xs.length ? [...xs].sort((a, b) => a - b)[xs.length >> 1] : null);
  const split = (list) => ({
    n: list.length,
    totalMs: med(list.map((s) => s.totalMs)),
    totalAllMs: list.map((s) => Math.round(s.totalMs * 10) / 10),
    inputMs: med(list.map((s) => s.inputMs)),
    engineMs: med(list.map((s) => s.engineMs)),
    cracksMs: med(list.map((s) => s.cracksMs)),
    renderMs: med(list.map((s) => s.renderMs)),
    deferredSyncMs: med(list.map((s) => s.syncMs)),
    deferredMeshMs: med(list.map((s) => s.meshMs)),
    deferredReleaseMs: med(list.map((s) => s.releaseMs)),
    released: med(list.map((s) => s.released)),
    deferredFrames: med(list.map((s) => s.meshFrames)),
    meshRead: med(list.map((s) => s.meshRead)),
    fragments: med(list.map((s) => s.fragments)),
    segments: med(list.map((s) => s.segments)),
  });
  const figures = {
    strikeToScreen40: split(strikes),
    secondStrike40: split(seconds),
    busyStrike40: split(busy),
    stepShards: bench.shards,
    stepMedianMs: bench.medianMs,
    stepP90Ms: bench.p90Ms,
    stepMaxMs: bench.maxMs,
    loopStepMedianMs: loopStepMs,
    idleFps,
    fallingFps,
    renderScale,
    viewport: '960x600',
    renderer: await page.evaluate(() => window.splitterDebug.renderer),
  };
  console.log(JSON.stringify(figures));
  assert.deepEqual(problems, []);

  // The high tier, forced on in software GL (adaptive render scale as a
  // visitor would get it).
  const high = await openApp(chrome.context, server.url + '?quality=high&fence=1');
  const hp = high.page;
  assert.equal(await hp.evaluate(() => window.splitterDebug.quality), 'high');
  await frames(hp, 3);
  const intact = await turningRate(hp, 4000);
  for (let i = 0; i < 20; i++) await hp.keyboard.press('Equal');
  const highStrikes = [];
  for (let k = 0; k < 3; k++) {
    await hp.keyboard.press('Space');
    await frames(hp, 2);
    await sleep(400);
    await clickPane(hp, 0.5, 0.5);
    await hp.waitForFunction(() => !window.splitterDebug.building && Number.isFinite(window.splitterDebug.lastStrike?.meshMs));
    highStrikes.push(await hp.evaluate(() => window.splitterDebug.lastStrike));
  }
  const web = await turningRate(hp, 4000);
  await hp.evaluate(() => window.splitterDebug.benchPhysics({ minShards: 300, steps: 10 }));
  const shards = await hp.evaluate(() => window.splitterDebug.bodies);
  const falling = await turningRate(hp, 4000);
  const highFigures = {
    highTier: {
      renderScale: await hp.evaluate(() => window.splitterDebug.renderScale),
      intactTurning: intact,
      web40Turning: web,
      shards,
      shardsTurning: falling,
      strikeToScreen40: split(highStrikes),
    },
  };
  console.log(JSON.stringify(highFigures));
  assert.deepEqual(high.problems, []);
  await hp.close();
});
