import { viscosityLaplacian } from '../kernels.ts';
import type { PairTerm } from './pair-term.ts';

/**
 * Müller et al. 2003's viscosity (eq. 14), with the velocity difference so that the pair forces
 * are equal and opposite:
 *   a_i = (μ/ρ_i) Σ_j m (v_j − v_i)/ρ_j ∇²W_visc(r_ij)
 * (shaders/pair-terms/viscosity.wgsl). PBF smooths velocities with XSPH instead.
 */
export const VISCOSITY: PairTerm<'viscosity', 'viscosity'> = {
  id: 'viscosity',
  label: 'viscosity',
  color: [0.3, 0.95, 0.4],
  param: {
    key: 'viscosity', unit: 'Pa·s', default: 0.2, min: 0, max: 1000, step: 0.01,
    label: 'viscosity μ', help: 'Dynamic viscosity (Müller et al. 2003). 0 turns the viscosity term off.',
  },
  solvers: ['wcsph', 'dfsph'],
  uniforms: { viscosity: (mu) => mu },
  reference: (mu) => ({
    addPair({ i, j, r }, s, sum) {
      const f = (s.mass / s.density[j]) * viscosityLaplacian(r, s.kernel);
      for (let a = 0; a < 3; a++) sum[a] += f * (s.velocity[3 * j + a] - s.velocity[3 * i + a]);
    },
    scale: (i, s) => mu / s.density[i],
  }),
};
