/**
 * The animation-frame loop of one canvas: calls `frame` once per display frame with the wall time
 * since the last one, skips a display frame while `busy()` (the GPU is the given number of frames
 * behind), stops while hidden and for good on the first frame that throws (reported to `failed`:
 * a frame that fails once fails every time, and must not flood the console).
 */
export class FrameLoop {
  private handle = 0;
  private lastTime = 0;
  private visible = true;
  private stopped = false;

  constructor(
    private readonly frame: (frameMs: number) => void,
    private readonly busy: () => boolean,
    private readonly failed: (error: unknown) => void,
  ) {
    this.schedule();
  }

  /** Pauses or resumes the loop (an instance scrolled out of view stops drawing). */
  setVisible(visible: boolean): void {
    if (visible === this.visible || this.stopped) return;
    this.visible = visible;
    cancelAnimationFrame(this.handle);
    if (visible) this.schedule();
  }

  stop(): void {
    this.stopped = true;
    cancelAnimationFrame(this.handle);
  }

  private schedule(): void {
    this.handle = requestAnimationFrame((t) => this.tick(t));
  }

  private tick(now: number): void {
    if (this.stopped || !this.visible) return;
    if (this.busy()) {
      this.schedule();
      return;
    }
    const frameMs = this.lastTime > 0 ? now - this.lastTime : 0;
    this.lastTime = now;
    try {
      this.frame(frameMs);
    } catch (error) {
      this.failed(error);
      return;
    }
    this.schedule();
  }
}
