// PBF 2: the multipliers of one constraint iteration (Macklin & Müller 2013, eq. 1–11), at the
// positions the last iteration left (the predicted ones in the first):
//   ρ_i = Σ_j m W_ij + m D_i,  C_i = max(ρ_i − ρ_t,i, 0)/ρ0  (one-sided: src/reference/pbf.ts),
//   ρ_t,i = max(ρ0, ρ*_i − dt R ρ0)  (ρ*_i the density pass's, at the predicted positions; R ρ0 = pbf.decompressionRate),
//   λ_i = −C_i / (|(m/ρ0)(Σ_j ∇W_ij + G_i)|² + Σ_j |(m/ρ0) ∇W_ij|² + ε),
// with poly6 W, the spiky ∇W, and the ghost walls' density D_i and gradient sum G_i. Writes
// (λ_i, ρ_i, Σ λ_i over the step's iterations so far, p_i); the neighbours are the density pass's
// list at the predicted positions. The sum is the step's pressure, p_i = −ρ0 Σ_k λ_i/dt²: the
// corrections (m/ρ0) Σ_j (λ_i + λ_j) ∇W_ij are those of −dt² Σ_j m (p_i/ρ0² + p_j/ρ0²) ∇W_ij.

override GHOST_WALLS: bool = false;
override PISTON: bool = false;
override BODIES: bool = false;
override FIRST_ITERATION: bool = false;  // the step's sum of λ starts here

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> positions: array<vec4f>;   // sorted, this iteration's
@group(0) @binding(2) var<storage, read> cellStart: array<u32>;
@group(0) @binding(3) var<storage, read> neighbourList: array<u32>;
@group(0) @binding(4) var<storage, read_write> state: StepState;
@group(0) @binding(5) var<storage, read_write> multipliers: array<vec4f>; // sorted (λ, ρ, Σλ, p)
@group(0) @binding(6) var<uniform> pbf: PbfParams;
@group(0) @binding(7) var<storage, read> predictedDensity: array<f32>;    // sorted, the density pass's

struct Particle {
  x: vec3f,
  index: u32,
}

struct PairSums {
  density: f32,    // Σ_j W_ij / poly6Scaled (the shape; self excluded)
  gradient: vec3f, // Σ_j (m/ρ0) ∇W_ij
  squares: f32,    // Σ_j |(m/ρ0) ∇W_ij|²
}

fn addPair(sums: ptr<function, PairSums>, me: Particle, j: u32) {
  if (j == me.index) { return; }
  let d = me.x - positions[j].xyz;
  let r2 = dot(d, d);
  if (r2 >= params.h2) { return; }
  (*sums).density += poly6Shape(r2 * params.invH * params.invH);
  if (r2 == 0.0) { return; }
  let r = sqrt(r2);
  let w = 1.0 - r * params.invH;
  let g = (params.mass / params.restDensity * params.spikyGradScaled * w * w / r) * d;
  (*sums).gradient += g;
  (*sums).squares += dot(g, g);
}

// The bodies' boundary particles (body-loop.wgsl) add Ψ_b = ρ0 V_b each to the density and
// V_b ∇W_ib to the constraint's gradient; they do not move with the correction (Macklin & Müller
// 2013 with Akinci et al. 2012's boundary).
struct BoundarySums {
  shape: f32,       // Σ_b V_b W_ib / poly6Scaled
  gradient: vec3f,  // Σ_b V_b ∇W_ib
}

fn addBoundary(sums: ptr<function, BoundarySums>, me: Particle, b: BoundaryNeighbour) {
  (*sums).shape += b.volume * poly6Shape(b.r2 * params.invH * params.invH);
  if (b.r2 == 0.0) { return; }
  let r = sqrt(b.r2);
  let w = 1.0 - r * params.invH;
  (*sums).gradient += (b.volume * params.spikyGradScaled * w * w / r) * b.d;
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let xi = positions[i].xyz;
  // The particle itself: W(0) = poly6Scaled, no gradient.
  var sums = PairSums(1.0, vec3f(0.0), 0.0);
  forEachNeighbour(&sums, Particle(xi, i), i);
  var rho = params.mass * params.poly6Scaled * sums.density;
  var gradient = sums.gradient;
  if (GHOST_WALLS) {
    var xMin = params.domainMin.x;
    if (PISTON) { xMin = pistonPosition(state.pistonTime); }
    let ghost = ghostTerms(xi, xMin);
    rho += params.mass * ghost.density;
    gradient += (params.mass / params.restDensity) * ghost.force;
  }
  if (BODIES) {
    var boundary = BoundarySums(0.0, vec3f(0.0));
    forEachBoundaryNeighbour(&boundary, Particle(xi, i), xi);
    rho += params.restDensity * params.poly6Scaled * boundary.shape;
    gradient += boundary.gradient;
  }
  let targetDensity = max(params.restDensity, predictedDensity[i] - state.dt * pbf.decompressionRate);
  let constraint = max(rho - targetDensity, 0.0) / params.restDensity;
  let lambda = -constraint / (dot(gradient, gradient) + sums.squares + pbf.epsilon);
  let before = select(multipliers[i].z, 0.0, FIRST_ITERATION);
  let sum = before + lambda;
  multipliers[i] = vec4f(lambda, rho, sum, -params.restDensity * sum / (state.dt * state.dt));
}
