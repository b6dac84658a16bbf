import { solverOf, type SphParameters } from '../physics/parameters.ts';
import type { Solver } from '../physics/dfsph.ts';

/**
 * The terms and passes a step is built with, derived from the parameters: what a scene does not
 * use is not compiled (override constants) or not encoded at all.
 */
export interface StepFeatures {
  /** The pressure solver whose passes follow the shared grid, sort and neighbour search. */
  readonly solver: Solver;
  /** The viscosity sum (off when μ = 0). */
  readonly viscosity: boolean;
  /** The user's push. */
  readonly interaction: boolean;
  /** A moving x = min wall. */
  readonly piston: boolean;
  /** The ghost-wall density and pressure terms. */
  readonly ghostWalls: boolean;
  /** dt chosen on the GPU each step (the timestep pass reduces |v| and |a|). */
  readonly adaptive: boolean;
  /** Monaghan's artificial viscosity (off when α = 0). */
  readonly artificialViscosity: boolean;
}

export function stepFeatures(p: SphParameters, interaction: boolean): StepFeatures {
  return {
    solver: solverOf(p),
    viscosity: p.viscosity > 0,
    interaction,
    piston: p.piston !== undefined && p.piston.amplitude > 0,
    ghostWalls: p.wallModel === 'ghost',
    adaptive: p.timeStepping === 'adaptive',
    artificialViscosity: p.artificialViscosity > 0,
  };
}
