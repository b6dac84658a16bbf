import type { SphParameters } from '../physics/parameters.ts';
import type { ParticleSample } from './metrics.ts';

/**
 * Kinetic, potential (gravity) and internal energy of a particle state [J]. The internal energy is
 * what compression stores under p = k(ρ − ρ0): per kilogram e = ∫ p/ρ² dρ ≈ k (ρ/ρ0 − 1)²/2, and
 * nothing below ρ0 when negative pressure is clamped (or always, for simplicity: tension is not
 * counted). A stable run never has more kinetic energy than the potential and internal energy it
 * has released.
 */
export function energies(s: ParticleSample, p: SphParameters, particleMass: number): { kinetic: number; potential: number; internal: number } {
  let kinetic = 0, potential = 0, internal = 0;
  const g = p.gravity;
  const m = particleMass;
  for (let i = 0; i < s.count; i++) {
    const o = s.stride * i;
    if (s.velocities) kinetic += 0.5 * m * (s.velocities[o] ** 2 + s.velocities[o + 1] ** 2 + s.velocities[o + 2] ** 2);
    potential -= m * (g[0] * s.positions[o] + g[1] * s.positions[o + 1] + g[2] * s.positions[o + 2]);
    const compression = Math.max(s.density[i] / p.restDensity - 1, 0);
    internal += 0.5 * m * p.stiffness * compression * compression;
  }
  return { kinetic, potential, internal };
}
