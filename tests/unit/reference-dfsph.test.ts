import { describe, expect, it } from 'vitest';
import { closedTank } from '../support/closed-tank.ts';
import { fillBoxes } from '../../src/physics/fill.ts';
import { deriveConstants, wallInset, type SphParameters } from '../../src/physics/parameters.ts';
import { DFSPH_DEFAULTS } from '../../src/physics/dfsph.ts';
import { findNeighbors } from '../../src/reference/neighbors.ts';
import { computeDensity, createState } from '../../src/reference/sph.ts';
import { createDfsphState, densityRates, dfsphStep, meanDivergenceError } from '../../src/reference/dfsph.ts';
import { chebyshevWeight, CHEBYSHEV_RESTART, CHEBYSHEV_RHO, CHEBYSHEV_RHO_LATE, densityCorrectionWeight, DIVERGENCE_DENSE_RATIO } from '../../src/physics/dfsph.ts';
import { DECOMPRESSION_RATE } from '../../src/physics/decompression.ts';


const closedTankDfsph = (overrides: Partial<SphParameters> = {}) => closedTank('dfsph', overrides);

const ITERATIONS = 300;

describe('CPU reference DFSPH', () => {
  it('a still lattice at rest density gets no corrective pressure', () => {
    const { params, box } = closedTankDfsph();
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
    // Relaxed Jacobi (ω = 1/2) takes this 6 % compression, far more than one step of any flow
    // brings, down to η in ITERATIONS corrections: the test allows them.
    const { params, box } = closedTankDfsph({ domain: closedTankDfsph().box, dfsph: { ...DFSPH_DEFAULTS, maxIterations: ITERATIONS } });
    const s = params.particleSpacing;
    const inner = { min: [0.2 * s, 0.2 * s, 0.2 * s] as [number, number, number], max: [9.9 * s, 9.9 * s, 9.9 * s] as [number, number, number] };
    const state = createDfsphState(createState(fillBoxes([inner], 0.97 * s, 2, 0.02)));
    const c = deriveConstants({ ...params, domain: box });
    const before = computeDensity(state, findNeighbors(state.position, state.count, c.grid, params.smoothingRadius), c, params);
    const compressionBefore = before.reduce((sum, rho) => sum + Math.max(rho - params.restDensity, 0), 0) / state.count / params.restDensity;
    const record = dfsphStep(state, params, c);
    console.log(`compressed block: mean compression ${compressionBefore.toExponential(2)} → predicted ${record.densitySolve.error.toExponential(2)} in ${record.densitySolve.iterations} iterations`);
    expect(compressionBefore).toBeGreaterThan(0.02);
    expect(record.densitySolve.iterations).toBeLessThan(ITERATIONS);
    expect(record.densitySolve.error).toBeLessThanOrEqual(DFSPH_DEFAULTS.densityTolerance);
  });

  it('takes a dense start back at most R ρ0 a second, and the divergence solve leaves it to the density solve', () => {
    // A block at half the spacing (up to 8× ρ0) in the middle of the closed tank, at rest.
    const { params } = closedTankDfsph({ dfsph: { ...DFSPH_DEFAULTS, maxIterations: ITERATIONS } });
    const s = params.particleSpacing;
    const dense = { min: [3.6 * s, 3.6 * s, 3.6 * s] as [number, number, number], max: [6.4 * s, 6.4 * s, 6.4 * s] as [number, number, number] };
    const state = createDfsphState(createState(fillBoxes([dense], s / 2, 4, 0)));
    const c = deriveConstants(params);
    // A velocity field that compresses: the divergence solve would correct it where it acts.
    const centre = 0.025;
    for (let k = 0; k < state.velocity.length; k++) state.velocity[k] = -(state.position[k] - centre);
    const before = Float64Array.from(state.velocity);
    const record = dfsphStep(state, params, c);
    const rho0 = params.restDensity;
    const cap = DECOMPRESSION_RATE * params.timeStep * rho0;
    let denseCount = 0, takenBack = 0, untouched = 0;
    for (let i = 0; i < state.count; i++) {
      if (record.density[i] <= DIVERGENCE_DENSE_RATIO * rho0) continue;
      denseCount++;
      // What the density solve predicts it takes back, against the cap.
      takenBack += (record.density[i] - record.predictedDensity[i]) / cap;
      const change = Math.hypot(...[0, 1, 2].map((a) => record.divergenceFreeVelocity[3 * i + a] - before[3 * i + a]));
      if (change < 0.05 * Math.hypot(before[3 * i], before[3 * i + 1], before[3 * i + 2]) + 1e-6) untouched++;
    }
    takenBack /= denseCount;
    console.log(`dense block: ${denseCount} of ${state.count} particles above ${DIVERGENCE_DENSE_RATIO} ρ0, on average ${(100 * takenBack).toFixed(1)} % of R dt ρ0 taken back; ${untouched} left as they were by the divergence solve`);
    expect(denseCount).toBeGreaterThan(state.count / 4);
    // A pressed particle (S > 0) is held at ρ_t = ρ_i − R dt ρ0 to within the solve's tolerance; one
    // the solve does not press (S = 0) may expand further, pushed by its neighbours: on average the
    // block loses R dt ρ0 a step (±10 %), not the 7 ρ0 between it and ρ0.
    expect(takenBack).toBeLessThan(1.1);
    expect(takenBack).toBeGreaterThan(0.9);
    // The divergence solve corrects only the particles at or below 1.2 ρ0 (here none): the
    // compressing velocities are left to the density solve.
    expect(untouched).toBe(denseCount);
  });

  it('the divergence solve removes an imposed expansion', () => {
    const { params, box } = closedTankDfsph();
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

  it('predicts the density change the next step computes: the rate is the derivative of the density, walls included', () => {
    // The density solve zeroes ρ_i + dt Dρ_i/Dt; unless Dρ_i/Dt is the derivative of the summed
    // density, walls and edges included, it drives the wrong quantity to zero (Müller's poly6
    // density with the spiky gradient was 10 % off inside; the wall table held below s/2 was 30 %
    // off at the wall layers, and a still tank ended several per cent compressed).
    // The rate is that of the velocities the walls leave (they keep centres s/2 inside the faces):
    // the jittered fill is put inside that box first, as after any step, and the finite difference
    // moves each particle by eps v and puts it back in the box, as a step of dt = eps would.
    const eps = 1e-7;
    const { params, box } = closedTankDfsph({ gravity: [0, -9.81, 0], timeStep: eps });
    const c = deriveConstants(params);
    const inset = wallInset(params);
    const inBox = (x: number, k: number) => Math.min(Math.max(x, params.domain.min[k % 3] + inset), params.domain.max[k % 3] - inset);
    const state = createState(fillBoxes([box], params.particleSpacing, 4, 0.1).map(inBox));
    for (let k = 0; k < state.velocity.length; k++) state.velocity[k] = Math.sin(977 * k) * 0.1;
    const { density, rate } = densityRates(state, params, c);
    const moved = createState(state.position.map((x, k) => inBox(x + eps * state.velocity[k], k)), state.velocity);
    const after = densityRates(moved, params, c).density;
    const h = params.smoothingRadius;
    const nearWall = (i: number) => [0, 1, 2].some((a) => Math.min(state.position[3 * i + a] - box.min[a], box.max[a] - state.position[3 * i + a]) < h);
    const worst = { inside: 0, walls: 0 };
    let scale = 0;
    for (let i = 0; i < state.count; i++) {
      const finiteDifference = (after[i] - density[i]) / eps;
      const where = nearWall(i) ? 'walls' : 'inside';
      worst[where] = Math.max(worst[where], Math.abs(finiteDifference - rate[i]));
      scale = Math.max(scale, Math.abs(finiteDifference));
    }
    console.log(`density rate against the finite difference, worst of the largest rate: inside ${(worst.inside / scale).toExponential(2)}, within h of a wall ${(worst.walls / scale).toExponential(2)}`);
    // Inside, rate and density are one kernel's: the difference quotient's own error,
    // O(eps |v| |W''|/|W'|) ~ 1e-5, is all there is (W'' jumps at q = 1/2: C¹ only). At the walls, D and its gradient are
    // interpolated linearly, each from its own samples, (h − d0)/47 ≈ 0.03 s apart: where D bends
    // (near the face) the slope of the interpolated D is ~2 % off the interpolated gradient.
    expect(worst.inside / scale).toBeLessThan(1e-4);
    expect(worst.walls / scale).toBeLessThan(3e-2);
  });

  it("the Chebyshev weights are those of the recursion ω_{k+1} = 4/(4 − ρ² ω_k)", () => {
    const rho = CHEBYSHEV_RHO;
    let omega = 1;
    for (let k = 0; k < 60; k++) {
      if (k === 1) omega = 2 / (2 - rho * rho);
      else if (k > 1) omega = 4 / (4 - rho * rho * omega);
      expect(chebyshevWeight(k)).toBeCloseTo(omega, 12);
    }
    // They tend to the optimal SOR factor 2/(1 + √(1 − ρ²)) and stay finite however many iterations run.
    expect(chebyshevWeight(10_000)).toBeCloseTo(2 / (1 + Math.sqrt(1 - rho * rho)), 12);
  });

  it('the density solve restarts its weights at the late ρ after CHEBYSHEV_RESTART corrections', () => {
    for (let k = 0; k < CHEBYSHEV_RESTART; k++) expect(densityCorrectionWeight(k)).toBe(chebyshevWeight(k, CHEBYSHEV_RHO));
    // The restart is a plain relaxed Jacobi step (ω = 1: no momentum from the last correction).
    expect(densityCorrectionWeight(CHEBYSHEV_RESTART)).toBe(1);
    for (let k = 1; k < 50; k++) expect(densityCorrectionWeight(CHEBYSHEV_RESTART + k)).toBe(chebyshevWeight(k, CHEBYSHEV_RHO_LATE));
    expect(CHEBYSHEV_RHO_LATE).toBeGreaterThan(CHEBYSHEV_RHO);
  });
});

describe('CPU reference DFSPH, a still column under gravity', () => {
  it('stays at ρ0 and at rest: the density the solve predicts is the one the next step computes', () => {
    // 6 × 12 × 4 lattice cells of s = 5 mm under gravity in a tank with 2 cells of air above.
    const s = 0.005;
    const fluid = { min: [0, 0, 0] as [number, number, number], max: [6 * s, 12 * s, 4 * s] as [number, number, number] };
    const { params } = closedTankDfsph({ gravity: [0, -9.81, 0], viscosity: 0.5, timeStep: 2e-3, domain: { min: [0, 0, 0], max: [6 * s, 14 * s, 4 * s] } });
    const c = deriveConstants(params);
    const state = createDfsphState(createState(fillBoxes([fluid], s, 5, 0)));
    let worstMean = 0, kinetic = 0;
    for (let step = 0; step < 100; step++) {
      const record = dfsphStep(state, params, c);
      // Below the top h (whose deficit is the free surface's, not compression).
      let sum = 0, n = 0;
      for (let i = 0; i < state.count; i++)
        if (state.position[3 * i + 1] < 12 * s - params.smoothingRadius) {
          sum += Math.abs(record.density[i] / params.restDensity - 1);
          n++;
        }
      if (step >= 50) worstMean = Math.max(worstMean, sum / n);
      kinetic = 0;
      for (let k = 0; k < state.velocity.length; k++) kinetic += 0.5 * c.particleMass * state.velocity[k] ** 2;
    }
    const potential = state.count * c.particleMass * 9.81 * 6 * s;
    console.log(`still column: worst mean |ρ/ρ0 − 1| over the second 0.1 s ${worstMean.toExponential(2)}, kinetic energy at 0.2 s ${(kinetic / potential).toExponential(2)} of the potential`);
    // The mean density error the issue asks of the tank (0.1 %), and at rest: before the solve saw
    // its walls (a kink in the wall table under the resting layer) the column ended 2–9 % compressed.
    expect(worstMean).toBeLessThan(1e-3);
    expect(kinetic / potential).toBeLessThan(1e-3);
  });
});
