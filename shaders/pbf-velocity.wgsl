// PBF 4: the velocities from the step's displacement and XSPH (Macklin & Müller 2013, Algorithm 1,
// lines 21–24, eq. 17):
//   v_i = v*_i + (p_i − x*_i)/dt   (= (p_i − x_i)/dt),   v_i ← v_i + c Σ_j (m/ρ_j)(v_j − v_i) W_ij,
// x_i ← p_i. The neighbours' v_j are computed here from their own displacement, so the smoothing
// reads every neighbour's unsmoothed velocity. Writes the state to `current` in sorted order, as the
// WCSPH force pass does.

override XSPH: bool = true;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> predicted: array<vec4f>;         // sorted x*
@group(0) @binding(2) var<storage, read> predictedVelocities: array<vec4f>; // sorted v*
@group(0) @binding(3) var<storage, read> positions: array<vec4f>;         // sorted, the last iteration's
@group(0) @binding(4) var<storage, read> cellStart: array<u32>;
@group(0) @binding(5) var<storage, read> neighbourList: array<u32>;
@group(0) @binding(6) var<storage, read_write> state: StepState;
@group(0) @binding(7) var<storage, read> multipliers: array<vec4f>;       // sorted (λ, ρ, Σλ, p)
@group(0) @binding(8) var<uniform> pbf: PbfParams;
@group(0) @binding(9) var<storage, read_write> positionsOut: array<vec4f>;
@group(0) @binding(10) var<storage, read_write> velocitiesOut: array<vec4f>;

fn velocityOf(j: u32, invDt: f32) -> vec3f {
  return predictedVelocities[j].xyz + (positions[j].xyz - predicted[j].xyz) * invDt;
}

struct Particle {
  x: vec3f,
  v: vec3f,
  invDt: f32,
  index: u32,
}

struct PairSums {
  smoothing: vec3f, // Σ_j (m/ρ_j)(v_j − v_i) W_ij / (m poly6Scaled)
}

fn addPair(sums: ptr<function, PairSums>, me: Particle, j: u32) {
  if (j == me.index) { return; }
  let d = me.x - positions[j].xyz;
  let r2 = dot(d, d);
  if (r2 >= params.h2) { return; }
  let w = poly6Shape(r2 * params.invH * params.invH) / multipliers[j].y;
  (*sums).smoothing += w * (velocityOf(j, me.invDt) - me.v);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let invDt = 1.0 / state.dt;
  let xi = positions[i].xyz;
  var v = velocityOf(i, invDt);
  if (XSPH) {
    var sums = PairSums(vec3f(0.0));
    forEachNeighbour(&sums, Particle(xi, v, invDt, i), i);
    v += (pbf.xsph * params.mass * params.poly6Scaled) * sums.smoothing;
  }
  positionsOut[i] = vec4f(xi, 0.0);
  velocitiesOut[i] = vec4f(v, predictedVelocities[i].w); // w: |a| of the external terms (the time step's force limit)
}
