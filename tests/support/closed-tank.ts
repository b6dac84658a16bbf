import type { SphParameters } from '../../src/physics/parameters.ts';
import type { Solver } from '../../src/physics/solvers.ts';

type Box = { min: [number, number, number]; max: [number, number, number] };

/**
 * A closed tank of 10³ lattice cells of s = 5 mm, h = 2s, with ghost walls and no gravity, for the
 * incompressible solvers' float64 tests (fill it wall to wall with `box`).
 */
export function closedTank(solver: Solver, overrides: Partial<SphParameters> = {}): { params: SphParameters; box: Box } {
  const s = 0.005;
  const n = 10;
  const box: Box = { min: [0, 0, 0], max: [n * s, n * s, n * s] };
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
    solver,
    ...overrides,
  };
  return { params, box };
}
