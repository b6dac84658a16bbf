import { describe, expect, it } from 'vitest';
import { usePage } from './harness/page.ts';
import type { AggregateComparison, OneStepErrors, PistonComparison } from './fixtures/gpu-step.ts';

const FIXTURE = '/tests/browser/fixtures/gpu-step.ts';

describe('GPU step against the CPU reference', () => {
  const page = usePage();

  // Tolerances: density 1e-4 and acceleration 1e-3 (relative) are what the issue asks; float32
  // sums of ~30 terms of O(1) relative size reach ~1e-6 for density. The pressure acceleration
  // is a difference of nearly equal sums, scaled by k(ρ − ρ0), which loses a further factor of
  // ρ0/|ρ − ρ0| ≈ 10-100: ~1e-5…1e-4, still under 1e-3 with margin. Measured values are printed.
  it('one step from rest matches (negative pressure clamped)', async () => {
    const e = await page().run<OneStepErrors>(FIXTURE, 'oneStepErrors', { initialSpeed: 0 });
    console.log('one step from rest:', JSON.stringify(e));
    expect(e.count).toBe(4096);
    expect(e.densityMaxRel).toBeLessThan(1e-4);
    expect(e.accelerationMaxRel).toBeLessThan(1e-3);
    expect(e.velocityMaxRel).toBeLessThan(1e-3);
  });

  it('one step with random velocities (viscosity active, unclamped equation of state) matches', async () => {
    const e = await page().run<OneStepErrors>(FIXTURE, 'oneStepErrors', { initialSpeed: 0.2, clampNegativePressure: false });
    console.log('one step, random velocities:', JSON.stringify(e));
    expect(e.densityMaxRel).toBeLessThan(1e-4);
    expect(e.accelerationMaxRel).toBeLessThan(1e-3);
    expect(e.velocityMaxRel).toBeLessThan(1e-3);
  });

  it('one step with ghost walls (density and pressure of the virtual particles) and artificial viscosity matches', async () => {
    const e = await page().run<OneStepErrors>(FIXTURE, 'oneStepErrors', { initialSpeed: 0.1, wallModel: 'ghost', artificialViscosity: 0.05 });
    console.log('one step, ghost walls:', JSON.stringify(e));
    expect(e.densityMaxRel).toBeLessThan(1e-4);
    expect(e.accelerationMaxRel).toBeLessThan(1e-3);
    expect(e.velocityMaxRel).toBeLessThan(1e-3);
  });

  // The push (src/reference/push.ts, the force pass's formula) centred in the column with a radius
  // of half its width, a strength of 200 1/s and u = (1, 0.5, 0) m/s: ~200 m/s² at the centre,
  // 20|g|, so the comparison is dominated by the push where it acts. Same tolerances as above: the
  // push is one product per particle in float32 (relative error ~1e-7).
  it('one step with the pointer push matches the reference', async () => {
    const push = { point: [0.028, 0.05, 0.014], velocity: [1, 0.5, 0], radius: 0.028, strength: 200 };
    const e = await page().run<OneStepErrors>(FIXTURE, 'oneStepErrors', { initialSpeed: 0.1, push });
    console.log('one step, pointer push:', JSON.stringify(e));
    expect(e.pushScale).toBeGreaterThan(10 * 9.81);
    expect(e.densityMaxRel).toBeLessThan(1e-4);
    expect(e.accelerationMaxRel).toBeLessThan(1e-3);
    expect(e.velocityMaxRel).toBeLessThan(1e-3);
  });

  // Filled at 0.7 of the rest spacing (2.9× ρ0), most particles have more neighbours than the
  // density pass's list holds (1.5× the expected count plus 8), and their force loop walks the grid
  // instead of the list. Same tolerances: the sums are the same, only gathered another way.
  it('one step past the neighbour list (compressed fill: the loops walk the grid) matches the reference', async () => {
    const e = await page().run<OneStepErrors>(FIXTURE, 'oneStepErrors', { initialSpeed: 0.1, packing: 0.7 });
    console.log('one step, compressed past the neighbour list:', JSON.stringify(e));
    expect(e.overflowed).toBeGreaterThan(e.count / 2);
    expect(e.densityMaxRel).toBeLessThan(1e-4);
    expect(e.accelerationMaxRel).toBeLessThan(1e-3);
    expect(e.velocityMaxRel).toBeLessThan(1e-3);
  });

  // The piston (A = 2 cm, T = 0.1 s, ghost walls) pushes the block for 50 steps (1.9 mm of travel).
  // The fluid's mean x-velocity is the piston's doing and must agree as the one-step cases do: a
  // piston half a step out of phase would move it by ~0.3 %. Particle by particle the run agrees to
  // a few 1e-4 of the spacing in the median (without the piston: 3e-6); the largest differences
  // (1e-2 of the spacing) are particles the moving wall puts back on its face each step, where the
  // ghost-wall force switches on at d = s/2 and float32 and float64 fall on either side (docs/physics.md).
  it('50 steps pushed by the piston (moving wall, its ghosts and its contact) agree with the reference', async () => {
    const r = await page().run<PistonComparison>(FIXTURE, 'pistonComparison', 50);
    console.log('50 steps with the piston:', JSON.stringify(r));
    expect(r.pistonTravel).toBeGreaterThan(0.001);
    expect(r.meanVxCpu).toBeGreaterThan(0.1);
    expect(Math.abs(r.meanVxGpu - r.meanVxCpu) / r.meanVxCpu).toBeLessThan(1e-3);
    expect(r.positionP50).toBeLessThan(1e-3);
  });

  for (const sort of ['counting', 'bitonic'] as const) {
    it(`200 steps (${sort} sort): centre of mass within 1 % of the box, kinetic energy within 5 %`, async () => {
      const r = await page().run<AggregateComparison>(FIXTURE, 'aggregateComparison', 200, sort);
      console.log(`200 steps, ${sort}:`, JSON.stringify(r));
      expect(r.nonFinite).toBe(0);
      expect(r.kineticEnergyCpu).toBeGreaterThan(0);
      expect(r.centreOfMassDistance / r.boxSize).toBeLessThan(0.01);
      expect(Math.abs(r.kineticEnergyGpu - r.kineticEnergyCpu) / r.kineticEnergyCpu).toBeLessThan(0.05);
    });
  }
});
