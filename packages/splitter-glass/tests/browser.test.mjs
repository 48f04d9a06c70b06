// The packed tarball in Chromium (headless, Debian's /usr/bin/chromium):
// from a plain <script type="module"> with no bundler, and from an app that
// vite builds with no configuration. Both strike a pane and read it out;
// the fingerprint must equal Node's for the same strikes (determinism
// across platforms), and bad options must throw typed errors there too.
//   bash scripts/npm.sh && node --test packages/splitter-glass/tests/
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawn } from 'node:child_process';
import { createReadStream, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const here = fileURLToPath(new URL('.', import.meta.url));
const repo = resolve(here, '../../..');
const version = JSON.parse(readFileSync(join(here, '../package.json'), 'utf8')).version;
const tarball = resolve(process.env.SPLITTER_GLASS_TGZ ?? join(repo, `target/npm/splitter-glass-${version}.tgz`));
const vite = join(here, '../node_modules/vite/bin/vite.js');

// What the page runs, once imported: the same in Node, for comparison.
const PROBE = `
export function probe(Pane) {
  const pane = new Pane({ width: 1.4, height: 1.4, thickness: 0.006, glass: 'annealed' });
  const report = pane.strike({ x: 0.7, y: 0.7, velocity: 30, seed: 2 });
  pane.strike({ x: 0.3, y: 1.1, velocity: 12, seed: 3 });
  const shards = pane.shards();
  const errors = [];
  for (const bad of [() => new Pane({ width: '1' }), () => pane.strike({ x: 9, y: 0.7, velocity: 20 })]) {
    try { bad(); errors.push('none'); } catch (e) { errors.push(e.constructor.name); }
  }
  const result = {
    broke: report.broke,
    fingerprint: pane.fingerprint(),
    shards: shards.count,
    vertices: shards.positions.length / 3,
    json: pane.toJSON().length,
    errors,
    after: pane.strike({ x: 1.2, y: 0.2, velocity: 15, seed: 4 }).hit,
  };
  pane.free();
  return result;
}
`;

let project;
let servers; // { plain, app, dev }: the project's files, vite's build at its root, vite's dev server
let browser;
let devServer; // the `vite` dev server's process

before(async () => {
  assert.ok(existsSync(tarball), `no tarball at ${tarball}: run scripts/npm.sh first`);
  project = mkdtempSync(join(tmpdir(), 'splitter-glass-web-'));
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'web-user', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--loglevel=error', tarball], { cwd: project, stdio: 'inherit' });
  writeFileSync(join(project, 'probe.js'), PROBE);

  // A plain page: the package's files as they are, no bundler, no init.
  mkdirSync(join(project, 'plain'));
  writeFileSync(
    join(project, 'plain/index.html'),
    `<!doctype html><link rel="icon" href="data:,"><script type="module">
import { Pane } from '../node_modules/splitter-glass/dist/index.js';
import { probe } from '../probe.js';
window.result = probe(Pane);
</script>`,
  );

  // An app that vite builds with no configuration at all.
  mkdirSync(join(project, 'app'));
  writeFileSync(join(project, 'app/index.html'), '<!doctype html><link rel="icon" href="data:,"><script type="module" src="./main.js"></script>');
  writeFileSync(
    join(project, 'app/main.js'),
    "import { Pane } from 'splitter-glass';\nimport { probe } from '../probe.js';\nwindow.result = probe(Pane);\n",
  );
  execFileSync(process.execPath, [vite, 'build', 'app', '--logLevel', 'warn'], { cwd: project, stdio: 'inherit' });

  servers = { plain: await serveStatic(project), app: await serveStatic(join(project, 'app/dist')) };
  const port = await freePort();
  devServer = spawn(process.execPath, [vite, 'app', '--host', '127.0.0.1', '--port', String(port), '--strictPort'], {
    cwd: project,
    stdio: 'ignore',
  });
  servers.dev = { address: () => ({ port }), close: () => devServer.kill() };
  await waitForHttp(`http://127.0.0.1:${port}/`);
  browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
});

after(async () => {
  await browser?.close();
  for (const server of Object.values(servers ?? {})) server.close();
  if (project) rmSync(project, { recursive: true, force: true });
});

/** A free TCP port of 127.0.0.1. */
function freePort() {
  return new Promise((ok) => {
    const srv = createServer();
    srv.listen(0, '127.0.0.1', () => {
      const { port } = srv.address();
      srv.close(() => ok(port));
    });
  });
}

/** Waits until `url` answers (the dev server is up), 30 s at most. */
async function waitForHttp(url) {
  for (let tries = 0; tries < 300; tries++) {
    try {
      if ((await fetch(url)).ok) return;
    } catch {
      // not up yet
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`no answer from ${url}`);
}

/** Serves `root` over HTTP on a free port of 127.0.0.1 (static files). */
function serveStatic(root) {
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json' };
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

/** Opens `path` on `server`, waits for window.result; fails on any page error. */
async function resultOf(server, path) {
  const page = await browser.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  page.on('response', (r) => r.status() >= 400 && problems.push(`${r.status()} ${r.url()}`));
  try {
    await page.goto(`http://127.0.0.1:${server.address().port}${path}`);
    // No timed assertion: a page that never sets its result fails below.
    await page.waitForFunction(() => window.result !== undefined, null, { timeout: 60_000 }).catch(() => {});
    assert.deepEqual(problems, [], `page errors at ${path}`);
    return await page.evaluate(() => window.result);
  } finally {
    await page.close();
  }
}

async function inNode() {
  const { Pane } = await import(pathToFileURL(join(project, 'node_modules/splitter-glass/dist/index.js')).href);
  const { probe } = await import(pathToFileURL(join(project, 'probe.js')).href);
  return probe(Pane);
}

for (const [name, server, path] of [
  ['a plain <script type="module">, no bundler', 'plain', '/plain/'],
  ['an app built by vite with no configuration', 'app', '/'],
  ["the same app on vite's dev server", 'dev', '/'],
]) {
  test(`in Chromium from ${name}: the same fracture as in Node`, async () => {
    const got = await resultOf(servers[server], path);
    assert.ok(got, 'the page set no result');
    assert.equal(got.broke, true);
    assert.ok(got.shards > 10 && got.vertices > 100);
    assert.deepEqual(got.errors, ['TypeError', 'RangeError']);
    assert.equal(got.after, 'glass');
    assert.deepEqual(got, await inNode());
  });
}
