// What the simulator's parts share: the stage, the panel's settings, the
// effects, the HUD, the physics clock, and the pane scene of the moment
// (swapped when the pane's size or glass changes).

import type { BreakFx } from '../fx';
import type { Hud } from '../hud';
import type { PanelParams } from '../panel';
import type { Stage } from '../scene/stage';
import type { PaneScene } from './paneScene';
import type { PhysicsClock } from './physicsClock';

export interface AppCore {
  readonly stage: Stage;
  readonly params: PanelParams;
  readonly fx: BreakFx;
  readonly hud: Hud;
  readonly clock: PhysicsClock;
  /** The pane and its views now. */
  readonly scene: PaneScene;
  /** A GPU fence after the strike's render (timings include the GPU). */
  readonly fenced: boolean;
}
