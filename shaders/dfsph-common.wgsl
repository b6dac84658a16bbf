// Shared by the DFSPH passes (src/physics/dfsph.ts, src/reference/dfsph.ts): their uniforms and the
// loop control of one solve.

// Host layout: DFSPH_PARAMS in src/sim/uniforms.ts.
struct DfsphParams {
  workgroups: vec2u,        // one thread per particle, as the host folds the dispatch (x, y)
  iterationLimit: vec2u,    // corrections the host encoded per step (divergence, density): at most maxIterations
  partialCount: u32,        // workgroups of that dispatch: the error sums the check reduces
  densityTolerance: f32,    // η: mean max(ρ* − ρ0, 0)/ρ0
  divergenceTolerance: f32, // η_v: mean |Dρ/Dt| dt/ρ0
  warmStart: f32,           // fraction of the last step's stiffness a solve starts from
  surfaceDensity: f32,      // below this density [kg/m³] a particle is at a free surface
  divergenceRelaxation: f32, // ω of the divergence solve's Jacobi step
  _pad0: f32,
  _pad1: f32,
}

// One solve's loop, read by the GPU as the indirect dispatch arguments of the solve's passes: the
// check zeroes `workgroups` once the solve has converged, so the remaining iterations the host
// encoded dispatch nothing. No readback: the CPU never waits for a solve.
struct SolveControl {
  workgroups: vec3u,
  iteration: u32,           // corrections applied so far in this step's solve
}
