// The lil-gui panel: velocity, seed, pane size, the look (quality tier,
// slow motion), the sound, and the actions. It starts folded in the top
// right corner, out of the pane's way; its title unfolds it. Using a
// control gives the keyboard back to the simulator (input/focus.ts).

import GUI, { type Controller } from 'lil-gui';
import { GLASS_KINDS, SHAPES, isGlassKind, isRelease, isShape, type GlassKind, type Release, type ShapeName } from './engine';
import { releaseFocus } from './input/focus';
import { SLOWDOWNS } from './replay';
import type { Tier } from './scene/glassMaterials';

export interface PanelParams {
  velocity: number;
  seed: number;
  randomSeed: boolean;
  width: number;
  height: number;
  glass: GlassKind;
  /** The pane's outline, sized by width x height. */
  shape: ShapeName;
  shadows: boolean;
  quality: Tier;
  slowMotion: boolean;
  slowdown: number;
  volume: number;
  muted: boolean;
  /** When freed pieces leave the pane (tempered dice always wait). */
  release: Release;
}

export interface PanelActions {
  velocityChanged(v: number): void;
  applySize(width: number, height: number): void;
  /** A new pane and room of this glass (annealed, tempered, laminated). */
  glassChanged(glass: GlassKind): void;
  /** A new pane and room of this shape (rectangle, circle, ellipse, arch, rounded, car). */
  shapeChanged(shape: ShapeName): void;
  shadowsChanged(on: boolean): void;
  qualityChanged(tier: Tier): void;
  slowMotionChanged(on: boolean, slowdown: number): void;
  replay(): void;
  soundChanged(volume: number, muted: boolean): void;
  /** Freed pieces fall at the strike, or wait in the pane until knocked out. */
  releaseChanged(mode: Release): void;
  knockOut(): void;
  reset(): void;
  exportGlb(): void;
}

export class Panel {
  private readonly gui: GUI;
  private readonly velocityCtl: Controller;
  private readonly velocityMin = 0;

  constructor(
    readonly params: PanelParams,
    actions: PanelActions,
  ) {
    this.gui = new GUI({ title: 'Splitter (settings)' });
    this.velocityCtl = this.gui
      .add(params, 'velocity', 0, 40, 1)
      .name('velocity (m/s)')
      .onChange((v: number) => actions.velocityChanged(v));
    const strike = this.gui.addFolder('Strike');
    strike.add(params, 'seed', 0, 2 ** 31, 1).name('seed');
    strike.add(params, 'randomSeed').name('random seed');
    strike
      .add(params, 'release', { 'fall at once': 'onStrike', 'wait for knock-out (R)': 'onKnockOut' })
      .name('loose pieces')
      .onChange((mode: string) => {
        if (isRelease(mode)) actions.releaseChanged(mode);
      });
    const pane = this.gui.addFolder('Pane');
    pane
      .add(params, 'glass', [...GLASS_KINDS])
      .name('glass')
      .onChange((g: string) => {
        if (isGlassKind(g)) actions.glassChanged(g);
      });
    pane
      .add(params, 'shape', [...SHAPES])
      .name('shape')
      .onChange((s: string) => {
        if (isShape(s)) actions.shapeChanged(s);
      });
    pane.add(params, 'width', 0.2, 3, 0.05).name('width (m)');
    pane.add(params, 'height', 0.2, 2.2, 0.05).name('height (m)');
    pane.add({ apply: () => actions.applySize(params.width, params.height) }, 'apply').name('apply size');
    const look = this.gui.addFolder('Look');
    look
      .add(params, 'quality', { 'high (transmission)': 'high', 'fast (weak GPUs)': 'fast' })
      .name('quality')
      .onChange((t: Tier) => actions.qualityChanged(t));
    look.add(params, 'shadows').onChange((on: boolean) => actions.shadowsChanged(on));
    look
      .add(params, 'slowMotion')
      .name('slow motion (Y)')
      .onChange(() => actions.slowMotionChanged(params.slowMotion, params.slowdown));
    const slowdowns = Object.fromEntries(SLOWDOWNS.map((s) => [s === 1 ? '1 (real time)' : `1/${s}`, s]));
    look
      .add(params, 'slowdown', slowdowns)
      .name('slow-motion factor')
      .onChange(() => actions.slowMotionChanged(params.slowMotion, params.slowdown));
    look.add({ replay: () => actions.replay() }, 'replay').name('replay the break (T)');
    const sound = this.gui.addFolder('Sound');
    sound
      .add(params, 'volume', 0, 1, 0.05)
      .name('volume')
      .onChange(() => actions.soundChanged(params.volume, params.muted));
    sound
      .add(params, 'muted')
      .name('mute (M)')
      .onChange(() => actions.soundChanged(params.volume, params.muted));
    this.gui.add({ knock: () => actions.knockOut() }, 'knock').name('knock out (R)');
    this.gui.add({ reset: () => actions.reset() }, 'reset').name('new pane (Space)');
    this.gui.add({ exportGlb: () => actions.exportGlb() }, 'exportGlb').name('Export glTF');
    releaseFocus(this.gui.domElement);
    // Folded at first: at 1280×720 the open panel would cover the pane.
    this.gui.close();
  }

  /** The panel's element (its title bar while folded). */
  get element(): HTMLElement {
    return this.gui.domElement;
  }

  /** Shows a velocity changed from the keyboard or the wheel. */
  showVelocity(): void {
    this.velocityCtl.updateDisplay();
  }

  /** The velocity slider's range, 0–max m/s. */
  setVelocityMax(max: number): void {
    this.velocityCtl.min(this.velocityMin).max(max);
    this.velocityCtl.updateDisplay();
  }

  /** Shows values changed elsewhere (pane sizes the engine corrected, keys). */
  refresh(): void {
    for (const c of this.gui.controllersRecursive()) c.updateDisplay();
  }
}
