// Browser test of a shaped pane (issue 12): the panel's shape selector
// builds a circle whose room closes the wall's opening around it (the
// fill), a click at its centre breaks it into fragments, and a screenshot
// is kept for a look (target/shapes-circle.png).

import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import { describe, test } from 'node:test';
import { clickPane, debugFields, frames, openPanel, useApp } from './harness.mjs';

let page;
let problems;

const state = () => debugFields(page, ['shape', 'fillTriangles', 'fragments', 'strikes', 'lastHit']);

useApp({
  query: '?scale=0.5',
  view: { width: 800, height: 500 },
  opened: (app) => ({ page, problems } = app),
});

describe('shaped panes', () => {
  test('the circle from the panel has a fill and breaks at its centre', async () => {
    const before = await state();
    assert.equal(before.shape, 'rectangle');
    assert.equal(before.fillTriangles, 0);
    await openPanel(page);
    await page.locator('.lil-controller', { hasText: /^shape/ }).locator('select').selectOption('circle');
    await openPanel(page, false);
    await page.waitForFunction(() => window.splitterDebug.shape === 'circle');
    await frames(page, 2);
    const circle = await state();
    assert.ok(circle.fillTriangles > 8, `fill: ${circle.fillTriangles} triangles`);
    await clickPane(page, 0.5, 0.5);
    await page.waitForFunction(() => !window.splitterDebug.building);
    const broken = await state();
    assert.equal(broken.strikes, 1);
    assert.equal(broken.lastHit.hit, 'glass', JSON.stringify(broken.lastHit));
    assert.ok(broken.fragments > 1, `${broken.fragments} fragments`);
    await frames(page, 30);
    mkdirSync('../target', { recursive: true });
    writeFileSync('../target/shapes-circle.png', await page.screenshot());
    assert.deepEqual(problems, []);
  });
});
