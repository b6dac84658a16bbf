import { describe, expect, it } from 'vitest';
import { columnPeriod, compareWithExperiment, curveDifference, frontDensity, hydrostaticError, runSurgeFront, surgeFront, type ParticleSample } from '../../src/validation/metrics.ts';
import { deriveConstants, type SphParameters } from '../../src/physics/parameters.ts';
import { findNeighbors } from '../../src/reference/neighbors.ts';
import { computeDensity } from '../../src/reference/sph.ts';
import { MARTIN_MOYCE_A, SURGE_N2_2 } from '../../src/validation/martin-moyce.ts';
import { damBreakSetup } from '../support/fluid.ts';

const a = MARTIN_MOYCE_A;
const g = 9.81;

describe('surge front', () => {
  it('is the largest x among particles of the fluid body, not of the spray', () => {
    // A body from x = 0 to 2a at rest density, a droplet ahead of it at x = 3a with 0.2 ρ0.
    const xs = [0.1 * a, a, 1.9 * a, 2 * a, 3 * a];
    const density = [1000, 1000, 600, 450, 200];
    const s: ParticleSample = { count: xs.length, stride: 3, positions: xs.flatMap((x) => [x, 0, 0]), density };
    expect(surgeFront(s, 1000)).toBe(2 * a);
    expect(surgeFront(s, 1000) / a).toBeCloseTo(2, 12);
  });
});

describe('surge front, whichever solver ran', () => {
  // A lattice block at rest, and ahead of it (4h, mid-height) a droplet of three particles in a row at the spacing.
  const { params } = damBreakSetup();
  const sp = params.particleSpacing, h = params.smoothingRadius;
  const positions: number[] = [];
  for (let i = 0; i < 8; i++) for (let j = 0; j < 8; j++) for (let k = 0; k < 8; k++) positions.push((i + 0.5) * sp, (j + 0.5) * sp, (k + 0.5) * sp);
  const blockFront = 7.5 * sp, droplet = blockFront + 4 * h;
  positions.push(droplet, 4 * sp, 4 * sp, droplet + sp, 4 * sp, 4 * sp, droplet + 2 * sp, 4 * sp, 4 * sp);
  const middle = positions.length / 3 - 2;
  const count = positions.length / 3;
  const ownDensity = (p: SphParameters) => {
    const position = Float64Array.from(positions);
    const c = deriveConstants(p);
    return computeDensity({ count, position, velocity: new Float64Array(3 * count), time: 0 }, findNeighbors(position, count, c.grid, h), c, p);
  };

  it("DFSPH's own cubic-spline density would count the droplet as the front; the criterion's does not", () => {
    const dfsph: SphParameters = { ...params, solver: 'dfsph' };
    const own = ownDensity(dfsph);
    // The droplet's middle particle reads 0.48 ρ0 with the cubic spline (0.32 ρ0 alone)…
    expect(own[middle]).toBeGreaterThan(0.45 * params.restDensity);
    expect(surgeFront({ count, stride: 3, positions, density: own }, params.restDensity)).toBeCloseTo(droplet + sp, 12);
    // … and 0.36 ρ0 with poly6: the front is the block's.
    expect(frontDensity({ count, stride: 3, positions }, dfsph)[middle]).toBeLessThan(0.38 * params.restDensity);
    expect(runSurgeFront({ count, stride: 3, positions, density: own }, dfsph, 0)).toBeCloseTo(blockFront, 12);
  });

  it('for WCSPH the criterion reads its own poly6 density', () => {
    const own = ownDensity(params);
    const front = frontDensity({ count, stride: 3, positions }, params);
    for (let i = 0; i < count; i++) expect(front[i]).toBeCloseTo(own[i], 9);
    expect(runSurgeFront({ count, stride: 3, positions, density: own }, params, 0)).toBeCloseTo(blockFront, 12);
  });
});

describe('front against Martin & Moyce', () => {
  // The experiment's own curve, as a simulation would report it in seconds and metres.
  const exact = SURGE_N2_2.map(([T, Z]) => ({ t: T / Math.sqrt((2 * g) / a), x: Z * a }));

  it('the experiment compared with itself has zero error', () => {
    const r = compareWithExperiment(exact, g, { shift: 0 });
    expect(r.points).toBe(SURGE_N2_2.length - 1); // the first point has nothing before it to interpolate from
    expect(r.rms).toBeLessThan(1e-12);
  });

  it('a front 0.3 a ahead everywhere gives an RMS error of 0.3', () => {
    const ahead = exact.map(({ t, x }) => ({ t, x: x + 0.3 * a }));
    expect(compareWithExperiment(ahead, g, { shift: 0 }).rms).toBeCloseTo(0.3, 10);
  });
});

describe('hydrostatic error', () => {
  const { params } = damBreakSetup();
  const H = 0.1;
  const tank = { ...params, gravity: [0, -g, 0] as [number, number, number] };
  const hydrostatic = (y: number) => params.restDensity * g * (H - y);
  /** A column whose force pressure (p − p0)/2 is the given function of height. */
  const column = (forcePressureAt: (y: number) => number): ParticleSample => {
    const ys = Array.from({ length: 50 }, (_, i) => (i + 0.5) * (H / 50));
    // Density by inverting p = p0 + k(ρ − ρ0) for p − p0 = 2 p_force.
    const density = ys.map((y) => params.restDensity + (2 * forcePressureAt(y)) / params.stiffness);
    return { count: ys.length, stride: 3, positions: ys.flatMap((y) => [0.01, y, 0.01]), density, velocities: ys.flatMap(() => [0, 0, 0]) };
  };

  it('an exact hydrostatic profile gives zero error and a gradient ratio of 1', () => {
    const e = hydrostaticError(column(hydrostatic), tank, H);
    expect(e.pressureL2).toBeLessThan(1e-12);
    expect(e.pressureL2PerParticle).toBeLessThan(1e-12);
    expect(e.gradientRatio).toBeCloseTo(1, 10);
    expect(e.meanSpeed).toBe(0);
    expect(e.samples).toBe(1);
  });

  it('a profile shifted by 10 % of its bottom pressure gives the expected L2 error', () => {
    const shift = 0.1 * params.restDensity * g * H;
    const e = hydrostaticError(column((y) => hydrostatic(y) + shift), tank, H);
    // ‖shift‖ / ‖ρ0 g (H − y)‖ over uniformly spaced y: 0.1 H / √(mean (H − y)²) = 0.1 √3 (per
    // particle, midpoint sampling: ≈; over depth bins the reference is taken at each bin's mean height).
    expect(e.pressureL2PerParticle).toBeCloseTo(0.1 * Math.sqrt(3), 3);
    expect(e.pressureL2).toBeCloseTo(0.1 * Math.sqrt(3), 2);
    expect(e.gradientRatio).toBeCloseTo(1, 10); // a shift leaves the gradient alone
  });

  it('a profile 20 % too steep has a gradient ratio of 1.2', () => {
    expect(hydrostaticError(column((y) => 1.2 * hydrostatic(y)), tank, H).gradientRatio).toBeCloseTo(1.2, 10);
  });

  it('averages samples: a column ringing ± 10 % about the profile averages to no error', () => {
    const up = column((y) => 1.1 * hydrostatic(y)), down = column((y) => 0.9 * hydrostatic(y));
    expect(hydrostaticError(up, tank, H).pressureL2).toBeCloseTo(0.1, 2);
    const e = hydrostaticError([up, down], tank, H);
    expect(e.pressureL2).toBeLessThan(1e-12);
    expect(e.samples).toBe(2);
  });

  it("the column's acoustic period is 4H over the force's speed of sound √(k/2)", () => {
    expect(columnPeriod(0.1, 200)).toBeCloseTo(0.04, 12);
  });
});

describe('convergence measure', () => {
  it('is zero for the same curve and the offset for a shifted one', () => {
    const c = [0, 1, 2, 3].map((t) => ({ t, x: t * t }));
    expect(curveDifference(c, c)).toBe(0);
    expect(curveDifference(c.map(({ t, x }) => ({ t, x: x + 0.5 })), c)).toBeCloseTo(0.5, 12);
  });
});
