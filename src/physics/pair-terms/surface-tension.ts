import type { KernelCoefficients } from '../kernels.ts';
import type { PairTerm } from './pair-term.ts';

/**
 * Akinci et al. 2013's cohesion kernel (Versatile Surface Tension and Adhesion for SPH Fluids,
 * eq. 2), in terms of q = r/h: C(r) = 32/(π h³) c(q),
 *   c(q) = (1 − q)³ q³             for 1/2 < q ≤ 1   (attraction)
 *        = 2(1 − q)³ q³ − 1/64     for 0 < q ≤ 1/2   (repulsion at short range)
 */
export function cohesionShape(q: number): number {
  if (q <= 0 || q > 1) return 0;
  const cubes = (1 - q) ** 3 * q ** 3;
  return q > 0.5 ? cubes : 2 * cubes - 1 / 64;
}

function cohesionFactor(k: KernelCoefficients): number {
  return 32 / (Math.PI * k.h ** 3);
}

/**
 * Surface tension as Akinci et al. 2013's cohesion between particle pairs (eq. 1 and the
 * symmetric correction K_ij of eq. 3; the paper's curvature term, which needs the surface normals
 * of a pass of their own, is not included):
 *   a_i = −γ Σ_j m K_ij C(r_ij) r⃗_ij/r_ij,   K_ij = 2ρ0/(ρ_i + ρ_j)
 * (shaders/pair-terms/surface-tension.wgsl). Inside the fluid the pulls cancel; at the surface they
 * pull particles inwards, so a free blob rounds up. K_ij strengthens the pull where a particle misses
 * neighbours (its density is low), which keeps the surface from clumping (the paper's reason for it).
 */
export const SURFACE_TENSION: PairTerm<'surfaceTension', 'tension'> = {
  id: 'surfaceTension',
  label: 'surface tension',
  color: [1.0, 0.62, 0.15],
  param: {
    key: 'tension', unit: 'm⁴/(kg·s²)', default: 0, min: 0, max: 10, step: 0.01,
    label: 'surface tension γ',
    help: 'Akinci et al. 2013\'s cohesion between particles: pulls the surface inwards, so blobs round up and splashes hold together (0: off; WCSPH and DFSPH).',
  },
  solvers: ['wcsph', 'dfsph'],
  uniforms: { surfaceTension: (gamma, _p, c) => gamma * cohesionFactor(c.kernel) },
  reference: (gamma, p) => ({
    addPair({ i, j, dx, dy, dz, r }, s, sum) {
      if (r === 0) return;
      const correction = (2 * p.restDensity) / (s.density[i] + s.density[j]);
      const f = (-s.mass * correction * cohesionFactor(s.kernel) * cohesionShape(r / s.kernel.h)) / r;
      sum[0] += f * dx; sum[1] += f * dy; sum[2] += f * dz;
    },
    scale: () => gamma,
  }),
};
