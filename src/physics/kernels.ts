/**
 * SPH smoothing kernels of Müller, Charypar & Gross 2003 ("Particle-Based Fluid Simulation for
 * Interactive Applications"), as used by Harada et al. 2007. All have support radius h and are
 * normalised so that ∫ W dV = 1 over the ball |r| < h.
 *
 *   poly6       W(r)    = 315 / (64 π h⁹) · (h² − r²)³            density
 *   spiky       W(r)    = 15 / (π h⁶) · (h − r)³
 *               ∇W(r)   = −45 / (π h⁶) · (h − r)² · r/|r|          pressure force
 *   viscosity   W(r)    = 15 / (2π h³) · (−r³/2h³ + r²/h² + h/2r − 1)
 *               ∇²W(r)  = 45 / (π h⁶) · (h − r)                   viscosity force
 *
 * DFSPH (src/physics/dfsph.ts) uses one kernel for both the density and its gradient, the cubic
 * spline of Monaghan & Lattanzio 1985 as Bender & Koschier 2015 do, with support h (q = r/h):
 *   cubic       W(r)    = 8 / (π h³) · (6q³ − 6q² + 1)   for q ≤ 1/2,   8 / (π h³) · 2(1 − q)³   for q ≤ 1
 *               ∇W(r)   = 48 / (π h⁴) · (3q² − 2q) r̂      for q ≤ 1/2,   −48 / (π h⁴) · (1 − q)² r̂ for q ≤ 1
 * An implicit pressure solve predicts the density change from the gradient of the kernel that
 * sums the density; Müller's pair (poly6 density, spiky gradient) would let it zero a quantity
 * 10 % off the density's actual rate on a lattice at h = 2s.
 *
 * The seed slides print the spiky gradient with (h − r)³ and without the minus sign; the correct
 * derivative of the spiky kernel is the one above (tests/unit/kernels.test.ts checks it against a
 * numerical derivative).
 *
 * These float64 functions are the ground truth; shaders/common.wgsl implements the same formulas in
 * float32 with the coefficients computed here (see KernelCoefficients).
 */

/** The kernels' constant factors, computed once from h (on the CPU) and uploaded to the GPU. */
export interface KernelCoefficients {
  /** Support radius h [m]. */
  readonly h: number;
  /** h² [m²]. */
  readonly h2: number;
  /** 315 / (64 π h⁹) [1/m⁹]. */
  readonly poly6: number;
  /** −45 / (π h⁶): the spiky gradient's factor [1/m⁶]. */
  readonly spikyGrad: number;
  /** 45 / (π h⁶): the viscosity Laplacian's factor [1/m⁶]. */
  readonly viscLaplacian: number;
  /** 8 / (π h³): the cubic spline's factor [1/m³]. */
  readonly cubic: number;
}

export function kernelCoefficients(h: number): KernelCoefficients {
  if (!(h > 0) || !Number.isFinite(h)) throw new RangeError(`smoothing radius h must be a positive number, got ${h}`);
  const h3 = h * h * h;
  const h6 = h3 * h3;
  const h9 = h6 * h3;
  return {
    h,
    h2: h * h,
    poly6: 315 / (64 * Math.PI * h9),
    spikyGrad: -45 / (Math.PI * h6),
    viscLaplacian: 45 / (Math.PI * h6),
    cubic: 8 / (Math.PI * h3),
  };
}

/** Poly6 kernel from the squared distance r² (no square root needed: that is why it is used for density). */
export function poly6(r2: number, c: KernelCoefficients): number {
  if (r2 >= c.h2) return 0;
  const d = c.h2 - r2;
  return c.poly6 * d * d * d;
}

/** Spiky kernel value (used only to check normalisation and the gradient). */
export function spiky(r: number, c: KernelCoefficients): number {
  if (r >= c.h) return 0;
  const d = c.h - r;
  return (15 / (Math.PI * c.h ** 6)) * d * d * d;
}

/**
 * Scalar s with ∇W_spiky(r⃗) = s · r⃗, for r = |r⃗|. Zero for r ≥ h, and zero at r = 0 where the
 * direction is undefined (coincident particles must not produce NaN; the gradient of a symmetric
 * kernel at its centre is zero by symmetry anyway).
 */
export function spikyGradFactor(r: number, c: KernelCoefficients): number {
  if (r >= c.h || r <= 0) return 0;
  const d = c.h - r;
  return (c.spikyGrad * d * d) / r;
}

/** Viscosity kernel value (used only to check normalisation and the Laplacian). */
export function viscosityKernel(r: number, c: KernelCoefficients): number {
  if (r >= c.h || r <= 0) return 0;
  const h = c.h;
  return (15 / (2 * Math.PI * h ** 3)) * ((-r * r * r) / (2 * h ** 3) + (r * r) / (h * h) + h / (2 * r) - 1);
}

/** ∇²W_viscosity(r): positive inside the support, so viscosity pulls velocities together. */
export function viscosityLaplacian(r: number, c: KernelCoefficients): number {
  if (r >= c.h) return 0;
  return c.viscLaplacian * (c.h - r);
}

/** Cubic spline kernel value from the squared distance r². */
export function cubicSpline(r2: number, c: KernelCoefficients): number {
  if (r2 >= c.h2) return 0;
  const q = Math.sqrt(r2) / c.h;
  return q <= 0.5 ? c.cubic * (6 * q * q * q - 6 * q * q + 1) : c.cubic * 2 * (1 - q) ** 3;
}

/** Scalar s with ∇W_cubic(r⃗) = s · r⃗ (zero for r ≥ h and at r = 0, as spikyGradFactor). */
export function cubicGradFactor(r: number, c: KernelCoefficients): number {
  if (r >= c.h || r <= 0) return 0;
  const q = r / c.h;
  const derivative = q <= 0.5 ? (6 * c.cubic * (3 * q * q - 2 * q)) / c.h : (-6 * c.cubic * (1 - q) * (1 - q)) / c.h;
  return derivative / r;
}

/**
 * The kernels a solver sums the density with and takes the pressure gradient of: Müller's pair for
 * WCSPH (poly6 needs no square root, spiky keeps its gradient finite as particles close in), one
 * cubic spline for DFSPH (see above).
 */
export interface KernelPair {
  readonly name: 'poly6/spiky' | 'cubic';
  /** W(r) from r². */
  readonly density: (r2: number, c: KernelCoefficients) => number;
  /** s with ∇W(r⃗) = s r⃗, from r. */
  readonly gradient: (r: number, c: KernelCoefficients) => number;
}

export const MULLER_KERNELS: KernelPair = { name: 'poly6/spiky', density: poly6, gradient: spikyGradFactor };
export const CUBIC_KERNELS: KernelPair = { name: 'cubic', density: cubicSpline, gradient: cubicGradFactor };
