/**
 * Position-based fluids (Macklin & Müller, "Position Based Fluids", ACM TOG 32(4), 2013): the
 * settings and constants both the float64 reference (src/reference/pbf.ts) and the GPU passes
 * (src/sim/passes/pbf-*.ts) read. The step's equations are written out in src/reference/pbf.ts.
 */
import { kernelCoefficients, poly6, spikyGradFactor } from './kernels.ts';

export interface PbfSettings {
  /** Constraint iterations per step (each: the multipliers λ, then the position corrections). */
  readonly iterations: number;
  /**
   * ε of λ_i = −C_i / (Σ_k |∇_k C_i|² + ε) (the paper's constraint-force mixing), as a fraction
   * of the denominator of a particle in the rest lattice (restDenominator): the paper's ε is in
   * its scenes' units, this one is the same softening at any spacing.
   */
  readonly relaxation: number;
  /** k of the artificial pressure s_corr = −k (W(r)/W(Δq))ⁿ (0: off, the term is not compiled). */
  readonly artificialPressure: number;
  /** c of the XSPH velocity smoothing v_i += c Σ_j (m/ρ_j)(v_j − v_i) W_ij (0: off). */
  readonly xsph: number;
}

/**
 * The paper's values: k = 0.1, n = 4, |Δq| = 0.2 h for the artificial pressure (it gives
 * |Δq| = 0.1 … 0.3 h), c = 0.01 for XSPH. The paper leaves ε and the iteration count to the user:
 * 4 iterations, within the few its real-time scenes run with; ε = a full neighbourhood's term,
 * which halves λ inside the fluid and bounds it where a particle has few neighbours: a still
 * column (float64, 1,000 particles, dt = 2 ms) held a mean density error of 0.5–0.6 % at
 * ε = 0.5–1, jittered at 0.3 (rms speed 9 cm/s) and blew up at 0.01 (docs/solvers.md).
 */
export const PBF_DEFAULTS: PbfSettings = { iterations: 4, relaxation: 1, artificialPressure: 0.1, xsph: 0.01 };

/** n of s_corr = −k (W(r)/W(Δq))ⁿ (Macklin & Müller 2013, eq. 13). */
export const ARTIFICIAL_PRESSURE_EXPONENT = 4;
/** |Δq| / h of s_corr. */
export const ARTIFICIAL_PRESSURE_DISTANCE = 0.2;

/**
 * The CFL guard of PBF's step: dt ≤ PBF_CFL_FACTOR h/|v|max (and the `dt` parameter). The
 * neighbours are found at the predicted positions, so the constraint sees where the particles
 * are going; what breaks with longer steps is that a particle crosses more than its kernel's
 * support in one step, past neighbours it never met.
 */
export const PBF_CFL_FACTOR = 0.4;

/**
 * Σ_j |(m/ρ0) ∇W_spiky(x_i − x_j)|² over a particle's neighbours in the rest lattice of spacing s
 * (|∇_i C_i|² is zero there by symmetry): the denominator of λ for a particle with a full
 * neighbourhood [1/m²]. ε and the artificial pressure are scaled by it: s_corr is then λ of a
 * full neighbourhood's constraint violation of k (W/W(Δq))ⁿ.
 */
export function restDenominator(spacing: number, h: number, particleMass: number, restDensity: number): number {
  const c = kernelCoefficients(h);
  const n = Math.ceil(h / spacing);
  let sum = 0;
  for (let i = -n; i <= n; i++)
    for (let j = -n; j <= n; j++)
      for (let k = -n; k <= n; k++) {
        const r = Math.hypot(i, j, k) * spacing;
        if (r === 0 || r >= h) continue;
        const g = (particleMass / restDensity) * spikyGradFactor(r, c) * r;
        sum += g * g;
      }
  return sum;
}

/** What the PBF passes and the reference use, computed once from the parameters. */
export interface PbfConstants {
  /** ε of λ [1/m²]. */
  readonly epsilon: number;
  /** k / D_rest: s_corr's scale in λ's units [m²]. */
  readonly artificialPressureScale: number;
  /** 1 / W_poly6(Δq) [m³]. */
  readonly inverseKernelAtDeltaQ: number;
}

export function pbfConstants(settings: PbfSettings, spacing: number, h: number, particleMass: number, restDensity: number): PbfConstants {
  const rest = restDenominator(spacing, h, particleMass, restDensity);
  const dq = ARTIFICIAL_PRESSURE_DISTANCE * h;
  return {
    epsilon: settings.relaxation * rest,
    artificialPressureScale: settings.artificialPressure / rest,
    inverseKernelAtDeltaQ: 1 / poly6(dq * dq, kernelCoefficients(h)),
  };
}
