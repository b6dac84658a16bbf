/**
 * Position-based fluids (Macklin & Müller, "Position Based Fluids", ACM TOG 32(4), 2013): the
 * settings and constants both the float64 reference (src/reference/pbf.ts) and the GPU passes
 * (src/sim/passes/pbf-*.ts) read. The step's equations are written out in src/reference/pbf.ts.
 */
import { kernelCoefficients, poly6, spikyGradFactor } from './kernels.ts';
import type { SolverControl } from './solver-control.ts';

export interface PbfSettings {
  /** Constraint iterations per step (each: the multipliers λ, then the position corrections). */
  readonly iterations: number;
  /**
   * ε of λ_i = −C_i / (Σ_k |∇_k C_i|² + ε) (the paper's constraint-force mixing), as a fraction
   * of the denominator of a particle in the rest lattice (restDenominator): the paper's ε is in
   * its scenes' units, this one is the same softening at any spacing.
   */
  readonly relaxation: number;
  /** k of the artificial pressure s_corr = −k (W(r)/W(Δq))ⁿ (0: off, the term is not compiled; the paper's 0.1). */
  readonly artificialPressure: number;
  /** c of the XSPH velocity smoothing v_i += c Σ_j (m/ρ_j)(v_j − v_i) W_ij (0: off). */
  readonly xsph: number;
  /** ε of the vorticity confinement a_i = ε (N_i × ω_i) [m/s] (the paper's eq. 16; 0: off, its passes are not encoded). */
  readonly vorticity: number;
}

/**
 * The default ε of the vorticity confinement [m/s]. The paper gives none in physical units. The
 * dam break at 8,000 particles (RMS Z against Martin & Moyce, 4 iterations): 0.080 without,
 * 0.077 at 0.02, 0.061 at 0.1, 0.056 at 0.2, 0.108 at 0.5 (the front then overshoots); the still
 * tank reads the same at 0.1 (docs/solvers.md). Chosen on that case, so the dam break calibrates
 * it rather than validates it; 0.1 rather than the best 0.2, below where it overshoots.
 */
export const VORTICITY_CONFINEMENT = 0.1;

/**
 * The paper's c = 0.01 for XSPH and, where the artificial pressure is switched on, its n = 4 and
 * |Δq| = 0.2 h (it gives 0.1 … 0.3 h); k = 0 by default, not the paper's 0.1: the constraint here
 * is one-sided (src/reference/pbf.ts), so there is no tensile instability for s_corr to counter,
 * and it only pushes particles apart. The paper leaves ε and the iteration count to the user:
 * 4 iterations, within the few its real-time scenes run with; ε = a full neighbourhood's term,
 * which halves λ inside the fluid and bounds it where a particle has few neighbours (a still
 * column, float64, 1,000 particles, dt = 2 ms: rms speed 3.6 cm/s at ε = 1, 5 cm/s at 0.1; with
 * the two-sided constraint 0.3 jittered at 9 cm/s and 0.01 blew up; docs/solvers.md).
 */
export const PBF_DEFAULTS: PbfSettings = { iterations: 4, relaxation: 1, artificialPressure: 0, xsph: 0.01, vorticity: VORTICITY_CONFINEMENT };

/** PBF's own controls (the schema shows them with solver=pbf; src/physics/solvers.ts lists them). */
export const PBF_CONTROLS = {
  pbfiter: {
    integer: true, unit: '', default: PBF_DEFAULTS.iterations, min: 1, max: 100, step: 1,
    label: 'PBF iterations', help: 'PBF: density-constraint iterations per step (each: the multipliers λ, then the position corrections).',
  },
  pbfeps: {
    unit: '', default: PBF_DEFAULTS.relaxation, min: 1e-6, max: 100, step: 0.001,
    label: 'PBF relaxation ε', help: 'PBF: the constraint-force mixing ε of λ = −C/(Σ|∇C|² + ε), as a fraction of a full neighbourhood\'s Σ|∇C|² (larger: softer, slower to reach ρ0).',
  },
  scorr: {
    unit: '', default: PBF_DEFAULTS.artificialPressure, min: 0, max: 10, step: 0.01,
    label: 'PBF artificial pressure k', help: 'PBF: k of Macklin & Müller\'s tensile-instability term s_corr = −k (W(r)/W(0.2h))⁴, which pushes close particles apart (the paper: 0.1; 0: off — the constraint here only corrects compression, so nothing pulls particles together).',
  },
  xsph: {
    unit: '', default: PBF_DEFAULTS.xsph, min: 0, max: 1, step: 0.001,
    label: 'PBF XSPH c', help: 'PBF: the XSPH velocity smoothing v_i += c Σ_j (m/ρ_j)(v_j − v_i) W_ij, PBF\'s viscosity (0: off).',
  },
  vorticity: {
    unit: 'm/s', default: PBF_DEFAULTS.vorticity, min: 0, max: 10, step: 0.001,
    label: 'PBF vorticity confinement ε', help: 'PBF: a_i = ε (N × ω), which gives back the rotation the position projection and XSPH damp (Macklin & Müller 2013, eq. 16; 0: off).',
  },
} as const satisfies Readonly<Record<string, SolverControl>>;

export type PbfControlValues = { readonly [K in keyof typeof PBF_CONTROLS]: number };

/** The settings the controls give. */
export function pbfSettingsOf(v: PbfControlValues): PbfSettings {
  return { iterations: v.pbfiter, relaxation: v.pbfeps, artificialPressure: v.scorr, xsph: v.xsph, vorticity: v.vorticity };
}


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
 * λf of PBF's step, dt ≤ λf √(h/|a|max) with the external accelerations (gravity, the push). The
 * constraint iterations hold a column up only as far as they reach into it: like a weakly
 * compressible fluid whose stiffness grows with the iterations and 1/dt², a still column settles
 * compressed by about g H dt²/(K h²) (K iterations) and its mean density error grows as dt². The
 * 8,000-particle tank (h = 5.6 mm): 1.3 % at dt = 1 ms, 5.1 % at 2 ms, boiling at 8.3 ms
 * (1/120 s) until it blew up; λf = 0.08 keeps it at ~1.9 ms there (docs/solvers.md). The flow's
 * CFL limit alone does not: a still fluid has no speed.
 */
export const PBF_FORCE_FACTOR = 0.08;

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
