import { spikyGradFactor } from '../kernels.ts';
import type { FluidParameters } from '../fluid-parameters.ts';
import type { PairTerm } from './pair-term.ts';

/** α c h, with the equation of state's speed of sound c = √k (DFSPH keeps k for this alone). */
function artificialViscosityScale(alpha: number, p: FluidParameters): number {
  return alpha * Math.sqrt(p.stiffness) * p.smoothingRadius;
}

/**
 * Monaghan's artificial viscosity (Monaghan 1992, eq. 4.1), between approaching particles only:
 *   a_i = −Σ_j m Π_ij ∇W_spiky(r⃗_ij),  Π_ij = −α c h (v_ij·r⃗_ij) / ((r² + 0.01h²) ρ̄_ij)  where v_ij·r⃗_ij < 0
 * (shaders/pair-terms/artificial-viscosity.wgsl). Müller's scheme computes density with poly6 but
 * the pressure force with the spiky gradient; the two do not derive from one energy, and without
 * any dissipation an inviscid flow gains energy (docs/stability.md). α ≈ 0.02 is enough to make it
 * dissipative again; 0 switches it off.
 */
export const ARTIFICIAL_VISCOSITY: PairTerm<'artificialViscosity', 'av'> = {
  id: 'artificialViscosity',
  label: 'artificial viscosity',
  color: [1.0, 0.35, 0.9],
  param: {
    key: 'av', unit: '', default: 0.02, min: 0, max: 1, step: 0.005,
    label: 'artificial viscosity α', help: "Monaghan's artificial viscosity between approaching particles; keeps the scheme from gaining energy when μ is small (0: off).",
  },
  solvers: ['wcsph', 'dfsph'],
  uniforms: { artificialViscosity: artificialViscosityScale },
  reference: (alpha, p) => {
    const alphaCH = artificialViscosityScale(alpha, p);
    return {
      addPair({ i, j, dx, dy, dz, r }, s, sum) {
        const v = s.velocity;
        const approach = (v[3 * i] - v[3 * j]) * dx + (v[3 * i + 1] - v[3 * j + 1]) * dy + (v[3 * i + 2] - v[3 * j + 2]) * dz;
        if (approach >= 0) return;
        const pi = (-alphaCH * approach) / ((r * r + 0.01 * s.kernel.h2) * 0.5 * (s.density[i] + s.density[j]));
        const f = -s.mass * pi * spikyGradFactor(r, s.kernel);
        sum[0] += f * dx; sum[1] += f * dy; sum[2] += f * dz;
      },
      scale: () => 1,
    };
  },
};
