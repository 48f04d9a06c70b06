// The lil-gui panel: velocity, seed, pane size and the actions.

import GUI, { type Controller } from 'lil-gui';
import { GLASS_KINDS, isGlassKind, type GlassKind } from './engine';

export interface PanelParams {
  velocity: number;
  seed: number;
  randomSeed: boolean;
  width: number;
  height: number;
  glass: GlassKind;
  shadows: boolean;
}

export interface PanelActions {
  velocityChanged(v: number): void;
  applySize(width: number, height: number): void;
  /** A new pane and room of this glass (annealed, tempered, laminated). */
  glassChanged(glass: GlassKind): void;
  shadowsChanged(on: boolean): void;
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
    this.gui = new GUI({ title: 'Splitter' });
    this.velocityCtl = this.gui
      .add(params, 'velocity', 0, 40, 1)
      .name('velocity (m/s)')
      .onChange((v: number) => actions.velocityChanged(v));
    const strike = this.gui.addFolder('Strike');
    strike.add(params, 'seed', 0, 2 ** 31, 1).name('seed');
    strike.add(params, 'randomSeed').name('random seed');
    const pane = this.gui.addFolder('Pane');
    pane
      .add(params, 'glass', [...GLASS_KINDS])
      .name('glass')
      .onChange((g: string) => {
        if (isGlassKind(g)) actions.glassChanged(g);
      });
    pane.add(params, 'width', 0.2, 3, 0.05).name('width (m)');
    pane.add(params, 'height', 0.2, 2.2, 0.05).name('height (m)');
    pane.add({ apply: () => actions.applySize(params.width, params.height) }, 'apply').name('apply size');
    this.gui.add(params, 'shadows').onChange((on: boolean) => actions.shadowsChanged(on));
    this.gui.add({ knock: () => actions.knockOut() }, 'knock').name('knock out (R)');
    this.gui.add({ reset: () => actions.reset() }, 'reset').name('new pane (Space)');
    this.gui.add({ exportGlb: () => actions.exportGlb() }, 'exportGlb').name('Export glTF');
    // A clicked button keeps the focus, and Space would press it again:
    // hand the keyboard back to the simulator.
    this.gui.domElement.addEventListener('click', (e) => {
      if (e.target instanceof HTMLButtonElement) e.target.blur();
    });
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

  /** Shows pane sizes the engine corrected. */
  refresh(): void {
    for (const c of this.gui.controllersRecursive()) c.updateDisplay();
  }
}
