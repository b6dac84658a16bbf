import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';
import type { DfsphStepErrors, DfsphTimeStep } from './fixtures/dfsph-step.ts';
import { CHEBYSHEV_RESTART } from '../../src/physics/dfsph.ts';

const FIXTURE = '/tests/browser/fixtures/dfsph-step.ts';
/** Corrections per solve in the fixed-count comparison: past CHEBYSHEV_RESTART, so both weight schedules run. */
const ITERATIONS = CHEBYSHEV_RESTART + 2;

describe('GPU DFSPH step against the float64 reference', () => {
  const page = usePage();

  // Tolerances, float32 against float64: the density and α' are sums of ~30 O(1) terms (~1e-6
  // relative; 1e-4 allowed, as for WCSPH). The velocity goes through 2 × ITERATIONS corrections (the
  // density solve's last two with the restarted weights of CHEBYSHEV_RESTART), each a difference
  // of stiffness sums: ~1e-5 of the velocity scale, 1e-3 allowed. The solves' mean
  // errors are means of such terms: 1e-3 relative. `velocityChangeMax` shows the solves did
  // something the comparison could miss (the largest correction is O(1) of the scale).
  it('two steps with fixed iteration counts (warm start included) match', async () => {
    const e = await page().run<DfsphStepErrors>(FIXTURE, 'dfsphStepErrors', { steps: 2, maxIterations: ITERATIONS });
    console.log('DFSPH, two steps:', JSON.stringify(e));
    expect(e.count).toBe(4096);
    expect(e.gpu.divergence.iterations).toBe(ITERATIONS);
    expect(e.gpu.density.iterations).toBe(ITERATIONS);
    expect(e.gpu.density.totalIterations).toBe(2 * ITERATIONS);
    expect(e.densityMaxRel).toBeLessThan(1e-4);
    expect(e.factorMaxRel).toBeLessThan(1e-4);
    expect(e.velocityChangeMax).toBeGreaterThan(0.1);
    expect(e.velocityMaxRel).toBeLessThan(1e-3);
    expect(Math.abs(e.gpu.divergence.error / e.cpu.divergence.error - 1)).toBeLessThan(1e-3);
    expect(Math.abs(e.gpu.density.error / e.cpu.density.error - 1)).toBeLessThan(1e-3);
  });

  it('with the paper\'s tolerances the GPU stops where the reference does', async () => {
    const e = await page().run<DfsphStepErrors>(FIXTURE, 'dfsphStepErrors', { steps: 2, maxIterations: 100, tolerances: true });
    console.log('DFSPH, tolerances:', JSON.stringify(e));
    // The stopping test compares a float32 mean with the tolerance: within one iteration of the
    // reference's count (equal unless the mean lands within ~1e-6 of η).
    expect(Math.abs(e.gpu.divergence.iterations - e.cpu.divergence.iterations)).toBeLessThanOrEqual(1);
    expect(Math.abs(e.gpu.density.iterations - e.cpu.density.iterations)).toBeLessThanOrEqual(1);
    expect(e.gpu.density.iterations).toBeGreaterThanOrEqual(2);
    expect(e.gpu.density.error).toBeLessThanOrEqual(1e-4);
    expect(e.gpu.divergence.error).toBeLessThanOrEqual(1e-3);
    expect(e.velocityMaxRel).toBeLessThan(1e-3);
  });

  // The force limit reads the external accelerations only (src/physics/timestep.ts,
  // DFSPH_FORCE_FACTOR): the GPU's next dt is the float64 rule's with |a| = |g| (float32 sums and
  // square roots: 1e-5 relative), although the block's random velocities give its friction terms
  // several times g, which would have set a dt at least 1.5× shorter.
  it('chooses the next dt from the flow and the external accelerations, not the friction terms', async () => {
    const t = await page().run<DfsphTimeStep>(FIXTURE, 'dfsphTimeStep', null);
    console.log('DFSPH time step:', JSON.stringify(t));
    expect(t.limitedBy).toBe(t.expected.limitedBy);
    expect(t.limitedBy).toBe('force');
    expect(Math.abs(t.dt / t.expected.dt - 1)).toBeLessThan(1e-5);
    expect(t.frictionLimitedDt).toBeLessThan(t.dt / 1.5);
  });
});
