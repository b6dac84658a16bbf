/**
 * Divergence-free SPH (Bender & Koschier, "Divergence-Free Smoothed Particle Hydrodynamics",
 * SCA 2015; "Divergence-Free SPH for Incompressible and Viscous Fluids", IEEE TVCG 2017): the
 * settings both the float64 reference (src/reference/dfsph.ts) and the GPU passes
 * (src/sim/passes/dfsph-*.ts) read. The equations are written out in src/reference/dfsph.ts.
 */
import type { SolverControl } from './solver-control.ts';

export interface DfsphSettings {
  /** η: the density solve stops once the mean predicted density error is at most this (src/reference/dfsph.ts defines it). */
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

/** DFSPH's own controls (the schema shows them with solver=dfsph; src/physics/solvers.ts lists them), in per cent where they are fractions. */
export const DFSPH_CONTROLS = {
  eta: {
    unit: '%', default: 100 * DFSPH_DEFAULTS.densityTolerance, min: 0, max: 10, step: 0.001,
    label: 'density tolerance η', help: 'DFSPH: the density solve stops once the mean density error (compression; expansion too where the fluid holds a pressure) is at most this (0: always the maximum iterations). Looser is faster: at 1 % (with η_v = 10 %) the dam break runs in about half the time with its front as close to the experiment, but in a deep still column 0.1 % and more let single particles collapse (docs/solvers.md).',
  },
  etav: {
    unit: '%', default: 100 * DFSPH_DEFAULTS.divergenceTolerance, min: 0, max: 10, step: 0.01,
    label: 'divergence tolerance η_v', help: 'DFSPH: the divergence solve stops once the mean density change per step is at most this.',
  },
  maxiter: {
    integer: true, unit: '', default: DFSPH_DEFAULTS.maxIterations, min: 2, max: 1000, step: 1,
    label: 'max solver iterations', help: 'DFSPH: the most corrections either solve applies in one step.',
  },
} as const satisfies Readonly<Record<string, SolverControl>>;

export type DfsphControlValues = { readonly [K in keyof typeof DFSPH_CONTROLS]: number };

/** The settings the controls give. */
export function dfsphSettingsOf(v: DfsphControlValues): DfsphSettings {
  return { densityTolerance: v.eta / 100, divergenceTolerance: v.etav / 100, maxIterations: v.maxiter };
}

/**
 * Corrections each solve applies at least. The density solve takes two (Bender & Koschier 2017,
 * Algorithm 2: the first correction is computed from a prediction, the second checks it); the
 * divergence solve one.
 */
export const MIN_DENSITY_ITERATIONS = 2;
export const MIN_DIVERGENCE_ITERATIONS = 1;

/**
 * The solves start from these fractions of the stiffness each particle accumulated in the previous
 * step (warm start, Bender & Koschier 2017, section 4.3), and only at particles that are inside the
 * fluid now (ρ_i ≥ SURFACE_DENSITY_RATIO ρ0). The density solve's stiffness is the pressure that
 * holds the fluid up, much the same from one step to the next: all of it. The divergence solve's
 * is an impulse the previous step already applied: half. A particle that has reached the free
 * surface starts from none: the solves correct no expansion there, so a stale push would stay in
 * its velocity (measured: spray at 4× the free-fall speed of the dam break without the mask).
 */
export const WARM_START_FRACTION = { divergence: 0.5, density: 1 } as const;

/**
 * Particles whose density is below this fraction of ρ0 are at a free surface (their kernel
 * support is partly empty): the divergence solve corrects only their compression, so the liquid
 * can separate from the air, while interior particles are held to Dρ/Dt = 0 both ways.
 */
export const SURFACE_DENSITY_RATIO = 0.99;

/**
 * Relaxation ω of both solves' Jacobi steps (s_i = ω × the correction of i's own error). Both
 * correct expansion as well as compression where the fluid holds a pressure, and there the plain
 * step (ω = 1) diverges: the diagonal α' underestimates the coupling of a particle's stiffness to
 * its neighbours', and the alternating mode grows: the plain iteration's error on an imposed
 * expansion grows without bound at ω ≥ 0.8, and the hydrostatic tank blows up at ω = 0.7. Below
 * that, the larger ω the faster the smooth, tank-deep mode decays, which sets the density solve's
 * count in a deep column (docs/solvers.md: ω = 0.6 against IISPH's 0.5, Ihmsen et al. 2014,
 * takes a third fewer corrections in the 8,000-particle tank). With the Chebyshev weights below,
 * the alternating mode stays bounded while ω λmax ≤ 1 + ρ.
 */
export const JACOBI_RELAXATION = 0.6;

/**
 * The density solve's Jacobi iteration, Chebyshev-accelerated (Golub & Varga 1961; as Wang 2015
 * does for projective dynamics): the k-th correction (k = 0, 1, …) is
 *   s⁽ᵏ⁾ = ω_k · (the relaxed Jacobi correction) + (ω_k − 1) · s⁽ᵏ⁻¹⁾,
 *   ω_0 = 1,  ω_k = 2 T_k(1/ρ) / (ρ T_{k+1}(1/ρ)) for k ≥ 1,
 * the weights of the recursion ω_{k+1} = 4/(4 − ρ² ω_k) written with T_k(1/ρ) = cosh(kθ),
 * θ = acosh(1/ρ), so that each iteration computes its own from k. ρ estimates the relaxed Jacobi
 * iteration's spectral radius on what is left to remove, and that differs between solves:
 *
 * - in a flow (the dam break) most of a step's error is particle-scale — the neighbours moved —
 *   and the solves take ~10 corrections, as many at ρ = 0.95 as at 0.97 (float64, 8,000
 *   particles, the whole run: 10.56 and 10.60 corrections a step; from a snapshot at t = 0.13 s,
 *   0.98: 12.7);
 * - in a still, deep column (the 40-layer tank) the error left is the column's smooth pressure
 *   mode, which decays by ~1 − c/L² per plain iteration on a column L particles deep and wants ρ
 *   nearer 1 (20 steps from a snapshot: 52 corrections a step at 0.97; 6 steps: 32 at 0.99,
 *   18.5 at 0.997, 29 at 0.999).
 *
 * So a solve still running after CHEBYSHEV_RESTART corrections restarts its weights (ω = 1, then
 * the recursion again) at CHEBYSHEV_RHO_LATE: the tank 22.5 corrections a step, the dam break
 * 10.6 as before (restarting at 8 or 12 corrections cut the tank to 17.8–19.6 but cost the dam
 * break's long early solves more: 11.0 and 10.9). A ρ above the true radius only slows a solve
 * (the smooth mode's factor tends to ρ/(1 + √(1 − ρ²)), 0.93 at 0.997); the alternating mode
 * stays bounded while ω λmax ≤ 1 + ρ, which a larger ρ only relaxes. docs/solvers.md has the scan.
 */
export const CHEBYSHEV_RHO = 0.97;
export const CHEBYSHEV_RESTART = 16;
export const CHEBYSHEV_RHO_LATE = 0.997;

/** ω_k of the density solve's k-th correction: the schedule above. */
export function densityCorrectionWeight(iteration: number): number {
  return iteration < CHEBYSHEV_RESTART ? chebyshevWeight(iteration, CHEBYSHEV_RHO) : chebyshevWeight(iteration - CHEBYSHEV_RESTART, CHEBYSHEV_RHO_LATE);
}

/**
 * A start far denser than ρ0 needs safeguards; ordinary flows never reach them (the validation's
 * dam break steps bit for bit as without them, its tank reads the same). Measured with the float64
 * reference and on the GPU (docs/solvers.md). Two are DFSPH's own, below; the third, the cap on
 * how fast the density solve expands a particle, PBF shares (src/physics/decompression.ts).
 *
 * The Jacobi diagonal α' bounds a particle's coupling to its neighbours only while it has about
 * the rest number of them: the relaxed iteration's spectral radius grows with the neighbour count
 * n_i (each of the n_i neighbours' stiffness moves particle i, and each of theirs moves its n_i
 * neighbours), and at 8× the rest density the first density solve diverged (mean error 6·10³⁵
 * after 100 corrections, 1,575 particles). So α'_i is scaled by min(1, n_max/n_i), with
 * n_max = JACOBI_NEIGHBOUR_MARGIN × the neighbours a particle has at the rest spacing s,
 * (4π/3)(h/s)³: the row's Gershgorin bound grows with its length, and this keeps it at the rest
 * lattice's. At 8× ρ0 the solves then converge (10–75 corrections a step), where they diverged.
 */
export const JACOBI_NEIGHBOUR_MARGIN = 1.2;

/** n_max of JACOBI_NEIGHBOUR_MARGIN: the neighbour count above which α' is scaled down. */
export function jacobiNeighbourBound(smoothingRadius: number, particleSpacing: number): number {
  return JACOBI_NEIGHBOUR_MARGIN * ((4 * Math.PI) / 3) * (smoothingRadius / particleSpacing) ** 3;
}

/**
 * Above DIVERGENCE_DENSE_RATIO ρ0 the divergence solve leaves a particle alone (no correction, no
 * error): the density solve is expanding it at the rate R of src/physics/decompression.ts, and a divergence-free target would
 * take that expansion back at the start of every step — the two solves then fight, and it was the
 * divergence solve that diverged in the start at half the spacing (float64: 100 corrections and a
 * mean error of 2 % to 43 % before the speeds overflowed). Ordinary flows stay far below it: the
 * solves hold them to a fraction of a per cent (the validation tank's densest particle: 0.36 %).
 */
export const DIVERGENCE_DENSE_RATIO = 1.2;

export function chebyshevWeight(iteration: number, rho = CHEBYSHEV_RHO): number {
  if (iteration === 0 || rho <= 0) return 1;
  const theta = Math.acosh(1 / rho);
  // cosh(kθ)/cosh((k+1)θ) without overflow: e^−θ (1 + e^−2kθ) / (1 + e^−2(k+1)θ).
  const ratio = (Math.exp(-theta) * (1 + Math.exp(-2 * iteration * theta))) / (1 + Math.exp(-2 * (iteration + 1) * theta));
  return (2 * ratio) / rho;
}
