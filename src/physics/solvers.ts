import { DFSPH_CONTROLS, type DfsphControlValues } from './dfsph.ts';
import { PBF_CONTROLS, type PbfControlValues } from './pbf.ts';
import type { SolverControl } from './solver-control.ts';

/**
 * The pressure solvers a step can run after the shared grid, sort and neighbour search:
 * - 'wcsph': Müller et al. 2003's weakly compressible state equation (the slides' method);
 * - 'dfsph': divergence-free SPH, Bender & Koschier 2015/2017 (src/physics/dfsph.ts);
 * - 'pbf':   position-based fluids, Macklin & Müller 2013 (src/physics/pbf.ts).
 */
export type Solver = 'wcsph' | 'dfsph' | 'pbf';
export const SOLVERS: readonly Solver[] = ['wcsph', 'dfsph', 'pbf'];

/**
 * Each solver's own controls, by solver: its module states them (their key, range, default and
 * help) and maps their values to its settings (dfsphSettingsOf, pbfSettingsOf). WCSPH has none
 * of its own: its stiffness, rest pressure and clamp are the fluid's (DFSPH's artificial viscosity
 * reads k too).
 */
export const SOLVER_CONTROLS: { readonly [S in Solver]: Readonly<Record<string, SolverControl>> } = { wcsph: {}, dfsph: DFSPH_CONTROLS, pbf: PBF_CONTROLS };

/** One value per solver control, by its key: the part of the schema's values the solvers own. */
export type SolverControlValues = DfsphControlValues & PbfControlValues;
export type SolverControlKey = keyof SolverControlValues;

/** The solver whose control `key` is, if it is one. */
export function solverOfControl(key: string): Solver | undefined {
  return SOLVERS.find((solver) => key in SOLVER_CONTROLS[solver]);
}
