// The accelerations of the slides' step 3.0, one particle at a time (and src/reference/sph.ts):
//   a_i = −(1/ρ_i) Σ_j m (p_i + p_j)/(2ρ_j) ∇W_spiky(r⃗_ij)   pressure (symmetrised)
//       + (μ/ρ_i) Σ_j m (v_j − v_i)/ρ_j ∇²W_visc(r_ij)        viscosity
//       − Σ_j m Π_ij ∇W_spiky(r⃗_ij)                            artificial viscosity (Monaghan 1992)
//       + g  (+ the user's push)
// from the sorted state the density pass packed. Shared by the force pass (forces.wgsl), which
// integrates them, and the inspector (inspect.wgsl), which reports them for one particle: one
// formula, so what the inspector shows is what the step used.
//
// Terms a scene does not use are compiled out (override constants), not multiplied by zero.
// DFSPH compiles it without PRESSURE: its pressure comes from the solves.

override VISCOSITY: bool = true;
override INTERACTION: bool = false;
override PISTON: bool = false;
override GHOST_WALLS: bool = false;
override ARTIFICIAL_VISCOSITY: bool = false;
override PRESSURE: bool = true;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> packedPositions: array<vec4f>;   // sorted (x, 1/ρ)
@group(0) @binding(2) var<storage, read> packedVelocities: array<vec4f>;  // sorted (v, p/(2ρ))
@group(0) @binding(3) var<storage, read> cellStart: array<u32>;
@group(0) @binding(6) var<storage, read_write> state: StepState;
@group(0) @binding(7) var<storage, read> neighbourList: array<u32>;

// The pair sums of one particle's neighbours (see the formulas above).
struct PairSums {
  pressure: vec3f,
  viscosity: vec3f,
  artificial: vec3f,
}

// Particle i's own values the pair terms use.
struct Particle {
  x: vec3f,
  v: vec3f,
  rho: f32,
  halfP: f32,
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
  let invRhoJ = pj.w;
  let vj = packedVelocities[j];
  // ∇W = spikyGradScaled (1 − q)² r⃗/r;  (p_i + p_j)/(2ρ_j) = p_i/2 · (1/ρ_j) + p_j/(2ρ_j).
  let gradFactor = params.spikyGradScaled * w * w * invR;
  if (PRESSURE) {
    (*sums).pressure -= ((me.halfP * invRhoJ + vj.w) * gradFactor) * d;
  }
  if (VISCOSITY) {
    (*sums).viscosity += (vj.xyz - me.v) * (params.viscLaplacianScaled * w * invRhoJ);
  }
  if (ARTIFICIAL_VISCOSITY) {
    // Π_ij = −α c h (v_ij·r_ij)/((r² + 0.01h²) ρ̄_ij) for approaching pairs only.
    let approach = dot(me.v - vj.xyz, d);
    if (approach < 0.0) {
      let pi = -params.artificialViscosity * approach / ((r2 + 0.01 * params.h2) * 0.5 * (me.rho + 1.0 / invRhoJ));
      (*sums).artificial -= (pi * gradFactor) * d;
    }
  }
}

// Each term's acceleration of sorted particle i [m/s²] (zero where compiled out; gravity is
// params.gravity), and the particle's own state they were computed from.
struct Accelerations {
  x: vec3f,
  v: vec3f,
  rho: f32,
  p: f32,
  pressure: vec3f,
  viscosity: vec3f,
  artificial: vec3f,
  push: vec3f,
}

fn accelerationsOf(i: u32) -> Accelerations {
  let packedI = packedPositions[i];
  let xi = packedI.xyz;
  let vi = packedVelocities[i].xyz;
  let rhoI = 1.0 / packedI.w;
  let pI = pressureOf(rhoI);
  let me = Particle(xi, vi, rhoI, 0.5 * pI);
  var sums = PairSums(vec3f(0.0), vec3f(0.0), vec3f(0.0));
  forEachNeighbour(&sums, me, i);
  var out = Accelerations(xi, vi, rhoI, pI, vec3f(0.0), vec3f(0.0), vec3f(0.0), vec3f(0.0));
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
  if (ARTIFICIAL_VISCOSITY) {
    out.artificial = params.mass * sums.artificial;
  }
  if (VISCOSITY) {
    out.viscosity = (params.mass / rhoI) * params.viscosity * sums.viscosity;
  }
  if (INTERACTION) {
    out.push = pushAcceleration(xi, vi);
  }
  return out;
}
