import { ForcesPass } from '../passes/forces.ts';
import type { GpuSolver, GpuSolverPlugin, SolverContext } from './gpu-solver.ts';

/**
 * Müller et al. 2003's weakly compressible SPH, as in the slides: the force pass after the shared
 * front half (pressure from the state equation p = p0 + k(ρ − ρ0), the pair terms, gravity, the
 * push, integration and the walls). No buffers or uniforms of its own; its float64 twin is
 * src/reference/sph.ts (referenceStep).
 */
export const WCSPH_SOLVER: GpuSolverPlugin = {
  id: 'wcsph',
  create(context: SolverContext): GpuSolver {
    return {
      id: 'wcsph',
      buffers: undefined,
      pressure: undefined,
      // p/(2ρ) in w of the density pass's packed velocities.
      bodyPressure: (particles) => particles.packedVelocities,
      createStages: async (features) => ({ before: [], after: [await ForcesPass.create(context.device, features, context.cellsPerH)] }),
      write: () => undefined,
      observe: () => undefined,
      restart: () => undefined,
      destroy: () => undefined,
    };
  },
};
