// The heads-up display: crosshair, impact velocity, FPS, pane state, a
// message line and the help text. Plain DOM over the canvas; it never takes
// the mouse except for its "look" button.

export interface HudState {
  velocity: number;
  glass: string;
  fps: number;
  fragments: number;
  loose: number;
  bodies: number;
  sleeping: number;
  locked: boolean;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, cls: string, parent: HTMLElement): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  e.className = cls;
  parent.append(e);
  return e;
}

/** A whole number for the HUD; a dash for NaN or infinity (never "NaN"). */
export function count(x: number): string {
  return Number.isFinite(x) ? x.toFixed(0) : '–';
}

export class Hud {
  private readonly velocity: HTMLElement;
  private readonly stats: HTMLElement;
  private readonly message: HTMLElement;
  private readonly lockButton: HTMLButtonElement;
  private messageTimer = 0;
  private last = '';

  constructor(root: HTMLElement, onLock: () => void) {
    const hud = el('div', 'hud', root);
    el('div', 'crosshair', hud);
    const box = el('div', 'hud-box', hud);
    this.velocity = el('div', 'hud-velocity', box);
    this.velocity.id = 'velocity';
    this.stats = el('div', 'hud-stats', box);
    this.stats.id = 'stats';
    this.lockButton = el('button', 'hud-lock', box);
    this.lockButton.type = 'button';
    this.lockButton.id = 'look';
    this.lockButton.addEventListener('click', (e) => {
      e.stopPropagation();
      onLock();
    });
    const help = el('div', 'hud-help', hud);
    help.innerHTML =
      '<b>Click</b> hit the glass (hits add up) &nbsp; <b>Right click / R</b> knock the loose pieces out &nbsp; ' +
      '<b>Space</b> new pane<br><b>+ / − / wheel</b> velocity &nbsp; <b>W A S D / arrows</b> walk &nbsp; ' +
      '<b>Drag</b> or <b>L</b> (mouse lock, <b>Esc</b> frees it) look around';
    this.message = el('div', 'hud-message', hud);
    this.message.id = 'message';
  }

  update(s: HudState): void {
    const text =
      `${s.velocity.toFixed(0)}|${s.glass}|${s.fps.toFixed(0)}|${s.fragments}|${s.loose}|${s.bodies}|${s.sleeping}|${s.locked}`;
    if (text === this.last) return;
    this.last = text;
    this.velocity.textContent = `impact ${count(s.velocity)} m/s · ${s.glass}`;
    this.stats.textContent =
      `${count(s.fps)} fps · ${s.fragments} fragment${s.fragments === 1 ? '' : 's'}, ` +
      `${s.loose} loose · ${s.bodies} falling (${s.sleeping} at rest)`;
    this.lockButton.textContent = s.locked ? 'mouse locked (Esc frees it)' : 'look (lock the mouse: L)';
  }

  say(text: string, seconds = 3): void {
    this.message.textContent = text;
    this.message.classList.add('shown');
    window.clearTimeout(this.messageTimer);
    this.messageTimer = window.setTimeout(() => this.message.classList.remove('shown'), seconds * 1000);
  }
}
