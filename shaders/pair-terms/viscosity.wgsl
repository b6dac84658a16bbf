// Müller et al. 2003's viscosity (eq. 14; src/physics/pair-terms/viscosity.ts):
//   a_i = (μ/ρ_i) Σ_j m (v_j − v_i)/ρ_j ∇²W_visc(r_ij),  ∇²W_visc = viscLaplacianScaled · (1 − q)
// The velocity difference makes the pair forces equal and opposite.

fn viscosityPair(me: Particle, pair: Pair) -> vec3f {
  return (pair.vj - me.v) * (params.viscLaplacianScaled * pair.w * pair.invRhoJ);
}

fn viscosityAcceleration(me: Particle, sum: vec3f) -> vec3f {
  return (params.mass / me.rho) * pairTerms.viscosity * sum;
}
