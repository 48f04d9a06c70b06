// The heads-up display: crosshair, impact velocity and glass, what the
// velocity does to the break, rendered frames per second, pane state,
// sound and slow motion (a strip along the top), the help text (bottom
// left) and messages (bottom right). Plain DOM over the canvas, kept off
// the glass in the middle; it never takes the mouse except for its "look"
// button. Text is only touched when it changes.

export interface HudState {
  velocity: number;
  glass: string;
  /** Full renders per second (0 while nothing moves: nothing is drawn). */
  renderFps: number;
  fragments: number;
  loose: number;
  bodies: number;
  sleeping: number;
  locked: boolean;
  sound: 'waiting' | 'on' | 'muted' | 'unavailable';
  /** Slow motion for new breaks: its slowdown, or 0 when off. */
  slowdown: number;
  replaying: boolean;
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

/** One line on what the impact velocity does to this glass (the report's model). */
export function velocityNote(glass: string): string {
  switch (glass) {
    case 'tempered':
      return 'Tempered: about 4.5× as strong, but once broken the whole pane dices into small blunt pieces.';
    case 'laminated':
      return 'Laminated: harder hits crack a tighter web; the film holds the pieces, and 30 m/s or more punches a hole.';
    default:
      return 'Harder hits crack more radials with rings closer to the impact: smaller pieces and a smaller hole (no wandering cracks above ~35 m/s).';
  }
}

function soundText(s: HudState['sound']): string {
  switch (s) {
    case 'on':
      return 'sound on (M mutes)';
    case 'muted':
      return 'muted (M)';
    case 'unavailable':
      return 'no sound here';
    default:
      return 'sound starts with your first click';
  }
}

export class Hud {
  private readonly velocity: HTMLElement;
  private readonly note: HTMLElement;
  private readonly stats: HTMLElement;
  private readonly status: HTMLElement;
  private readonly message: HTMLElement;
  private readonly lockButton: HTMLButtonElement;
  private messageTimer = 0;
  /** What is shown (the text is only touched when something changed). */
  private readonly shown: HudState = {
    velocity: NaN,
    glass: '',
    renderFps: NaN,
    fragments: NaN,
    loose: NaN,
    bodies: NaN,
    sleeping: NaN,
    locked: false,
    sound: 'waiting',
    slowdown: NaN,
    replaying: false,
  };

  constructor(root: HTMLElement, onLock: () => void) {
    const hud = el('div', 'hud', root);
    el('div', 'crosshair', hud);
    const box = el('div', 'hud-box', hud);
    this.velocity = el('div', 'hud-velocity', box);
    this.velocity.id = 'velocity';
    this.note = el('div', 'hud-note', box);
    this.note.id = 'velocity-note';
    this.stats = el('div', 'hud-stats', box);
    this.stats.id = 'stats';
    this.status = el('div', 'hud-status', box);
    this.status.id = 'status';
    this.lockButton = el('button', 'hud-lock', box);
    this.lockButton.type = 'button';
    this.lockButton.id = 'look';
    this.lockButton.addEventListener('click', (e) => {
      e.stopPropagation();
      this.lockButton.blur();
      onLock();
    });
    this.message = el('div', 'hud-message', hud);
    this.message.id = 'message';
    const help = el('div', 'hud-help', hud);
    help.innerHTML =
      '<b>Click</b> hit the glass (hits add up) &nbsp; <b>Right click / R</b> knock the loose pieces out &nbsp; ' +
      '<b>Space</b> new pane &nbsp; <b>+ / − / wheel</b> velocity<br><b>W A S D / arrows</b> walk &nbsp; ' +
      '<b>Drag</b> or <b>L</b> look around (<b>Esc</b> frees the mouse) &nbsp; <b>T</b> replay the break in slow motion &nbsp; ' +
      '<b>Y</b> slow motion on/off &nbsp; <b>M</b> mute';
  }

  update(s: HudState): void {
    const o = this.shown;
    const fps = Math.round(s.renderFps);
    const same =
      o.velocity === s.velocity &&
      o.glass === s.glass &&
      o.renderFps === fps &&
      o.fragments === s.fragments &&
      o.loose === s.loose &&
      o.bodies === s.bodies &&
      o.sleeping === s.sleeping &&
      o.locked === s.locked &&
      o.sound === s.sound &&
      o.slowdown === s.slowdown &&
      o.replaying === s.replaying;
    if (same) return;
    Object.assign(o, s);
    o.renderFps = fps;
    this.velocity.textContent = `impact ${count(s.velocity)} m/s · ${s.glass}`;
    this.note.textContent = velocityNote(s.glass);
    const drawn = fps >= 1 ? `${fps} frame${fps === 1 ? '' : 's'}/s drawn` : 'still: nothing to draw';
    this.stats.textContent =
      `${drawn} · ${s.fragments} fragment${s.fragments === 1 ? '' : 's'}, ` +
      `${s.loose} loose · ${s.bodies} pieces out (${s.sleeping} at rest)`;
    const slow = s.replaying
      ? 'replaying the break in slow motion'
      : s.slowdown > 1
        ? `slow motion 1/${s.slowdown} (Y: off)`
        : 'slow motion off (Y: on, T: replay)';
    this.status.textContent = `${soundText(s.sound)} · ${slow}`;
    this.lockButton.textContent = s.locked ? 'mouse locked (Esc)' : 'lock the mouse (L)';
  }

  say(text: string, seconds = 3): void {
    this.message.textContent = text;
    this.message.classList.add('shown');
    window.clearTimeout(this.messageTimer);
    this.messageTimer = window.setTimeout(() => this.message.classList.remove('shown'), seconds * 1000);
  }
}
