import { describe, expect, it } from 'vitest';
import { fillBoxes } from '../../src/physics/fill.ts';
import { deriveConstants, type SphParameters } from '../../src/physics/parameters.ts';
import { DFSPH_DEFAULTS } from '../../src/physics/dfsph.ts';
import { findNeighbors } from '../../src/reference/neighbors.ts';
import { computeDensity, createState } from '../../src/reference/sph.ts';
import { createDfsphState, dfsphStep, meanDivergenceError } from '../../src/reference/dfsph.ts';

/** A closed tank of 10³ lattice cells of s = 5 mm, h = 2s, with ghost walls and no gravity, filled wall to wall. */
function closedTank(overrides: Partial<SphParameters> = {}): { params: SphParameters; box: { min: [number, number, number]; max: [number, number, number] } } {
  const s = 0.005;
  const n = 10;
  const box = { min: [0, 0, 0] as [number, number, number], max: [n * s, n * s, n * s] as [number, number, number] };
  const params: SphParameters = {
    smoothingRadius: 2 * s,
    particleSpacing: s,
    restDensity: 1000,
    stiffness: 200,
    restPressure: 0,
    clampNegativePressure: true,
    viscosity: 0,
    artificialViscosity: 0,
    gravity: [0, 0, 0],
    timeStep: 1e-3,
    wallRestitution: 0.3,
    wallModel: 'ghost',
    timeStepping: 'fixed',
    domain: box,
    solver: 'dfsph',
    ...overrides,
  };
  return { params, box };
}

describe('CPU reference DFSPH', () => {
  it('a still lattice at rest density gets no corrective pressure', () => {
    const { params, box } = closedTank();
    const c = deriveConstants(params);
    const state = createDfsphState(createState(fillBoxes([box], params.particleSpacing, 1, 0)));
    const record = dfsphStep(state, params, c);
    const rest = Math.max(...record.density.map((rho) => Math.abs(rho / params.restDensity - 1)));
    console.log(`still lattice: max |ρ/ρ0 − 1| = ${rest.toExponential(2)}, iterations ${record.divergenceSolve.iterations}/${record.densitySolve.iterations}`);
    // Every particle, walls and edges included, starts at ρ0 (the ghost table is calibrated on the
    // lattice; corners keep an uncorrected −0.3 %): nothing is compressed or moving.
    expect(rest).toBeLessThan(5e-3);
    expect(record.densitySolve.error).toBeLessThanOrEqual(DFSPH_DEFAULTS.densityTolerance);
    let maxSpeed = 0;
    for (let i = 0; i < state.count; i++) maxSpeed = Math.max(maxSpeed, Math.hypot(state.velocity[3 * i], state.velocity[3 * i + 1], state.velocity[3 * i + 2]));
    // A correction of even the tolerance's size, η ρ0 over a step, would move particles at
    // ~η h/dt = 1e-4 · 0.01 m / 1e-3 s = 1e-3 m/s; the lattice (whose wall layers read the ghost
    // table's interpolation, ~1e-6 off ρ0) gets at least an order less.
    console.log(`still lattice: max speed after one step ${maxSpeed.toExponential(2)} m/s`);
    expect(maxSpeed).toBeLessThan(1e-4);
  });

  it('a compressed block converges to a mean density error within η', () => {
    // The same tank filled at 0.97 of the spacing: ~9 % denser than ρ0 in the middle.
    const { params, box } = closedTank({ domain: closedTank().box });
    const s = params.particleSpacing;
    const inner = { min: [0.2 * s, 0.2 * s, 0.2 * s] as [number, number, number], max: [9.9 * s, 9.9 * s, 9.9 * s] as [number, number, number] };
    const state = createDfsphState(createState(fillBoxes([inner], 0.97 * s, 2, 0.02)));
    const c = deriveConstants({ ...params, domain: box });
    const before = computeDensity(state, findNeighbors(state.position, state.count, c.grid, params.smoothingRadius), c, params);
    const compressionBefore = before.reduce((sum, rho) => sum + Math.max(rho - params.restDensity, 0), 0) / state.count / params.restDensity;
    const record = dfsphStep(state, params, c);
    console.log(`compressed block: mean compression ${compressionBefore.toExponential(2)} → predicted ${record.densitySolve.error.toExponential(2)} in ${record.densitySolve.iterations} iterations`);
    expect(compressionBefore).toBeGreaterThan(0.02);
    expect(record.densitySolve.iterations).toBeLessThan(DFSPH_DEFAULTS.maxIterations);
    expect(record.densitySolve.error).toBeLessThanOrEqual(DFSPH_DEFAULTS.densityTolerance);
  });

  it('the divergence solve removes an imposed expansion', () => {
    const { params, box } = closedTank();
    const c = deriveConstants(params);
    const state = createDfsphState(createState(fillBoxes([box], params.particleSpacing, 3, 0)));
    // v = ε (x − centre): uniform expansion, div v = 3ε = 30 s⁻¹, i.e. 3 % of the density per step.
    const centre = 0.025;
    for (let k = 0; k < state.velocity.length; k++) state.velocity[k] = 10 * (state.position[k] - centre);
    const before = meanDivergenceError(state, params, c);
    const start = Float64Array.from(state.position);
    const record = dfsphStep(state, params, c);
    console.log(`imposed expansion: divergence error ${before.toExponential(2)} → ${record.divergenceSolve.error.toExponential(2)} in ${record.divergenceSolve.iterations} iterations`);
    expect(before).toBeGreaterThan(10 * DFSPH_DEFAULTS.divergenceTolerance);
    expect(record.divergenceSolve.error).toBeLessThanOrEqual(DFSPH_DEFAULTS.divergenceTolerance);
    // The velocities that came out of the solve, measured again from scratch at the positions they were solved at.
    const after = meanDivergenceError({ ...state, position: start, velocity: record.divergenceFreeVelocity }, params, c);
    expect(after).toBeLessThanOrEqual(DFSPH_DEFAULTS.divergenceTolerance);
  });
});
