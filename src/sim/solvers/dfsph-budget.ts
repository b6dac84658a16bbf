import { MIN_DENSITY_ITERATIONS, MIN_DIVERGENCE_ITERATIONS } from '../../physics/dfsph.ts';
import type { SolveStats, StepStateReadback } from '../step-state.ts';

/**
 * The corrections a step encodes after one that needed `last`: one more and a quarter more (the
 * counts of consecutive steps differ by one or two at ten, by none at the minimum), at least one
 * more than the solve's own minimum.
 */
export function encodedIterations(last: number, solveMinimum: number): number {
  return Math.max(solveMinimum + 1, last + 1 + Math.floor(last / 4));
}

/**
 * How many iterations of each DFSPH solve a step encodes. Every encoded iteration is three
 * dispatches, which cost even when the solve has converged and they do nothing (their indirect
 * arguments are zero): on SwiftShader about as much as a dispatch that works on 8,000 particles
 * (docs/solvers.md), so at the minimum of two density corrections each idle iteration is a tenth
 * of the solve. A step therefore encodes what the last step needed with a little headroom
 * (encodedIterations), and never more than the user's maximum. The GPU counts the steps whose
 * solve this limit stopped above its tolerance; when that count grows, the limit doubles (up to the
 * maximum). Until the first readback it is the maximum. Nothing waits for the GPU: the counts
 * arrive with the readbacks a page, test or benchmark makes anyway (statistics, snapshots, state
 * reads).
 */
export class IterationBudget {
  private limit: number;
  private unconvergedSeen = 0;

  constructor(
    private maximum: number,
    private readonly solveMinimum: number,
  ) {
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
    else this.limit = Math.min(this.maximum, encodedIterations(s.iterations, this.solveMinimum));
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
    this.divergence = new IterationBudget(maximum, MIN_DIVERGENCE_ITERATIONS);
    this.density = new IterationBudget(maximum, MIN_DENSITY_ITERATIONS);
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
