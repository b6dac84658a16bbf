// DFSPH, one iteration's first half (Bender & Koschier 2017, Algorithms 2 and 3): each particle's
// density rate from the solve's velocities,
//   Dρ_i/Dt = Σ_j m (v_i − v_j)·∇W_ij + m (v_i − v_wall)·G_i,
// its stiffness s_i (the velocity correction per unit gradient that cancels its own error with
// the Jacobi diagonal α'_i of dfsph-factor.wgsl) and its error:
//   density solve (DENSITY_SOLVE): ρ*_i = ρ_i + dt Dρ_i/Dt,  s_i = max(ρ*_i − ρ0, 0)/dt · α'_i,
//                                  error max(ρ*_i − ρ0, 0)/ρ0
//   divergence solve:              s_i = ω Dρ_i/Dt · α'_i,  error |Dρ_i/Dt| dt/ρ0,
//                                  compression only (Dρ/Dt > 0) at a free surface (ρ_i < surfaceDensity),
//                                  ω = divergenceRelaxation (src/physics/dfsph.ts says why)
// The errors are summed per workgroup into `partials` for the check (dfsph-check.wgsl).
// Dispatched indirectly from the solve's SolveControl: nothing runs once the solve has converged.

override DENSITY_SOLVE: bool = false;
override GHOST_WALLS: bool = false;
override PISTON: bool = false;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> packedPositions: array<vec4f>;  // sorted (x, 1/ρ)
@group(0) @binding(2) var<storage, read> cellStart: array<u32>;
@group(0) @binding(3) var<storage, read> neighbourList: array<u32>;
@group(0) @binding(4) var<storage, read_write> state: StepState;
@group(0) @binding(5) var<storage, read> factors: array<vec4f>;          // sorted (G, α')
@group(0) @binding(6) var<storage, read> velocities: array<vec4f>;       // the solve's, sorted
@group(0) @binding(7) var<storage, read_write> stiffness: array<f32>;
@group(0) @binding(8) var<storage, read_write> partials: array<f32>;
@group(0) @binding(9) var<uniform> dfsph: DfsphParams;

var<workgroup> errors: array<f32, WORKGROUP_SIZE>;

struct Particle {
  x: vec3f,
  v: vec3f,
}

struct PairSums {
  change: f32,  // Σ_j (v_i − v_j)·∇W_ij / spikyGradScaled
}

fn addPair(sums: ptr<function, PairSums>, me: Particle, j: u32) {
  let d = me.x - packedPositions[j].xyz;
  let r2 = dot(d, d);
  if (r2 >= params.h2 || r2 == 0.0) { return; }
  (*sums).change += spikyPairFactor(r2) * dot(me.v - velocities[j].xyz, d);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(
  @builtin(global_invocation_id) gid: vec3u,
  @builtin(num_workgroups) workgroups: vec3u,
  @builtin(workgroup_id) group: vec3u,
  @builtin(local_invocation_index) local: u32,
) {
  let i = threadIndex(gid, workgroups);
  var error = 0.0;
  if (i < params.particleCount) {
    let packed = packedPositions[i];
    let xi = packed.xyz;
    let rho = 1.0 / packed.w;
    let vi = velocities[i].xyz;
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
    let rate = params.mass * (params.spikyGradScaled * sums.change + dot(vi - wallVelocity, factor.xyz));
    var s = 0.0;
    let dt = state.dt;
    if (DENSITY_SOLVE) {
      let excess = max(rho + dt * rate - params.restDensity, 0.0);
      s = excess / dt * factor.w;
      error = excess / params.restDensity;
    } else {
      var r = rate;
      if (rho < dfsph.surfaceDensity) { r = max(r, 0.0); }
      s = dfsph.divergenceRelaxation * r * factor.w;
      error = abs(r) * dt / params.restDensity;
    }
    stiffness[i] = s;
  }
  // The workgroup's error sum, by a tree in workgroup memory (WORKGROUP_SIZE is a power of two).
  errors[local] = error;
  workgroupBarrier();
  for (var stride = WORKGROUP_SIZE / 2u; stride > 0u; stride >>= 1u) {
    if (local < stride) { errors[local] += errors[local + stride]; }
    workgroupBarrier();
  }
  if (local == 0u) { partials[group.x + group.y * workgroups.x] = errors[0]; }
}
