// PBF 3: the position corrections of one constraint iteration (Macklin & Müller 2013, eq. 12–14),
//   Δp_i = (m/ρ0) [Σ_j (λ_i + λ_j + s_corr,ij) ∇W_ij + λ_i G_i],   p_i ← p_i + Δp_i,
// then the walls: each coordinate kept s/2 inside the faces (the piston's where it will be at the
// end of the step). Reads this iteration's positions and writes the next iteration's (another
// buffer: every correction is computed from the same positions, a Jacobi iteration).

override GHOST_WALLS: bool = false;
override PISTON: bool = false;
override ARTIFICIAL_PRESSURE: bool = true;
override BODIES: bool = false;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> positions: array<vec4f>;        // sorted, this iteration's
@group(0) @binding(2) var<storage, read> cellStart: array<u32>;
@group(0) @binding(3) var<storage, read> neighbourList: array<u32>;
@group(0) @binding(4) var<storage, read_write> state: StepState;
@group(0) @binding(5) var<storage, read> multipliers: array<vec4f>;     // sorted (λ, ρ, Σλ, p)
@group(0) @binding(6) var<uniform> pbf: PbfParams;
@group(0) @binding(7) var<storage, read_write> positionsOut: array<vec4f>; // sorted, the next iteration's

struct Particle {
  x: vec3f,
  lambda: f32,
  index: u32,
}

struct PairSums {
  correction: vec3f, // Σ_j (λ_i + λ_j + s_corr) ∇W_ij
}

fn addPair(sums: ptr<function, PairSums>, me: Particle, j: u32) {
  if (j == me.index) { return; }
  let d = me.x - positions[j].xyz;
  let r2 = dot(d, d);
  if (r2 >= params.h2 || r2 == 0.0) { return; }
  var weight = me.lambda + multipliers[j].x;
  if (ARTIFICIAL_PRESSURE) { weight += artificialPressure(r2); }
  let r = sqrt(r2);
  let w = 1.0 - r * params.invH;
  (*sums).correction += (weight * params.spikyGradScaled * w * w / r) * d;
}

// The bodies' boundary particles take the particle's own λ (pbf-lambda.wgsl): Δx_i += V_b λ_i ∇W_ib,
// written here as (ρ0 V_b/m) λ_i ∇W_ib inside the (m/ρ0) of the fluid's correction.
struct BoundarySums {
  gradient: vec3f,  // Σ_b V_b ∇W_ib / spikyGradScaled
}

fn addBoundary(sums: ptr<function, BoundarySums>, me: Particle, b: BoundaryNeighbour) {
  if (b.r2 == 0.0) { return; }
  let r = sqrt(b.r2);
  let w = 1.0 - r * params.invH;
  (*sums).gradient += (b.volume * w * w / r) * b.d;
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let xi = positions[i].xyz;
  let lambda = multipliers[i].x;
  var sums = PairSums(vec3f(0.0));
  forEachNeighbour(&sums, Particle(xi, lambda, i), i);
  var correction = sums.correction;
  if (GHOST_WALLS) {
    var xMin = params.domainMin.x;
    if (PISTON) { xMin = pistonPosition(state.pistonTime); }
    correction += lambda * ghostTerms(xi, xMin).force;
  }
  if (BODIES) {
    var boundary = BoundarySums(vec3f(0.0));
    forEachBoundaryNeighbour(&boundary, Particle(xi, lambda, i), xi);
    correction += (lambda * params.restDensity / params.mass * params.spikyGradScaled) * boundary.gradient;
  }
  var low = params.domainMin + vec3f(params.wallInset);
  if (PISTON) { low.x = pistonPosition(state.pistonTime + state.dt) + params.wallInset; }
  let high = params.domainMax - vec3f(params.wallInset);
  var x = clamp(xi + (params.mass / params.restDensity) * correction, low, high);
  // Out of any body a correction left it in (body-contact.wgsl; the velocity follows the positions).
  if (BODIES) { x = bodyProjection(x, state.dt); }
  positionsOut[i] = vec4f(x, 0.0);
}
