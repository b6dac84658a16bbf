// DFSPH, one iteration's second half: the velocity correction of the stiffnesses s (Bender &
// Koschier 2017, eq. 9 and 12, with s_i = dt κ_i/ρ_i),
//   Δv_i = −Σ_j m (s_i + s_j) ∇W_ij − m s_i G_i,
// the walls' ghosts taking the particle's own stiffness. Each particle writes only its own
// velocity, and reads its neighbours' stiffness: no thread reads what another writes. The
// correction is added to the particle's accumulated stiffness for the next step's warm start.
// WARM_START applies the accumulated stiffness itself, once, before the iterations (the density
// solve's warm start; the divergence solve's is applied in its factor pass, dfsph-factor.wgsl).
// Dispatched indirectly from the solve's SolveControl (directly with WARM_START).

override DENSITY_SOLVE: bool = false;
override WARM_START: bool = false;
override BODIES: bool = false;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> packedPositions: array<vec4f>;  // sorted (x, 1/ρ)
@group(0) @binding(2) var<storage, read> cellStart: array<u32>;
@group(0) @binding(3) var<storage, read> neighbourList: array<u32>;
@group(0) @binding(4) var<storage, read> factors: array<vec4f>;          // sorted (G, α')
@group(0) @binding(5) var<storage, read> stiffness: array<f32>;
@group(0) @binding(6) var<storage, read_write> velocities: array<vec4f>; // the solve's, sorted
@group(0) @binding(7) var<storage, read_write> accumulated: array<vec2f>; // (divergence, density)

struct Particle {
  x: vec3f,
  s: f32,
}

struct PairSums {
  gradient: vec3f,  // Σ_j (s_i + s_j) ∇W_ij / cubicGradScale()
}

fn stiffnessOf(j: u32) -> f32 {
  if (WARM_START) {
    let a = accumulated[j];
    return select(a.x, a.y, DENSITY_SOLVE);
  }
  return stiffness[j];
}

fn addPair(sums: ptr<function, PairSums>, me: Particle, j: u32) {
  let d = me.x - packedPositions[j].xyz;
  let r2 = dot(d, d);
  if (r2 >= params.h2 || r2 == 0.0) { return; }
  (*sums).gradient += ((me.s + stiffnessOf(j)) * cubicPairFactor(r2)) * d;
}

// The bodies' boundary particles take the particle's own stiffness, as the ghosts do:
// Δv_i −= s_i Σ_b Ψ_b ∇W_ib (body-loop.wgsl).
struct BoundarySums {
  gradient: vec3f,  // Σ_b V_b ∇W_ib / cubicGradScale()
}

fn addBoundary(sums: ptr<function, BoundarySums>, me: Particle, b: BoundaryNeighbour) {
  if (b.r2 == 0.0) { return; }
  (*sums).gradient += (b.volume * cubicPairFactor(b.r2)) * b.d;
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let me = Particle(packedPositions[i].xyz, stiffnessOf(i));
  var sums = PairSums(vec3f(0.0));
  forEachNeighbour(&sums, me, i);
  var dv = -params.mass * (cubicGradScale() * sums.gradient + me.s * factors[i].xyz);
  if (BODIES) {
    var boundary = BoundarySums(vec3f(0.0));
    forEachBoundaryNeighbour(&boundary, me, me.x);
    dv -= (me.s * params.restDensity * cubicGradScale()) * boundary.gradient;
  }
  let v = velocities[i];
  velocities[i] = vec4f(v.xyz + dv, v.w);
  if (!WARM_START) {
    var a = accumulated[i];
    if (DENSITY_SOLVE) { a.y += me.s; } else { a.x += me.s; }
    accumulated[i] = a;
  }
}
