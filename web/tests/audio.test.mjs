// The synthesized sound, rendered without a speaker through an
// OfflineAudioContext in Chromium (the same synth and master chain the
// page plays live): not silent, louder for harder hits, the glass kinds
// sound their own way, the physics' contact events make the shard sounds
// (from synthetic arrays in the physics' format), and no audio errors.

import assert from 'node:assert/strict';
import { after, before, describe, test } from 'node:test';
import { clickPane, frames, launch, openApp, serve } from './harness.mjs';

let server;
let chrome;
let page;
let problems;

const breakSound = (opts) => page.evaluate((o) => window.splitterDebug.renderBreakSound(o), opts);
const impactSound = (groups) => page.evaluate((g) => window.splitterDebug.renderImpactSound(g), groups);

before(async () => {
  server = await serve();
  chrome = await launch({ width: 800, height: 500 });
  ({ page, problems } = await openApp(chrome.context, server.url + '?scale=0.5'));
  await frames(page, 2);
});

after(async () => {
  await chrome?.stop();
  await server?.stop();
});

describe('sound', () => {
  test('a break is not silent, and its RMS grows with the impact velocity', async () => {
    const figures = [];
    for (const velocity of [14, 18, 24, 30, 38]) {
      const r = await breakSound({ glass: 'annealed', velocity, seed: 3 });
      assert.ok(!r.broken, `${velocity} m/s: a sample is not finite`);
      assert.ok(r.energy > 0, `${velocity} m/s breaks the pane`);
      assert.ok(r.rms > 1e-3, `${velocity} m/s: RMS ${r.rms}`);
      assert.ok(r.peak <= 1, `${velocity} m/s: peak ${r.peak} clips`);
      figures.push({ velocity, energy: r.energy, pieces: r.pieces, rms: r.rms, peak: r.peak });
    }
    console.log(JSON.stringify({ breakRms: figures }));
    for (let i = 1; i < figures.length; i++) {
      assert.ok(figures[i].rms > figures[i - 1].rms, `RMS grows with velocity: ${figures.map((f) => f.rms.toFixed(4)).join(', ')}`);
    }
  });

  test('laminated glass thuds (lower), tempered glass hisses on (a long tail)', async () => {
    const annealed = await breakSound({ glass: 'annealed', velocity: 25, seed: 5 });
    const laminated = await breakSound({ glass: 'laminated', velocity: 25, seed: 5 });
    const tempered = await breakSound({ glass: 'tempered', velocity: 110, seed: 5 });
    console.log(JSON.stringify({ kinds: { annealed, laminated, tempered } }));
    for (const r of [laminated, tempered]) assert.ok(r.rms > 1e-3 && !r.broken);
    assert.ok(laminated.crossings < 0.6 * annealed.crossings, `the thud is lower: ${laminated.crossings} against ${annealed.crossings} crossings/s`);
    assert.ok(
      tempered.tailRms > 0.2 * tempered.rms && tempered.tailRms > 3 * annealed.tailRms,
      `tempered lingers after 0.8 s: tail RMS ${tempered.tailRms} (whole ${tempered.rms}) against annealed ${annealed.tailRms}`,
    );
  });

  test('shard impacts from contact events: louder with the impulse, higher for smaller pieces, soft ones silent', async () => {
    // [fragment id, impulse N·s, area m², kind] per contact.
    const soft = await impactSound([1, 0.05, 1e-3, 0]);
    const hard = await impactSound([1, 0.5, 1e-3, 0]);
    assert.ok(hard.rms > 2 * soft.rms && soft.rms > 0, `impulse 0.5 against 0.05: RMS ${hard.rms} against ${soft.rms}`);
    const big = await impactSound([2, 0.3, 2e-2, 1]);
    const small = await impactSound([2, 0.3, 2e-4, 1]);
    assert.ok(small.crossings > 1.5 * big.crossings, `2 cm² rings higher than 200 cm²: ${small.crossings} against ${big.crossings} crossings/s`);
    const silent = await impactSound([3, 0.001, 1e-3, 0, 4, Number.NaN, 1e-3, 0, 5, 0.2, -1, 2]);
    assert.equal(silent.voices, 0, 'too soft, NaN and a bad area make no sound');
    assert.equal(silent.rms, 0);
    // Many contacts at once: only the loudest few sound, one per piece.
    const many = [];
    for (let i = 0; i < 40; i++) many.push(i % 20, 0.02 + 0.01 * i, 1e-3, i % 3);
    const crowd = await impactSound(many);
    assert.equal(crowd.voices, 8);
    console.log(JSON.stringify({ impacts: { soft: soft.rms, hard: hard.rms, big: big.crossings, small: small.crossings, crowd: crowd.rms } }));
  });

  test('live: sound starts at the first gesture, a break plays, M mutes, and there are no audio errors', async () => {
    assert.equal((await page.evaluate(() => window.splitterDebug.audio)).state, 'waiting');
    await clickPane(page, 0.5, 0.5);
    await page.waitForFunction(() => window.splitterDebug.audio.state === 'on');
    assert.ok((await page.evaluate(() => window.splitterDebug.audio)).played >= 1, 'the break played');
    await page.keyboard.press('KeyM');
    assert.equal((await page.evaluate(() => window.splitterDebug.audio)).state, 'muted');
    const played = (await page.evaluate(() => window.splitterDebug.audio)).played;
    await page.keyboard.press('Space');
    await clickPane(page, 0.5, 0.5);
    assert.equal((await page.evaluate(() => window.splitterDebug.audio)).played, played, 'muted: nothing plays');
    await page.keyboard.press('KeyM');
    assert.deepEqual(problems, []);
  });
});
