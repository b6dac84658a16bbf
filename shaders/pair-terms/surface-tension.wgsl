// Surface tension as Akinci et al. 2013's cohesion (eq. 1–3; src/physics/pair-terms/surface-tension.ts):
//   a_i = −γ Σ_j m K_ij C(r) r⃗/r,   K_ij = 2ρ0/(ρ_i + ρ_j),
//   C(r) = 32/(π h³) c(q),  c(q) = (1 − q)³q³ for q > 1/2,  2(1 − q)³q³ − 1/64 for 0 < q ≤ 1/2
// with pairTerms.surfaceTension = γ · 32/(π h³).

fn cohesionShape(q: f32) -> f32 {
  let cubes = pow(1.0 - q, 3.0) * q * q * q;
  return select(2.0 * cubes - 1.0 / 64.0, cubes, q > 0.5);
}

fn surfaceTensionPair(me: Particle, pair: Pair) -> vec3f {
  let q = 1.0 - pair.w;  // r/h
  let correction = 2.0 * params.restDensity / (me.rho + 1.0 / pair.invRhoJ);
  // invR = 0 at r = 0: the particle itself pulls on nothing.
  return -(correction * cohesionShape(q) * pair.invR) * pair.d;
}

fn surfaceTensionAcceleration(me: Particle, sum: vec3f) -> vec3f {
  return (params.mass * pairTerms.surfaceTension) * sum;
}
