/** Simulated seconds per wall second, over about the last second of readbacks. */
export class SpeedMeter {
  private readonly window: { wall: number; sim: number }[] = [];

  constructor(private readonly spanMs = 1000) {}

  /** The simulated time read back at wall time `wall` [ms]. */
  note(simTime: number, wall = performance.now()): void {
    this.window.push({ wall, sim: simTime });
    while (this.window.length > 2 && wall - this.window[0].wall > this.spanMs) this.window.shift();
  }

  /** 0 until two readbacks are in. */
  get speed(): number {
    const w = this.window;
    if (w.length < 2) return 0;
    const a = w[0], b = w[w.length - 1];
    return b.wall > a.wall ? (b.sim - a.sim) / ((b.wall - a.wall) / 1000) : 0;
  }

  clear(): void {
    this.window.length = 0;
  }
}
