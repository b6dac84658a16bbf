// 3.0 Force update, then integration and walls, as in the slides' step 3.0: the accelerations of
// force-terms.wgsl, then
//   v ← v + a dt,  x ← x + v dt  (semi-implicit Euler), then the walls.
// Reads the sorted state and writes the new state to the other buffer, in the same (sorted) order,
// so no thread reads a neighbour another thread has already moved.
//
// The step's dt comes from the GPU-side StepState (fixed, or computed by the timestep pass); |a| is
// left in velocity.w for the next adaptive dt.
//
// DFSPH compiles it without PRESSURE and INTEGRATE: the non-pressure accelerations only, and the
// predicted velocity v* = v + a dt written to velocitiesOut (the positions move after the density
// solve, in dfsph-integrate.wgsl).

override INTEGRATE: bool = true;

@group(0) @binding(4) var<storage, read_write> positionsOut: array<vec4f>;
@group(0) @binding(5) var<storage, read_write> velocitiesOut: array<vec4f>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let terms = accelerationsOf(i);
  // Summed in the order the reference sums them.
  var a = terms.pressure + pairTermTotal(terms.pairTerms) + params.gravity;
  if (BODIES) { a += terms.bodies; }
  if (INTERACTION) { a += terms.push; }
  let dt = state.dt;
  let v = terms.v + a * dt;
  if (!INTEGRATE) {
    velocitiesOut[i] = vec4f(v, length(a));
    return;
  }
  let moved = wallContact(terms.x + v * dt, v, dt);
  positionsOut[i] = vec4f(moved.x, 0.0);
  velocitiesOut[i] = vec4f(moved.v, length(a));
}
