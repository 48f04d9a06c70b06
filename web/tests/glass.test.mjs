// Browser tests of repeated strikes and the glass kinds: hits add up until
// Space, a loose piece struck falls at once, a hole is a miss, the glass
// selector builds laminated and tempered panes (tempered: tens of thousands
// of dice, one merged mesh, falling without physics bodies, the page keeps
// answering). Real mouse and keyboard input; splitterDebug is only read.

import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { clickPane, debugFields, frames, openPanel, sleep, useApp } from './harness.mjs';

const VIEW = { width: 800, height: 500 };

let page;
let problems;

const state = () => debugFields(page, ['fragments', 'loose', 'bodies', 'fallen', 'debris', 'strikes', 'velocity', 'glass', 'lastHit']);

/** Clicks a pane-frame point (it must be on screen). */
async function clickAt(x, y, button = 'left') {
  const p = await page.evaluate(([px, py]) => window.splitterDebug.screenOf(px, py), [x, y]);
  await page.mouse.click(p.x, p.y, { button });
}

/** Types a velocity into the panel (lil-gui clamps it to the slider's range). */
async function panelVelocity(v) {
  await openPanel(page);
  const input = page.locator('.lil-controller', { hasText: 'velocity (m/s)' }).locator('input');
  await input.fill(String(v));
  await input.press('Enter');
  await openPanel(page, false);
  await frames(page, 1);
  return (await state()).velocity;
}

async function chooseGlass(kind) {
  await openPanel(page);
  const select = page.locator('.lil-controller', { hasText: /^glass/ }).locator('select');
  await select.selectOption(kind);
  await openPanel(page, false);
  await page.waitForFunction((k) => window.splitterDebug.glass === k, kind);
  await frames(page, 2);
}

/** No "NaN" anywhere on the HUD. */
async function hudHasNoNaN() {
  const text = await page.evaluate(() => document.querySelector('.hud')?.textContent ?? '');
  assert.doesNotMatch(text, /NaN/, `HUD: ${text}`);
}

/** Time (ms) until the page renders another frame of its loop. */
async function nextFrameMs() {
  const t0 = Date.now();
  const f = await page.evaluate(() => window.splitterDebug.frames);
  await page.waitForFunction((s) => window.splitterDebug.frames > s, f, { timeout: 60_000 });
  return Date.now() - t0;
}

useApp({
  query: '?scale=0.5&release=onKnockOut',
  view: VIEW,
  opened: (app) => ({ page, problems } = app),
});

describe('repeated strikes and glass kinds', () => {
  test('two clicks at different spots both crack: fragments grow, strikes = 2', async () => {
    assert.equal((await state()).glass, 'annealed');
    await clickPane(page, 0.5, 0.5);
    const one = await state();
    assert.equal(one.strikes, 1);
    assert.equal(one.lastHit.hit, 'glass');
    assert.ok(one.fragments > 1, `first hit: ${one.fragments} fragments`);
    // Far from the first impact, on glass the frame still holds.
    await clickAt(0.2 * (await page.evaluate(() => window.splitterDebug.pane.width)), 0.25);
    const two = await state();
    assert.equal(two.strikes, 2);
    assert.equal(two.lastHit.hit, 'glass', JSON.stringify(two.lastHit));
    assert.ok(two.lastHit.broke, 'the second hit broke the cracked pane');
    assert.ok(two.fragments > one.fragments, `fragments ${one.fragments} → ${two.fragments}`);
    // The merged pane mesh catches up with the engine within a few frames.
    await page.waitForFunction(() => !window.splitterDebug.building && window.splitterDebug.meshFragments === window.splitterDebug.fragments);
    const segs = await page.evaluate(() => window.splitterDebug.crackSegments);
    assert.ok(segs > 0);
    await hudHasNoNaN();
    assert.deepEqual(problems, []);
  });

  test('a loose piece still in place, struck, falls at once and alone', async () => {
    const first = await state();
    assert.ok(first.loose > 1, 'the hits cut loose pieces');
    assert.equal(first.bodies, 0);
    const centers = await page.evaluate(() => window.splitterDebug.looseCenters());
    // Any loose piece whose centre of mass lies in it will do, so try a
    // few (a centre can lie outside its piece, on held glass or a hole).
    let s0 = first;
    let s1 = null;
    for (const [x, y] of centers.slice(0, 8)) {
      s0 = await state();
      await clickAt(x, y);
      s1 = await state();
      if (s1.lastHit.hit === 'loose') break;
    }
    assert.equal(s1?.lastHit.hit, 'loose', `a click on a loose piece's centre: ${JSON.stringify(s1?.lastHit)}`);
    assert.equal(s1.bodies, s0.bodies + 1, 'it falls (one physics body) at once, without a right click');
    assert.equal(s1.loose, s0.loose - 1, 'the other loose pieces stay in place');
    assert.equal(s1.fragments, s0.fragments - 1);
    assert.equal(s1.fallen, s0.fallen + 1);
    const body = await page.evaluate(() => window.splitterDebug.bodyIds());
    assert.equal(body.at(-1), s1.lastHit.fragment, 'the body is the struck piece');
    assert.match(await page.textContent('#message'), /knocked out a loose piece: it falls \(\d+ loose pieces? still in place\)/);
    // It falls, and nothing else does.
    await frames(page, 10);
    const s2 = await state();
    assert.equal(s2.bodies, s1.bodies);
    assert.equal(s2.loose, s1.loose);
    await hudHasNoNaN();
  });

  test('right click knocks every other loose piece out; a click on a hole after it is a miss', async () => {
    const before = await state();
    await clickPane(page, 0.5, 0.5, 'right'); // whatever is still loose falls too
    await frames(page, 2);
    const s0 = await state();
    assert.equal(s0.loose, 0);
    assert.equal(s0.bodies, before.bodies + before.loose, 'each loose piece falls once');
    assert.equal(s0.fallen, before.fallen + before.loose);
    // The first impact point: its pieces were all loose, so it is a hole now.
    await clickPane(page, 0.5, 0.5);
    const s1 = await state();
    assert.equal(s1.lastHit.hit, 'hole', JSON.stringify(s1.lastHit));
    assert.equal(s1.strikes, s0.strikes + 1, 'a miss still counts as a strike');
    assert.equal(s1.fragments, s0.fragments);
    assert.match(await page.textContent('#message'), /missed: hole/);
    await hudHasNoNaN();
    // Space resets: an intact pane, no strikes.
    await page.keyboard.press('Space');
    const s2 = await state();
    assert.equal(s2.fragments, 1);
    assert.equal(s2.strikes, 0);
    assert.equal(s2.bodies, 0);
    assert.deepEqual(problems, []);
  });

  test('a harder hit crushes a larger spot at the impact; a new pane has none', async () => {
    const radii = [];
    for (const v of [12, 24, 38]) {
      await page.keyboard.press('Space');
      await frames(page, 2);
      assert.equal(await page.evaluate(() => window.splitterDebug.impacts), 0, 'a new pane has no crushed spot');
      assert.equal(await panelVelocity(v), v);
      await clickPane(page, 0.5, 0.5);
      await page.waitForFunction(() => window.splitterDebug.impacts === 1);
      const r = await page.evaluate(() => window.splitterDebug.impactRadii());
      assert.equal(r.length, 1);
      radii.push(r[0]);
    }
    for (let i = 1; i < radii.length; i++) assert.ok(radii[i] > radii[i - 1], `spot radii grow with velocity: ${radii.join(', ')} m`);
    assert.ok(radii[0] > 0 && radii[2] < 0.05, `spot radii ${radii.join(', ')} m`);
    await page.keyboard.press('Space');
    await frames(page, 2);
    assert.deepEqual(problems, []);
  });

  test('laminated: 20 m/s leaves no loose piece, a 30 m/s hit punches loose pieces out only around the impact', async () => {
    await chooseGlass('laminated');
    assert.match(await page.textContent('#velocity'), /laminated/);
    assert.equal(await panelVelocity(120), 40, 'annealed/laminated range ends at 40 m/s');
    assert.equal(await panelVelocity(20), 20);
    await clickPane(page, 0.5, 0.5);
    const soft = await state();
    assert.ok(soft.lastHit.broke && soft.fragments > 1, `20 m/s cracks laminated glass (${soft.fragments} fragments)`);
    assert.equal(soft.loose, 0, 'the interlayer holds every piece at 20 m/s');
    await page.keyboard.press('Space');
    assert.equal(await panelVelocity(32), 32);
    await clickPane(page, 0.5, 0.5);
    const hard = await state();
    assert.ok(hard.loose > 0, `a 32 m/s hit cuts loose pieces (${hard.loose})`);
    const { x, y } = hard.lastHit;
    const centers = await page.evaluate(() => window.splitterDebug.looseCenters());
    assert.equal(centers.length, hard.loose);
    const far = Math.max(...centers.map(([cx, cy]) => Math.hypot(cx - x, cy - y)));
    console.log(JSON.stringify({ laminated: { fragments: hard.fragments, loose: hard.loose, farthestLooseCentreM: far } }));
    // The punch is a projectile-sized disc (radius 3.5 cm).
    assert.ok(far < 0.045, `loose pieces only inside the punch: farthest centre ${far.toFixed(3)} m from the impact`);
    await hudHasNoNaN();
    assert.deepEqual(problems, []);
  });

  test('tempered: 120 m/s range; a hard hit dices the pane into > 20 000 pieces and the page keeps answering', async () => {
    await chooseGlass('tempered');
    assert.equal(await page.evaluate(() => window.splitterDebug.maxVelocity), 120);
    assert.equal(await panelVelocity(150), 120, 'tempered range ends at 120 m/s');
    assert.equal(await panelVelocity(100), 100);
    const t0 = Date.now();
    await clickPane(page, 0.5, 0.5);
    const clickMs = Date.now() - t0;
    const s = await state();
    assert.equal(s.lastHit.hit, 'glass');
    assert.ok(s.lastHit.broke, 'tempered glass breaks at 100 m/s');
    assert.ok(s.fragments > 20_000, `diced: ${s.fragments} pieces`);
    const firstFrameMs = await nextFrameMs();
    // The merged mesh of every die is built a slice per frame.
    const b0 = Date.now();
    const gaps = [];
    while (await page.evaluate(() => window.splitterDebug.building)) gaps.push(await nextFrameMs());
    const buildMs = Date.now() - b0;
    assert.equal(await page.evaluate(() => window.splitterDebug.meshFragments), s.fragments);
    assert.equal(await page.evaluate(() => window.splitterDebug.crackSegments) > 3 * 20_000, true, 'the diced pattern is drawn');
    const laterFrameMs = await nextFrameMs();
    const timing = await page.evaluate(() => window.splitterDebug.lastStrike);
    // Walk sideways a moment: every frame is drawn (the diced pane included).
    const r0 = await page.evaluate(() => [window.splitterDebug.frames, window.splitterDebug.renders]);
    const w0 = Date.now();
    await page.keyboard.down('KeyA');
    await sleep(3000);
    await page.keyboard.up('KeyA');
    const r1 = await page.evaluate(() => [window.splitterDebug.frames, window.splitterDebug.renders]);
    const ws = (Date.now() - w0) / 1000;
    console.log(
      JSON.stringify({
        tempered: {
          fragments: s.fragments,
          segments: timing.segments,
          clickRoundTripMs: clickMs,
          engineMs: timing.engineMs,
          cracksToScreenMs: timing.totalMs,
          firstFrameAfterMs: firstFrameMs,
          meshBuildMs: buildMs,
          meshBuildFrames: gaps.length,
          slowestFrameGapMs: Math.max(0, ...gaps),
          laterFrameMs,
          walkingLoopFps: (r1[0] - r0[0]) / ws,
          walkingRenderFps: (r1[1] - r0[1]) / ws,
        },
      }),
    );
    // Frame times are figures (logged above), not assertions: the machine is
    // shared. What must hold is that the build is sliced over frames rather
    // than done in one blocking call.
    assert.ok(gaps.length >= 2, `the dice mesh is built over several frames (${gaps.length})`);
    await hudHasNoNaN();
    assert.deepEqual(problems, []);
  });

  test('tempered: a struck die falls alone (no physics bodies); right click lets every die fall and the page keeps answering', async () => {
    await page.evaluate(() => window.splitterDebug.aim(window.splitterDebug.pane.width / 2, window.splitterDebug.pane.height / 2));
    await frames(page, 1);
    const s0 = await state();
    assert.ok(s0.loose === s0.fragments && s0.fragments > 20_000, 'every die is loose');
    await clickPane(page, 0.3, 0.6);
    const s1 = await state();
    assert.equal(s1.lastHit.hit, 'loose', JSON.stringify(s1.lastHit));
    assert.equal(s1.fragments, s0.fragments - 1);
    assert.equal(s1.debris, 1, 'the struck die falls');
    assert.equal(s1.bodies, 0, 'no physics bodies for tempered dice');
    const t0 = Date.now();
    await clickPane(page, 0.5, 0.5, 'right');
    const knockMs = Date.now() - t0;
    const s2 = await state();
    assert.equal(s2.fragments, 0, 'the pane is empty');
    assert.equal(s2.debris, s0.fragments, 'every die falls');
    assert.equal(s2.bodies, 0);
    const gaps = [];
    for (let i = 0; i < 5; i++) gaps.push(await nextFrameMs());
    const r0 = await page.evaluate(() => [window.splitterDebug.frames, window.splitterDebug.renders]);
    const w0 = Date.now();
    await sleep(3000);
    const r1 = await page.evaluate(() => [window.splitterDebug.frames, window.splitterDebug.renders]);
    const ws = (Date.now() - w0) / 1000;
    console.log(JSON.stringify({ temperedFall: { dice: s2.debris, knockOutMs: knockMs, frameGapsMs: gaps, loopFps: (r1[0] - r0[0]) / ws, renderFps: (r1[1] - r0[1]) / ws } }));
    // Frames keep coming while the dice fall (each nextFrameMs above resolved,
    // and the loop ran during the 3 s sleep); their times are figures only.
    assert.ok(r1[0] - r0[0] >= 2, `the loop keeps running while the dice fall (${r1[0] - r0[0]} frames in ${ws.toFixed(1)} s)`);
    // A click where the glass was is a miss now.
    await clickPane(page, 0.5, 0.5);
    assert.equal((await state()).lastHit.hit, 'hole');
    await page.keyboard.press('Space');
    const s3 = await state();
    assert.equal(s3.fragments, 1);
    assert.equal(s3.debris, 0);
    await hudHasNoNaN();
    assert.deepEqual(problems, []);
  });
});
