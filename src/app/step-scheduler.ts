/**
 * How many simulation steps a frame runs. With `realtime`, enough that simulated time keeps up
 * with wall time (steps = ⌈speed · frame interval / dt⌉), but never more than the frame budget
 * allows: the budget shrinks when frames take longer than the target on the GPU and grows back
 * when they are quick, so a slow device shows a slower simulation at a usable frame rate instead
 * of a frozen page. Without `realtime`, exactly `maxSteps` every frame (reproducible runs).
 */
export class StepScheduler {
  private budget: number;

  constructor(
    private maxSteps: number,
    /** GPU time a frame should take [ms] (30 fps). */
    private readonly targetFrameMs = 1000 / 30,
  ) {
    this.budget = maxSteps;
  }

  setMaxSteps(maxSteps: number): void {
    this.maxSteps = maxSteps;
    this.budget = Math.min(this.budget, maxSteps);
  }

  /** Steps for the next frame. */
  steps(options: { realtime: boolean; wallFrameMs: number; dt: number }): number {
    if (!options.realtime) return this.maxSteps;
    // A frame after a long pause (tab in the background) must not try to catch up on seconds.
    const interval = Math.min(Math.max(options.wallFrameMs, 1), 100) / 1000;
    const wanted = Math.max(1, Math.ceil(interval / options.dt));
    return Math.max(1, Math.min(wanted, this.budget, this.maxSteps));
  }

  /** Feedback after a frame: how long the GPU took for it and how many steps it ran. */
  frameDone(gpuFrameMs: number, steps: number): void {
    if (steps === 0) return;
    if (gpuFrameMs > 1.2 * this.targetFrameMs) this.budget = Math.max(1, Math.floor(this.budget * 0.8));
    else if (gpuFrameMs < 0.8 * this.targetFrameMs && steps >= this.budget) this.budget = Math.min(this.maxSteps, Math.ceil(this.budget * 1.25));
  }

  get currentBudget(): number {
    return this.budget;
  }
}
