// Shared test harness: serve the production build (web/dist) with vite
// preview on a free port, drive Debian's Chromium through playwright-core
// with the flags from TOOLCHAIN.md, and collect console problems.

import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { after, before } from 'node:test';
import { chromium } from 'playwright-core';

const WEB = join(dirname(fileURLToPath(import.meta.url)), '..');

export const CHROMIUM_FLAGS = [
  '--headless',
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

function freePort() {
  return new Promise((resolve, reject) => {
    const srv = createServer();
    srv.unref();
    srv.on('error', reject);
    srv.listen(0, '127.0.0.1', () => {
      const { port } = srv.address();
      srv.close(() => resolve(port));
    });
  });
}

async function waitForHttp(url, child, ms) {
  const end = Date.now() + ms;
  while (Date.now() < end) {
    if (child.exitCode !== null) throw new Error(`vite preview exited with ${child.exitCode}`);
    try {
      const r = await fetch(url);
      if (r.ok) return;
    } catch {
      // not up yet
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`no answer from ${url} within ${ms} ms`);
}

/** Starts `vite preview` on the built app; returns { url, stop }. */
export async function serve() {
  if (!existsSync(join(WEB, 'dist', 'index.html'))) {
    throw new Error('web/dist is missing: run `npm run build` first (npm test does it)');
  }
  const port = await freePort();
  const child = spawn(
    process.execPath,
    [join(WEB, 'node_modules', 'vite', 'bin', 'vite.js'), 'preview', '--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock'],
    { cwd: WEB, stdio: ['ignore', 'pipe', 'pipe'] },
  );
  let log = '';
  child.stdout.on('data', (d) => (log += d));
  child.stderr.on('data', (d) => (log += d));
  const url = `http://127.0.0.1:${port}/`;
  try {
    await waitForHttp(url, child, 20_000);
  } catch (err) {
    child.kill();
    throw new Error(`${err.message}\n${log}`);
  }
  return {
    url,
    stop: () =>
      new Promise((resolve) => {
        if (child.exitCode !== null) return resolve();
        child.once('exit', () => resolve());
        child.kill('SIGTERM');
      }),
  };
}

/**
 * Launches Chromium with a fresh profile (playwright wants it as a
 * persistent context rather than a --user-data-dir flag); returns
 * { context, stop }.
 */
export async function launch({ width = 960, height = 600 } = {}) {
  const profile = mkdtempSync(join(tmpdir(), 'splitter-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium',
    args: CHROMIUM_FLAGS,
    viewport: { width, height },
    acceptDownloads: true,
  });
  return {
    context,
    stop: async () => {
      await context.close();
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

/**
 * Opens the app in a new page and waits until it has rendered. `problems`
 * collects every console error and warning and every page error.
 */
export async function openApp(context, url) {
  const page = await context.newPage();
  const problems = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error' || msg.type() === 'warning') problems.push(`console.${msg.type()}: ${msg.text()}`);
  });
  page.on('pageerror', (err) => problems.push(`pageerror: ${err.message}`));
  await page.goto(url);
  await page.waitForFunction(() => window.splitterDebug?.ready || window.splitterDebug?.error, null, {
    timeout: 60_000,
  });
  const error = await page.evaluate(() => window.splitterDebug.error);
  if (error) throw new Error(`the app failed to start: ${error}`);
  return { page, problems };
}

/** Waits for n more rendered frames. */
export async function frames(page, n = 2) {
  const start = await page.evaluate(() => window.splitterDebug.frames);
  await page.waitForFunction((s) => window.splitterDebug.frames >= s, start + n, { timeout: 60_000 });
}

/** Clicks the centre of the pane on screen (no pointer lock). */
export async function clickPane(page, fx = 0.5, fy = 0.5, button = 'left') {
  const r = await page.evaluate(() => window.splitterDebug.paneRegion());
  await page.mouse.click(r.x + r.width * fx, r.y + r.height * fy, { button });
}

export function sleep(ms) {
  return new Promise((r) => setTimeout(r, ms));
}

/**
 * Unfolds the settings panel (it starts folded, out of the pane's way);
 * `open = false` folds it again.
 */
export async function openPanel(page, open = true) {
  const closed = await page.evaluate(() => document.querySelector('.lil-gui.lil-root')?.classList.contains('lil-closed') ?? false);
  if (closed === open) {
    await page.click('.lil-gui.lil-root > .lil-title');
    // lil-gui's folding transition: it starts on the next animation frame
    // (the class lil-transition) and ends at the transitionend; a fixed
    // sleep is too short on a loaded machine.
    const moving = () => document.querySelector('.lil-gui.lil-root')?.classList.contains('lil-transition') ?? false;
    await page.waitForFunction(moving, null, { timeout: 2000 }).catch(() => {});
    await page.waitForFunction(() => !document.querySelector('.lil-gui.lil-root')?.classList.contains('lil-transition'), null, { timeout: 10_000 });
  }
}

/**
 * The named fields of the page's `window.splitterDebug` (the app's debug
 * getters), read in one evaluation, as one plain object.
 */
export function debugFields(page, names) {
  return page.evaluate((keys) => Object.fromEntries(keys.map((k) => [k, window.splitterDebug[k]])), names);
}

/**
 * The usual fixture of a test file: before its tests, serve the build,
 * launch Chromium at `view` and open the app at `query`, waiting for two
 * frames; after them, close both. `opened({ page, problems, context })`
 * (awaited) hands the page over before any test runs. Returns the fixture
 * object (its fields are set once the app is open).
 */
export function useApp({ query = '?scale=0.5', view = { width: 800, height: 500 }, opened = () => {} } = {}) {
  const app = { server: null, chrome: null, page: null, problems: null, context: null };
  before(async () => {
    app.server = await serve();
    app.chrome = await launch(view);
    app.context = app.chrome.context;
    ({ page: app.page, problems: app.problems } = await openApp(app.context, app.server.url + query));
    await opened(app);
    await frames(app.page, 2);
  });
  after(async () => {
    await app.chrome?.stop();
    await app.server?.stop();
  });
  return app;
}
