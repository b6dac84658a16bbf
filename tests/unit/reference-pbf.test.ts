import { describe, expect, it } from 'vitest';
import { closedTank } from '../support/closed-tank.ts';
import { fillBoxes } from '../../src/physics/fill.ts';
import { deriveConstants, type SphParameters } from '../../src/physics/parameters.ts';
import { PBF_DEFAULTS, pbfConstants, restDenominator } from '../../src/physics/pbf.ts';
import { createState } from '../../src/reference/sph.ts';
import { pbfStep } from '../../src/reference/pbf.ts';


const maxSpeed = (v: Float64Array) => {
  let m = 0;
  for (let i = 0; i < v.length / 3; i++) m = Math.max(m, Math.hypot(v[3 * i], v[3 * i + 1], v[3 * i + 2]));
  return m;
};

/** The shared tank at PBF's test step of 2 ms. */
const closedTankPbf = (overrides: Partial<SphParameters> = {}) => closedTank('pbf', { timeStep: 2e-3, ...overrides });

describe('CPU reference PBF', () => {
  it('a still lattice at rest density does not move', () => {
    // With the artificial pressure on as well: inside the lattice its pushes cancel by symmetry,
    // and the walls' ghosts complete the boundary layers' neighbourhoods.
    for (const artificialPressure of [0, 0.1]) {
      const { params, box } = closedTankPbf({ pbf: { ...PBF_DEFAULTS, artificialPressure } });
      const state = createState(fillBoxes([box], params.particleSpacing, 1, 0));
      const record = pbfStep(state, params, deriveConstants(params));
      // Every particle starts within 0.3 % of ρ0 (the ghost table is calibrated on the lattice;
      // the corners read −0.3 %): the one-sided constraint has nothing to correct.
      const rest = Math.max(...record.predictedDensity.map((rho) => Math.abs(rho / params.restDensity - 1)));
      const speed = maxSpeed(state.velocity);
      console.log(`still lattice (k = ${artificialPressure}): max |ρ/ρ0 − 1| ${rest.toExponential(2)}, max speed ${speed.toExponential(2)} m/s`);
      expect(rest).toBeLessThan(5e-3);
      // A correction of 1e-6 of the spacing over the step would be 2.5e-6 m/s; the lattice's
      // interpolated wall density (~1e-6 over ρ0 at the wall layers) gets less.
      expect(speed).toBeLessThan(1e-5);
    }
  });

  it('a compressed block relaxes towards ρ0 within the iteration budget', () => {
    // The tank filled at 0.97 of the spacing: ~6 % denser than ρ0 on average. Each Jacobi
    // iteration takes a share of the compression back, the first ones the most (the short-range
    // modes), the smooth block-wide mode slowly (~1 − 1/L² per iteration, L layers deep).
    const { params, box } = closedTankPbf({ pbf: { ...PBF_DEFAULTS, iterations: 20 } });
    const s = params.particleSpacing;
    const inner = { min: [0.2 * s, 0.2 * s, 0.2 * s] as [number, number, number], max: [9.9 * s, 9.9 * s, 9.9 * s] as [number, number, number] };
    const fill = fillBoxes([inner], 0.97 * s, 2, 0.02);
    const c = deriveConstants({ ...params, domain: box });
    const mean = pbfStep(createState(fill), params, c).meanConstraint;
    console.log(`compressed block, one step: mean C per iteration ${mean.map((x) => x.toExponential(2)).join(' ')}`);
    expect(mean[0]).toBeGreaterThan(0.05);
    for (let k = 1; k < mean.length; k++) expect(mean[k]).toBeLessThan(mean[k - 1]);
    expect(mean[3]).toBeLessThan(0.5 * mean[0]);
    expect(mean[mean.length - 1]).toBeLessThan(0.15 * mean[0]);
    // With the default 4 iterations a step, the steps go on where the last one stopped.
    const defaults = { ...params, pbf: PBF_DEFAULTS };
    const state = createState(fill);
    const perStep: number[] = [];
    for (let step = 0; step < 10; step++) perStep.push(pbfStep(state, defaults, c).meanConstraint.at(-1)!);
    console.log(`compressed block, 10 steps of 4 iterations: mean C after each ${perStep.map((x) => x.toExponential(2)).join(' ')}`);
    expect(perStep[perStep.length - 1]).toBeLessThan(0.1 * mean[0]);
  });

  it('the scales of ε and s_corr are the rest lattice\'s denominator', () => {
    const { params } = closedTankPbf();
    const c = deriveConstants(params);
    const rest = restDenominator(params.particleSpacing, params.smoothingRadius, c.particleMass, params.restDensity);
    // Σ_j |(m/ρ0) ∇W_ij|² ≈ n (s³ · 45/(π h⁶) (h − r)²)² over ~30 neighbours at h = 2s: of order 6/h².
    expect(rest * params.smoothingRadius ** 2).toBeGreaterThan(1);
    expect(rest * params.smoothingRadius ** 2).toBeLessThan(20);
    const k = pbfConstants({ ...PBF_DEFAULTS, relaxation: 0.5, artificialPressure: 0.1 }, params.particleSpacing, params.smoothingRadius, c.particleMass, params.restDensity);
    expect(k.epsilon).toBeCloseTo(0.5 * rest, 9);
    expect(k.artificialPressureScale * rest).toBeCloseTo(0.1, 12);
  });

  it('a still column under gravity is held up near ρ0', () => {
    // 1,000 particles, 10 layers, dt = 2 ms, the default 4 iterations: the column settles
    // compressed by ~g H dt²/(K h²) (src/physics/pbf.ts, PBF_FORCE_FACTOR) and keeps a small jitter.
    const { params, box } = closedTankPbf({ gravity: [0, -9.81, 0] });
    const tall = { ...params, domain: { min: box.min, max: [box.max[0], 2 * box.max[1], box.max[2]] as [number, number, number] } };
    const c = deriveConstants(tall);
    const state = createState(fillBoxes([box], params.particleSpacing, 1, 0));
    let worst = 0;
    for (let step = 0; step < 100; step++) {
      const record = pbfStep(state, tall, c);
      const density = record.iterationDensity[record.iterationDensity.length - 1];
      worst = Math.max(worst, Math.abs(density.reduce((a, b) => a + b, 0) / density.length / tall.restDensity - 1));
    }
    let top = 0;
    for (let i = 0; i < state.count; i++) top = Math.max(top, state.position[3 * i + 1]);
    const rms = Math.sqrt(state.velocity.reduce((a, v) => a + v * v, 0) / state.count);
    console.log(`still column: worst mean |ρ/ρ0 − 1| ${worst.toExponential(2)}, top at ${(top / params.particleSpacing).toFixed(2)} s, rms speed ${rms.toFixed(4)} m/s`);
    expect(worst).toBeLessThan(0.02);
    // The top layer starts at 9.5 s: it neither sinks nor rises by more than a spacing.
    expect(Math.abs(top / params.particleSpacing - 9.5)).toBeLessThan(1);
    // The free-fall speed over the column is ~1 m/s; the jitter stays a few per cent of it.
    expect(rms).toBeLessThan(0.06);
  });
});
