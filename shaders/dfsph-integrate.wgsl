// DFSPH, end of the step: the positions move with the velocities the density solve made
// divergence-free to its tolerance, as the walls leave them, v ← the wall-clamped v*, x ← x + dt v
// (shaders/wall-contact.wgsl): the velocity the solves predicted the density with, and no bounce.
// A wall's restitution would turn the push into the floor that the solve is free to give a particle
// resting on it (the clamp takes it back in its prediction) into an upward velocity that no solve
// saw: energy created, most at small dt.
// Writes the state to `current` in sorted order, as the WCSPH force pass does, and the stiffness
// each particle accumulated this step for the next step's warm start (in the same order).

override PISTON: bool = false;
override BODIES: bool = false;  // selects the body contact's part (src/sim/shaders.ts)

@group(0) @binding(0) var<uniform> params: SimParams;
@group(0) @binding(1) var<storage, read> packedPositions: array<vec4f>;  // sorted (x, 1/ρ)
@group(0) @binding(2) var<storage, read_write> velocities: array<vec4f>; // v* (xyz), |a| of the non-pressure terms (w)
@group(0) @binding(3) var<storage, read_write> positionsOut: array<vec4f>;
@group(0) @binding(4) var<storage, read_write> state: StepState;
@group(0) @binding(5) var<storage, read> accumulated: array<vec2f>;
@group(0) @binding(6) var<storage, read_write> warmStart: array<vec2f>;

@compute @workgroup_size(WORKGROUP_SIZE)
fn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) workgroups: vec3u) {
  let i = threadIndex(gid, workgroups);
  if (i >= params.particleCount) { return; }
  let dt = state.dt;
  let v = velocities[i];
  let x = packedPositions[i].xyz;
  let clamped = wallClampedVelocity(x, v.xyz, dt);
  // wallContact only rounds x + dt v onto the face here (and counts escapes).
  let moved = wallContact(x + clamped * dt, clamped, dt);
  positionsOut[i] = vec4f(moved.x, 0.0);
  velocities[i] = vec4f(moved.v, v.w);
  // The density solve's stiffness per unit dt, so that the next step scales it to its own dt.
  warmStart[i] = accumulated[i] / vec2f(1.0, dt);
}
