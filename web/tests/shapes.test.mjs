// Browser test of shaped panes (issue 12), every preset from the panel's
// shape selector, at 960×600 (the ellipse in a 1.8 × 1.2 m box, the others
// in the default 1.4 × 1.4 m):
//  - the frame follows the outline: frame prisms lie along it (every point
//    2 cm outside each outline edge is frame, no frame corner is farther
//    than a mitre's tip), the wall closes in beyond the frame and nothing of
//    the fill reaches into the glass; the glass's mesh lies inside the
//    outline;
//  - a 20 m/s strike near the top of the glass breaks it: every crack lies
//    inside the outline and some reach it; the pieces that fall come to rest
//    in the room, none lodged in the window's slab.
// Screenshots (intact, broken, at rest, seen at an angle) go to
// target/screenshots/shape-*.png.

import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { before, describe, test } from 'node:test';
import { debugFields, frames, openPanel, useApp } from './harness.mjs';

const VIEW = { width: 960, height: 600 };
const OUT = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'target', 'screenshots');
const PRESETS = ['circle', 'ellipse', 'arch', 'rounded', 'car'];
/** The frame's width in the pane's plane, m (splitter_sim::FRAME_WIDTH). */
const FRAME = 0.04;
/** Numbers per fill triangle: x0, y0, x1, y1, x2, y2, halfDepth, kind. */
const STRIDE = 8;
const FRAME_KIND = 3;

let page;
let problems;

const state = () => debugFields(page, ['shape', 'fillTriangles', 'fragments', 'strikes', 'lastHit', 'bodies', 'sleeping', 'velocity', 'building']);

before(() => mkdirSync(OUT, { recursive: true }));

useApp({
  query: '?scale=1',
  view: VIEW,
  opened: (app) => ({ page, problems } = app),
});

/** Pairs [x, y] of a flat list. */
function points(flat) {
  const out = [];
  for (let i = 0; i + 1 < flat.length; i += 2) out.push([flat[i], flat[i + 1]]);
  return out;
}

/** Distance from p to the closed polygon's edges. */
function distanceTo(poly, [px, py]) {
  let best = Infinity;
  for (let i = 0; i < poly.length; i++) {
    const [ax, ay] = poly[i];
    const [bx, by] = poly[(i + 1) % poly.length];
    const dx = bx - ax;
    const dy = by - ay;
    const t = Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)));
    best = Math.min(best, Math.hypot(px - ax - t * dx, py - ay - t * dy));
  }
  return best;
}

/** True when p is inside the closed polygon (winding number). */
function inside(poly, [px, py]) {
  let w = 0;
  for (let i = 0; i < poly.length; i++) {
    const [ax, ay] = poly[i];
    const [bx, by] = poly[(i + 1) % poly.length];
    const side = (bx - ax) * (py - ay) - (px - ax) * (by - ay);
    if (ay <= py && by > py && side > 0) w++;
    else if (ay > py && by <= py && side < 0) w--;
  }
  return w !== 0;
}

/** The fill's triangles in the pane frame: { tri: [[x, y] × 3], kind }. */
function fillTriangles(fill, o) {
  const out = [];
  for (let t = 0; t + STRIDE <= fill.length; t += STRIDE) {
    const tri = [0, 1, 2].map((k) => [fill[t + 2 * k] - o[0], fill[t + 2 * k + 1] - o[1]]);
    out.push({ tri, kind: Math.round(fill[t + 7]) });
  }
  return out;
}

/** A point 12 cm below the outline's top at mid-width (near its curved edge). */
function nearTheTop(poly, width) {
  const x = width / 2;
  let top = -Infinity;
  for (let i = 0; i < poly.length; i++) {
    const [ax, ay] = poly[i];
    const [bx, by] = poly[(i + 1) % poly.length];
    if ((ax - x) * (bx - x) > 0 || ax === bx) continue;
    top = Math.max(top, ay + ((x - ax) / (bx - ax)) * (by - ay));
  }
  return [x, top - 0.12];
}

async function look(eye, at) {
  const r = await page.evaluate(() => window.splitterDebug.renders);
  await page.evaluate(([e, a]) => window.splitterDebug.look(e, a), [eye, at]);
  await page.waitForFunction((n) => window.splitterDebug.renders > n, r, { timeout: 60_000 });
  await frames(page, 2);
}

async function shot(name) {
  writeFileSync(join(OUT, `shape-${name}.png`), await page.screenshot());
}

/** Rebuilds the pane at width × height (m) from the panel. */
async function applySize(width, height) {
  await openPanel(page);
  for (const [name, v] of [
    ['width (m)', width],
    ['height (m)', height],
  ]) {
    const input = page.locator('.lil-controller', { hasText: name }).locator('input');
    await input.fill(String(v));
    await input.press('Enter');
  }
  await page.getByText('apply size').click();
  await openPanel(page, false);
  // A preset's box may come out up to 0.5 mm smaller (its chord error).
  await page.waitForFunction(([w, h]) => Math.abs(window.splitterDebug.pane.width - w) < 1e-3 && Math.abs(window.splitterDebug.pane.height - h) < 1e-3, [width, height]);
  await frames(page, 2);
}

async function chooseShape(shape) {
  await openPanel(page);
  await page.locator('.lil-controller', { hasText: /^shape/ }).locator('select').selectOption(shape);
  await openPanel(page, false);
  await page.waitForFunction((s) => window.splitterDebug.shape === s && window.splitterDebug.strikes === 0, shape);
  await frames(page, 2);
}

describe('shaped panes', () => {
  test('the default pane is a rectangle with no fill', async () => {
    const s = await state();
    assert.equal(s.shape, 'rectangle');
    assert.equal(s.fillTriangles, 0);
    assert.deepEqual((await page.evaluate(() => window.splitterDebug.shapeGeometry())).outline, []);
  });

  for (const shape of process.env.SHAPES?.split(',') ?? PRESETS) {
    test(`a ${shape}: the frame follows the outline, it breaks inside it, the pieces come to rest`, async () => {
      await chooseShape(shape);
      // The ellipse in a wide box (in the default square one it is the circle).
      if (shape === 'ellipse') await applySize(1.8, 1.2);
      else if (shape === 'arch') await applySize(1.4, 1.4);
      const o = await page.evaluate(() => window.splitterDebug.paneOrigin);
      const pane = await page.evaluate(() => window.splitterDebug.pane);
      const geo = await page.evaluate(() => window.splitterDebug.shapeGeometry());
      const outline = points(geo.outline);
      assert.ok(outline.length >= 12, `${shape}: ${outline.length} outline vertices`);
      const fill = fillTriangles(await page.evaluate(() => window.splitterDebug.roomFill()), o);
      const frame = fill.filter((t) => t.kind === FRAME_KIND);
      const wall = fill.filter((t) => t.kind !== FRAME_KIND);
      assert.ok(frame.length > 8, `${shape}: ${frame.length} frame triangles`);

      // Nothing of the fill in the glass; the frame hugs the outline, the
      // wall keeps a frame width off it (1e-4 m: float32 vertices).
      for (const { tri, kind } of fill) {
        const c = [0, 1].map((a) => (tri[0][a] + tri[1][a] + tri[2][a]) / 3);
        assert.ok(!inside(outline, c) || distanceTo(outline, c) < 1e-6, `${shape}: a fill triangle in the glass at ${c}`);
        for (const p of tri) {
          const d = distanceTo(outline, p);
          if (kind === FRAME_KIND) assert.ok(d <= 3.9 * FRAME + 1e-4, `${shape}: frame corner ${p} is ${d} m off the outline`);
          else assert.ok(d >= FRAME - 1e-4, `${shape}: wall corner ${p} is ${d} m off the outline`);
        }
      }
      // Half a frame width outside the middle of every outline edge: frame.
      const inTri = (p, [a, b, c]) => {
        const s = (u, v) => (v[0] - u[0]) * (p[1] - u[1]) - (v[1] - u[1]) * (p[0] - u[0]);
        return s(a, b) >= 0 && s(b, c) >= 0 && s(c, a) >= 0;
      };
      let missed = 0;
      for (let i = 0; i < outline.length; i++) {
        const [ax, ay] = outline[i];
        const [bx, by] = outline[(i + 1) % outline.length];
        const len = Math.hypot(bx - ax, by - ay);
        // Counter-clockwise: outwards is the edge's right-hand side.
        const p = [(ax + bx) / 2 + (0.5 * FRAME * (by - ay)) / len, (ay + by) / 2 - (0.5 * FRAME * (bx - ax)) / len];
        if (!frame.some((t) => inTri(p, t.tri))) missed++;
      }
      assert.equal(missed, 0, `${shape}: ${missed} of ${outline.length} edges have no frame beside them`);
      // The intact glass is drawn from the outline.
      const glass = points(geo.glass);
      assert.ok(glass.length >= outline.length, `${shape}: ${glass.length} glass vertices`);
      const off = glass.filter((p) => !inside(outline, p) && distanceTo(outline, p) > 1e-4);
      assert.equal(off.length, 0, `${shape}: ${off.length} glass vertices off the outline, e.g. ${off[0]}`);
      const xs = glass.map((p) => p[0]);
      assert.ok(Math.max(...xs) - Math.min(...xs) > 0.99 * pane.width, `${shape}: the glass does not span the outline`);
      if (wall.length === 0) assert.ok(shape === 'arch' || shape === 'rounded', `${shape}: no wall around the frame`);

      const cx = o[0] + pane.width / 2;
      const front = { eye: [cx, 1.55, o[2] + 1.9], at: [cx, o[1] + pane.height / 2, o[2]] };
      const angle = { eye: [cx + 1.4, 1.75, o[2] + 1.3], at: [cx, o[1] + pane.height / 2, o[2]] };
      const behind = { eye: [cx + 0.9, 1.5, o[2] - 2.3], at: [cx, 0.95, o[2] - 0.2] };
      await look(front.eye, front.at);
      await shot(`${shape}-intact`);
      await look(angle.eye, angle.at);
      await shot(`${shape}-intact-angle`);

      // A click on the frame in a corner of the box misses the glass.
      await look(front.eye, front.at);
      const corner = [
        [0.015, 0.015],
        [pane.width - 0.015, pane.height - 0.015],
        [0.015, pane.height - 0.015],
      ].find((p) => !inside(outline, p));
      const cp = await page.evaluate(([x, y]) => window.splitterDebug.screenOf(x, y), corner);
      await page.mouse.click(cp.x, cp.y);
      await frames(page, 2);
      assert.equal((await state()).strikes, 0, `${shape}: a click on the frame at ${corner} struck the glass`);
      assert.match(await page.textContent('#message'), /missed the glass/);

      // A 20 m/s strike 12 cm under the top of the glass.
      assert.equal((await state()).velocity, 20, 'the default velocity');
      const at = nearTheTop(outline, pane.width);
      assert.ok(inside(outline, at), `${shape}: strike point ${at} off the glass`);
      const px = await page.evaluate(([x, y]) => window.splitterDebug.screenOf(x, y), at);
      await page.mouse.click(px.x, px.y);
      await page.waitForFunction(() => window.splitterDebug.strikes === 1 && !window.splitterDebug.building, null, { timeout: 60_000 });
      const broken = await state();
      assert.equal(broken.lastHit.hit, 'glass', JSON.stringify(broken.lastHit));
      assert.ok(Math.hypot(broken.lastHit.x - at[0], broken.lastHit.y - at[1]) < 0.01, `${shape}: hit ${broken.lastHit.x}, ${broken.lastHit.y} for ${at}`);
      assert.ok(broken.lastHit.broke, `${shape}: the glass held`);
      // Its loose pieces fell at once ("onStrike"): what stays is held.
      assert.ok(broken.bodies > 5, `${shape}: ${broken.bodies} pieces fell`);
      const after = await page.evaluate(() => window.splitterDebug.shapeGeometry());
      const ends = points(after.cracks);
      assert.ok(ends.length > 10, `${shape}: ${ends.length} crack ends`);
      const outside = ends.filter((p) => !inside(outline, p) && distanceTo(outline, p) > 1e-6);
      assert.equal(outside.length, 0, `${shape}: ${outside.length} crack ends off the glass, e.g. ${outside[0]}`);
      const reaching = ends.filter((p) => distanceTo(outline, p) < 1e-4).length;
      const nearest = Math.min(...ends.map((p) => distanceTo(outline, p)));
      assert.ok(reaching > 0, `${shape}: no crack reaches the outline (nearest end ${nearest} m off it)`);
      const glassAfter = points(after.glass).filter((p) => !inside(outline, p) && distanceTo(outline, p) > 1e-4);
      assert.equal(glassAfter.length, 0, `${shape}: broken glass drawn off the outline`);
      await frames(page, 4);
      await shot(`${shape}-broken`);

      // The pieces that fell come to rest in the room, none in the window's
      // slab (the frame stands 5 cm either side of the pane's plane).
      let s = await state();
      for (let i = 0; i < 8 && s.sleeping < s.bodies; i++) {
        await page.evaluate(() => window.splitterDebug.advance(600));
        s = await state();
      }
      assert.equal(s.sleeping, s.bodies, `${shape}: ${s.sleeping} of ${s.bodies} pieces asleep after 80 s`);
      const centers = await page.evaluate(() => window.splitterDebug.bodyCenters());
      const bottoms = await page.evaluate(() => window.splitterDebug.bodyBottoms());
      const lodged = centers.filter((c) => Math.abs(c[2] - o[2]) < 0.05 && c[1] > 0.05).length;
      assert.equal(lodged, 0, `${shape}: ${lodged} pieces rest in the window's slab`);
      assert.ok(Math.min(...bottoms) > -0.011, `${shape}: a piece ${Math.min(...bottoms)} m under the floor`);
      await look(behind.eye, behind.at);
      await shot(`${shape}-rest-behind`);
      await look(angle.eye, angle.at);
      await shot(`${shape}-broken-angle`);
      console.log(JSON.stringify({ shape, outline: outline.length, frame: frame.length, wall: wall.length, fragments: broken.fragments, crackEnds: ends.length, reaching, bodies: s.bodies }));
      await look(front.eye, front.at);
      assert.deepEqual(problems, []);
    });
  }
});
