// PBF 5, vorticity confinement (Macklin & Müller 2013, eq. 15–16; Fedkiw et al. 2001), after the
// velocity update, on the step's final state (current, in sorted order), with V_j = m/ρ_j:
//   curl:     ω_i = Σ_j V_j ∇W_ij × (v_j − v_i)                 (the SPH curl of v; spiky ∇W)
//   confine:  η_i = Σ_j V_j (|ω_j| − |ω_i|) ∇W_ij,  N_i = η_i/|η_i|,  v_i += dt ε (N_i × ω_i)
// which gives back the rotation the position projection and XSPH damp. Only with VORTICITY's
// feature (ε > 0); the pass is not encoded otherwise.

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> positions: array<vec4f>;        // current (sorted order)
@group(0) @binding(2) var<storage, read_write> velocities: array<vec4f>; // current: read by curl, corrected by confine
@group(0) @binding(3) var<storage, read> cellStart: array<u32>;
@group(0) @binding(4) var<storage, read> neighbourList: array<u32>;
@group(0) @binding(5) var<storage, read_write> state: StepState;
@group(0) @binding(6) var<storage, read> multipliers: array<vec4f>;      // sorted (λ, ρ, Σλ, p)
@group(0) @binding(7) var<uniform> pbf: PbfParams;
@group(0) @binding(8) var<storage, read_write> vorticity: array<vec4f>;  // (ω, |ω|)

// The spiky gradient ∇W(d), d = x_i − x_j, 0 < |d| < h.
fn spikyGradient(d: vec3f, r2: f32) -> vec3f {
  let r = sqrt(r2);
  let w = 1.0 - r * params.invH;
  return (params.spikyGradScaled * w * w / r) * d;
}

struct Particle {
  x: vec3f,
  v: vec3f,       // curl: v_i; confine: unused
  magnitude: f32, // confine: |ω_i|
  index: u32,
}

struct PairSums {
  sum: vec3f,     // curl: ω_i; confine: η_i (both without the factor m)
}

// CONFINE: which sum addPair adds (the two entry points share the neighbour loop).
override CONFINE: bool = false;

fn addPair(sums: ptr<function, PairSums>, me: Particle, j: u32) {
  if (j == me.index) { return; }
  let d = me.x - positions[j].xyz;
  let r2 = dot(d, d);
  if (r2 >= params.h2 || r2 == 0.0) { return; }
  let volume = 1.0 / multipliers[j].y;
  if (CONFINE) {
    (*sums).sum += (volume * (vorticity[j].w - me.magnitude)) * spikyGradient(d, r2);
  } else {
    (*sums).sum += volume * cross(spikyGradient(d, r2), velocities[j].xyz - me.v);
  }
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn curl(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  var sums = PairSums(vec3f(0.0));
  forEachNeighbour(&sums, Particle(positions[i].xyz, velocities[i].xyz, 0.0, i), i);
  let omega = params.mass * sums.sum;
  vorticity[i] = vec4f(omega, length(omega));
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn confine(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let own = vorticity[i];
  var sums = PairSums(vec3f(0.0));
  forEachNeighbour(&sums, Particle(positions[i].xyz, vec3f(0.0), own.w, i), i);
  let eta = params.mass * sums.sum;
  let size = length(eta);
  if (size == 0.0) { return; }
  let v = velocities[i];
  velocities[i] = vec4f(v.xyz + (state.dt * pbf.vorticity) * cross(eta / size, own.xyz), v.w);
}
