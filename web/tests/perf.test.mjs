// Performance figures, measured in the page with performance.now() and
// printed as one JSON line (not asserted against budgets: the machine is
// shared and noisy; the numbers go into the report).
//  - strike to screen at 40 m/s: from the click event to the end of the
//    first frame that shows the cracks (strike, geometry upload, render,
//    GPU finish);
//  - one physics step with >= 300 falling shards (wasm);
//  - frames per second of headless software rendering with shards falling.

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

async function fpsOver(page, ms) {
  const f0 = await page.evaluate(() => window.splitterDebug.frames);
  const t0 = Date.now();
  await sleep(ms);
  const f1 = await page.evaluate(() => window.splitterDebug.frames);
  return ((f1 - f0) * 1000) / (Date.now() - t0);
}

test('performance figures', async () => {
  // Default quality (what a visitor gets): adaptive resolution in software GL.
  const { page, problems } = await openApp(chrome.context, server.url);
  await frames(page, 3);
  const idleFps = await fpsOver(page, 3000);
  for (let i = 0; i < 20; i++) await page.keyboard.press('Equal');
  assert.equal(await page.evaluate(() => window.splitterDebug.velocity), 40);

  const strikes = [];
  for (let k = 0; k < 3; k++) {
    await page.keyboard.press('Space');
    await frames(page, 2);
    await clickPane(page, 0.5, 0.5);
    await page.waitForFunction(() => window.splitterDebug.lastStrike && window.splitterDebug.strikes === 1);
    await frames(page, 1);
    strikes.push(await page.evaluate(() => window.splitterDebug.lastStrike));
  }
  for (const s of strikes) assert.ok(s.fragments > 1 && Number.isFinite(s.totalMs));

  const bench = await page.evaluate(() => window.splitterDebug.benchPhysics({ minShards: 300, steps: 60 }));
  assert.ok(bench.shards >= 300, `bench made ${bench.shards} shards`);
  const fallingFps = await fpsOver(page, 5000);
  const loopStepMs = await page.evaluate(() => window.splitterDebug.stepMs);
  const renderScale = await page.evaluate(() => window.splitterDebug.renderScale);

  const med = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
  const figures = {
    strikeToScreenMs: med(strikes.map((s) => s.totalMs)),
    strikeEngineMs: med(strikes.map((s) => s.engineMs)),
    strikeGeometryMs: med(strikes.map((s) => s.geometryMs)),
    strikeRenderMs: med(strikes.map((s) => s.renderMs)),
    strikeFragments: strikes[0].fragments,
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
});
