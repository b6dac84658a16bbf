import { describe, expect, it } from 'vitest';
import { DfsphBudget, encodedIterations } from '../../src/sim/solvers/dfsph-budget.ts';
import type { SolveStats, StepStateReadback } from '../../src/sim/step-state.ts';
import { MIN_DENSITY_ITERATIONS, MIN_DIVERGENCE_ITERATIONS } from '../../src/physics/dfsph.ts';

/** A readback after `steps` steps whose last step's solves took these corrections. */
function readback(steps: number, divergence: Partial<SolveStats>, density: Partial<SolveStats>): StepStateReadback {
  const solve = (s: Partial<SolveStats>): SolveStats => ({ iterations: 0, error: 0, totalIterations: 0, unconvergedSteps: 0, ...s });
  return { steps, solves: { divergence: solve(divergence), density: solve(density) } } as unknown as StepStateReadback;
}

describe('DFSPH iteration budget', () => {
  it('encodes one iteration and a quarter more than the last step needed, at least one above the solve minimum', () => {
    expect(encodedIterations(1, MIN_DIVERGENCE_ITERATIONS)).toBe(2);
    expect(encodedIterations(2, MIN_DENSITY_ITERATIONS)).toBe(3);
    expect(encodedIterations(0, MIN_DENSITY_ITERATIONS)).toBe(3);
    expect(encodedIterations(11, MIN_DENSITY_ITERATIONS)).toBe(14);
    expect(encodedIterations(40, MIN_DENSITY_ITERATIONS)).toBe(51);
  });

  it('starts at the maximum, follows the last step, doubles after a step the limit stopped, and never passes the maximum', () => {
    const budget = new DfsphBudget(100);
    expect(budget.limits).toEqual([100, 100]);
    // A readback before any step teaches nothing.
    expect(budget.observe(readback(0, { iterations: 1 }, { iterations: 2 }))).toBe(false);
    expect(budget.limits).toEqual([100, 100]);
    expect(budget.observe(readback(5, { iterations: 1 }, { iterations: 2 }))).toBe(true);
    expect(budget.limits).toEqual([2, 3]);
    // The density solve was stopped at its limit above the tolerance: twice the limit.
    budget.observe(readback(6, { iterations: 1 }, { iterations: 3, unconvergedSteps: 1 }));
    expect(budget.limits).toEqual([2, 6]);
    // Converged again: back to what the last step needed.
    budget.observe(readback(7, { iterations: 1 }, { iterations: 4, unconvergedSteps: 1 }));
    expect(budget.limits).toEqual([2, 6]);
    budget.observe(readback(8, { iterations: 1 }, { iterations: 2, unconvergedSteps: 1 }));
    expect(budget.limits).toEqual([2, 3]);
    const small = new DfsphBudget(4);
    small.observe(readback(1, { iterations: 4 }, { iterations: 4 }));
    expect(small.limits).toEqual([4, 4]);
    small.observe(readback(2, { iterations: 4, unconvergedSteps: 1 }, { iterations: 4, unconvergedSteps: 1 }));
    expect(small.limits).toEqual([4, 4]);
  });
});
