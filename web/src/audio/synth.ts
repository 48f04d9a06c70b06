// Glass sounds synthesized with WebAudio nodes: no audio files. Every
// function schedules onto any BaseAudioContext (the live AudioContext, or
// an OfflineAudioContext in the tests) into a given node, with a seeded
// random stream so a sound can be rendered again exactly.
//
//  - crack: a sharp broadband transient (a noise burst of a few ms through
//    a high-pass, with a ringing band where glass "ticks"), louder and a
//    little longer with the crack energy;
//  - shatter: short high pings, one per few pieces, scattered over the
//    first half second (pieces parting and touching);
//  - laminated glass: a dull thud (low sine and low-passed noise) under a
//    muffled crack, the film absorbing the ring;
//  - tempered glass: a long crackling hiss (sparse clicks thinning out
//    over two seconds through a high-pass) as the dice part;
//  - impact: a piece hitting the floor or another piece, a few decaying
//    modes of a small plate: louder with the impulse, higher for smaller
//    pieces, duller on the floor.

import { seeded } from '../random';

export type GlassKindName = 'annealed' | 'tempered' | 'laminated';

/** Where and how a sound is made. */
export interface Voice {
  ctx: BaseAudioContext;
  out: AudioNode;
  /** Uniform in [0, 1). */
  rand: () => number;
}

export interface BreakSound {
  glass: GlassKindName;
  /** Crack energy: m/s above the break limit. */
  energy: number;
  /** Pieces the strike left (fragments in the pane and knocked out). */
  pieces: number;
}

/** What a contact event hit: the room (floor, walls, sill), another piece, or held glass / frame. */
export type ImpactKind = 0 | 1 | 2;

export interface ImpactSound {
  /** Contact impulse, N·s. */
  impulse: number;
  /** The piece's area, m². */
  area: number;
  kind: ImpactKind;
}


const noiseBuffers = new WeakMap<BaseAudioContext, AudioBuffer>();

/** One second of white noise, made once per context. */
function noise(ctx: BaseAudioContext): AudioBuffer {
  let b = noiseBuffers.get(ctx);
  if (!b) {
    b = ctx.createBuffer(1, ctx.sampleRate, ctx.sampleRate);
    const d = b.getChannelData(0);
    const r = seeded(0x5eed);
    for (let i = 0; i < d.length; i++) d[i] = 2 * r() - 1;
    noiseBuffers.set(ctx, b);
  }
  return b;
}

/** A noise source from a random point of the noise buffer, playing `t`..`t + length`. */
function noiseSource(v: Voice, t: number, length: number): AudioBufferSourceNode {
  const src = v.ctx.createBufferSource();
  src.buffer = noise(v.ctx);
  src.loop = true;
  src.start(t, v.rand() * 0.9);
  src.stop(t + length);
  return src;
}

/** A gain with an attack of `attack` s to `peak`, then an exponential decay of time constant `tau` s. */
function envelope(v: Voice, t: number, peak: number, attack: number, tau: number): GainNode {
  const g = v.ctx.createGain();
  g.gain.setValueAtTime(0, t);
  g.gain.linearRampToValueAtTime(peak, t + attack);
  g.gain.setTargetAtTime(0, t + attack, tau);
  return g;
}

function filter(v: Voice, type: BiquadFilterType, frequency: number, q = 0.7): BiquadFilterNode {
  const f = v.ctx.createBiquadFilter();
  f.type = type;
  f.frequency.value = frequency;
  f.Q.value = q;
  return f;
}

/** A decaying sine at `f` Hz. */
function mode(v: Voice, t: number, f: number, peak: number, tau: number): void {
  if (f >= 0.45 * v.ctx.sampleRate) return; // above what the context can play
  const o = v.ctx.createOscillator();
  o.frequency.value = f;
  const g = envelope(v, t, peak, 0.0006, tau);
  o.connect(g).connect(v.out);
  o.start(t);
  o.stop(t + 6 * tau + 0.01);
}

/** Level of a crack with energy `e` (m/s above the limit): 0.2 at the limit, 1 at about 30 m/s. */
export function crackLevel(e: number): number {
  return Math.min(1.1, 0.2 + Math.max(0, e) / 36);
}

function crack(v: Voice, t: number, energy: number, muffled: boolean): void {
  const level = crackLevel(energy) * (muffled ? 0.55 : 1);
  const tau = 0.005 + 0.00035 * Math.max(0, energy);
  const src = noiseSource(v, t, 12 * tau + 0.02);
  const hp = filter(v, 'highpass', muffled ? 350 : 1400);
  const lp = filter(v, 'lowpass', muffled ? 2200 : 16000);
  src.connect(hp).connect(lp).connect(envelope(v, t, level, 0.0004, tau)).connect(v.out);
  // The ring of the pane where it ticks.
  const ring = noiseSource(v, t, 0.2);
  const band = filter(v, 'bandpass', muffled ? 1500 : 3000 + 2500 * v.rand(), muffled ? 2 : 9);
  ring.connect(band).connect(envelope(v, t, 0.9 * level, 0.0005, 0.02)).connect(v.out);
  // The blow itself: a low knock.
  mode(v, t, 95 + 40 * v.rand(), 0.35 * level, 0.035);
}

function pings(v: Voice, t: number, count: number, level: number, spread: number): void {
  for (let i = 0; i < count; i++) {
    const start = t + 0.004 + spread * -Math.log(1 - 0.95 * v.rand()) / 3;
    const f = 2400 + 6800 * Math.pow(v.rand(), 1.4);
    const peak = level * (0.03 + 0.11 * v.rand());
    const tau = 0.015 + 0.05 * v.rand();
    mode(v, start, f, peak, tau);
    mode(v, start, f * 2.71, 0.4 * peak, 0.6 * tau);
  }
}

function thud(v: Voice, t: number, energy: number): void {
  const level = crackLevel(energy);
  mode(v, t, 62 + 25 * v.rand(), 0.9 * level, 0.09);
  const src = noiseSource(v, t, 0.6);
  src.connect(filter(v, 'lowpass', 320)).connect(envelope(v, t, 1.4 * level, 0.002, 0.07)).connect(v.out);
}

/** Sparse clicks, dense at first and thinning out, over `length` s. */
function crackleBuffer(ctx: BaseAudioContext, length: number, rand: () => number): AudioBuffer {
  const rate = ctx.sampleRate;
  const b = ctx.createBuffer(1, Math.ceil(length * rate), rate);
  const d = b.getChannelData(0);
  let time = 0;
  while (time < length) {
    const density = 2500 * Math.exp(-time / 0.45) + 120;
    time += -Math.log(1 - rand()) / density;
    const at = Math.floor(time * rate);
    const amp = (0.25 + 0.75 * rand()) * Math.exp(-time / 0.8) * (rand() < 0.5 ? -1 : 1);
    const width = 8 + Math.floor(40 * rand());
    for (let k = 0; k < width && at + k < d.length; k++) d[at + k] += amp * Math.exp(-k / (width / 4)) * (2 * rand() - 1);
  }
  return b;
}

function hiss(v: Voice, t: number, energy: number): void {
  const level = 0.5 + 0.5 * Math.min(1, Math.max(0, energy) / 60);
  const src = v.ctx.createBufferSource();
  src.buffer = crackleBuffer(v.ctx, 2.4, v.rand);
  const g = v.ctx.createGain();
  g.gain.value = 1.3 * level;
  src.connect(filter(v, 'highpass', 2200)).connect(g).connect(v.out);
  src.start(t + 0.002);
  // The fizz under the clicks.
  const n = noiseSource(v, t, 2.6);
  n.connect(filter(v, 'highpass', 5000)).connect(envelope(v, t, 0.12 * level, 0.01, 0.6)).connect(v.out);
}

/** The sound of a strike that broke the glass; returns when it has died away (s, context time). */
export function playBreak(v: Voice, when: number, s: BreakSound): number {
  const pieces = Number.isFinite(s.pieces) ? Math.max(0, s.pieces) : 0;
  const energy = Number.isFinite(s.energy) ? s.energy : 0;
  switch (s.glass) {
    case 'laminated':
      crack(v, when, energy, true);
      thud(v, when, energy);
      pings(v, when, Math.min(10, Math.round(pieces / 40)), 0.5, 0.2);
      return when + 1;
    case 'tempered':
      crack(v, when, energy, false);
      hiss(v, when, energy);
      pings(v, when + 0.05, 40, 0.5, 1.2);
      return when + 2.8;
    default:
      crack(v, when, energy, false);
      pings(v, when, Math.min(64, Math.round(2 + pieces / 4)), Math.min(1, 0.5 + energy / 40), 0.35);
      return when + 1.2;
  }
}

/** Fundamental of a piece of `area` m²: ~3 kHz for 10 cm², higher for smaller ones. */
export function impactPitch(area: number): number {
  const a = Number.isFinite(area) && area > 0 ? area : 1e-3;
  return Math.min(9000, Math.max(900, 3000 * Math.pow(1e-3 / a, 0.25)));
}

/** Loudness of a contact of `impulse` N·s: 0.5 at 0.3 N·s (a shard landing from a metre or so). */
export function impactLevel(impulse: number): number {
  const j = Number.isFinite(impulse) ? Math.max(0, impulse) : 0;
  return 0.5 * Math.pow(Math.min(2, j / 0.3), 0.6);
}

/** A piece hitting something. */
export function playImpact(v: Voice, when: number, s: ImpactSound): void {
  const level = impactLevel(s.impulse);
  if (level <= 0) return;
  const f = impactPitch(s.area) * (0.94 + 0.12 * v.rand());
  // The floor damps the ring; another piece rings longer and brighter.
  const damp = s.kind === 0 ? 0.55 : s.kind === 1 ? 1.2 : 0.8;
  const tau = damp * 0.09 * Math.sqrt(2000 / f);
  mode(v, when, f, level * 0.45, tau);
  mode(v, when, f * 2.32, level * 0.3, 0.7 * tau);
  mode(v, when, f * 4.25, level * 0.18, 0.45 * tau);
  if (s.kind !== 1) {
    const src = noiseSource(v, when, 0.08);
    src.connect(filter(v, 'bandpass', 700, 1.2)).connect(envelope(v, when, 0.6 * level, 0.0005, 0.008)).connect(v.out);
  }
}

/** The chain every sound goes through: master gain, then a limiter. */
export function masterChain(ctx: BaseAudioContext, volume: number): { input: GainNode; output: AudioNode } {
  const input = ctx.createGain();
  input.gain.value = volume;
  const limiter = ctx.createDynamicsCompressor();
  limiter.threshold.value = -8;
  limiter.knee.value = 6;
  limiter.ratio.value = 8;
  limiter.attack.value = 0.002;
  limiter.release.value = 0.15;
  input.connect(limiter).connect(ctx.destination);
  return { input, output: limiter };
}
