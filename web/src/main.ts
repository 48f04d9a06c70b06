// Entry point: load the wasm engine, start the simulator, expose the debug
// view. A failure to start is shown on the page (and in window.splitterDebug).

import './style.css';
import { App } from './app';
import { installDebug } from './debug';
import { isRelease, loadEngine, type Release } from './engine';
import { chooseQuality } from './quality';

let app: App | null = null;
let error: string | null = null;
installDebug(
  () => app,
  () => error,
);

async function main(): Promise<void> {
  const canvas = document.querySelector<HTMLCanvasElement>('#view');
  if (!canvas) throw new Error('no #view canvas');
  await loadEngine();
  const started = new App(canvas, document.body, chooseQuality(), releaseAsked());
  started.start();
  app = started;
}

/** `?release=onKnockOut`: freed pieces wait in the pane until knocked out. */
function releaseAsked(): Release {
  const asked = new URLSearchParams(window.location.search).get('release');
  return asked !== null && isRelease(asked) ? asked : 'onStrike';
}

main().catch((err: unknown) => {
  error = err instanceof Error ? err.message : String(err);
  const box = document.createElement('div');
  box.className = 'fatal';
  box.textContent = `Splitter could not start: ${error}`;
  document.body.append(box);
  throw err;
});
