// Shared by the DFSPH passes (src/physics/dfsph.ts, src/reference/dfsph.ts): their uniforms and the
// loop control of one solve.

// Host layout: DFSPH_PARAMS in src/sim/uniforms.ts, reflected from this declaration.
struct DfsphParams {
  workgroups: vec2u,        // one thread per particle, as the host folds the dispatch (x, y)
  iterationLimit: vec2u,    // corrections the host encoded per step (divergence, density): at most maxIterations
  densityTolerance: f32,    // η: mean density error (dfsph-error.wgsl)
  divergenceTolerance: f32, // η_v: mean |Dρ/Dt| dt/ρ0
  warmStartDensity: f32,    // fraction of the last step's stiffness the density solve starts from
  surfaceDensity: f32,      // below this density [kg/m³] a particle is at a free surface
  relaxation: f32,          // ω of both solves' Jacobi steps
  warmStartDivergence: f32, // … and the divergence solve
  chebyshevRho: f32,        // ρ of the density solve's Chebyshev weights (densityCorrectionWeight) …
  neighbourBound: f32,      // n_max: above it α' is scaled by n_max/n_i (jacobiNeighbourBound)
  decompressionRate: f32,   // R ρ0 [kg/(m³ s)]: the most density the density solve takes back per second
  denseDensity: f32,        // above this density [kg/m³] the divergence solve leaves a particle to the density solve
  chebyshevRhoLate: f32,    // … and their ρ after the restart
  chebyshevRestart: u32,    // the correction at which the weights restart
}


// One solve's loop, read by the GPU as the indirect dispatch arguments of the solve's passes: the
// check zeroes `workgroups` once the solve has converged, so the remaining iterations the host
// encoded dispatch nothing. No readback: the CPU never waits for a solve.
struct SolveControl {
  workgroups: vec3u,
  iteration: u32,           // corrections applied so far in this step's solve
}
