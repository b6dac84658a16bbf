// DFSPH factor (Bender & Koschier 2017, eq. 11, per unit density): with the neighbours j and the
// ghost walls' gradient sum G_i = Σ_ghosts ∇W_ib (shaders/ghost-walls.wgsl),
//   α'_i = 1 / (|Σ_j m ∇W_ij + m G_i|² + Σ_j |m ∇W_ij|²) × min(1, n_max/n_i),
// the Jacobi diagonal of both solves (the last factor, for n_i neighbours, only where a particle
// has far more than at the rest spacing: src/physics/dfsph.ts, JACOBI_NEIGHBOUR_MARGIN): a stiffness s_i that moves particle i by
// Δv_i = −s_i (Σ_j m ∇W_ij + m G_i) and its neighbours by Δv_j = m s_i ∇W_ij changes its density
// rate by −s_i / α'_i. The ghosts are walls, which do not move, so they enter the first sum only.
// Also starts both solves from the last step's stiffness (warm start): the sums each particle
// accumulated, carried in the previous step's order (current), gathered into this step's; and
// applies the divergence solve's, Δv_i = −Σ_j m (S_i + S_j) ∇W_ij − m S_i G_i (dfsph-apply.wgsl),
// in the same loop: each particle reads its neighbours' S from the gathered sums' source, writes
// only its own velocity. The density solve's waits for the non-pressure velocities (its own pass).
// Thread 0 arms both solves' loops (SolveControl) for this step.

override GHOST_WALLS: bool = false;
override PISTON: bool = false;
override BODIES: bool = false;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> packedPositions: array<vec4f>;  // sorted (x, 1/ρ)
@group(0) @binding(2) var<storage, read> cellStart: array<u32>;
@group(0) @binding(3) var<storage, read> neighbourList: array<u32>;
@group(0) @binding(4) var<storage, read_write> state: StepState;
@group(0) @binding(5) var<storage, read_write> factors: array<vec4f>;    // sorted (G, α')
@group(0) @binding(6) var<storage, read_write> accumulated: array<vec2f>; // sorted (divergence, density)
@group(0) @binding(7) var<storage, read> warmStart: array<vec2f>;       // current order
@group(0) @binding(8) var<storage, read> sortedSource: array<u32>;
@group(0) @binding(9) var<uniform> dfsph: DfsphParams;
@group(0) @binding(10) var<storage, read_write> velocities: array<vec4f>; // the divergence solve's, sorted
@group(0) @binding(11) var<storage, read_write> control: array<SolveControl, 2>;  // divergence, density

struct Particle {
  x: vec3f,
}

struct PairSums {
  gradient: vec3f,  // Σ_j m ∇W_ij
  squares: f32,     // Σ_j |m ∇W_ij|²
  count: f32,       // n_i
  warm: vec3f,      // Σ_j S_j m ∇W_ij, S the divergence solve's warm start
}

// The stiffness a particle starts the solves from: its sums of the last step, none at the free
// surface (src/physics/dfsph.ts, WARM_START_FRACTION), the density solve's scaled to this step's dt.
fn warmStartOf(j: u32, packed: vec4f) -> vec2f {
  let inside = select(0.0, 1.0, 1.0 / packed.w >= dfsph.surfaceDensity);
  return inside * vec2f(dfsph.warmStartDivergence, dfsph.warmStartDensity * state.dt) * warmStart[sortedSource[j]];
}

fn addPair(sums: ptr<function, PairSums>, me: Particle, j: u32) {
  let pj = packedPositions[j];
  let d = me.x - pj.xyz;
  let r2 = dot(d, d);
  if (r2 >= params.h2 || r2 == 0.0) { return; }
  let g = (params.mass * cubicGradScale() * cubicPairFactor(r2)) * d;
  (*sums).gradient += g;
  (*sums).squares += dot(g, g);
  (*sums).count += 1.0;
  (*sums).warm += warmStartOf(j, pj).x * g;
}

// The bodies' boundary particles (body-loop.wgsl) enter the gradient as the mass Ψ_b = ρ0 V_b
// each, and not the squares: within a step's solves they do not move (Bender & Koschier 2017, §4).
struct BoundarySums {
  gradient: vec3f,  // Σ_b Ψ_b ∇W_ib
}

fn addBoundary(sums: ptr<function, BoundarySums>, me: Particle, b: BoundaryNeighbour) {
  if (b.r2 == 0.0) { return; }
  (*sums).gradient += (params.restDensity * b.volume * cubicGradScale() * cubicPairFactor(b.r2)) * b.d;
}

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  if (i == 0u) {
    for (var c = 0u; c < 2u; c++) { control[c] = SolveControl(vec3u(dfsph.workgroups, 1u), 0u); }
    // The density solve's error pass reads its corrections so far here (its Chebyshev weight).
    state.densityIterations = 0u;
  }
  let packed = packedPositions[i];
  let xi = packed.xyz;
  var sums = PairSums(vec3f(0.0), 0.0, 0.0, vec3f(0.0));
  forEachNeighbour(&sums, Particle(xi), i);
  var xMin = params.domainMin.x;
  if (PISTON) { xMin = pistonPosition(state.pistonTime); }
  let ghost = ghostTerms(xi, xMin).force;
  var total = sums.gradient + params.mass * ghost;
  if (BODIES) {
    var boundary = BoundarySums(vec3f(0.0));
    forEachBoundaryNeighbour(&boundary, Particle(xi), xi);
    total += boundary.gradient;
  }
  let denominator = dot(total, total) + sums.squares;
  // A particle with no neighbour and no wall within h has nothing to correct (α' = 0).
  let bound = min(1.0, dfsph.neighbourBound / max(sums.count, 1.0));
  factors[i] = vec4f(ghost, select(0.0, bound / denominator, denominator > 0.0));
  // The density solve's stiffness is kept per unit dt (dfsph-integrate.wgsl): the pressure it
  // stands for needs a correction of its acceleration × this step's dt.
  let start = warmStartOf(i, packed);
  accumulated[i] = start;
  let v = velocities[i];
  velocities[i] = vec4f(v.xyz - (start.x * total + sums.warm), v.w);
}
