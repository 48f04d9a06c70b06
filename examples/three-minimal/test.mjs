// examples/three-minimal in Chromium (headless, Debian's /usr/bin/chromium,
// software WebGL): the example installed as a user would (the packed
// tarball, three and rapier.js), built by vite with no configuration.
// A click on the tilted pane breaks it where clicked (the cracks' centre
// projects to the click within 2 px) and the shards come to rest on the
// example's floor (y = 0). Screenshots go to target/examples/.
//   bash scripts/npm.sh && node --test examples/three-minimal/test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { copyFileSync, createReadStream, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync, symlinkSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = fileURLToPath(new URL('.', import.meta.url));
const repo = resolve(here, '../..');
const pkg = join(repo, 'packages/splitter-glass');
const version = JSON.parse(readFileSync(join(pkg, 'package.json'), 'utf8')).version;
const tarball = resolve(process.env.SPLITTER_GLASS_TGZ ?? join(repo, `target/npm/splitter-glass-${version}.tgz`));
// The build and test tools are the package's devDependencies (scripts/npm.sh installs them).
const tools = join(pkg, 'node_modules');
const { chromium } = createRequire(join(tools, 'x.js'))('playwright-core');
const vite = join(tools, 'vite/bin/vite.js');
const shots = join(repo, 'target/examples');
const FLAGS = ['--headless', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'];

let project;
let server;
let browser;

before(async () => {
  assert.ok(existsSync(tarball), `no tarball at ${tarball}: run scripts/npm.sh first`);
  project = mkdtempSync(join(tmpdir(), 'three-minimal-'));
  for (const file of ['index.html', 'main.js']) copyFileSync(join(here, file), join(project, file));
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'three-minimal', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--loglevel=error', tarball], { cwd: project, stdio: 'inherit' });
  // three and rapier.js, the example's other dependencies, as installed (offline: the package's copies).
  mkdirSync(join(project, 'node_modules/@dimforge'), { recursive: true });
  symlinkSync(join(tools, 'three'), join(project, 'node_modules/three'));
  symlinkSync(join(tools, '@dimforge/rapier3d-compat'), join(project, 'node_modules/@dimforge/rapier3d-compat'));
  execFileSync(process.execPath, [vite, 'build', '--logLevel', 'warn'], { cwd: project, stdio: 'inherit' });
  server = await serveStatic(join(project, 'dist'));
  browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: FLAGS });
  mkdirSync(shots, { recursive: true });
});

after(async () => {
  await browser?.close();
  server?.close();
  if (project) rmSync(project, { recursive: true, force: true });
});

/** Serves `root` over HTTP on a free port of 127.0.0.1 (static files). */
function serveStatic(root) {
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css' };
  const srv = createServer((req, res) => {
    const path = normalize(join(root, decodeURIComponent(new URL(req.url, 'http://x').pathname)));
    const file = path.endsWith('/') ? join(path, 'index.html') : path;
    if (!file.startsWith(root) || !existsSync(file) || !statSync(file).isFile()) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream' });
    createReadStream(file).pipe(res);
  });
  return new Promise((ok) => srv.listen(0, '127.0.0.1', () => ok(srv)));
}

test('a click on the tilted pane breaks it where clicked, and its shards come to rest on the floor', async () => {
  const page = await browser.newPage({ viewport: { width: 960, height: 600 } });
  const problems = [];
  page.on('pageerror', (e) => problems.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  page.on('response', (r) => r.status() >= 400 && problems.push(`${r.status()} ${r.url()}`));
  try {
    await page.goto(`http://127.0.0.1:${server.address().port}/`);
    await page.waitForFunction(() => window.example !== undefined, null, { timeout: 60_000 });
    // The first frames compile the glass's shaders and prefilter its
    // environment (seconds in software GL on a loaded machine): wait for
    // two frames drawn before the first screenshot.
    const firstFrames = await page.evaluate(async () => {
      const t0 = performance.now();
      for (let k = 0; k < 2; k++) await new Promise((done) => requestAnimationFrame(() => done()));
      return performance.now() - t0;
    });
    console.log(`first two frames: ${Math.round(firstFrames)} ms`);
    await page.screenshot({ path: join(shots, 'three-minimal-intact.png') });
    // The pixel of a point on the pane off its centre (pane frame 0.45, 0.55 m), rounded.
    const [x, y] = await page.evaluate(() => {
      const { THREE, camera, glass } = window.example;
      const p = glass.frame.localToWorld(new THREE.Vector3(0.45, 0.55, glass.thickness / 2)).project(camera);
      return [Math.round(((p.x + 1) / 2) * innerWidth), Math.round(((1 - p.y) / 2) * innerHeight)];
    });
    await page.mouse.click(x, y);
    const broken = await page.evaluate(() => {
      const { THREE, camera, glass, physics } = window.example;
      const { segments, times } = glass.pane.cracks();
      let first = 0;
      for (let k = 1; k < times.length; k++) if (times[k] < times[first]) first = k;
      const [s, e] = [first >> 1, first & 1];
      const centre = glass.frame.localToWorld(new THREE.Vector3(segments[4 * s + 2 * e], segments[4 * s + 2 * e + 1], glass.thickness / 2)).project(camera);
      return {
        strikes: glass.pane.strikeCount,
        cracks: segments.length / 4,
        bodies: physics.bodies.length,
        pixel: [((centre.x + 1) / 2) * innerWidth, ((1 - centre.y) / 2) * innerHeight],
      };
    });
    assert.equal(broken.strikes, 1, 'the click struck the pane');
    assert.ok(broken.cracks > 10, `${broken.cracks} crack segments`);
    assert.ok(broken.bodies > 10, `${broken.bodies} falling shards`);
    const miss = Math.hypot(broken.pixel[0] - x, broken.pixel[1] - y);
    assert.ok(miss <= 2, `the cracks' centre is ${miss.toFixed(2)} px from the click (${broken.pixel} against ${[x, y]})`);
    await page.waitForTimeout(300);
    await page.screenshot({ path: join(shots, 'three-minimal-falling.png') });
    // No timed assertion: shards that never settle fail the wait below.
    const settled = await page
      .waitForFunction(
        () => window.example.physics.bodies.every(({ body }) => body.isSleeping() || Math.hypot(...Object.values(body.linvel())) < 0.02),
        null,
        { timeout: 240_000, polling: 500 },
      )
      .then(() => true, () => false);
    await page.screenshot({ path: join(shots, 'three-minimal-rest.png') });
    const rest = await page.evaluate(() => {
      const { THREE, physics } = window.example;
      const v = new THREE.Vector3();
      return physics.bodies.map(({ mesh }) => {
        mesh.updateMatrixWorld(true);
        const p = mesh.geometry.getAttribute('position');
        let [low, far] = [Infinity, 0];
        for (let k = 0; k < p.count; k++) {
          v.fromBufferAttribute(p, k).applyMatrix4(mesh.matrixWorld);
          low = Math.min(low, v.y);
          far = Math.max(far, Math.abs(v.x), Math.abs(v.z));
        }
        return { low, far };
      });
    });
    assert.ok(settled, 'the shards came to rest');
    assert.equal(rest.length, broken.bodies);
    for (const [i, { low, far }] of rest.entries()) {
      assert.ok(low > -2e-3, `shard ${i}: lowest corner ${low} m, under the floor`);
      assert.ok(low < 0.05, `shard ${i}: lowest corner ${low} m up, not on the floor`);
      assert.ok(far < 6, `shard ${i}: off the 12 m floor`);
    }
    assert.deepEqual(problems, [], 'page errors');
  } finally {
    await page.close();
  }
});
