/**
 * The pressure solvers a step can run after the shared grid, sort and neighbour search:
 * - 'wcsph': Müller et al. 2003's weakly compressible state equation (the slides' method);
 * - 'dfsph': divergence-free SPH, Bender & Koschier 2015/2017 (src/physics/dfsph.ts);
 * - 'pbf':   position-based fluids, Macklin & Müller 2013 (src/physics/pbf.ts).
 */
export type Solver = 'wcsph' | 'dfsph' | 'pbf';
export const SOLVERS: readonly Solver[] = ['wcsph', 'dfsph', 'pbf'];
