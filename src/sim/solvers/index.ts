import type { Solver } from '../../physics/solvers.ts';
import { DFSPH_SOLVER } from './dfsph.ts';
import type { GpuSolverPlugin } from './gpu-solver.ts';
import { PBF_SOLVER } from './pbf.ts';
import { WCSPH_SOLVER } from './wcsph.ts';

/**
 * The pressure solvers' GPU plug-ins, by id (a solver of src/physics/solvers.ts without one does not
 * type-check). A new solver is its plug-in module here (./gpu-solver.ts says what it declares), its
 * passes and WGSL, its float64 twin in src/reference, and its id in src/physics/solvers.ts.
 */
export const GPU_SOLVERS: Readonly<Record<Solver, GpuSolverPlugin>> = {
  wcsph: WCSPH_SOLVER,
  dfsph: DFSPH_SOLVER,
  pbf: PBF_SOLVER,
};

export type { GpuSolver, GpuSolverPlugin, SolverContext, SolverStages } from './gpu-solver.ts';
