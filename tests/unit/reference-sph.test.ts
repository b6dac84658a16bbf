import { describe, expect, it } from 'vitest';
import { fillBoxes } from '../../src/physics/fill.ts';
import { deriveConstants, particleMass } from '../../src/physics/parameters.ts';
import { findNeighbors } from '../../src/reference/neighbors.ts';
import { computeAccelerations, computeDensity, computePressure, createState, referenceStep } from '../../src/reference/sph.ts';
import { mulberry32 } from '../../src/physics/random.ts';
import { damBreakSetup } from '../support/fluid.ts';

describe('CPU reference SPH', () => {
  it('a lattice particle inside a block has exactly the rest density (mass from spacing)', () => {
    const { params } = damBreakSetup();
    const m = particleMass(params.particleSpacing, params.smoothingRadius, params.restDensity);
    // ~ρ0 s³ but not equal to it: the sum is not the integral at h = 2s.
    expect(m / (params.restDensity * params.particleSpacing ** 3)).toBeGreaterThan(0.8);
    expect(m / (params.restDensity * params.particleSpacing ** 3)).toBeLessThan(1.2);
    const s = params.particleSpacing;
    const block = [{ min: [0, 0, 0], max: [12 * s, 12 * s, 12 * s] }] as const;
    const state = createState(fillBoxes(block, s, 1, 0));
    const c = deriveConstants({ ...params, domain: { min: [0, 0, 0], max: [12 * s, 12 * s, 12 * s] } });
    const rho = computeDensity(state, findNeighbors(state.position, state.count, c.grid, params.smoothingRadius), c);
    const centre = 6 * 144 + 6 * 12 + 6; // lattice index (6, 6, 6)
    expect(Math.abs(rho[centre] / params.restDensity - 1)).toBeLessThan(1e-6); // float32 positions
  });

  it('internal pressure and every pair term (viscosity, artificial viscosity, surface tension) are pairwise antisymmetric: total ≈ 0', () => {
    const { params, fluid } = damBreakSetup({ layers: 6 });
    const c = deriveConstants(params);
    const state = createState(fillBoxes(fluid, params.particleSpacing, 3, 0.2));
    const random = mulberry32(11);
    for (let k = 0; k < state.velocity.length; k++) state.velocity[k] = random() - 0.5;
    const neighbors = findNeighbors(state.position, state.count, c.grid, params.smoothingRadius);
    const density = computeDensity(state, neighbors, c);
    // Stiff, with p0 > 0: large pressures make a missing symmetrisation show up.
    const pressure = computePressure(density, { ...params, stiffness: 1000, restPressure: 50, clampNegativePressure: false });
    const a = computeAccelerations(state, density, pressure, neighbors, { ...params, artificialViscosity: 0.1, surfaceTension: 0.5 }, c);
    for (const acc of [a.pressure, ...Object.values(a.pairTerms)]) {
      const total = [0, 0, 0];
      let magnitude = 0;
      for (let i = 0; i < state.count; i++) {
        // Force on particle i: m_i a_i (equal masses, but written out as the check means it).
        for (let d = 0; d < 3; d++) total[d] += c.particleMass * acc[3 * i + d];
        magnitude += c.particleMass * Math.hypot(acc[3 * i], acc[3 * i + 1], acc[3 * i + 2]);
      }
      expect(magnitude).toBeGreaterThan(0);
      expect(Math.hypot(...total) / magnitude).toBeLessThan(1e-6);
    }
  });

  it('a block of fluid under gravity runs 2,000 steps: no NaN, nothing leaves the box', () => {
    // 12 × 24 × 4 = 1,152 particles, h = 2s, k = 100 m²/s² (c = 10 m/s), dt = 2e-4 s: 0.4 s of flow.
    const { params, fluid } = damBreakSetup({ layers: 4, columnCells: 12 });
    const c = deriveConstants(params);
    const state = createState(fillBoxes(fluid, params.particleSpacing, 5));
    const potential = (s: typeof state) => {
      let e = 0;
      for (let i = 0; i < s.count; i++) e += c.particleMass * -params.gravity[1] * s.position[3 * i + 1];
      return e;
    };
    const initialPotential = potential(state);
    let last = referenceStep(state, params, c);
    for (let step = 1; step < 2000; step++) last = referenceStep(state, params, c);
    expect(state.position.every(Number.isFinite)).toBe(true);
    expect(state.velocity.every(Number.isFinite)).toBe(true);
    for (let i = 0; i < state.count; i++)
      for (let a = 0; a < 3; a++) {
        expect(state.position[3 * i + a]).toBeGreaterThanOrEqual(params.domain.min[a]);
        expect(state.position[3 * i + a]).toBeLessThanOrEqual(params.domain.max[a]);
      }
    // Energy: what the fluid moves with can only come from the height it lost (walls and viscosity
    // dissipate; an explosion would create energy).
    let kinetic = 0;
    for (let k = 0; k < state.velocity.length; k++) kinetic += 0.5 * c.particleMass * state.velocity[k] ** 2;
    expect(kinetic).toBeLessThan(initialPotential - potential(state));
    let max = 0, sum = 0, compression = 0;
    for (const rho of last.density) {
      const dev = Math.abs(rho - params.restDensity) / params.restDensity;
      max = Math.max(max, dev);
      sum += dev;
      compression = Math.max(compression, (rho - params.restDensity) / params.restDensity);
    }
    console.log(
      `reference block, ${state.count} particles after 2,000 steps: density deviation |ρ − ρ0|/ρ0 max ${(100 * max).toFixed(2)} %, ` +
        `mean ${((100 * sum) / state.count).toFixed(2)} %, max compression ${(100 * compression).toFixed(2)} %`,
    );
    // The column has collapsed into a surge (a dam break): splashed particles with few neighbours
    // have a low SPH density, so |ρ − ρ0| is large there by construction. What must stay bounded is
    // compression: with c = √k = 10 m/s and flow speeds up to v ≈ √(2g·2a) ≈ 1.5 m/s, a flowing
    // region compresses by ~(v/c)² ≈ 2 % and the surge stopping at the far wall by up to v/c ≈ 15 %
    // (acoustic impact). An unstable run compresses particles onto each other, far beyond 20 %.
    expect(compression).toBeLessThan(0.2);
  }, 120_000);
});
