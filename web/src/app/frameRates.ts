// Frames of the loop and full renders per second, counted over whole
// seconds.

export type Drawn = 'still' | 'waiting' | 'drawn';

export class FrameRates {
  /** Frames (of the loop) per second over the last full second. */
  fps = 0;
  /** Full renders per second over the last full second (0 while the view is still). */
  renderFps = 0;
  /** Frames of the loop so far. */
  frameCount = 0;
  private frames = 0;
  private rendered = 0;
  /** Frames that had something new to draw (drawn, or waiting for the GPU). */
  private wanted = 0;
  private since = 0;

  /**
   * Counts one frame at `now` (ms) and what the stage did with it. At the
   * end of each second after the first, `adapt(renderFps)` is called when
   * at least 80 % of the frames had something to draw (the view kept
   * changing, so the render rate says what the GPU manages).
   */
  count(now: number, drawn: Drawn, adapt: (renderFps: number) => void): void {
    if (drawn === 'drawn') this.rendered++;
    if (drawn !== 'still') this.wanted++;
    this.frameCount++;
    this.frames++;
    if (now - this.since < 1000) return;
    this.fps = (this.frames * 1000) / (now - this.since);
    this.renderFps = (this.rendered * 1000) / (now - this.since);
    if (this.since > 0 && this.wanted >= 0.8 * this.frames) adapt(this.renderFps);
    this.frames = 0;
    this.rendered = 0;
    this.wanted = 0;
    this.since = now;
  }
}
