// DFSPH convergence check, between an iteration's error pass and its correction: one workgroup
// sums the error pass's per-particle errors to the mean error, and stops the solve once it is at most
// the tolerance after MIN_ITERATIONS corrections, or at the iteration limit the host encoded.
// Stopping zeroes the solve's indirect dispatch arguments, so the passes of the remaining
// iterations do nothing, and records the iterations and the final error in the step state (and,
// when the limit stopped a solve above its tolerance, counts the step as unconverged: the host
// then encodes more iterations, src/sim/dfsph-budget.ts). The factor pass re-arms both solves
// each step (dfsph-factor.wgsl).

override DENSITY_SOLVE: bool = false;
override MIN_ITERATIONS: u32 = 1u;

const CHECK_THREADS: u32 = 256u;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<uniform> dfsph: DfsphParams;
@group(0) @binding(2) var<storage, read> errors: array<f32>;
@group(0) @binding(3) var<storage, read_write> control: array<SolveControl, 2>;  // divergence, density
@group(0) @binding(4) var<storage, read_write> state: StepState;

var<workgroup> sums: array<f32, CHECK_THREADS>;
var<workgroup> running: u32;

fn solveIndex() -> u32 {
  return select(0u, 1u, DENSITY_SOLVE);
}

@compute @workgroup_size(CHECK_THREADS)
fn check(@builtin(local_invocation_index) local: u32) {
  let c = solveIndex();
  if (local == 0u) { running = control[c].workgroups.x; }
  if (workgroupUniformLoad(&running) == 0u) { return; }
  var sum = 0.0;
  for (var k = local; k < params.particleCount; k += CHECK_THREADS) { sum += errors[k]; }
  sums[local] = sum;
  workgroupBarrier();
  for (var stride = CHECK_THREADS / 2u; stride > 0u; stride >>= 1u) {
    if (local < stride) { sums[local] += sums[local + stride]; }
    workgroupBarrier();
  }
  if (local != 0u) { return; }
  let error = sums[0] / f32(params.particleCount);
  let iteration = control[c].iteration;
  let tolerance = select(dfsph.divergenceTolerance, dfsph.densityTolerance, DENSITY_SOLVE);
  let converged = error <= tolerance && iteration >= MIN_ITERATIONS;
  if (converged || iteration >= dfsph.iterationLimit[c]) {
    control[c].workgroups = vec3u(0u);
    let unconverged = select(1u, 0u, error <= tolerance);
    if (DENSITY_SOLVE) {
      state.densityIterations = iteration;
      state.densityError = error;
      state.densityIterationsTotal += iteration;
      state.densityUnconverged += unconverged;
    } else {
      state.divergenceIterations = iteration;
      state.divergenceError = error;
      state.divergenceIterationsTotal += iteration;
      state.divergenceUnconverged += unconverged;
    }
  } else {
    control[c].iteration = iteration + 1u;
    if (DENSITY_SOLVE) { state.densityIterations = iteration + 1u; }
  }
}
