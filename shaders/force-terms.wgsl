// The accelerations of the slides' step 3.0, one particle at a time (and src/reference/sph.ts):
//   a_i = −(1/ρ_i) Σ_j m (p_i + p_j)/(2ρ_j) ∇W_spiky(r⃗_ij)   pressure (symmetrised)
//       + Σ over the pair terms of s_i Σ_j f(i, j)           viscosity, artificial viscosity, …
//       + g  (+ the user's push)
// from the sorted state the density pass packed. Each pair term is its own file (shaders/pair-terms,
// compiled before this one with the code that joins them, src/sim/pair-terms.ts). Shared by the force
// pass (forces.wgsl), which integrates them, and the inspector (inspect.wgsl), which reports them for
// one particle: one formula, so what the inspector shows is what the step used.
//
// Terms a scene does not use are compiled out (override constants), not multiplied by zero.
// DFSPH compiles it without PRESSURE: its pressure comes from the solves.

override INTERACTION: bool = false;
override PISTON: bool = false;
override GHOST_WALLS: bool = false;
override PRESSURE: bool = true;
override BODIES: bool = false;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> packedPositions: array<vec4f>;   // sorted (x, 1/ρ)
@group(0) @binding(2) var<storage, read> packedVelocities: array<vec4f>;  // sorted (v, p/(2ρ))
@group(0) @binding(3) var<storage, read> cellStart: array<u32>;
@group(0) @binding(6) var<storage, read_write> state: StepState;
@group(0) @binding(7) var<storage, read> neighbourList: array<u32>;

// Particle i's own values the pair terms use.
struct Particle {
  x: vec3f,
  v: vec3f,
  rho: f32,
  halfP: f32,
}

// What every pair term reads of a neighbour j within h (r⃗ = x_i − x_j).
struct Pair {
  d: vec3f,           // r⃗
  r2: f32,            // r²
  invR: f32,          // 1/r (0 at r = 0)
  w: f32,             // 1 − r/h
  gradFactor: f32,    // ∇W_spiky(r⃗) = gradFactor · r⃗
  invRhoJ: f32,       // 1/ρ_j
  vj: vec3f,
}

// The pair sums of one particle's neighbours (see the formulas above).
struct PairSums {
  pressure: vec3f,
  terms: PairTermVectors,
}

fn addPair(sums: ptr<function, PairSums>, me: Particle, j: u32) {
  let pj = packedPositions[j];
  let d = me.x - pj.xyz;
  let r2 = dot(d, d);
  if (r2 >= params.h2) { return; }
  // 1/r and r from one inverse square root; coincident particles (r = 0) get no pressure force
  // (the gradient of a symmetric kernel at its centre is zero), never a NaN.
  let invR = select(0.0, inverseSqrt(r2), r2 > 0.0);
  let w = 1.0 - r2 * invR * params.invH;
  let vj = packedVelocities[j];
  // ∇W = spikyGradScaled (1 − q)² r⃗/r;  (p_i + p_j)/(2ρ_j) = p_i/2 · (1/ρ_j) + p_j/(2ρ_j).
  let pair = Pair(d, r2, invR, w, params.spikyGradScaled * w * w * invR, pj.w, vj.xyz);
  if (PRESSURE) {
    (*sums).pressure -= ((me.halfP * pair.invRhoJ + vj.w) * pair.gradFactor) * d;
  }
  addPairTerms(&(*sums).terms, me, pair);
}

// The bodies' boundary particles b (Akinci et al. 2012, eq. 10 and 11, body-loop.wgsl), each the
// mass Ψ_b = ρ0 V_b of fluid at rest, in the fluid's own symmetrised pair with ρ_b = ρ_i:
//   pressure  a_i −= Σ_b Ψ_b (p_i + p_b)/(2ρ_i²) ∇W_spiky(x_i − x_b)
//   friction  a_i += (μ/ρ_i) Σ_b V_b (v_b − v_i) ∇²W_visc   (the viscosity term with ρ_b = ρ0, m_b = Ψ_b)
// The boundary particle's pressure is particle i's carried on along gravity (Adami et al. 2012),
// p_b = max(p_i + 2ρ_i g·(x_b − x_i), p_min) (boundaryPressure): the factor 2 because this
// symmetrised force balances gravity at twice the hydrostatic pressure (docs/physics.md). Mirrored
// as p_b = p_i instead, a box's bottom face (fluid below it) felt 5 % too much and its top face 4 %
// too little, and a submerged box 15 % more than its buoyancy. The body feels the reverse of both
// terms (body-forces.wgsl).
struct BoundarySums {
  pressure: vec3f,   // Σ_b V_b (p_i + p_b)/2 ∇W_spiky
  friction: vec3f,   // Σ_b V_b (v_b − v_i) ∇²W_visc
}

fn addBoundary(sums: ptr<function, BoundarySums>, me: Particle, b: BoundaryNeighbour) {
  if (b.r2 == 0.0) { return; }
  let invR = inverseSqrt(b.r2);
  let w = 1.0 - b.r2 * invR * params.invH;
  let pI = 2.0 * me.halfP;
  let mean = 0.5 * (pI + boundaryPressure(pI, me.rho, b.d));
  (*sums).pressure += (b.volume * mean * params.spikyGradScaled * w * w * invR) * b.d;
  (*sums).friction += (b.volume * params.viscLaplacianScaled * w) * (b.v - me.v);
}

// Each term's acceleration of sorted particle i [m/s²] (zero where compiled out; gravity is
// params.gravity), and the particle's own state they were computed from.
struct Accelerations {
  x: vec3f,
  v: vec3f,
  rho: f32,
  p: f32,
  pressure: vec3f,
  pairTerms: PairTermVectors,
  push: vec3f,
  bodies: vec3f,     // the bodies' pressure (WCSPH) and friction
}

fn accelerationsOf(i: u32) -> Accelerations {
  let packedI = packedPositions[i];
  let xi = packedI.xyz;
  let vi = packedVelocities[i].xyz;
  let rhoI = 1.0 / packedI.w;
  let pI = pressureOf(rhoI);
  let me = Particle(xi, vi, rhoI, 0.5 * pI);
  var sums = PairSums(vec3f(0.0), noPairTerms());
  forEachNeighbour(&sums, me, i);
  var out = Accelerations(xi, vi, rhoI, pI, vec3f(0.0), pairTermAccelerations(me, sums.terms), vec3f(0.0), vec3f(0.0));
  if (BODIES) {
    var boundary = BoundarySums(vec3f(0.0), vec3f(0.0));
    forEachBoundaryNeighbour(&boundary, me, xi);
    out.bodies = (params.kinematicViscosity * params.restDensity / rhoI) * boundary.friction;
    if (PRESSURE) { out.bodies -= (params.restDensity / (rhoI * rhoI)) * boundary.pressure; }
  }
  if (PRESSURE) {
    var pressureSum = sums.pressure;
    if (GHOST_WALLS) {
      var xMin = params.domainMin.x;
      if (PISTON) { xMin = pistonPosition(state.pistonTime); }
      // Mirror ghosts (ρ_j = ρ_i, p_j = p_i): −Σ m (2 p_i)/(2ρ_i) ∇W / ρ_i = −(m p_i/ρ_i²) F(d) n̂.
      pressureSum -= (pI / rhoI) * ghostTerms(xi, xMin).force;
    }
    out.pressure = (params.mass / rhoI) * pressureSum;
  }
  if (INTERACTION) {
    out.push = pushAcceleration(xi, vi);
  }
  return out;
}
