// DFSPH factor (Bender & Koschier 2017, eq. 11, per unit density). The density rate is measured
// with the gradient of the density kernel, ∇P = ∇W_poly6 (so that a predicted change is that of
// the density the next step computes), the corrections push along Müller's pressure gradient
// ∇S = ∇W_spiky (which, unlike poly6's, does not vanish as two particles close in); with the
// ghost walls' sums G^P = ∇_i Σ_ghosts W_ib and G^S = Σ_ghosts ∇W^S_ib (shaders/ghost-walls.wgsl),
//   α'_i = 1 / ((Σ_j m ∇S_ij + m G^S_i)·(Σ_j m ∇P_ij + m G^P_i) + Σ_j m² ∇S_ij·∇P_ij),
// the Jacobi diagonal of both solves: a stiffness s_i that moves particle i by
// Δv_i = −s_i (Σ_j m ∇S_ij + m G^S_i) and its neighbours by Δv_j = m s_i ∇S_ij changes its density
// rate by −s_i / α'_i. The ghosts are walls, which do not move, so they enter the first product only.
// Also starts both solves from the last step's stiffness (warm start): the sums each particle
// accumulated, carried in the previous step's order (current), gathered into this step's.

override GHOST_WALLS: bool = false;
override PISTON: bool = false;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> packedPositions: array<vec4f>;  // sorted (x, 1/ρ)
@group(0) @binding(2) var<storage, read> cellStart: array<u32>;
@group(0) @binding(3) var<storage, read> neighbourList: array<u32>;
@group(0) @binding(4) var<storage, read_write> state: StepState;
@group(0) @binding(5) var<storage, read_write> factors: array<vec4f>;    // sorted, two per particle: (G^P, α'), (G^S, 0)
@group(0) @binding(6) var<storage, read_write> accumulated: array<vec2f>; // sorted (divergence, density)
@group(0) @binding(7) var<storage, read> warmStart: array<vec2f>;       // current order
@group(0) @binding(8) var<storage, read> sortedSource: array<u32>;
@group(0) @binding(9) var<uniform> dfsph: DfsphParams;

struct Particle {
  x: vec3f,
}

struct PairSums {
  spiky: vec3f,     // Σ_j m ∇S_ij
  poly6: vec3f,     // Σ_j m ∇P_ij
  cross: f32,       // Σ_j m² ∇S_ij·∇P_ij
}

fn addPair(sums: ptr<function, PairSums>, me: Particle, j: u32) {
  let d = me.x - packedPositions[j].xyz;
  let r2 = dot(d, d);
  if (r2 >= params.h2 || r2 == 0.0) { return; }
  let invR = inverseSqrt(r2);
  let ws = 1.0 - r2 * invR * params.invH;
  let wp = 1.0 - r2 * params.invH * params.invH;
  let gs = (params.mass * params.spikyGradScaled * ws * ws * invR) * d;
  let gp = (params.mass * params.poly6GradScaled * wp * wp) * d;
  (*sums).spiky += gs;
  (*sums).poly6 += gp;
  (*sums).cross += dot(gs, gp);
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let xi = packedPositions[i].xyz;
  var sums = PairSums(vec3f(0.0), vec3f(0.0), 0.0);
  forEachNeighbour(&sums, Particle(xi), i);
  var xMin = params.domainMin.x;
  if (PISTON) { xMin = pistonPosition(state.pistonTime); }
  let ghostP = ghostDensityGradient(xi, xMin);
  let ghostS = ghostTerms(xi, xMin).force;
  let denominator = dot(sums.spiky + params.mass * ghostS, sums.poly6 + params.mass * ghostP) + sums.cross;
  // A particle with no neighbour and no wall within h has nothing to correct (α' = 0).
  factors[2u * i] = vec4f(ghostP, select(0.0, 1.0 / denominator, denominator > 0.0));
  factors[2u * i + 1u] = vec4f(ghostS, 0.0);
  // The density solve's stiffness is kept per unit dt (dfsph-integrate.wgsl): the pressure it
  // stands for needs a correction of its acceleration × this step's dt. Particles now at the free
  // surface start from none (src/physics/dfsph.ts, WARM_START_FRACTION).
  let inside = select(0.0, 1.0, 1.0 / packedPositions[i].w >= dfsph.surfaceDensity);
  accumulated[i] = inside * vec2f(dfsph.warmStartDivergence, dfsph.warmStartDensity * state.dt) * warmStart[sortedSource[i]];
}
