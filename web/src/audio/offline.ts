// Renders the synthesized sounds without a speaker, through an
// OfflineAudioContext and the live master chain: for the tests (is it
// silent? does it grow louder with the hit?) and for anyone tuning them.

import { ImpactFeed } from './impacts';
import { seeded } from '../random';
import { masterChain, playBreak, playImpact, type BreakSound } from './synth';

export interface Rendered {
  /** Root mean square of the samples (full scale 1). */
  rms: number;
  /** Largest absolute sample. */
  peak: number;
  /** RMS after the first 0.8 s (what lingers: tempered glass's hiss). */
  tailRms: number;
  /** Zero crossings per second: a rough pitch (a dull thud crosses less often than a ping). */
  crossings: number;
  /** True when a sample is not finite. */
  broken: boolean;
  /** Seconds rendered. */
  seconds: number;
  /** Sounds started. */
  voices: number;
}

const RATE = 44100;

function measure(buffer: AudioBuffer, voices: number): Rendered {
  const d = buffer.getChannelData(0);
  const tailFrom = Math.floor(0.8 * buffer.sampleRate);
  let sum = 0;
  let tail = 0;
  let peak = 0;
  let crossings = 0;
  let broken = false;
  for (let i = 0; i < d.length; i++) {
    const x = d[i];
    if (!Number.isFinite(x)) broken = true;
    sum += x * x;
    if (i >= tailFrom) tail += x * x;
    peak = Math.max(peak, Math.abs(x));
    if (i > 0 && (d[i - 1] < 0) !== (x < 0) && Math.abs(x - d[i - 1]) > 1e-4) crossings++;
  }
  return {
    rms: Math.sqrt(sum / Math.max(1, d.length)),
    peak,
    tailRms: Math.sqrt(tail / Math.max(1, d.length - tailFrom)),
    crossings: crossings / buffer.duration,
    broken,
    seconds: buffer.duration,
    voices,
  };
}

/** The sound of a break, `seconds` long, with random stream `seed`. */
export async function renderBreak(sound: BreakSound, seconds = 1.5, seed = 1): Promise<Rendered> {
  const ctx = new OfflineAudioContext(1, Math.ceil(seconds * RATE), RATE);
  const chain = masterChain(ctx, 0.7);
  playBreak({ ctx, out: chain.input, rand: seeded(seed) }, 0, sound);
  return measure(await ctx.startRendering(), 1);
}

/** The sounds the impact adapter makes of these contact events (4 floats each). */
export async function renderImpacts(groups: Float32Array, seconds = 0.6, seed = 1): Promise<Rendered> {
  const ctx = new OfflineAudioContext(1, Math.ceil(seconds * RATE), RATE);
  const chain = masterChain(ctx, 0.7);
  const voice = { ctx, out: chain.input, rand: seeded(seed) };
  const picked = new ImpactFeed().pick(groups, 0);
  for (const p of picked) playImpact(voice, 0, p);
  return measure(await ctx.startRendering(), picked.length);
}
