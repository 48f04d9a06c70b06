// The break in slow motion. The engine gives every crack segment the time
// the break's front reached its ends (seconds after the impact, at the
// glass's crack speed); a replay runs a clock through those times at
// `slowdown` times less than real speed and hands it to the crack and
// impact shaders (crackLines.ts, impactMarks.ts), which grow each segment
// of the replayed strike from the impact outwards. No CPU work per segment.

import type { CrackUniforms } from './scene/crackLines';

/** The slow-motion factors offered (1: real time, the break is instant). */
export const SLOWDOWNS = [1, 10, 100, 500, 1000, 2000, 5000] as const;

/** Real seconds the finished pattern is held before the replay ends. */
const HOLD = 0.6;

export class Replay {
  /** Slow motion for every new break (else only on request). */
  enabled = false;
  /** Real seconds per second of the break (1: real time; 2000: 1 ms over 2 s). */
  slowdown = 2000;
  private playing = false;
  private strike = -1;
  /** Seconds of the break shown so far. */
  private clock = 0;
  /** The break's length, seconds (its last crack). */
  private duration = 0;
  private held = 0;

  constructor(private readonly uniforms: CrackUniforms) {}

  /**
   * A strike broke the glass (number `strike`, its last crack formed at
   * `duration` s): it becomes the one to replay, now if slow motion is on.
   * True when it plays.
   */
  noteBreak(strike: number, duration: number): boolean {
    this.strike = strike;
    this.duration = Math.max(0, duration);
    if (this.enabled && this.slowdown > 1) this.play();
    else this.stop();
    return this.playing;
  }

  /** Replays the last break from its impact; false when there is none. */
  play(): boolean {
    if (this.strike < 0) return false;
    this.clock = 0;
    this.held = 0;
    this.playing = true;
    this.uniforms.replayStrike.value = this.strike;
    this.uniforms.time.value = 0;
    return true;
  }

  /** Shows the replayed break at `fraction` of its length, and pauses there. */
  seek(fraction: number): void {
    if (this.strike < 0) return;
    this.clock = Math.min(1, Math.max(0, fraction)) * this.duration;
    this.uniforms.replayStrike.value = this.strike;
    this.uniforms.time.value = this.clock;
    this.playing = false;
  }

  /** Advances by `dt` real seconds; true while the view must be redrawn. */
  advance(dt: number): boolean {
    if (!this.playing) return false;
    if (this.clock < this.duration) {
      this.clock = Math.min(this.duration, this.clock + dt / this.slowdown);
      this.uniforms.time.value = this.clock;
      return true;
    }
    this.held += dt;
    if (this.held >= HOLD) this.stop();
    return true;
  }

  /** Every crack shown whole again. */
  stop(): void {
    this.playing = false;
    this.uniforms.time.value = 1e9;
    this.uniforms.replayStrike.value = -1;
  }

  /** Forgets the last break (a new pane). */
  forget(): void {
    this.stop();
    this.strike = -1;
    this.duration = 0;
  }

  get active(): boolean {
    return this.playing;
  }

  /** The strike a replay would show (−1: none yet). */
  get lastStrike(): number {
    return this.strike;
  }

  /** Seconds of the break shown now, and its length. */
  get position(): { clock: number; duration: number } {
    return { clock: this.clock, duration: this.duration };
  }
}
