/**
 * Divergence-free SPH (Bender & Koschier, "Divergence-Free Smoothed Particle Hydrodynamics",
 * SCA 2015; "Divergence-Free SPH for Incompressible and Viscous Fluids", IEEE TVCG 2017): the
 * settings both the float64 reference (src/reference/dfsph.ts) and the GPU passes
 * (src/sim/passes/dfsph-*.ts) read. The equations are written out in src/reference/dfsph.ts.
 */

/** Which pressure solver a step runs after the shared grid, sort and neighbour search. */
export type Solver = 'wcsph' | 'dfsph';
export const SOLVERS: readonly Solver[] = ['wcsph', 'dfsph'];

export interface DfsphSettings {
  /** η: the density solve stops once the mean predicted compression max(ρ* − ρ0, 0)/ρ0 is at most this. */
  readonly densityTolerance: number;
  /** η_v: the divergence solve stops once the mean |Dρ/Dt| dt/ρ0 (density change per step) is at most this. */
  readonly divergenceTolerance: number;
  /** The most corrections either solve applies in one step. */
  readonly maxIterations: number;
}

/**
 * The papers' defaults (Bender & Koschier 2017, section 6): mean density error 0.01 %, divergence
 * error 0.1 % per step, at most 100 iterations.
 */
export const DFSPH_DEFAULTS: DfsphSettings = { densityTolerance: 1e-4, divergenceTolerance: 1e-3, maxIterations: 100 };

/**
 * Corrections each solve applies at least. The density solve takes two (Bender & Koschier 2017,
 * Algorithm 2: the first correction is computed from a prediction, the second checks it); the
 * divergence solve one.
 */
export const MIN_DENSITY_ITERATIONS = 2;
export const MIN_DIVERGENCE_ITERATIONS = 1;

/**
 * The solves start from this fraction of the stiffness each particle accumulated in the previous
 * step (warm start, Bender & Koschier 2017, section 4.3). Less than 1 because the flow changes
 * between steps: the whole previous correction overshoots where the compression is easing off,
 * and the solve has to take it back; half of it still saves most of the iterations.
 */
export const WARM_START_FRACTION = 1;

/**
 * Particles whose density is below this fraction of ρ0 are at a free surface (their kernel
 * support is partly empty): the divergence solve corrects only their compression, so the liquid
 * can separate from the air, while interior particles are held to Dρ/Dt = 0 both ways.
 */
export const SURFACE_DENSITY_RATIO = 0.99;

/**
 * Relaxation ω of the divergence solve's Jacobi step, s_i = ω Dρ_i/Dt α'_i. Inside the fluid that
 * solve corrects expansion as well as compression, and there the plain step (ω = 1) diverges: the
 * diagonal α' underestimates the coupling of a particle's stiffness to its neighbours', and the
 * alternating mode grows (measured on a closed tank: an imposed expansion's error halves in two
 * iterations, then grows without bound at ω ≥ 0.8). ω = 0.5, the relaxed Jacobi of IISPH (Ihmsen et
 * al. 2014), converges. The density solve corrects compression only and keeps ω = 1, as in the paper.
 */
export const DIVERGENCE_RELAXATION = 0.5;
