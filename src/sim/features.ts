import { pbfSettings, solverOf, usesViscosity, type SphParameters } from '../physics/parameters.ts';
import type { Solver } from '../physics/solvers.ts';

/**
 * The terms and passes a step is built with, derived from the parameters: what a scene does not
 * use is not compiled (override constants) or not encoded at all.
 */
export interface StepFeatures {
  /** The pressure solver whose passes follow the shared grid, sort and neighbour search. */
  readonly solver: Solver;
  /** The viscosity sum (off when μ = 0, and with PBF, which applies XSPH instead). */
  readonly viscosity: boolean;
  /** The user's push. */
  readonly interaction: boolean;
  /** A moving x = min wall. */
  readonly piston: boolean;
  /** The ghost-wall density and pressure terms. */
  readonly ghostWalls: boolean;
  /** dt chosen on the GPU each step (the timestep pass reduces |v| and |a|). */
  readonly adaptive: boolean;
  /** Monaghan's artificial viscosity (off when α = 0; WCSPH and DFSPH only). */
  readonly artificialViscosity: boolean;
  /** PBF: the XSPH velocity smoothing (off when c = 0). */
  readonly xsph: boolean;
  /** PBF: the artificial pressure s_corr (off when k = 0). */
  readonly artificialPressure: boolean;
  /** PBF: the vorticity confinement (off when ε = 0). */
  readonly vorticity: boolean;
}

export function stepFeatures(p: SphParameters, interaction: boolean): StepFeatures {
  const solver = solverOf(p);
  const pbf = solver === 'pbf' ? pbfSettings(p) : undefined;
  return {
    solver,
    viscosity: usesViscosity(p) && p.viscosity > 0,
    interaction,
    piston: p.piston !== undefined && p.piston.amplitude > 0,
    ghostWalls: p.wallModel === 'ghost',
    adaptive: p.timeStepping === 'adaptive',
    artificialViscosity: solver !== 'pbf' && p.artificialViscosity > 0,
    xsph: pbf !== undefined && pbf.xsph > 0,
    artificialPressure: pbf !== undefined && pbf.artificialPressure > 0,
    vorticity: pbf !== undefined && pbf.vorticity > 0,
  };
}
