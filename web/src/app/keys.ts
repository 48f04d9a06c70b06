// The simulator's keys and mouse wheel (the walker's own keys are in
// input/controls.ts).

import { isTyping } from '../input/focus';

export interface KeyActions {
  /** The effects' own keys (slow motion, sound); true when one was used. */
  effectsKey(e: KeyboardEvent): boolean;
  reset(): void;
  knockOut(): void;
  lock(): void;
  unlock(): void;
  /** Changes the strike velocity by `delta` m/s. */
  nudgeVelocity(delta: number): void;
}

/**
 * Space: a new pane; R: knock out the loose pieces; L: lock the pointer;
 * Escape: unlock; + and −, or the wheel over `canvas`: the velocity.
 */
export function bindKeys(canvas: HTMLElement, act: KeyActions): void {
  window.addEventListener('keydown', (e) => {
    if (isTyping(e)) return;
    if (act.effectsKey(e)) return;
    if (e.code === 'Space') {
      e.preventDefault();
      if (!e.repeat) act.reset();
    } else if (e.code === 'KeyR') {
      if (!e.repeat) act.knockOut();
    } else if (e.code === 'KeyL') {
      act.lock();
    } else if (e.code === 'Escape') {
      act.unlock(); // browsers do it themselves; this is for the rest
    } else if (e.key === '+' || e.key === '=' || e.code === 'NumpadAdd') {
      act.nudgeVelocity(1);
    } else if (e.key === '-' || e.code === 'NumpadSubtract') {
      act.nudgeVelocity(-1);
    }
  });
  canvas.addEventListener(
    'wheel',
    (e) => {
      e.preventDefault();
      if (e.deltaY !== 0) act.nudgeVelocity(e.deltaY < 0 ? 1 : -1);
    },
    { passive: false },
  );
}
