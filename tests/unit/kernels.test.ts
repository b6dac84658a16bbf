import { describe, expect, it } from 'vitest';
import {
  cubicGradFactor,
  cubicSpline,
  kernelCoefficients,
  poly6,
  spiky,
  spikyGradFactor,
  viscosityKernel,
  viscosityLaplacian,
} from '../../src/physics/kernels.ts';

const h = 0.0457; // Müller et al. 2003's water demo
const c = kernelCoefficients(h);

/** ∫_0^h 4π r² f(r) dr by composite Simpson's rule (the kernels are radial). */
function integrateOverBall(f: (r: number) => number, steps = 4000): number {
  const dr = h / steps;
  let sum = 0;
  for (let s = 0; s <= steps; s++) {
    const r = s * dr;
    const w = s === 0 || s === steps ? 1 : s % 2 === 1 ? 4 : 2;
    sum += w * 4 * Math.PI * r * r * f(r);
  }
  return (sum * dr) / 3;
}

describe('smoothing kernels', () => {
  it('each kernel integrates to 1 over its support (error ≤ 0.5 %)', () => {
    // Quadrature error of Simpson with 4000 steps is ~1e-10 for poly6/spiky; the viscosity kernel's
    // h/2r term is integrable (r² · 1/r) and converges to well under 0.5 % too.
    expect(Math.abs(integrateOverBall((r) => poly6(r * r, c)) - 1)).toBeLessThan(0.005);
    expect(Math.abs(integrateOverBall((r) => spiky(r, c)) - 1)).toBeLessThan(0.005);
    expect(Math.abs(integrateOverBall((r) => viscosityKernel(r, c)) - 1)).toBeLessThan(0.005);
    expect(Math.abs(integrateOverBall((r) => cubicSpline(r * r, c)) - 1)).toBeLessThan(0.005);
  });

  it("the cubic spline's gradient is its derivative, continuous at q = 1/2, and points from i towards j", () => {
    for (const f of [0.1, 0.3, 0.45, 0.55, 0.7, 0.9]) {
      const r = f * h;
      const d = 1e-7 * h;
      const numeric = (cubicSpline((r + d) ** 2, c) - cubicSpline((r - d) ** 2, c)) / (2 * d);
      expect(Math.abs(cubicGradFactor(r, c) * r - numeric) / Math.abs(numeric)).toBeLessThan(1e-6);
      expect(cubicGradFactor(r, c)).toBeLessThan(0);
    }
    const below = cubicGradFactor(0.5 * h * (1 - 1e-9), c), above = cubicGradFactor(0.5 * h * (1 + 1e-9), c);
    expect(Math.abs(below - above) / Math.abs(above)).toBeLessThan(1e-6);
    expect(cubicGradFactor(0, c)).toBe(0);
    expect(cubicGradFactor(h, c)).toBe(0);
    expect(cubicSpline(h * h, c)).toBe(0);
  });

  it('is zero at and beyond h', () => {
    for (const r of [h, h * 1.0001, 2 * h]) {
      expect(poly6(r * r, c)).toBe(0);
      expect(spiky(r, c)).toBe(0);
      expect(spikyGradFactor(r, c)).toBe(0);
      expect(viscosityKernel(r, c)).toBe(0);
      expect(viscosityLaplacian(r, c)).toBe(0);
    }
    // ...and positive just inside it.
    expect(poly6((0.999 * h) ** 2, c)).toBeGreaterThan(0);
    expect(viscosityLaplacian(0.999 * h, c)).toBeGreaterThan(0);
  });

  it('spiky gradient is the derivative of the spiky kernel and points from i towards j', () => {
    for (const f of [0.1, 0.3, 0.5, 0.7, 0.9]) {
      const r = f * h;
      const d = 1e-7 * h;
      const numeric = (spiky(r + d, c) - spiky(r - d, c)) / (2 * d); // dW/dr
      // ∇W(r⃗) = s·r⃗ has radial component s·r, which must equal dW/dr.
      const analytic = spikyGradFactor(r, c) * r;
      expect(Math.abs(analytic - numeric) / Math.abs(numeric)).toBeLessThan(1e-6);
      // W decreases outwards, so ∇_i W(r⃗_ij) is anti-parallel to r⃗_ij = x_i − x_j: s < 0.
      expect(spikyGradFactor(r, c)).toBeLessThan(0);
    }
  });

  it('viscosity Laplacian is the Laplacian of the viscosity kernel and positive inside the support', () => {
    for (const f of [0.2, 0.4, 0.6, 0.8, 0.95]) {
      const r = f * h;
      const d = 1e-5 * h;
      // Radial Laplacian: W'' + (2/r) W'.
      const w0 = viscosityKernel(r, c), wp = viscosityKernel(r + d, c), wm = viscosityKernel(r - d, c);
      const numeric = (wp - 2 * w0 + wm) / (d * d) + ((2 / r) * (wp - wm)) / (2 * d);
      expect(Math.abs(viscosityLaplacian(r, c) - numeric) / numeric).toBeLessThan(1e-4);
      expect(viscosityLaplacian(r, c)).toBeGreaterThan(0);
    }
  });

  it('coincident particles (r = 0) give finite values and a zero gradient', () => {
    expect(Number.isFinite(poly6(0, c))).toBe(true);
    expect(spikyGradFactor(0, c)).toBe(0);
    expect(Number.isFinite(viscosityLaplacian(0, c))).toBe(true);
  });

  it('rejects a non-positive smoothing radius', () => {
    expect(() => kernelCoefficients(0)).toThrow(/smoothing radius/);
    expect(() => kernelCoefficients(Number.NaN)).toThrow(/smoothing radius/);
  });
});

describe("Müller's symmetrised pressure force", () => {
  // A cubic lattice of spacing s at rest density (V = s³ per particle) with p = P0 + G y: the force
  //   a_i = −(1/ρ_i) Σ_j m_j (p_i + p_j)/(2ρ_j) ∇W_spiky(x_i − x_j)
  // on the centre particle, against the continuum −∇p/ρ0 = −G/ρ0 ŷ.
  const s = 0.01, rho0 = 1000, G = 5000;
  const force = (ratio: number, P0: number) => {
    const c = kernelCoefficients(ratio * s);
    const n = Math.ceil(ratio);
    let ay = 0, moment = 0;
    for (let i = -n; i <= n; i++)
      for (let j = -n; j <= n; j++)
        for (let k = -n; k <= n; k++) {
          const rij = [-i * s, -j * s, -k * s]; // x_i − x_j for the neighbour at (i, j, k) s
          const g = spikyGradFactor(Math.hypot(...rij), c);
          const pj = P0 + G * j * s;
          ay += (-(rho0 * s ** 3) * (P0 + pj)) / (2 * rho0) / rho0 * g * rij[1];
          // The lattice's discrete first moment −Σ V y_ij ∂_y W (1 in the continuum).
          moment += -(s ** 3) * rij[1] * g * rij[1];
        }
    return { ratio: ay / (-G / rho0), moment };
  };

  it('sees half the pressure gradient inside the fluid, whatever the background pressure', () => {
    for (const P0 of [0, 1e5]) {
      const { ratio, moment } = force(2, P0);
      // The p_i half sums to p_i Σ V ∇W = 0 on the symmetric lattice (to rounding of P0 · Σ terms);
      // what is left is ½ ∇p times the lattice's first moment.
      expect(ratio).toBeCloseTo(moment / 2, 9);
    }
  });

  it("the lattice's first moment at h = 2s is 4 % short of 1, at h = 1.7s 14 % (the numbers in docs/physics.md)", () => {
    expect(force(2, 0).moment).toBeCloseTo(0.956, 3);
    expect(force(1.7, 0).moment).toBeCloseTo(0.856, 3);
    expect(force(4, 0).moment).toBeCloseTo(1, 2);
  });
});

