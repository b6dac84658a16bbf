import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';
import type { PbfStepErrors } from './fixtures/pbf-step.ts';

const FIXTURE = '/tests/browser/fixtures/pbf-step.ts';

describe('GPU PBF step against the float64 reference', () => {
  const page = usePage();

  // Tolerances, float32 against float64: the density and λ are sums of ~30 O(1) terms (~1e-6
  // relative; 1e-4 and, for λ, a quotient of two such sums after four iterations of each other's
  // corrections, 1e-3 allowed). Positions are x + dt v* + four corrections, each ~1e-7 of the
  // tank's size: 1e-4 of the spacing allowed. The velocity is (x − x_old)/dt: the float32
  // cancellation of x near 0.1 m costs ~1e-5 m/s at dt = 2 ms, 5e-5 of the 0.2 m/s scale; 1e-3
  // allowed. `correctionMax` shows the constraint moved particles (up to 1/4 of the spacing).
  it('two steps of the constraint iterations match', async () => {
    const e = await page().run<PbfStepErrors>(FIXTURE, 'pbfStepErrors', { steps: 2 });
    console.log('PBF, two steps:', JSON.stringify(e));
    expect(e.count).toBe(4096);
    expect(e.correctionMax).toBeGreaterThan(0.01);
    expect(e.densityMaxRel).toBeLessThan(1e-4);
    expect(e.lambdaMaxRel).toBeLessThan(1e-3);
    expect(e.pressureMaxRel).toBeLessThan(1e-3);
    expect(e.positionMaxRel).toBeLessThan(1e-4);
    expect(e.velocityMaxRel).toBeLessThan(1e-3);
  });

  // The vorticity confinement on (ε = 0.05 m/s), with XSPH off: the same tolerances;
  // `vorticityChange` (float64, with against without) shows the term changed the velocities.
  it('with the vorticity confinement (and without XSPH) they match too', async () => {
    const e = await page().run<PbfStepErrors>(FIXTURE, 'pbfStepErrors', { steps: 2, vorticity: 0.05, xsph: 0 });
    console.log('PBF with vorticity confinement:', JSON.stringify(e));
    expect(e.vorticityChange).toBeGreaterThan(1e-3);
    expect(e.densityMaxRel).toBeLessThan(1e-4);
    expect(e.positionMaxRel).toBeLessThan(1e-4);
    expect(e.velocityMaxRel).toBeLessThan(1e-3);
  });
});
