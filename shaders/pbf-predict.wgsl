// PBF 1: predict (Macklin & Müller 2013, Algorithm 1, lines 1–4), before the grid is built: the
// external accelerations move the velocity, the velocity the position,
//   v* = v + dt (g + a_push),   x* = x + dt v*,
// in place in `current`; the grid, the sort and the density pass then run on x*. A particle more
// than h outside the box is counted (an exploding run shows there first); the constraint passes
// put every particle back inside. The velocity's w carries |a| to the time step (pbf-velocity.wgsl).

override INTERACTION: bool = false;

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read_write> positions: array<vec4f>;
@group(0) @binding(2) var<storage, read_write> velocities: array<vec4f>;
@group(0) @binding(3) var<storage, read_write> state: StepState;

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let dt = state.dt;
  let x = positions[i].xyz;
  var v = velocities[i].xyz;
  var a = params.gravity;
  if (INTERACTION) { a += pushAcceleration(x, v); }
  v += dt * a;
  let predicted = x + dt * v;
  let inside = clamp(predicted, params.domainMin, params.domainMax);
  if (any(abs(predicted - inside) > vec3f(params.h))) { atomicAdd(&state.escaped, 1u); }
  positions[i] = vec4f(predicted, 0.0);
  // |a| of the external terms, for the time step's force limit (carried through the reorder).
  velocities[i] = vec4f(v, length(a));
}
