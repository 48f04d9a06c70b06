// The packed tarball installed into a fresh temporary project, and its core
// and physics entries imported from there, as a user would.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = fileURLToPath(new URL('.', import.meta.url));
const repo = resolve(here, '../../..');
const version = JSON.parse(readFileSync(join(here, '../package.json'), 'utf8')).version;
export const tarball = resolve(process.env.SPLITTER_GLASS_TGZ ?? join(repo, `target/npm/splitter-glass-${version}.tgz`));

/** `{ project, core, physics, remove() }`, in a new temporary folder named `prefix…`. */
export async function installTarball(prefix) {
  assert.ok(existsSync(tarball), `no tarball at ${tarball}: run scripts/npm.sh first`);
  const project = mkdtempSync(join(tmpdir(), prefix));
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'user', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--loglevel=error', tarball], { cwd: project, stdio: 'inherit' });
  writeFileSync(join(project, 'entry.mjs'), "export * as core from 'splitter-glass';\nexport * as physics from 'splitter-glass/physics';\n");
  const { core, physics } = await import(pathToFileURL(join(project, 'entry.mjs')).href);
  return { project, core, physics, remove: () => rmSync(project, { recursive: true, force: true }) };
}
