/**
 * How many simulation steps a frame runs, and how many frames may be queued on the GPU.
 *
 * With `realtime`, enough steps that simulated time keeps up with wall time
 * (steps = ⌈speed · frame interval / dt⌉), but never more than the frame budget allows. The budget
 * starts at one step, since the cost of a step on this device is unknown until a frame has come
 * back, and then follows the measured GPU frame time: a frame that took t_gpu for n steps sets the
 * next budget to about n · t_target / t_gpu (at most twice the last, so a noisy quick frame cannot
 * queue seconds of work). Where the frame is a fixed render cost R plus n steps of s each, this
 * update approaches R + n s = t_target from either side without overshooting. A slow device thus
 * shows a slower simulation at a usable frame rate, and a fast one reaches `maxSteps` within a few
 * frames. Without `realtime`, exactly `maxSteps` every frame (reproducible runs).
 */
export class StepScheduler {
  private budget = 1;
  private lastGpuFrameMs: number | null = null;

  constructor(
    private maxSteps: number,
    /** GPU time a frame should take [ms] (30 fps). */
    private readonly targetFrameMs = 1000 / 30,
  ) {}

  setMaxSteps(maxSteps: number): void {
    this.maxSteps = maxSteps;
    this.budget = Math.min(this.budget, maxSteps);
  }

  /** Back to one step per frame: after a new particle count or scene the cost of a step is unknown again. */
  restart(): void {
    this.budget = 1;
    this.lastGpuFrameMs = null;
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
    this.lastGpuFrameMs = gpuFrameMs;
    if (steps === 0) return;
    const ratio = this.targetFrameMs / Math.max(gpuFrameMs, 1e-3);
    // Within ±20 % of the target the budget stays: timing noise must not make it wander.
    if (ratio < 1 / 1.2) {
      // Judged by the frame's own step count: frames queued before the last cut ran more.
      this.budget = Math.max(1, Math.min(this.budget, Math.floor(steps * ratio)));
    } else if (ratio > 1 / 0.8 && steps >= this.budget) {
      // Only a frame that ran the whole budget says the budget can grow.
      this.budget = Math.min(this.maxSteps, Math.max(this.budget + 1, Math.floor(steps * Math.min(ratio, MAX_GROWTH))));
    }
  }

  /**
   * Frames submitted but not finished on the GPU before the loop waits. Two keep the GPU busy while
   * the next frame is encoded; but when a frame takes longer than the target (a slow GPU, SwiftShader,
   * or a frame that is mostly rendering), each queued frame delays input, stats and anything that
   * waits for the GPU by a whole frame, so then only one is queued. Without a limit a slow device
   * queues frames faster than it runs them and everything lags further and further behind.
   */
  get maxFramesInFlight(): number {
    return this.lastGpuFrameMs !== null && this.lastGpuFrameMs <= this.targetFrameMs ? 2 : 1;
  }

  get currentBudget(): number {
    return this.budget;
  }
}

/** The most the budget grows from one frame to the next. */
const MAX_GROWTH = 2;
