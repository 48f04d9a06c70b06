// The simulator's sound: one AudioContext, made (or resumed) at the first
// user gesture as browsers require, a master volume with mute, and the
// synthesized sounds of synth.ts. Until the first gesture every sound is
// simply skipped.

import { ImpactFeed } from './impacts';
import { seeded } from '../random';
import { masterChain, playBreak, playImpact, type BreakSound, type Voice } from './synth';

export type AudioState = 'waiting' | 'on' | 'muted' | 'unavailable';

export class GlassAudio {
  private ctx: AudioContext | null = null;
  private master: GainNode | null = null;
  private voice: Voice | null = null;
  private readonly feed = new ImpactFeed();
  private readonly abort = new AbortController();
  private vol = 0.7;
  private mute = false;
  private failed = false;
  /** Sounds started so far (breaks and impacts). */
  played = 0;

  constructor(target: EventTarget = window) {
    const unlock = (): void => this.unlock();
    const opts = { capture: true, signal: this.abort.signal };
    for (const type of ['pointerdown', 'keydown', 'touchstart']) target.addEventListener(type, unlock, opts);
  }

  /** Makes or resumes the context (called from a user gesture). */
  private unlock(): void {
    if (this.failed) return;
    try {
      if (!this.ctx) {
        const ctx = new AudioContext({ latencyHint: 'interactive' });
        const chain = masterChain(ctx, this.mute ? 0 : this.vol);
        this.ctx = ctx;
        this.master = chain.input;
        this.voice = { ctx, out: chain.input, rand: seeded(Date.now() >>> 0) };
      }
      if (this.ctx.state === 'suspended') this.ctx.resume().catch(() => undefined);
    } catch {
      this.failed = true;
    }
  }

  get state(): AudioState {
    if (this.failed) return 'unavailable';
    if (!this.ctx) return 'waiting';
    return this.mute ? 'muted' : 'on';
  }

  get volume(): number {
    return this.vol;
  }

  set volume(v: number) {
    this.vol = Math.min(1, Math.max(0, Number.isFinite(v) ? v : 0));
    this.apply();
  }

  get muted(): boolean {
    return this.mute;
  }

  set muted(m: boolean) {
    this.mute = m;
    this.apply();
  }

  private apply(): void {
    if (!this.ctx || !this.master) return;
    this.master.gain.setTargetAtTime(this.mute ? 0 : this.vol, this.ctx.currentTime, 0.02);
  }

  private get live(): Voice | null {
    return this.voice && !this.mute && this.vol > 0 ? this.voice : null;
  }

  /** A strike broke the glass. */
  break(sound: BreakSound): void {
    const v = this.live;
    if (!v) return;
    playBreak(v, v.ctx.currentTime + 0.003, sound);
    this.played++;
  }

  /** Contact events from the physics (4 floats each, see impacts.ts). */
  impacts(groups: Float32Array): void {
    const v = this.live;
    if (!v || groups.length === 0) return;
    const now = v.ctx.currentTime;
    for (const p of this.feed.pick(groups, now)) {
      playImpact(v, now + 0.003, p);
      this.played++;
    }
  }

  /** A new pane: the pieces' ids start again. */
  reset(): void {
    this.feed.clear();
  }

  dispose(): void {
    this.abort.abort();
    this.ctx?.close().catch(() => undefined);
  }
}
