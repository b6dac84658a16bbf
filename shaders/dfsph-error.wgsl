// DFSPH, one iteration's first half (Bender & Koschier 2017, Algorithms 2 and 3): each particle's
// density rate from the solve's velocities as the walls will let the particles move (v the
// wall-clamped velocity of wall-contact.wgsl: the solve sees the walls' s/2 clamp),
//   Dρ_i/Dt = Σ_j m (v_i − v_j)·∇W_ij + m (v_i − v_wall)·G_i,
// its stiffness s_i (the velocity correction per unit gradient that cancels its own error with
// the Jacobi diagonal α'_i of dfsph-factor.wgsl) and its error:
//   density solve (DENSITY_SOLVE): ρ*_i = ρ_i + dt Dρ_i/Dt,
//                                  ρ_t = max(ρ0, ρ_i − dt R ρ0) (R ρ0 = dfsph.decompressionRate, src/physics/decompression.ts: ρ0 unless the start is far denser),
//                                  s_i = max(S_i + ω_k ω (ρ*_i − ρ_t)/dt · α'_i + (ω_k − 1) s_i', 0) − S_i
//                                  with S_i the stiffness accumulated so far (a pressure, ≥ 0), s_i'
//                                  the last correction and ω_k the Chebyshev weight of correction k,
//                                  error |ρ*_i − ρ_t|/ρ0 where S_i > 0, max(ρ*_i − ρ_t, 0)/ρ0 where S_i = 0
//   divergence solve:              s_i = ω Dρ_i/Dt · α'_i,  error |Dρ_i/Dt| dt/ρ0,
//                                  compression only (Dρ/Dt > 0) at a free surface (ρ_i < surfaceDensity),
//                                  nothing above dfsph.denseDensity (the density solve expands it)
// ω = dfsph.relaxation (src/physics/dfsph.ts says why; src/reference/dfsph.ts why the projection).
// Each particle writes its error to `errors`, which the check sums (dfsph-check.wgsl). The pass
// has no workgroup reduction of its own: where workgroups are emulated, as on SwiftShader, a
// barrier in a pass makes the whole neighbour loop run as interruptible code (docs/performance.md).
// Dispatched indirectly from the solve's SolveControl: nothing runs once the solve has converged.

override DENSITY_SOLVE: bool = false;
override GHOST_WALLS: bool = false;
override PISTON: bool = false;
override BODIES: bool = false;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> packedPositions: array<vec4f>;  // sorted (x, 1/ρ)
@group(0) @binding(2) var<storage, read> cellStart: array<u32>;
@group(0) @binding(3) var<storage, read> neighbourList: array<u32>;
@group(0) @binding(4) var<storage, read_write> state: StepState;
@group(0) @binding(5) var<storage, read> factors: array<vec4f>;          // sorted (G, α')
@group(0) @binding(6) var<storage, read> velocities: array<vec4f>;       // the solve's, sorted
@group(0) @binding(7) var<storage, read_write> stiffness: array<f32>;
@group(0) @binding(8) var<storage, read_write> errors: array<f32>;     // per particle, sorted
@group(0) @binding(9) var<uniform> dfsph: DfsphParams;
@group(0) @binding(10) var<storage, read> accumulated: array<vec2f>; // sorted (divergence, density)

// The Chebyshev weight of correction k for the spectral-radius estimate rho (src/physics/dfsph.ts,
// chebyshevWeight: 2 cosh(kθ) / (ρ cosh((k+1)θ)), θ = acosh(1/ρ), ω_0 = 1).
fn chebyshevWeight(k: u32, rho: f32) -> f32 {
  if (k == 0u || rho <= 0.0) { return 1.0; }
  let theta = log(1.0 / rho + sqrt(1.0 / (rho * rho) - 1.0));
  let n = f32(k);
  let ratio = exp(-theta) * (1.0 + exp(-2.0 * n * theta)) / (1.0 + exp(-2.0 * (n + 1.0) * theta));
  return 2.0 * ratio / rho;
}

// ω_k of the density solve's k-th correction: ρ = chebyshevRho, restarted at chebyshevRhoLate from
// correction chebyshevRestart on (src/physics/dfsph.ts, densityCorrectionWeight, says why).
fn densityCorrectionWeight(iteration: u32) -> f32 {
  if (iteration < dfsph.chebyshevRestart) { return chebyshevWeight(iteration, dfsph.chebyshevRho); }
  return chebyshevWeight(iteration - dfsph.chebyshevRestart, dfsph.chebyshevRhoLate);
}

struct Particle {
  x: vec3f,
  v: vec3f,
}

struct PairSums {
  change: f32,  // Σ_j (v_i − v_j)·∇W_ij / cubicGradScale()
}

fn addPair(sums: ptr<function, PairSums>, me: Particle, j: u32) {
  let xj = packedPositions[j].xyz;
  let d = me.x - xj;
  let r2 = dot(d, d);
  if (r2 >= params.h2 || r2 == 0.0) { return; }
  let vj = wallClampedVelocity(xj, velocities[j].xyz, state.dt);
  (*sums).change += cubicPairFactor(r2) * dot(me.v - vj, d);
}

// The bodies' boundary particles move with their bodies: Σ_b Ψ_b (v_i − v_b)·∇W_ib joins the rate
// (Bender & Koschier 2017, eq. 20, with Ψ_b = ρ0 V_b; body-loop.wgsl).
struct BoundarySums {
  change: f32,  // Σ_b V_b (v_i − v_b)·∇W_ib / cubicGradScale()
}

fn addBoundary(sums: ptr<function, BoundarySums>, me: Particle, b: BoundaryNeighbour) {
  if (b.r2 == 0.0) { return; }
  (*sums).change += b.volume * cubicPairFactor(b.r2) * dot(me.v - b.v, b.d);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let packed = packedPositions[i];
  let xi = packed.xyz;
  let rho = 1.0 / packed.w;
  let vi = wallClampedVelocity(xi, velocities[i].xyz, state.dt);
  var sums = PairSums(0.0);
  forEachNeighbour(&sums, Particle(xi, vi), i);
  let factor = factors[i];
  // The x = min wall moves with the piston; the ghosts' x gradient there is that wall's
  // (the one at x = max is a tank length away).
  var wallVelocity = vec3f(0.0);
  if (PISTON) {
    let xMin = pistonPosition(state.pistonTime);
    if (xi.x - xMin < params.domainMax.x - xi.x) { wallVelocity.x = pistonVelocity(state.pistonTime); }
  }
  var rate = params.mass * (cubicGradScale() * sums.change + dot(vi - wallVelocity, factor.xyz));
  if (BODIES) {
    var boundary = BoundarySums(0.0);
    forEachBoundaryNeighbour(&boundary, Particle(xi, vi), xi);
    rate += params.restDensity * cubicGradScale() * boundary.change;
  }
  var s = 0.0;
  var error = 0.0;
  let dt = state.dt;
  if (DENSITY_SOLVE) {
    let excess = rho + dt * rate - max(params.restDensity, rho - dt * dfsph.decompressionRate);
    let held = accumulated[i].y;
    // stiffness[i] still holds this particle's last correction (the first, ω_0 = 1, ignores it).
    let omega = densityCorrectionWeight(state.densityIterations);
    s = max(held + omega * dfsph.relaxation * excess / dt * factor.w + (omega - 1.0) * stiffness[i], 0.0) - held;
    error = select(max(excess, 0.0), abs(excess), held > 0.0) / params.restDensity;
  } else if (rho <= dfsph.denseDensity) {
    var r = rate;
    if (rho < dfsph.surfaceDensity) { r = max(r, 0.0); }
    s = dfsph.relaxation * r * factor.w;
    error = abs(r) * dt / params.restDensity;
  }
  stiffness[i] = s;
  errors[i] = error;
}
