import { pairTermActive, pbfSettings, solverOf, type SphParameters } from '../physics/parameters.ts';
import { PAIR_TERMS, type PairTermId } from '../physics/pair-terms/index.ts';
import type { Solver } from '../physics/solvers.ts';

/**
 * The terms and passes a step is built with, derived from the parameters: what a scene does not
 * use is not compiled (override constants) or not encoded at all.
 */
export interface StepFeatures {
  /** The pressure solver whose passes follow the shared grid, sort and neighbour search. */
  readonly solver: Solver;
  /** Each pair term (src/physics/pair-terms): on where its solver adds it and its coefficient is not 0. */
  readonly pairTerms: Readonly<Record<PairTermId, boolean>>;
  /** The user's push. */
  readonly interaction: boolean;
  /** A moving x = min wall. */
  readonly piston: boolean;
  /** The ghost-wall density and pressure terms. */
  readonly ghostWalls: boolean;
  /** dt chosen on the GPU each step (the timestep pass reduces |v| and |a|). */
  readonly adaptive: boolean;
  /** PBF: the XSPH velocity smoothing (off when c = 0). */
  readonly xsph: boolean;
  /** PBF: the artificial pressure s_corr (off when k = 0). */
  readonly artificialPressure: boolean;
  /** PBF: the vorticity confinement (off when ε = 0). */
  readonly vorticity: boolean;
  /** Bodies in the water (src/sim/boundaries/bodies.ts): their boundary terms, contact and passes. */
  readonly bodies: boolean;
}

export function stepFeatures(p: SphParameters, interaction: boolean): StepFeatures {
  const solver = solverOf(p);
  const pbf = solver === 'pbf' ? pbfSettings(p) : undefined;
  return {
    solver,
    pairTerms: pairTermsActive(p),
    interaction,
    piston: p.piston !== undefined && p.piston.amplitude > 0,
    ghostWalls: p.wallModel === 'ghost',
    adaptive: p.timeStepping === 'adaptive',
    xsph: pbf !== undefined && pbf.xsph > 0,
    artificialPressure: pbf !== undefined && pbf.artificialPressure > 0,
    vorticity: pbf !== undefined && pbf.vorticity > 0,
    bodies: (p.bodies?.length ?? 0) > 0,
  };
}

function pairTermsActive(p: SphParameters): Record<PairTermId, boolean> {
  const on = {} as Record<PairTermId, boolean>;
  for (const term of PAIR_TERMS) on[term.id] = pairTermActive(term, p);
  return on;
}

/** Every term and pass the solver has, whatever the parameters (a step built without pruning). */
export function everyFeature(derived: StepFeatures): StepFeatures {
  const pairTerms = {} as Record<PairTermId, boolean>;
  for (const term of PAIR_TERMS) pairTerms[term.id] = true;
  return { ...derived, pairTerms, interaction: true, piston: true, ghostWalls: true, xsph: true, artificialPressure: true, vorticity: true };
}
