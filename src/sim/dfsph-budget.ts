import type { SolveStats, StepStateReadback } from './step-state.ts';

/** The fewest corrections encoded per solve and step, whatever the recent steps needed. */
export const MIN_ENCODED_ITERATIONS = 4;

/**
 * How many iterations of each DFSPH solve a step encodes. Every encoded iteration is three
 * dispatches, which cost even when the solve has converged and they do nothing (their indirect
 * arguments are zero): measured on SwiftShader, 100 encoded iterations per solve cost more than
 * the work of a converged step. So a step encodes what the recent steps needed, with headroom —
 * twice the last step's count plus two, at least MIN_ENCODED_ITERATIONS — and never more than the
 * user's maximum. The GPU counts the steps whose solve this limit stopped above its tolerance;
 * when that count grows, the limit doubles (up to the maximum). Until the first readback it is the
 * maximum. Nothing waits for the GPU: the counts arrive with the readbacks a page, test or
 * benchmark makes anyway (statistics, snapshots, state reads).
 */
export class IterationBudget {
  private limit: number;
  private unconvergedSeen = 0;

  constructor(private maximum: number) {
    this.limit = maximum;
  }

  get iterations(): number {
    return this.limit;
  }

  /** A new user maximum (the budget starts over from it). */
  setMaximum(maximum: number): void {
    this.maximum = maximum;
    this.limit = maximum;
  }

  /** Counters restarted (new particles): nothing learnt so far applies. */
  reset(): void {
    this.limit = this.maximum;
    this.unconvergedSeen = 0;
  }

  /** Follows one solve's statistics from a readback; true when the limit changed. */
  observe(s: SolveStats): boolean {
    const before = this.limit;
    if (s.unconvergedSteps > this.unconvergedSeen) this.limit = Math.min(this.maximum, 2 * this.limit);
    else this.limit = Math.min(this.maximum, Math.max(MIN_ENCODED_ITERATIONS, 2 * s.iterations + 2));
    this.unconvergedSeen = s.unconvergedSteps;
    return this.limit !== before;
  }
}

/** The two solves' budgets. */
export class DfsphBudget {
  readonly divergence: IterationBudget;
  readonly density: IterationBudget;
  /** The step count of the last readback observed: one with no new step has nothing to learn from. */
  private observedSteps = 0;

  constructor(maximum: number) {
    this.divergence = new IterationBudget(maximum);
    this.density = new IterationBudget(maximum);
  }

  get limits(): [number, number] {
    return [this.divergence.iterations, this.density.iterations];
  }

  setMaximum(maximum: number): void {
    this.divergence.setMaximum(maximum);
    this.density.setMaximum(maximum);
  }

  reset(): void {
    this.divergence.reset();
    this.density.reset();
    this.observedSteps = 0;
  }

  /**
   * True when either limit changed. A readback with no step since the last one (a state read before
   * the first step, as a test or page makes) changes nothing: its last-step counts are not a step's,
   * and taken as one they set the limit to the minimum for the start — the densest moment of a
   * packed start, where the solves need the most corrections.
   */
  observe(step: StepStateReadback): boolean {
    if (step.steps === this.observedSteps) return false;
    this.observedSteps = step.steps;
    const a = this.divergence.observe(step.solves.divergence);
    const b = this.density.observe(step.solves.density);
    return a || b;
  }
}
