// Monaghan's artificial viscosity (Monaghan 1992, eq. 4.1; src/physics/pair-terms/artificial-viscosity.ts),
// between approaching particles only:
//   a_i = −Σ_j m Π_ij ∇W_spiky(r⃗_ij),  Π_ij = −α c h (v_ij·r⃗_ij) / ((r² + 0.01h²) ρ̄_ij)
// with pairTerms.artificialViscosity = α c h.

fn artificialViscosityPair(me: Particle, pair: Pair) -> vec3f {
  let approach = dot(me.v - pair.vj, pair.d);
  if (approach >= 0.0) { return vec3f(0.0); }
  let rhoMean = 0.5 * (me.rho + 1.0 / pair.invRhoJ);
  let pi = -pairTerms.artificialViscosity * approach / ((pair.r2 + 0.01 * params.h2) * rhoMean);
  return -(pi * pair.gradFactor) * pair.d;
}

fn artificialViscosityAcceleration(me: Particle, sum: vec3f) -> vec3f {
  return params.mass * sum;
}
